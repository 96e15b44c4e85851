//! The paper's iterative deepening search: the first candidate unit of every
//! object, explored depth-first with a depth bound (counted in units from the
//! goal) that starts at 0 and grows by 1 until nothing is left unexpanded
//! below it. An explicit stack, so no FOON can overflow the call stack.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use rustc_hash::{FxHashMap, FxHashSet};

/// The tree, and the depth bound at which the search stopped.
///
/// The paper's search tries bounds 0, 1, 2, ... and stops at the first pass
/// that cuts nothing. A pass cuts only where an object that needs a unit lies
/// exactly at the bound, so once a pass cuts nothing every larger bound makes
/// the very same pass; "cuts" is therefore monotone in the bound, and the
/// first bound that cuts nothing is found by doubling and then bisecting.
/// Same tree, same bound, but O(n log n) rather than O(n^2) on a deep FOON
/// (a chain of 100k units).
pub fn retrieve(p: &Problem, goal: ObjId) -> (TaskTree, u32) {
    // Invariant: every bound below `lo` cuts; `hi` (once found) does not.
    let (mut lo, mut hi) = (0u32, None);
    let mut probe = 0u32;
    let mut best = None;
    while hi.is_none() {
        let (units, cut) = bounded(p, goal, probe);
        if cut {
            lo = probe + 1;
            probe = probe.saturating_mul(2).max(1);
        } else {
            hi = Some(probe);
            best = Some(units);
        }
    }
    let mut hi = hi.expect("found");
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        let (units, cut) = bounded(p, goal, mid);
        if cut {
            lo = mid + 1;
        } else {
            hi = mid;
            best = Some(units);
        }
    }
    let units = best.expect("the bound that cuts nothing was run");
    (TaskTree { goal, units }, hi)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::{Motions, Utensils, read_foon_str};

    /// The paper's search as written: bounds 0, 1, 2, ... in turn.
    fn one_by_one(p: &Problem, goal: ObjId) -> (Vec<UnitId>, u32) {
        let mut bound = 0;
        loop {
            let (units, cut) = bounded(p, goal, bound);
            if !cut {
                return (units, bound);
            }
            bound += 1;
        }
    }

    proptest::proptest! {
        /// On random small FOONs (cycles, shared objects, units that need
        /// their own outputs), the bisected search returns what the
        /// one-by-one search returns, for every object as goal.
        #[test]
        fn bisecting_the_bound_changes_nothing(
            units in proptest::collection::vec(
                (proptest::collection::vec(0u8..12, 1..4), proptest::collection::vec(0u8..12, 1..3)),
                1..25,
            ),
            kitchen in proptest::collection::vec(0u8..12, 0..4),
        ) {
            let mut text = String::new();
            for (ins, outs) in &units {
                for i in ins { text.push_str(&format!("O\to{i}\nS\ts\n")); }
                text.push_str("M\tm\n");
                for o in outs { text.push_str(&format!("O\to{o}\nS\ts\n")); }
                text.push_str("//\n");
            }
            let foon = read_foon_str(&text, "t.txt").unwrap();
            let kitchen: Vec<_> = kitchen
                .iter()
                .map(|k| crate::ObjectSpec { label: format!("o{k}"), states: vec!["s".into()], ..Default::default() })
                .collect();
            let p = Problem::new(foon, &kitchen, &Utensils::default(), &Motions::default());
            for g in 0..p.foon.objects().len() as u32 {
                let (tree, bound) = retrieve(&p, ObjId(g));
                proptest::prop_assert_eq!((tree.units, bound), one_by_one(&p, ObjId(g)));
            }
        }
    }
}
