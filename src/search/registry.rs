//! One registry of algorithms. Each algorithm is a [`Spec`]: its name and
//! its [`Family`] — the depth-first iterative deepening, a greedy search
//! under a [`Heuristic`], or an exact search for an [`Objective`]. The
//! retrieval dispatches on the family alone, so a new greedy heuristic is
//! one file (its [`CandidateScore`]) and one line: a `Spec` with
//! `Family::Greedy(&TheScore)`, here in [`STANDARD`] or in the caller's own
//! list (see `examples/custom_heuristic.rs`).

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use crate::search::heuristics::{CandidateScore, FewestInputs, SuccessRate};
use crate::search::reachability::Reachability;

/// A greedy search's way of ranking candidates, in both modes. Every
/// [`CandidateScore`] is one.
pub trait Heuristic: Sync {
    /// The paper's greedy tree: one candidate per object, no backtracking.
    fn paper(&self, p: &Problem, goal: ObjId) -> TaskTree;
    /// The sound greedy tree's units and whether the strict search had to
    /// answer, or `None` when the goal cannot be made.
    fn sound(&self, p: &Problem, reach: &Reachability, goal: ObjId) -> Option<(Vec<UnitId>, bool)>;
}

impl<S: CandidateScore + Sync> Heuristic for S {
    fn paper(&self, p: &Problem, goal: ObjId) -> TaskTree {
        crate::search::paper::greedy::retrieve(p, goal, self)
    }
    fn sound(&self, p: &Problem, reach: &Reachability, goal: ObjId) -> Option<(Vec<UnitId>, bool)> {
        crate::search::sound::greedy::retrieve(p, reach, goal, self)
    }
}

/// What an exact search minimises.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Objective {
    /// The number of distinct units.
    Units,
    /// Minus the log of the product of the units' success rates.
    Probability,
    /// The user's cost per motion (every unit 1 without costs).
    UserCost,
}

/// How an algorithm searches.
#[derive(Copy, Clone)]
pub enum Family {
    /// Iterative deepening, candidates in file order.
    DepthFirst,
    /// Greedy best-first under a heuristic.
    Greedy(&'static dyn Heuristic),
    /// The proven optimum of an objective.
    Exact(Objective),
}

impl Family {
    /// One of the paper's families, which paper mode runs as the paper does.
    pub fn is_paper(self) -> bool {
        match self {
            Family::DepthFirst | Family::Greedy(_) => true,
            Family::Exact(_) => false,
        }
    }
}

impl std::fmt::Debug for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Family::DepthFirst => f.write_str("DepthFirst"),
            Family::Greedy(_) => f.write_str("Greedy"),
            Family::Exact(o) => write!(f, "Exact({o:?})"),
        }
    }
}

/// An algorithm: its name (on the command line, in JSON and file names) and
/// how it searches.
#[derive(Copy, Clone, Debug)]
pub struct Spec {
    /// The name, e.g. `gbfs-success`.
    pub name: &'static str,
    /// How it searches.
    pub family: Family,
}

/// The built-in algorithms, in the order of [`crate::Algorithm`]'s variants.
pub const STANDARD: [Spec; 6] = [
    Spec {
        name: "ids",
        family: Family::DepthFirst,
    },
    Spec {
        name: "gbfs-success",
        family: Family::Greedy(&SuccessRate),
    },
    Spec {
        name: "gbfs-inputs",
        family: Family::Greedy(&FewestInputs),
    },
    Spec {
        name: "optimal",
        family: Family::Exact(Objective::Units),
    },
    Spec {
        name: "max-success",
        family: Family::Exact(Objective::Probability),
    },
    Spec {
        name: "min-cost",
        family: Family::Exact(Objective::UserCost),
    },
];
