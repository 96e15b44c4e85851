//! The paper's iterative deepening search: the first candidate unit of every
//! object, explored depth-first with a depth bound (counted in units from the
//! goal) that starts at 0 and grows by 1 until nothing is left unexpanded
//! below it. An explicit stack, so no FOON can overflow the call stack.

use crate::graph::UnitId;
use crate::object::ObjId;
use crate::problem::Problem;
use crate::tree::TaskTree;
use rustc_hash::{FxHashMap, FxHashSet};

/// The tree, and the depth bound at which the search stopped.
pub fn retrieve(p: &Problem, goal: ObjId) -> (TaskTree, u32) {
    let mut bound = 0u32;
    loop {
        let (units, cut) = bounded(p, goal, bound);
        if !cut {
            return (TaskTree { goal, units }, bound);
        }
        bound += 1;
    }
}

/// One depth-limited pass; `cut` says whether some object that needed a unit
/// lay at the bound.
fn bounded(p: &Problem, goal: ObjId, bound: u32) -> (Vec<UnitId>, bool) {
    // Shallowest depth at which each object was met: meeting it again
    // shallower re-opens it, since more lies within the bound from there.
    let mut depth: FxHashMap<ObjId, u32> = FxHashMap::default();
    let mut taken: FxHashSet<UnitId> = FxHashSet::default();
    let mut units = Vec::new();
    let mut cut = false;
    let mut stack = vec![(goal, 0u32)];
    while let Some((o, d)) = stack.pop() {
        match depth.get(&o) {
            Some(&seen) if seen <= d => continue,
            _ => {
                depth.insert(o, d);
            }
        }
        if p.in_kitchen(o) {
            continue;
        }
        let Some(&u) = p.foon.producers(o).first() else {
            continue;
        };
        if d == bound {
            cut = true;
            continue;
        }
        if taken.insert(u) {
            units.push(u);
        }
        stack.extend(p.required(u).iter().rev().map(|&i| (i, d + 1)));
    }
    (units, cut)
}
