//! What a retrieval returns: one [`Row`] per goal and algorithm, with its
//! [`Outcome`] — a checked tree, "cannot be made" with the reason, or a goal
//! the FOON does not have — and how the search was asked to run
//! ([`Settings`]). The CLI, the experiment runner and every printer share
//! these types.

use crate::error::GoalError;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::cannot_make::CannotMake;
use crate::search::reachability::Reachability;
use crate::search::{self, Algorithm, Found, Mode, Retrieval};

/// One goal, one algorithm: what the search gave.
#[derive(Clone, Debug)]
pub struct Row {
    /// The goal as asked for.
    pub goal: ObjectSpec,
    /// The algorithm that ran.
    pub algorithm: Algorithm,
    /// What it gave.
    pub outcome: Outcome,
    /// Time of the search and its check, in seconds.
    pub seconds: f64,
}

/// What a search gave.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// The goal is not an object of the FOON; the error says what is close.
    NotInFoon(GoalError),
    /// A tree, checked.
    Tree {
        /// The goal object.
        goal: ObjId,
        /// The tree and what the search knows of it.
        found: Found,
        /// The check's verdict: executable, or where it is blocked.
        verdict: Verdict,
        /// Whether the goal can be made from the kitchen at all.
        reachable: bool,
    },
    /// Sound mode: the goal cannot be made from this kitchen, and why.
    CannotMake {
        /// The goal object.
        goal: ObjId,
        /// The derivation, the blocking objects and the fewest additions.
        why: Box<CannotMake>,
    },
}

/// How an experiment searches.
#[derive(Clone, Debug, Default)]
pub struct Settings {
    /// Sound (the default) or the paper's reproduction.
    pub mode: Mode,
    /// The user's costs, for `min-cost`.
    pub costs: Option<search::exact::cost::MotionCosts>,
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
    /// The number of units of the tree, if there is one.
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

    /// The tree can be executed from the kitchen.
    pub fn executable(&self) -> bool {
        matches!(&self.outcome, Outcome::Tree { verdict, .. } if verdict.is_executable())
    }

    /// The goal can be made from the kitchen at all.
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
    match search::retrieve(
        p,
        reach,
        goal,
        algorithm,
        settings.mode,
        settings.costs.as_ref(),
    ) {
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

/// The mode a row ran in, as printed: the exact searches are the same in
/// both modes, so they are always `sound`.
pub fn effective_mode(algorithm: Algorithm, mode: Mode) -> &'static str {
    match mode {
        Mode::Paper if algorithm.is_paper() => "paper",
        _ => "sound",
    }
}

/// What a goal's trees are called in file names: its label with spaces and
/// `/` made `_` (as the course's code names its tree files).
pub fn file_stem(goal: &ObjectSpec) -> String {
    goal.label.replace([' ', '/'], "_")
}
