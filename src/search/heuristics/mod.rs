//! Scoring of candidate units, kept apart from the search strategies so that a
//! new heuristic is one small type. Lower keys are preferred; among equal
//! keys the earlier unit (file order) wins, which the strategies guarantee.

use crate::model::graph::UnitId;
use crate::model::problem::Problem;

pub trait CandidateScore {
    type Key: Ord;
    fn key(&self, p: &Problem, unit: UnitId) -> Self::Key;
}

/// Heuristic 1: the highest success rate of the unit's motion.
pub struct SuccessRate;

impl CandidateScore for SuccessRate {
    type Key = std::cmp::Reverse<Rate>;
    fn key(&self, p: &Problem, u: UnitId) -> Self::Key {
        std::cmp::Reverse(Rate(p.success(u)))
    }
}

/// Heuristic 2: the fewest input objects, each input counting 1 plus the
/// number of its ingredients (all inputs as written, not only required ones:
/// this is what reproduces the paper's column).
pub struct FewestInputs;

impl CandidateScore for FewestInputs {
    type Key = usize;
    fn key(&self, p: &Problem, u: UnitId) -> usize {
        p.foon
            .inputs(u)
            .iter()
            .map(|&o| 1 + p.foon.object(o).ingredients().len())
            .sum()
    }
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
