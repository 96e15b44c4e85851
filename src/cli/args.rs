//! Arguments shared by several commands: where the data comes from, which
//! goal, how FOON files are read.

use clap::Args;
use foon::ReadOptions;
use foon::formats::OnBadUnit;
use foon::limits::MemoryLimit;
use foon::print::readable;
use foon::{Dataset, Error, Goal, Identity, Input, Inputs, Level, ObjId, ObjectSpec};
use std::path::PathBuf;

/// Where the data comes from. Without any of these, the example FOON
/// embedded in the binary is used.
#[derive(Args, Clone, Debug)]
pub struct DataArgs {
    /// Directory holding FOON.txt, kitchen.json, goal_nodes.json, motion.txt, utensils.txt.
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// The FOON (overrides the one in --data): plain, ID'd or JSON, a directory of them, or - for standard input.
    #[arg(long, value_name = "FILE")]
    pub foon: Option<PathBuf>,
    /// The kitchen: a JSON list of objects.
    #[arg(long, value_name = "FILE")]
    pub kitchen: Option<PathBuf>,
    /// The goals: a JSON list of objects.
    #[arg(long, value_name = "FILE")]
    pub goals: Option<PathBuf>,
    /// Motion success rates: motion<TAB>rate per line, or a JSON object of motion → rate.
    #[arg(long, value_name = "FILE")]
    pub motions: Option<PathBuf>,
    /// Utensil labels, one per line.
    #[arg(long, value_name = "FILE")]
    pub utensils: Option<PathBuf>,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// The files a picture uses: the FOON, the kitchen (whether an object was
/// there before the units ran), the motions (success rates) and the
/// utensils (required inputs). No goals: `draw` has none.
#[derive(Args, Clone, Debug)]
pub struct PictureDataArgs {
    /// Directory holding FOON.txt, kitchen.json, motion.txt, utensils.txt.
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// The FOON (overrides the one in --data): plain, ID'd or JSON, a directory of them, or - for standard input.
    #[arg(long, value_name = "FILE")]
    pub foon: Option<PathBuf>,
    /// The kitchen: a JSON list of objects (drawn at the top when a unit uses them).
    #[arg(long, value_name = "FILE")]
    pub kitchen: Option<PathBuf>,
    /// Motion success rates, printed under each motion: motion<TAB>rate per line.
    #[arg(long, value_name = "FILE")]
    pub motions: Option<PathBuf>,
    /// Utensil labels, one per line.
    #[arg(long, value_name = "FILE")]
    pub utensils: Option<PathBuf>,
    #[command(flatten)]
    pub read: ReadArgs,
}

impl PictureDataArgs {
    /// The same as [`DataArgs`], the goals left to the data directory.
    pub fn data_args(&self) -> DataArgs {
        DataArgs {
            data: self.data.clone(),
            foon: self.foon.clone(),
            kitchen: self.kitchen.clone(),
            goals: None,
            motions: self.motions.clone(),
            utensils: self.utensils.clone(),
            read: self.read,
        }
    }
}

/// The files `shape` uses: the FOON and the utensils (the utensil rule
/// decides which inputs are required). The kitchen, goals and motions play
/// no part in the figures.
#[derive(Args, Clone, Debug)]
pub struct ShapeDataArgs {
    /// Directory holding FOON.txt and utensils.txt.
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// The FOON (overrides the one in --data): plain, ID'd or JSON, a directory of them, or - for standard input.
    #[arg(long, value_name = "FILE")]
    pub foon: Option<PathBuf>,
    /// Utensil labels, one per line.
    #[arg(long, value_name = "FILE")]
    pub utensils: Option<PathBuf>,
    #[command(flatten)]
    pub read: ReadArgs,
}

impl ShapeDataArgs {
    /// The same as [`DataArgs`], the other files left to the data directory.
    pub fn data_args(&self) -> DataArgs {
        DataArgs {
            data: self.data.clone(),
            foon: self.foon.clone(),
            kitchen: None,
            goals: None,
            motions: None,
            utensils: self.utensils.clone(),
            read: self.read,
        }
    }
}

/// Level of detail of the graph (applies to every object as it is read).
#[derive(Args, Clone, Copy, Debug)]
pub struct LevelArg {
    /// Level of detail: 3 = full object, 2 = label and states, 1 = label only.
    #[arg(long, default_value = "3", value_name = "1|2|3")]
    pub level: Level,
}

impl DataArgs {
    /// The library's inputs, with `costs` for min-cost.
    pub fn inputs(&self, costs: Option<&PathBuf>) -> Inputs {
        let one = |p: &Option<PathBuf>| p.clone().map(Input::from_arg);
        Inputs {
            dir: self.data.clone(),
            foon: self.foon.clone().map(Input::from_arg).into_iter().collect(),
            kitchen: one(&self.kitchen),
            goals: one(&self.goals),
            motions: one(&self.motions),
            utensils: one(&self.utensils),
            costs: costs.cloned().map(Input::from_arg),
            read: self.read.options(),
        }
    }

    /// Loads the dataset, warning about motions the motion list lacks.
    pub fn load(&self) -> Result<Dataset, Error> {
        self.load_with_costs(None)
    }

    /// [`DataArgs::load`], with the user's costs.
    pub fn load_with_costs(&self, costs: Option<&PathBuf>) -> Result<Dataset, Error> {
        let data = Dataset::load(&self.inputs(costs))?;
        warn_skipped(&data.reads);
        let unknown = data.unknown_motions();
        if !unknown.is_empty() {
            let n = unknown.len();
            super::out::warn_line(&format!(
                "warning: {} used by the FOON {} not in the motion list ({}); {} success rate {}",
                readable::count(n, "motion"),
                if n == 1 { "is" } else { "are" },
                readable::bounded(&unknown, readable::LIST_MAX, ", "),
                if n == 1 { "it gets" } else { "they get" },
                readable::probability(foon::UNKNOWN_MOTION_RATE)
            ));
        }
        Ok(data)
    }
}

/// Says on standard error that what was named was judged against the
/// embedded example FOON, when that FOON lacks some of it.
pub fn say_reference(r: &foon::Reference, what: &str) {
    if let Some(w) = foon::print::reference::warning(r, what) {
        super::out::warn_line(&w);
    }
}

/// Which goal.
#[derive(Args)]
pub struct GoalArgs {
    /// The goal: a label from the goal list, or of a finished dish in the FOON.
    #[arg(long, required_unless_present = "goal_json")]
    pub goal: Option<String>,
    /// The goal as a JSON object {"label", "states", "ingredients", "container"}.
    #[arg(long, value_name = "JSON", conflicts_with = "goal")]
    pub goal_json: Option<String>,
}

impl GoalArgs {
    /// The goal as the library takes it.
    pub fn goal(&self) -> Result<Goal, Error> {
        match (&self.goal, &self.goal_json) {
            (_, Some(text)) => goal_json(text),
            (Some(label), None) => Ok(Goal::Label(label.clone())),
            (None, None) => unreachable!("clap requires one of them"),
        }
    }

    /// The goal object in `data`.
    pub fn resolve(&self, data: &Dataset) -> Result<(ObjId, ObjectSpec), Error> {
        data.goal(&self.goal()?)
    }
}

/// A goal given by `--goal-json`.
pub fn goal_json(text: &str) -> Result<Goal, Error> {
    let spec: ObjectSpec = serde_json::from_str(text).map_err(|e| {
        Error::Usage(format!(
            "--goal-json: {e}; expected {{\"label\", \"states\", \"ingredients\", \"container\"}}"
        ))
    })?;
    Ok(Goal::Object(spec))
}

/// How FOON files are read by the authoring commands.
#[derive(Args, Clone, Copy, Debug)]
pub struct ReadArgs {
    #[command(flatten)]
    pub level: LevelArg,
    /// Leave out defective units (a broken line, no motion line) with a warning naming file and line, instead of stopping.
    #[arg(long)]
    pub skip_bad_units: bool,
    /// Memory the read may use, in MiB (2^20 bytes); a FOON that needs more is refused.
    /// Default: what the machine has available (MemAvailable).
    #[arg(long, value_name = "MiB")]
    pub memory_limit: Option<u64>,
    /// Which objects are one object: course = label, states, ingredients and the last [..] line;
    /// fine = also the word before each {..} and [..] (on [plate] is not in [plate]) and every [..] line, as the lab's FOON_API.
    #[arg(long, default_value = "course", value_name = "course|fine")]
    pub identity: Identity,
}

impl ReadArgs {
    /// The library's read options.
    pub fn options(&self) -> ReadOptions {
        ReadOptions {
            level: self.level.level,
            on_bad_unit: if self.skip_bad_units {
                OnBadUnit::Skip
            } else {
                OnBadUnit::Fail
            },
            memory_limit: self.memory_limit.map(MemoryLimit::megabytes),
            identity: self.identity,
        }
    }
}

/// Paths or `-` as the library's inputs.
pub fn inputs(paths: &[PathBuf]) -> Vec<Input> {
    paths.iter().cloned().map(Input::from_arg).collect()
}

/// Warns about the units a read left out: the first
/// [`readable::LIST_MAX`], then how many more.
pub fn warn_skipped(reads: &[foon::FileRead]) {
    let all: Vec<_> = reads.iter().flat_map(|r| &r.skipped).collect();
    for e in all.iter().take(readable::LIST_MAX) {
        super::out::warn_line(&format!("warning: skipped a defective unit: {e}"));
    }
    if all.len() > readable::LIST_MAX {
        super::out::warn_line(&format!(
            "warning: {} defective units skipped",
            readable::more(all.len() - readable::LIST_MAX)
        ));
    }
}
