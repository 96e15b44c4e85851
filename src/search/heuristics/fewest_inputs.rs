//! The paper's heuristic 2: prefer the candidate with the fewest input
//! objects, an object counting 1 plus its number of ingredients.

use super::CandidateScore;
use crate::model::graph::UnitId;
use crate::model::problem::Problem;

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
