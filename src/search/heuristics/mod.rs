//! Evaluators, kept apart from the search algorithms (as Fast Downward keeps
//! them): the scores the greedy searches rank candidate units by — the
//! paper's two, [`success_rate`] and [`fewest_inputs`] — and the delete-free
//! estimates the exact search uses, [`h_add`] and [`landmarks`].
//!
//! A new candidate score is one small type implementing [`CandidateScore`]
//! in a file of its own, and one line in [`crate::search::registry`]. Lower
//! keys are preferred; among equal keys the earlier unit (file order) wins,
//! which the strategies guarantee.

pub mod fewest_inputs;
pub mod h_add;
pub mod landmarks;
pub mod success_rate;

pub use fewest_inputs::FewestInputs;
pub use success_rate::SuccessRate;

use crate::model::graph::UnitId;
use crate::model::problem::Problem;

/// How a greedy search ranks the candidate units of an object.
pub trait CandidateScore {
    /// The rank: lower is preferred.
    type Key: Ord;
    /// The rank of `unit`.
    fn key(&self, p: &Problem, unit: UnitId) -> Self::Key;
}

/// A success rate, or any cost, with a total order (for sorting and heaps).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Rate(pub f64);

impl Eq for Rate {}

impl PartialOrd for Rate {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Rate {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The preferred candidate: lowest key, earliest unit on ties.
pub fn best<S: CandidateScore>(p: &Problem, score: &S, candidates: &[UnitId]) -> Option<UnitId> {
    candidates.iter().copied().min_by_key(|&u| score.key(p, u))
}
