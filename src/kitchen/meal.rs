//! A meal: several goals made by one tree, and how much smaller it is than
//! the goals' own trees together.

use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::exact::cost::MotionCosts;
use crate::search::meal::{MealCannotMake, MealFound, MealRetrieval, meal_verdict, retrieve_meal};
use crate::search::reachability::Reachability;
use crate::search::{Algorithm, Mode, Retrieval, retrieve};
use std::time::Instant;

/// One meal, one algorithm: what the search gave.
#[derive(Clone, Debug)]
pub struct MealRow {
    /// The goals as asked for, each once.
    pub goals: Vec<ObjectSpec>,
    /// The algorithm that ran (sound mode).
    pub algorithm: Algorithm,
    /// What it gave.
    pub outcome: MealOutcome,
    /// Per goal, the units of its own tree by the same algorithm (`None`
    /// when it cannot be made).
    pub separate: Vec<Option<usize>>,
    /// Time of the meal's search and its check, in seconds (the separate
    /// searches apart).
    pub seconds: f64,
}

/// What a meal's search gave.
#[derive(Clone, Debug)]
pub enum MealOutcome {
    /// One tree for every goal, checked.
    Tree {
        /// The tree and what the search knows of it.
        found: MealFound,
        /// Executable when every unit runs and every goal is made.
        verdict: Verdict,
    },
    /// Some goal cannot be made: which, and why.
    CannotMake(MealCannotMake),
}

impl MealRow {
    /// Units of the meal's tree, if there is one.
    pub fn units(&self) -> Option<usize> {
        match &self.outcome {
            MealOutcome::Tree { found, .. } => Some(found.units.len()),
            MealOutcome::CannotMake(_) => None,
        }
    }

    /// The goals' own trees together, when every goal has one.
    pub fn separate_total(&self) -> Option<usize> {
        self.separate.iter().copied().sum()
    }

    /// How many units the meal saves over the goals' own trees together
    /// (negative when a heuristic's meal tree is the larger).
    pub fn saving(&self) -> Option<i64> {
        Some(self.separate_total()? as i64 - self.units()? as i64)
    }
}

/// Searches for one tree that makes every goal of `goals` (objects and
/// their specs, as asked) with `algorithm`, sound mode, and each goal's own
/// tree beside it.
pub fn run(
    p: &Problem,
    goals: &[(ObjId, ObjectSpec)],
    algorithm: Algorithm,
    costs: Option<&MotionCosts>,
) -> MealRow {
    let reach = Reachability::compute(p);
    let mut ids: Vec<ObjId> = Vec::new();
    let mut specs: Vec<ObjectSpec> = Vec::new();
    for (g, spec) in goals {
        if !ids.contains(g) {
            ids.push(*g);
            specs.push(spec.clone());
        }
    }
    let start = Instant::now();
    let outcome = match retrieve_meal(p, &reach, &ids, algorithm.spec(), costs) {
        MealRetrieval::Tree(found) => {
            let verdict = meal_verdict(p, &found.goals, &found.units);
            MealOutcome::Tree { found, verdict }
        }
        MealRetrieval::CannotMake(why) => MealOutcome::CannotMake(why),
    };
    let seconds = start.elapsed().as_secs_f64();
    let separate = ids
        .iter()
        .map(
            |&g| match retrieve(p, &reach, g, algorithm, Mode::Sound, costs) {
                Retrieval::Tree(f) => Some(f.tree.units.len()),
                Retrieval::CannotMake(_) => None,
            },
        )
        .collect();
    MealRow {
        goals: specs,
        algorithm,
        outcome,
        separate,
        seconds,
    }
}
