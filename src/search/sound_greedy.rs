//! Sound greedy best-first search: where the paper's greedy tree can be
//! executed, that same tree; otherwise candidates are taken in the
//! heuristic's order (ties to the earlier unit) and those that lead into a
//! cycle or a dead end are passed over, backtracking where a choice fails.

use super::andor::{CandidateOrder, Search, Solution};
use super::reachability::Reachability;
use super::score::CandidateScore;
use crate::graph::UnitId;
use crate::object::ObjId;
use crate::problem::Problem;

struct ByScore<'a, S>(&'a S);

impl<S: CandidateScore> CandidateOrder for ByScore<'_, S> {
    fn order(&self, p: &Problem, _: ObjId, candidates: &mut Vec<UnitId>) {
        // A stable sort keeps file order among equal scores.
        candidates.sort_by_cached_key(|&u| self.0.key(p, u));
    }
}

/// The tree's units, or `None` when the goal cannot be made.
pub fn retrieve<S: CandidateScore>(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    score: &S,
) -> Option<Vec<UnitId>> {
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return None;
    }
    let paper = super::greedy::retrieve(p, goal, score);
    if paper.check(p).is_executable() {
        return Some(paper.units);
    }
    let order = ByScore(score);
    let sol = match Search::new(p, reach, &order, false).solve(goal, u32::MAX) {
        Ok(found) => found,
        Err(_) => Search::new(p, reach, &order, true)
            .solve(goal, u32::MAX)
            .expect("the strict search has no budget"),
    }
    .expect("a reachable goal has a tree");
    Some(units_of(p, goal, &sol))
}

/// The units of a solution in the order a search would pick them (from the
/// goal down, breadth first), so that checking it gives a natural order.
pub(super) fn units_of(p: &Problem, goal: ObjId, sol: &Solution) -> Vec<UnitId> {
    let mut units = Vec::new();
    let mut seen = rustc_hash::FxHashSet::default();
    let mut queue = std::collections::VecDeque::from([goal]);
    while let Some(o) = queue.pop_front() {
        let Some(&u) = sol.chosen.get(&o) else {
            continue;
        };
        if !seen.insert(u) {
            continue;
        }
        units.push(u);
        queue.extend(p.required(u).iter().copied());
    }
    units
}
