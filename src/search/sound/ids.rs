//! Sound iterative deepening: a true iterative deepening over the AND/OR
//! graph. Candidates in file order, backtracking, no object repeated on a
//! path; the depth bound (in units) starts at 0 and grows by 1, so the first
//! tree found has the least depth any executable tree can have (the goal's
//! reachability level, which also prunes every bound below it at once).

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::reachability::Reachability;
use crate::search::sound::andor::{CandidateOrder, solve_or_strict};

struct FileOrder;

impl CandidateOrder for FileOrder {
    fn order(&self, _: &Problem, _: ObjId, _: &mut Vec<UnitId>) {}
}

/// The chosen units, the depth bound that succeeded, and whether the strict
/// search had to answer; `None` when the goal cannot be made.
pub fn retrieve(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
) -> Option<(Vec<UnitId>, u32, bool)> {
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return None;
    }
    let mut bound = 0;
    loop {
        if let Some((sol, strict)) = solve_or_strict(p, reach, &FileOrder, goal, bound) {
            return Some((sol.units, bound, strict));
        }
        bound += 1;
    }
}
