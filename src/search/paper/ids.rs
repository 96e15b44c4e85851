//! The paper's iterative deepening search: the first candidate unit of every
//! object, explored depth-first with a depth bound (counted in units from the
//! goal) that starts at 0 and grows by 1 until nothing is left unexpanded
//! below it. An explicit stack, so no FOON can overflow the call stack.

use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use crate::util::marks::Marks;

/// The tree, and the depth bound at which the search stopped.
///
/// The paper's search tries bounds 0, 1, 2, ... and stops at the first pass
/// that cuts nothing. One pass (`bounded` in `tests/paper.rs`, the paper's
/// pass as written) is a depth-first walk from the goal that takes the
/// first candidate unit of each object it expands and meets that unit's
/// required inputs one level deeper; an object met again *shallower* than
/// before is expanded again (more may lie within the bound from there), and
/// an object that needs a unit met exactly at the bound is cut. All of it
/// is found by one plain depth-first walk, each object expanded once:
///
/// 1. *Meeting again adds nothing new.* An object met again shallower is
///    never on the walk's current path (those objects lie at depths 0, 1,
///    ..., k and the walk is deeper than each), so its first expansion is
///    over; unless that expansion was cut, it met every input of the
///    object's unit. By induction, before the first cut a re-expansion only
///    meets objects already met. So up to the first cut, the objects met
///    for the first time, in order, with the depths at which they are first
///    met, are those of the plain walk that expands every object once, at
///    its first meeting (and so are the units taken).
/// 2. *Where a pass cuts.* Let `M` be the greatest depth at which the plain
///    walk first meets an object that needs a unit (the goal itself being
///    at 0; no such object: the pass at bound 0 cuts nothing). The pass at
///    bound `M` cuts: were it not to, it would be the plain walk
///    throughout, by 1., which meets such an object at depth `M`. The pass
///    at bound `M + 1` does not: first meetings happen at their plain depth
///    (at most `M`), and a meeting again is shallower than the first one.
///    Once a pass cuts nothing every larger bound makes that same pass, so
///    the bounds that cut are exactly `0..=M`.
///
/// Hence the paper's bound is `M + 1` (0 when the goal needs no unit), and
/// its tree is the units of the plain walk in the order it first takes
/// them: linear in the part of the FOON the goal leads to, where the
/// passes, each re-expanding objects as they were met shallower, took
/// quadratic time on a cyclic FOON. Same tree, same bound, same order:
/// the property test in `tests/paper.rs` runs the passes one by one.
pub fn retrieve(p: &Problem, goal: ObjId) -> (TaskTree, u32) {
    let mut met = Marks::new(p.foon.objects().len());
    let mut taken = Marks::new(p.foon.units().len());
    let mut units = Vec::new();
    // The bound: one more than the deepest object that needs a unit.
    let mut bound = 0u32;
    let mut stack = vec![(goal, 0u32)];
    while let Some((o, d)) = stack.pop() {
        if !met.insert(o.index()) || p.in_kitchen(o) {
            continue;
        }
        let Some(&u) = p.foon.producers(o).first() else {
            continue;
        };
        bound = bound.max(d + 1);
        if taken.insert(u.index()) {
            units.push(u);
        }
        stack.extend(p.required(u).iter().rev().map(|&i| (i, d + 1)));
    }
    (TaskTree { goal, units }, bound)
}
