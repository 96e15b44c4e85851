//! Every goal with every algorithm: the rows of the paper's table, with each
//! tree checked and the goal's reachability beside it.

use crate::goal;
use crate::object::{ObjId, ObjectSpec};
use crate::problem::Problem;
use crate::search::explain::CannotMake;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Found, Mode, Retrieval};
use crate::tree::Verdict;
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct Row {
    pub goal: ObjectSpec,
    pub algorithm: Algorithm,
    pub outcome: Outcome,
    /// Time of the search and its check, in seconds.
    pub seconds: f64,
}

#[derive(Clone, Debug)]
pub enum Outcome {
    /// The goal is not an object of the FOON; the message says what is close.
    NotInFoon(String),
    Tree {
        goal: ObjId,
        found: Found,
        verdict: Verdict,
        reachable: bool,
    },
    /// Sound mode: the goal cannot be made from this kitchen, and why.
    CannotMake { goal: ObjId, why: Box<CannotMake> },
}

/// How an experiment searches.
#[derive(Default)]
pub struct Settings {
    pub mode: Mode,
    /// The user's costs, for `min-cost`.
    pub costs: Option<search::cost::MotionCosts>,
}

impl Settings {
    /// The paper's reproduction.
    pub fn paper() -> Settings {
        Settings {
            mode: Mode::Paper,
            costs: None,
        }
    }
}

impl Row {
    pub fn units(&self) -> Option<usize> {
        match &self.outcome {
            Outcome::Tree { found, .. } => Some(found.tree.units.len()),
            Outcome::NotInFoon(_) | Outcome::CannotMake { .. } => None,
        }
    }

    /// Success probability of the tree: the product of its motions' rates.
    pub fn probability(&self, p: &Problem) -> Option<f64> {
        match &self.outcome {
            Outcome::Tree { found, .. } => Some(found.tree.probability(p)),
            _ => None,
        }
    }

    pub fn executable(&self) -> bool {
        matches!(&self.outcome, Outcome::Tree { verdict, .. } if verdict.is_executable())
    }

    pub fn reachable(&self) -> bool {
        matches!(
            &self.outcome,
            Outcome::Tree {
                reachable: true,
                ..
            }
        )
    }
}

/// Runs one search and checks its tree.
pub fn run_one(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    settings: &Settings,
) -> Outcome {
    outcome(
        p,
        reach,
        goal,
        search::retrieve(
            p,
            reach,
            goal,
            algorithm,
            settings.mode,
            settings.costs.as_ref(),
        ),
    )
}

/// [`run_one`], `None` when Ctrl-C stopped the search ([`search::try_retrieve`]).
fn run_one_until_stopped(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    settings: &Settings,
) -> Option<Outcome> {
    let r = search::try_retrieve(
        p,
        reach,
        goal,
        algorithm,
        settings.mode,
        settings.costs.as_ref(),
    )
    .ok()?;
    Some(outcome(p, reach, goal, r))
}

fn outcome(p: &Problem, reach: &Reachability, goal: ObjId, r: Retrieval) -> Outcome {
    match r {
        Retrieval::Tree(found) => {
            let verdict = found.tree.check(p);
            Outcome::Tree {
                goal,
                found,
                verdict,
                reachable: reach.can_make(goal),
            }
        }
        Retrieval::CannotMake(why) => Outcome::CannotMake { goal, why },
    }
}

/// All goals × algorithms, goal by goal.
pub fn run(
    p: &Problem,
    goals: &[ObjectSpec],
    algorithms: &[Algorithm],
    settings: &Settings,
) -> Vec<Row> {
    run_with(p, goals, algorithms, settings, |_, _| {}, &|| false).0
}

/// [`run`], telling `progress` before each search how many are done and
/// which goal comes next, and asking `stop` before each goal; returns the
/// rows of the goals done and whether all were. A search that Ctrl-C stops
/// (under [`crate::interrupt::polling`]: see [`search::try_retrieve`]) ends
/// the run too, without its goal's rows.
pub fn run_with(
    p: &Problem,
    goals: &[ObjectSpec],
    algorithms: &[Algorithm],
    settings: &Settings,
    mut progress: impl FnMut(usize, &str),
    stop: &dyn Fn() -> bool,
) -> (Vec<Row>, bool) {
    let reach = Reachability::compute(p);
    let mut rows = Vec::with_capacity(goals.len() * algorithms.len());
    for spec in goals {
        if stop() {
            return (rows, false);
        }
        let id = goal::find(p, spec);
        // Why a goal cannot be made does not depend on the algorithm: it is
        // worked out once per goal and shared.
        let mut cannot: Option<Box<CannotMake>> = None;
        for &algorithm in algorithms {
            progress(rows.len(), &spec.label);
            let start = Instant::now();
            let returns_a_tree = settings.mode == Mode::Paper && algorithm.is_paper();
            let outcome = match (&id, &cannot) {
                (Ok(g), Some(why)) if !returns_a_tree => Outcome::CannotMake {
                    goal: *g,
                    why: why.clone(),
                },
                (Ok(g), _) => match run_one_until_stopped(p, &reach, *g, algorithm, settings) {
                    Some(outcome) => outcome,
                    None => {
                        // The goal's rows so far go too: a goal is done
                        // with all its algorithms or not at all.
                        rows.truncate(rows.len() - rows.len() % algorithms.len().max(1));
                        return (rows, false);
                    }
                },
                (Err(e), _) => Outcome::NotInFoon(e.to_string()),
            };
            if let Outcome::CannotMake { why, .. } = &outcome {
                cannot = Some(why.clone());
            }
            rows.push(Row {
                goal: spec.clone(),
                algorithm,
                outcome,
                seconds: start.elapsed().as_secs_f64(),
            });
        }
    }
    (rows, true)
}
