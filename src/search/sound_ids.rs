//! Sound iterative deepening: a true iterative deepening over the AND/OR
//! graph. Candidates in file order, backtracking, no object repeated on a
//! path; the depth bound (in units) starts at 0 and grows by 1, so the first
//! tree found has the least depth any executable tree can have (the goal's
//! reachability level, which also prunes every bound below it at once).

use super::andor::{CandidateOrder, Search};
use super::reachability::Reachability;
use crate::graph::UnitId;
use crate::object::ObjId;
use crate::problem::Problem;

struct FileOrder;

impl CandidateOrder for FileOrder {
    fn order(&self, _: &Problem, _: ObjId, _: &mut Vec<UnitId>) {}
}

/// The chosen units and the depth bound that succeeded, or `None` when the
/// goal cannot be made.
pub fn retrieve(p: &Problem, reach: &Reachability, goal: ObjId) -> Option<(Vec<UnitId>, u32)> {
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return None;
    }
    let mut bound = 0;
    loop {
        let found = match Search::new(p, reach, &FileOrder, false).solve(goal, bound) {
            Ok(found) => found,
            // Backtracking ran out of budget: the strict search, which only
            // steps to lower levels, succeeds at this bound without it.
            Err(_) => Search::new(p, reach, &FileOrder, true)
                .solve(goal, bound)
                .expect("the strict search has no budget"),
        };
        if let Some(sol) = found {
            return Some((super::sound_greedy::units_of(p, goal, &sol), bound));
        }
        bound += 1;
    }
}
