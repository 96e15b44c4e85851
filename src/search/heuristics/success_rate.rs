//! The paper's heuristic 1: prefer the candidate whose motion is most
//! likely to succeed (`motion.txt`).

use super::{CandidateScore, Rate};
use crate::model::graph::UnitId;
use crate::model::problem::Problem;

/// Heuristic 1: the highest success rate of the unit's motion.
pub struct SuccessRate;

impl CandidateScore for SuccessRate {
    type Key = std::cmp::Reverse<Rate>;
    fn key(&self, p: &Problem, u: UnitId) -> Self::Key {
        std::cmp::Reverse(Rate(p.success(u)))
    }
}
