//! Every goal with every algorithm: the rows of the paper's table, with each
//! tree checked and the goal's reachability beside it.

pub mod paper;

use crate::answer::{Outcome, Row, Settings, run_one_until_stopped};
use crate::model::goal;
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;
use crate::search::cannot_make::CannotMake;
use crate::search::reachability::Reachability;
use crate::search::{Algorithm, Mode};
use std::time::Instant;

/// All goals × algorithms, goal by goal, telling `progress` before each
/// search how many are done and which goal comes next, and asking `stop` before each goal; returns the
/// rows of the goals done and whether all were. A search that Ctrl-C stops
/// (under [`crate::interrupt::polling`]: see [`crate::search::try_retrieve`])
/// ends the run too, without its goal's rows.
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
                (Err(e), _) => Outcome::NotInFoon(e.clone()),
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
