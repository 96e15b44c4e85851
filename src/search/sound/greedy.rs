//! Sound greedy best-first search: where the paper's greedy tree can be
//! executed, that same tree; otherwise candidates are taken in the
//! heuristic's order (ties to the earlier unit) and those that lead into a
//! cycle or a dead end are passed over, backtracking where a choice fails.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::heuristics::CandidateScore;
use crate::search::reachability::Reachability;
use crate::search::sound::andor::{CandidateOrder, solve_or_strict};

struct ByScore<'a, S>(&'a S);

impl<S: CandidateScore> CandidateOrder for ByScore<'_, S> {
    fn order(&self, p: &Problem, _: ObjId, candidates: &mut Vec<UnitId>) {
        // A stable sort keeps file order among equal scores.
        candidates.sort_by_cached_key(|&u| self.0.key(p, u));
    }
}

/// The tree's units and whether the strict search had to answer, or `None`
/// when the goal cannot be made.
pub fn retrieve<S: CandidateScore>(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    score: &S,
) -> Option<(Vec<UnitId>, bool)> {
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return None;
    }
    let paper = crate::search::paper::greedy::retrieve(p, goal, score);
    if paper.check(p).is_executable() {
        return Some((paper.units, false));
    }
    let (sol, strict) = solve_or_strict(p, reach, &ByScore(score), goal, u32::MAX)
        .expect("a reachable goal has a tree");
    Some((sol.units, strict))
}
