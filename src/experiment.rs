//! Every goal with every algorithm: the rows of the paper's table, with each
//! tree checked and the goal's reachability beside it.

use crate::goal;
use crate::object::{ObjId, ObjectSpec};
use crate::problem::Problem;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Found};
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
}

impl Row {
    pub fn units(&self) -> Option<usize> {
        match &self.outcome {
            Outcome::Tree { found, .. } => Some(found.tree.units.len()),
            Outcome::NotInFoon(_) => None,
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

/// Runs one search (paper mode) and checks its tree.
pub fn run_one(p: &Problem, reach: &Reachability, goal: ObjId, algorithm: Algorithm) -> Outcome {
    let found = search::paper(p, goal, algorithm);
    let verdict = found.tree.check(p);
    Outcome::Tree {
        goal,
        found,
        verdict,
        reachable: reach.can_make(goal),
    }
}

/// All goals × algorithms, goal by goal.
pub fn run(p: &Problem, goals: &[ObjectSpec], algorithms: &[Algorithm]) -> Vec<Row> {
    run_until(p, goals, algorithms, &|| false).0
}

/// [`run`], asking `stop` before each goal; returns the rows of the goals
/// done and whether all were.
pub fn run_until(
    p: &Problem,
    goals: &[ObjectSpec],
    algorithms: &[Algorithm],
    stop: &dyn Fn() -> bool,
) -> (Vec<Row>, bool) {
    let reach = Reachability::compute(p);
    let mut rows = Vec::with_capacity(goals.len() * algorithms.len());
    for spec in goals {
        if stop() {
            return (rows, false);
        }
        let id = goal::find(p, spec);
        for &algorithm in algorithms {
            let start = Instant::now();
            let outcome = match &id {
                Ok(g) => run_one(p, &reach, *g, algorithm),
                Err(e) => Outcome::NotInFoon(e.to_string()),
            };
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
