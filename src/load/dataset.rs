//! A dataset: a FOON with the kitchen, goals, motion rates, utensils and
//! costs beside it, each resolved once from what the caller gave — a file,
//! standard input, text, a data directory's standard file, or the example
//! embedded in the crate — and read once.

use super::files::{self, FileRead, ReadOptions};
use super::input::{Input, Small};
use crate::error::{Error, Result};
use crate::format::{self, OnBadUnit, SuccessRates, Utensils};
use crate::model::level::Level;
use crate::model::lists::MotionCosts;
use crate::model::object::ObjectSpec;
use crate::model::problem::{ObjectWords, Problem};
use crate::util::limits::MemoryLimit;
use std::path::PathBuf;

/// The example FOON written for this project (`examples/kitchen/`): a few
/// recipes with one goal that can be made, one that cannot, and one that
/// needs the utensil rule.
pub mod example {
    /// The FOON, plain dialect.
    pub const FOON: &str = include_str!("../../examples/kitchen/foon.txt");
    /// What the kitchen holds.
    pub const KITCHEN: &str = include_str!("../../examples/kitchen/kitchen.json");
    /// The goals.
    pub const GOALS: &str = include_str!("../../examples/kitchen/goal_nodes.json");
    /// The motions' success rates.
    pub const MOTIONS: &str = include_str!("../../examples/kitchen/motion.txt");
    /// The utensils.
    pub const UTENSILS: &str = include_str!("../../examples/kitchen/utensils.txt");
}

/// The files of a dataset. Each one not given is the data directory's
/// standard file when a directory is given, else the embedded example's.
#[derive(Clone, Debug, Default)]
pub struct Inputs {
    /// A directory holding `FOON.txt`, `kitchen.json`, `goal_nodes.json`,
    /// `motion.txt`, `utensils.txt`.
    pub dir: Option<PathBuf>,
    /// The FOON: files in any form, directories of them, or standard input,
    /// read into one graph (overrides the one in `dir`).
    pub foon: Vec<Input>,
    /// The kitchen: a JSON list of objects.
    pub kitchen: Option<Input>,
    /// The goals: a JSON list of objects.
    pub goals: Option<Input>,
    /// Motion success rates: `motion<TAB>rate` per line.
    pub motions: Option<Input>,
    /// Utensil labels, one per line.
    pub utensils: Option<Input>,
    /// Per-motion costs for `min-cost`: `motion<TAB>cost` per line. Never
    /// taken from `dir` or the example.
    pub costs: Option<Input>,
    /// How the FOON is read: level of detail, defective units, memory.
    pub read: ReadOptions,
}

/// The paper's goal list in a data directory (the shared data's seven
/// goals), beside `goal_nodes.json`.
pub const PAPER_GOALS: &str = "paper_goals.json";

/// One of the dataset's standard files.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum File {
    /// `FOON.txt`.
    Foon,
    /// `kitchen.json`.
    Kitchen,
    /// `goal_nodes.json`.
    Goals,
    /// `motion.txt`.
    Motions,
    /// `utensils.txt`.
    Utensils,
}

impl File {
    /// Its names inside a data directory, the usual one first.
    fn names(self) -> &'static [&'static str] {
        match self {
            File::Foon => &["FOON.txt", "foon.txt"],
            File::Kitchen => &["kitchen.json"],
            File::Goals => &["goal_nodes.json"],
            File::Motions => &["motion.txt"],
            File::Utensils => &["utensils.txt"],
        }
    }

    /// Which small file it is, for bounds and messages (the FOON is not one).
    pub(crate) fn small(self) -> Small {
        match self {
            File::Kitchen => Small::Kitchen,
            File::Goals => Small::Goals,
            File::Motions => Small::Motions,
            File::Utensils | File::Foon => Small::Utensils,
        }
    }

    /// The embedded example's copy.
    fn example(self) -> Input {
        let (name, text) = match self {
            File::Foon => ("foon.txt", example::FOON),
            File::Kitchen => ("kitchen.json", example::KITCHEN),
            File::Goals => ("goal_nodes.json", example::GOALS),
            File::Motions => ("motion.txt", example::MOTIONS),
            File::Utensils => ("utensils.txt", example::UTENSILS),
        };
        Input::text(format!("<example>/{name}"), text)
    }
}

/// Where a file not given comes from.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Fallback {
    /// The data directory's file, which must exist; without a directory the
    /// embedded example's.
    Example,
    /// The data directory's file if it exists; otherwise there is none.
    Optional,
}

impl Inputs {
    /// Refuses standard input named for more than one input (`--foon -
    /// --kitchen -`): it can be read once, and the second input would read
    /// nothing. `also` names the caller's own inputs read from it (`the
    /// tree`).
    pub fn stdin_once(&self, also: &[&str]) -> Result<()> {
        let is_stdin = |i: &Option<Input>| matches!(i, Some(Input::Stdin));
        let mut names: Vec<&str> = Vec::new();
        let foons = self
            .foon
            .iter()
            .filter(|i| matches!(i, Input::Stdin))
            .count();
        names.extend(std::iter::repeat_n("the FOON", foons));
        for (input, name) in [
            (&self.kitchen, "the kitchen"),
            (&self.goals, "the goals"),
            (&self.motions, "the motion list"),
            (&self.utensils, "the utensil list"),
            (&self.costs, "the cost list"),
        ] {
            if is_stdin(input) {
                names.push(name);
            }
        }
        names.extend_from_slice(also);
        if names.len() > 1 {
            return Err(Error::Usage(format!(
                "standard input (-) can be read once, but stands here for {}",
                names.join(" and ")
            )));
        }
        Ok(())
    }

    /// The standard files of a data directory.
    pub fn dir(dir: impl Into<PathBuf>) -> Inputs {
        Inputs {
            dir: Some(dir.into()),
            ..Inputs::default()
        }
    }

    fn given(&self, file: File) -> Option<&Input> {
        match file {
            File::Foon => self.foon.first(),
            File::Kitchen => self.kitchen.as_ref(),
            File::Goals => self.goals.as_ref(),
            File::Motions => self.motions.as_ref(),
            File::Utensils => self.utensils.as_ref(),
        }
    }

    /// Where `file` comes from: as given, else in the data directory, else
    /// by `fallback`.
    pub fn resolve(&self, file: File, fallback: Fallback) -> Result<Option<Input>> {
        if let Some(i) = self.given(file) {
            return Ok(Some(i.clone()));
        }
        if let Some(dir) = &self.dir {
            if dir.is_file() {
                return Err(Error::Usage(format!(
                    "{}: a file, not a data directory (one that holds FOON.txt, kitchen.json, goal_nodes.json, motion.txt and utensils.txt)",
                    crate::error::shown_path(&dir.display().to_string())
                )));
            }
            for n in file.names() {
                let p = dir.join(n);
                if p.exists() {
                    return Ok(Some(Input::Path(p)));
                }
            }
            return match fallback {
                Fallback::Optional => Ok(None),
                Fallback::Example => Err(Error::io(
                    &dir.join(file.names()[0]).display().to_string(),
                    std::io::Error::new(
                        std::io::ErrorKind::NotFound,
                        "no such file in the data directory",
                    ),
                )),
            };
        }
        Ok(match fallback {
            Fallback::Example => Some(file.example()),
            Fallback::Optional => None,
        })
    }

    /// The text of a small `file` as [`Inputs::resolve`] finds it (the
    /// example's when none is given), bounded, with its name.
    pub(crate) fn read_text(
        &self,
        file: File,
        limit: Option<MemoryLimit>,
    ) -> Result<(String, String)> {
        let input = self
            .resolve(file, Fallback::Example)?
            .expect("the example fallback always gives a file");
        Ok((input.read_small(file.small(), limit)?, input.name()))
    }

    /// Whether the FOON is the embedded example: neither a data directory
    /// nor a FOON file was given.
    pub fn uses_example(&self) -> bool {
        self.foon.is_empty() && self.dir.is_none()
    }

    /// The paper's own goal list, `paper_goals.json` in the data directory,
    /// for the paper's experiment when no goal list was given: the data
    /// directory's `goal_nodes.json` holds more goals than the paper ran.
    pub fn paper_goals(&self) -> Option<Input> {
        let p = self.dir.as_ref()?.join(PAPER_GOALS);
        (self.goals.is_none() && p.is_file()).then_some(Input::Path(p))
    }

    /// The goals of [`Inputs::paper_goals`] and the file's name, read as
    /// the goal list is (bounded).
    pub fn read_paper_goals(
        &self,
        limit: Option<MemoryLimit>,
    ) -> Result<Option<(Vec<ObjectSpec>, String)>> {
        let Some(input) = self.paper_goals() else {
            return Ok(None);
        };
        let name = input.name();
        let text = input.read_small(Small::Goals, limit)?;
        Ok(Some((format::read_objects_str(&text, &name)?, name)))
    }

    /// The name of the goal list a load reads: as given, in the data
    /// directory, or the example's.
    pub fn goals_name(&self) -> String {
        match self.resolve(File::Goals, Fallback::Example) {
            Ok(Some(i)) => i.name(),
            _ => "the embedded example's goals".to_string(),
        }
    }

    /// What the data is, for headings: the FOON file, the data directory,
    /// or the embedded example.
    pub fn describe(&self) -> String {
        match (self.foon.first(), &self.dir) {
            (Some(f), _) => f.name(),
            (None, Some(dir)) => dir.display().to_string(),
            (None, None) => "the embedded example".to_string(),
        }
    }
}

/// The small lists a dataset was loaded with, kept for what needs them as
/// lists again (the tree checker, the approximator), so that each file is
/// read once: a second read of standard input would find nothing.
#[derive(Clone, Debug)]
pub struct Lists {
    /// The motion success rates.
    pub motions: SuccessRates,
    /// The utensil labels.
    pub utensils: Utensils,
    /// Whether the kitchen was given rather than the example's.
    pub kitchen_given: bool,
    kitchen: KitchenList,
}

/// The kitchen's objects as read: the load parses them anyway (the
/// problem matches the kitchen by their words), and the approximator needs
/// them again, which used to cost a second read and parse of the file.
#[derive(Clone, Debug)]
struct KitchenList(Vec<ObjectSpec>);

impl Lists {
    /// The kitchen's objects.
    pub fn kitchen(&self) -> Result<Vec<ObjectSpec>> {
        Ok(self.kitchen.0.clone())
    }

    /// The kitchen's objects, borrowed.
    pub(crate) fn kitchen_objects(&self) -> &[ObjectSpec] {
        &self.kitchen.0
    }

    /// These lists with `kitchen` in place of the kitchen.
    pub(crate) fn with_kitchen(&self, kitchen: &[ObjectSpec]) -> Lists {
        Lists {
            kitchen: KitchenList(kitchen.to_vec()),
            kitchen_given: true,
            ..self.clone()
        }
    }
}

/// A problem, its list of goals, and the user's costs.
#[derive(Clone, Debug)]
pub struct Dataset {
    /// The FOON with the kitchen, utensils and motion rates.
    pub problem: Problem,
    /// The goal list.
    pub goals: Vec<ObjectSpec>,
    /// Per-motion costs for `min-cost`, when given.
    pub costs: Option<MotionCosts>,
    /// The FOON files read, with the units each left out.
    pub reads: Vec<FileRead>,
    /// What the data is, for headings.
    pub name: String,
    /// The memory limit it was loaded under (`--memory-limit`, or what the
    /// machine had available); searches and writers check against it too.
    pub memory_limit: Option<MemoryLimit>,
    /// The kitchen, motion and utensil lists as read.
    pub lists: Lists,
}

impl Dataset {
    /// Loads every file of `inputs`, each once.
    pub fn load(inputs: &Inputs) -> Result<Dataset> {
        inputs.stdin_once(&[])?;
        let foon: Vec<Input> = if inputs.foon.is_empty() {
            inputs
                .resolve(File::Foon, Fallback::Example)?
                .into_iter()
                .collect()
        } else {
            inputs.foon.clone()
        };
        // The small files first: a wrong one is found before a long read of
        // the FOON, and each is bounded (see `Input::read_small`).
        // What the machine has available is asked once, here, and every
        // check of this load measures against that: each reading of
        // `/proc/meminfo` is a file the kernel composes afresh.
        let limit = inputs.read.memory_limit.or_else(MemoryLimit::of_machine);
        let read = ReadOptions {
            memory_limit: limit,
            ..inputs.read
        };
        files::check_sizes(&foon, read)?;
        let text = |file: File| inputs.read_text(file, limit);
        let (kitchen_text, kitchen_name) = text(File::Kitchen)?;
        let kitchen_specs = format::read_objects_str(&kitchen_text, &kitchen_name)?;
        let kitchen = ObjectWords::of_specs(&kitchen_specs);
        let (t, n) = text(File::Goals)?;
        let goals = format::read_objects_str(&t, &n)?;
        let (t, n) = text(File::Motions)?;
        let motions: SuccessRates = format::read_motions_str(&t, &n)?;
        let (t, n) = text(File::Utensils)?;
        let utensils: Utensils = format::read_utensils_str(&t, &n)?;
        let costs = match &inputs.costs {
            Some(c) => Some(format::read_costs_str(
                &c.read_small(Small::Costs, limit)?,
                &c.name(),
            )?),
            None => None,
        };
        let (f, reads) = files::read_all(&foon, read, |_| {})?;
        if let Some(l) = limit {
            l.check_room(
                &format!("{}: indexing the units", files::describe(&foon)),
                Problem::bytes_for(&f),
            )?;
        }
        let problem = Problem::with_words(f, &kitchen, &utensils, &motions);
        Ok(Dataset {
            problem,
            goals,
            costs,
            reads,
            name: inputs.describe(),
            memory_limit: limit,
            lists: Lists {
                motions,
                utensils,
                kitchen_given: inputs.kitchen.is_some(),
                kitchen: KitchenList(kitchen_specs),
            },
        })
    }

    /// Loads the standard files of a data directory.
    pub fn load_dir(dir: impl Into<PathBuf>) -> Result<Dataset> {
        Dataset::load(&Inputs::dir(dir))
    }

    /// Loads the dataset with the FOON built at a level of detail; kitchen
    /// entries and goals are matched at that level too.
    pub fn load_at(inputs: &Inputs, level: Level) -> Result<Dataset> {
        let mut i = inputs.clone();
        i.read.level = level;
        Dataset::load(&i)
    }

    /// The embedded example.
    pub fn example() -> Dataset {
        Dataset::load(&Inputs::default()).expect("the embedded example is valid")
    }
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            level: Level::default(),
            on_bad_unit: OnBadUnit::Fail,
            memory_limit: None,
            identity: Default::default(),
        }
    }
}
