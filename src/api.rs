//! The library's front door: what the `foon` command, the Python package
//! and the web page call. Each call takes typed inputs and returns a typed
//! value; none prints, exits or names a command-line flag.

mod approx;
pub mod formats;
mod vectors;
pub use vectors::{CompiledVectors, compile_vectors, compile_vectors_within};
pub mod heuristics;
pub mod print;
use crate::answer::{Outcome, Row, Settings, run_one};
use crate::authoring::{convert, lint, merge, stats};
use crate::check::plan::PlanCheck;
use crate::emit;
use crate::error::{Error, Result};
use crate::experiment;
use crate::format::pddl::{self, plan::PlanStep};
use crate::load::files::{FileRead, Progress, ReadOptions};
use crate::load::{Dataset, Input, Inputs};
use crate::model::graph::UnitId;
use crate::model::object::{ObjId, ObjectSpec};
use crate::search::reachability::Reachability;
use crate::search::{Algorithm, Mode};
pub use approx::{
    ApproxSummary, VECTORS_ENV, answer_json, answer_line, answer_svg, answer_text, load_similarity,
    load_similarity_within, read_recipe, read_recipes, recipes_html, recipes_html_bytes,
    stand_ins_json, stand_ins_text, summary, summary_json, summary_line, write_report,
    write_report_dir,
};
use std::path::{Path, PathBuf};
use std::time::Instant;

mod kitchen;
mod kitchen_questions;
pub use kitchen_questions::{read_human_rates, read_prices};
mod lookup;
mod schedule;
pub use schedule::{
    MAX_AGENTS, MAX_NODES, ScheduleAsk, ScheduleTree, read_agent_motions, read_durations,
    schedule_rates,
};
mod unit_source;
pub use unit_source::UnitSource;
mod trees;
pub use trees::*;
mod reference;
pub use reference::tree_labels;
mod report_files;
pub use report_files::{
    write_consolidation_report, write_experiment_pictures, write_experiment_report,
};

/// A goal as a caller names it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Goal {
    /// A label: the goal list's entry of that label, else the one finished
    /// dish of that label in the FOON; `label#N` is the Nth object (from 1)
    /// of that label that units make, as the ambiguity message numbers them.
    Label(String),
    /// An object given in full, as in `kitchen.json`.
    Object(ObjectSpec),
}

impl From<&str> for Goal {
    fn from(label: &str) -> Goal {
        Goal::Label(label.to_string())
    }
}

impl From<ObjectSpec> for Goal {
    fn from(spec: ObjectSpec) -> Goal {
        Goal::Object(spec)
    }
}

/// The rows of an experiment, and whether every goal was done (an
/// experiment asked to stop returns the goals done so far).
#[derive(Clone, Debug)]
pub struct Experiment {
    /// Goals × algorithms, goal by goal.
    pub rows: Vec<Row>,
    /// False when the run was stopped before the last goal.
    pub complete: bool,
}

/// Which units to draw.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Selection {
    /// Every unit of the FOON.
    All,
    /// Units `START-END` (ids, inclusive) or one unit id, as text.
    Range(String),
    /// The units within `radius` steps of the objects with a label.
    Around {
        /// The label.
        label: String,
        /// Steps: 1 is the units that use or make it.
        radius: u32,
    },
}

/// What [`Dataset::check_plan`] found, with the steps as read.
#[derive(Clone, Debug)]
pub struct PlanReport {
    /// The plan's steps, in its order.
    pub steps: Vec<PlanStep>,
    /// The check of the tree and of the order.
    pub check: PlanCheck,
}

impl Dataset {
    /// The goal object a caller names, and the goal as an object.
    pub fn goal(&self, goal: &Goal) -> Result<(ObjId, ObjectSpec)> {
        match goal {
            Goal::Label(label) => crate::model::goal::resolve(&self.problem, &self.goals, label),
            Goal::Object(spec) => Ok((
                crate::model::goal::find(&self.problem, spec).map_err(Error::Goal)?,
                spec.clone(),
            )),
        }
    }

    /// How the searches run: `mode`, with the dataset's costs. `min-cost`
    /// without costs is an error.
    pub fn settings(&self, algorithms: &[Algorithm], mode: Mode) -> Result<Settings> {
        if self.costs.is_none() && algorithms.contains(&Algorithm::MinCost) {
            return Err(Error::Usage(
                "min-cost needs motion costs (motion<TAB>cost per line)".into(),
            ));
        }
        Ok(Settings {
            mode,
            costs: self.costs.clone(),
        })
    }

    /// Retrieves the task tree of one goal with one algorithm and checks it.
    /// A goal the FOON does not have is an error; one that cannot be made is
    /// an [`Outcome::CannotMake`].
    pub fn search(&self, goal: &Goal, algorithm: Algorithm, mode: Mode) -> Result<Row> {
        let settings = self.settings(&[algorithm], mode)?;
        let (id, spec) = self.goal(goal)?;
        self.check_memory("searching", self.problem.search_bytes())?;
        let p = &self.problem;
        let start = Instant::now();
        let outcome = run_one(p, &Reachability::compute(p), id, algorithm, &settings);
        Ok(Row {
            goal: spec,
            algorithm,
            outcome,
            seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// Every goal of the goal list with every algorithm, goal by goal;
    /// `progress` hears before each search how many are done and which goal
    /// is next, and `stop` is asked before each goal.
    pub fn experiment(
        &self,
        algorithms: &[Algorithm],
        mode: Mode,
        progress: impl FnMut(usize, &str),
        stop: &dyn Fn() -> bool,
    ) -> Result<Experiment> {
        self.experiment_on(&self.goals, algorithms, mode, progress, stop)
    }

    /// [`Dataset::experiment`] over another goal list (the paper's own, for
    /// one: [`Inputs::paper_goals`]).
    pub fn experiment_on(
        &self,
        goals: &[ObjectSpec],
        algorithms: &[Algorithm],
        mode: Mode,
        progress: impl FnMut(usize, &str),
        stop: &dyn Fn() -> bool,
    ) -> Result<Experiment> {
        let settings = self.settings(algorithms, mode)?;
        // The goals are searched one after another: one search at a time.
        self.check_memory("searching", self.problem.search_bytes())?;
        let (rows, complete) =
            experiment::run_with(&self.problem, goals, algorithms, &settings, progress, stop);
        Ok(Experiment { rows, complete })
    }

    /// The goal as a planning task for a classical planner.
    pub fn pddl(&self, goal: ObjId, form: pddl::Form) -> pddl::PddlTask<'_> {
        pddl::PddlTask::build(&self.problem, goal, form)
    }

    /// Writes the goal's planning task as `dir/domain.pddl` and
    /// `dir/problem.pddl`.
    pub fn export_pddl(&self, goal: ObjId, form: pddl::Form, dir: &Path) -> Result<pddl::Written> {
        self.check_memory("sizing the planning task", self.problem.search_bytes())?;
        let need = pddl_bytes(&self.problem, goal, form);
        self.check_memory("writing the planning task", need)?;
        pddl::write(&self.problem, goal, form, dir)
    }

    /// Reads a planner's plan for `goal` and checks it.
    pub fn check_plan(&self, goal: ObjId, plan: &Input) -> Result<PlanReport> {
        let text = plan.read_small(crate::load::input::Small::Plan, self.memory_limit)?;
        self.check_memory("checking the plan", self.problem.search_bytes())?;
        let steps = pddl::plan::read_plan_str(&text, &plan.name(), &self.problem)?;
        let check = crate::check::plan::check(&self.problem, goal, &steps);
        Ok(PlanReport { steps, check })
    }

    /// Whether `goal` cannot be made from the kitchen at all.
    pub fn cannot_make(&self, goal: ObjId) -> bool {
        let p = &self.problem;
        // Reachability: far less than a search, which the callers check for.
        !p.in_kitchen(goal) && !Reachability::compute(p).can_make(goal)
    }

    /// The units a selection names.
    pub fn select(&self, selection: &Selection) -> Result<Vec<UnitId>> {
        let f = &self.problem.foon;
        self.check_memory("selecting units", self.problem.search_bytes())?;
        match selection {
            Selection::All => Ok(f.unit_ids().collect()),
            Selection::Range(r) => crate::model::select::unit_range(f, r),
            Selection::Around { label, radius } => crate::model::select::around(f, label, *radius),
        }
    }

    /// A picture of the selected units, refused beyond `max_units`.
    pub fn draw(&self, selection: &Selection, max_units: usize) -> Result<emit::picture::Picture> {
        let units = self.select(selection)?;
        if units.len() > max_units {
            return Err(Error::TooBig {
                what: crate::error::TooMany::UnitsToDraw,
                count: units.len(),
                limit: max_units,
            });
        }
        // The layout is built whole before a byte is written.
        self.check_memory(
            "drawing the units",
            emit::picture::bytes_for(&self.problem, &units),
        )?;
        let heading = match selection {
            Selection::All => self.name.clone(),
            Selection::Range(r) => format!("{}: units {r}", self.name),
            Selection::Around { label, radius } => format!(
                "{}: units within {} of {label}",
                self.name,
                emit::readable::count(*radius as usize, "step")
            ),
        };
        Ok(emit::picture::of_units(
            &self.problem,
            &units,
            format!("{heading} ({})", emit::readable::count(units.len(), "unit")),
        ))
    }

    /// The figures the generator imitates.
    pub fn shape(&self) -> Result<crate::generate::shape::FoonStats> {
        let need = crate::generate::shape::FoonStats::bytes_for(&self.problem);
        self.check_memory("measuring the shape", need)?;
        Ok(crate::generate::shape::FoonStats::measure(&self.problem))
    }

    /// Refuses a step that needs `need` bytes more than the process holds
    /// when that passes the limit the data was loaded under.
    pub fn check_memory(&self, what: &str, need: u64) -> Result<()> {
        match self.memory_limit {
            Some(l) => l.check_room(&format!("{}: {what}", self.name), need),
            None => Ok(()),
        }
    }

    /// The motions the FOON uses that the motion list lacks.
    pub fn unknown_motions(&self) -> Vec<String> {
        self.problem.unknown_motions().to_vec()
    }
}

/// The memory writing the planning task of `goal` takes, in bytes, found
/// before the task is built: its units and propositions are found as
/// [`pddl::PddlTask::build`] finds them (the units that make the goal, then
/// those that make a required input of a unit taken, kitchen objects aside
/// in the delete-free form; the propositions are their required inputs and
/// outputs), then sized: per proposition its name twice (in the table and
/// in the set of names taken, at most 100 bytes) with the tables' entries,
/// and its line in the domain; per action its comment, name, motion and
/// place and each proposition it names. A quarter more and 64 MB for the
/// tables' and the text's growth (measured at 1M units: 268 MB for a 209
/// MB domain).
fn pddl_bytes(p: &crate::Problem, goal: ObjId, form: pddl::Form) -> u64 {
    let f = &p.foon;
    let units = pddl::relevant_units(p, goal, form);
    let mut fact = vec![false; f.objects().len()];
    let mut facts = vec![goal];
    fact[goal.index()] = true;
    for &u in &units {
        for &o in p.required(u).iter().chain(f.outputs(u)) {
            if !std::mem::replace(&mut fact[o.index()], true) {
                facts.push(o);
            }
        }
    }
    let mut name = vec![0u32; f.objects().len()];
    let mut n: u64 = 1 << 10;
    for &o in &facts {
        let described = f.describe(o).len() as u64;
        let named = described.min(100);
        name[o.index()] = named as u32;
        // The name in the table and in the set, their entries; its line.
        n += 2 * (named + 32) + 64 + 16 + named + described;
    }
    let name = |o: &ObjId| name[o.index()] as u64;
    for &u in &units {
        n += 160 + 2 * pddl::action_name(p, u).len() as u64;
        n += (f.motion_name(u).len() + f.locate(u).len()) as u64;
        n += p.required(u).iter().map(|o| 2 * name(o) + 9).sum::<u64>();
        n += f.outputs(u).iter().map(|o| name(o) + 3).sum::<u64>();
    }
    n * 5 / 4 + (64 << 20)
}

/// What a tree file of a row is called: `output_<algorithm>_<goal>.txt`,
/// the goal as `names` (the names of the run's goals) calls it in files:
/// unique per goal, safe and bounded in length (see
/// `crate::answer::GoalNames`).
pub fn tree_file_name(row: &Row, names: &crate::answer::GoalNames) -> String {
    format!("output_{}_{}.txt", row.algorithm, names.stem(&row.goal))
}

/// What the experiment report calls the picture of `goal`'s tree found by
/// `algorithm`, for a goal alone in its run (a run's goals of one name are
/// told apart as [`tree_file_name`] tells them).
pub fn picture_file_name(goal: &ObjectSpec, algorithm: Algorithm) -> String {
    emit::report::picture_name(&crate::answer::file_stem(goal), algorithm)
}

/// Writes the tree of every row that has one into `dir` as FOON text, in
/// execution order, one file per goal and algorithm ([`tree_file_name`]);
/// returns the files written.
pub fn write_trees(data: &Dataset, rows: &[Row], dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(&dir.display().to_string(), e))?;
    let names = crate::answer::GoalNames::of_rows(rows);
    let mut written = Vec::new();
    for r in rows {
        if let Outcome::Tree { found, verdict, .. } = &r.outcome {
            // Each file is made whole, then written and dropped: refused
            // first when it would not fit beside what is held (issue 27).
            data.check_memory(
                "writing the trees as text (--out)",
                emit::text::foon_bytes_for(&data.problem, &found.tree.units),
            )?;
            let mut text = String::new();
            crate::format::foon_text::write_units(
                &data.problem.foon,
                &emit::display_order(&found.tree, verdict),
                &mut text,
            );
            let path = dir.join(tree_file_name(r, &names));
            crate::util::atomic_write::write_atomic(&path, text.as_bytes())?;
            written.push(path);
        }
    }
    Ok(written)
}

/// Reads subgraphs (files or directories, any form) and merges them into
/// one FOON; nothing is written.
pub fn merge(
    inputs: &[Input],
    opts: ReadOptions,
    progress: impl FnMut(Progress),
) -> Result<(crate::model::graph::Foon, merge::Summary, Vec<FileRead>)> {
    merge::merge(inputs, opts, progress)
}

/// Merges `inputs` and writes the universal FOON to `out` whole.
pub fn merge_into(
    inputs: &[Input],
    out: &Path,
    opts: ReadOptions,
    progress: impl FnMut(Progress),
) -> Result<(merge::Summary, Vec<FileRead>)> {
    merge::merge_into(inputs, out, opts, progress)
}

/// Reads a FOON in any form and writes it in `format`: to `out` (whole), or
/// returned as text.
pub fn convert(
    input: &Input,
    out: Option<&Path>,
    format: convert::Format,
    sources: bool,
    opts: ReadOptions,
) -> Result<(Option<String>, Vec<FileRead>)> {
    convert::convert(input, out, format, sources, opts)
}

/// Counts what FOON files hold and ranks it.
pub fn stats(
    inputs: &[Input],
    top: usize,
    opts: ReadOptions,
) -> Result<(stats::Stats, Vec<FileRead>)> {
    let (f, reads) = crate::load::files::read_all(inputs, opts, |_| {})?;
    if let Some(l) = opts
        .memory_limit
        .or_else(crate::util::limits::MemoryLimit::of_machine)
    {
        let what = format!("{}: counting", crate::load::files::describe(inputs));
        l.check_room(&what, stats::bytes_for(&f))?;
    }
    Ok((stats::stats(&f, top), reads))
}

/// Runs every check of a FOON that its inputs allow.
pub fn lint(inputs: &Inputs) -> Result<lint::Report> {
    lint::run(inputs)
}

/// A synthetic universal FOON, unless `stop` says to stop first.
pub fn generate(
    options: crate::generate::Options,
    stop: &dyn Fn() -> bool,
) -> Option<crate::generate::Generated> {
    crate::generate::generate_until(options, stop)
}

/// [`generate`], telling `progress` between recipes how many units are
/// made (for a progress bar).
pub fn generate_watched(
    options: crate::generate::Options,
    progress: &mut dyn FnMut(usize),
    stop: &dyn Fn() -> bool,
) -> Option<crate::generate::Generated> {
    crate::generate::generate_watched(options, progress, stop)
}
