//! Task trees and their executability.
//!
//! A task tree is executable when its units can be put in an order in which
//! every required input of every unit is in the kitchen or an output of an
//! earlier unit, and the goal is in the kitchen or made by some unit. The
//! check simulates that order (Kahn's algorithm with a counter of unmet inputs
//! per unit), so a tree comes back either with its execution order or with
//! the first unit that cannot run and the input it lacks.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::util::marks::Marks;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The units a search picked for a goal, in the order it picked them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TaskTree {
    /// The object the tree is for.
    pub goal: ObjId,
    /// The units, in the order the search picked them; the check prefers the
    /// reverse as execution order.
    pub units: Vec<UnitId>,
}

/// Why a tree cannot be executed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Blocked {
    /// The unit that cannot run; `None` when the goal itself is neither in
    /// the kitchen nor made by any unit of the tree.
    pub unit: Option<UnitId>,
    /// The required input it lacks (or the goal).
    pub missing: ObjId,
    /// Why it is lacking: nothing in the tree makes it, only this unit does,
    /// or only units that cannot run before this one.
    pub cause: BlockCause,
}

/// Why a required input (or the goal) cannot be had when it is needed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum BlockCause {
    /// Not in the kitchen and made by no unit of the tree.
    NotAvailable,
    /// Made only by this same unit: it needs its own output.
    OwnOutput,
    /// Made only by units of the tree that cannot run before this one.
    Cycle,
}

/// The outcome of checking a tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every unit after the units that make its inputs.
    Executable {
        /// The units in an order in which each can run.
        order: Vec<UnitId>,
    },
    /// Some unit cannot run, or the goal is not made.
    Blocked(Blocked),
}

impl Verdict {
    /// Whether the tree can be executed.
    pub fn is_executable(&self) -> bool {
        matches!(self, Verdict::Executable { .. })
    }
}

impl TaskTree {
    /// The product of the success rates of the tree's motions.
    pub fn probability(&self, p: &Problem) -> f64 {
        self.units.iter().map(|&u| p.success(u)).product()
    }

    /// Simulates the tree from the kitchen. Units become ready in the order a
    /// robot would meet them: the reverse of the order they were picked
    /// (the last unit picked needs only what the kitchen has), the earliest
    /// such unit first.
    pub fn check(&self, p: &Problem) -> Verdict {
        let n = self.units.len();
        // Position in the preferred order: reversed retrieval order.
        let units: Vec<UnitId> = self.units.iter().rev().copied().collect();
        // The units waiting for each object not in the kitchen, as
        // (object, position) pairs packed in a u64 and sorted, so that one
        // object's are a run found by binary search: a tree is small, and a
        // flat sorted list costs far fewer allocations than a map of lists.
        let mut waiting: Vec<u64> = Vec::with_capacity(4 * n);
        let mut unmet = vec![0u32; n];
        for (i, &u) in units.iter().enumerate() {
            for &o in p.required(u) {
                if !p.in_kitchen(o) {
                    unmet[i] += 1;
                    waiting.push(u64::from(o.0) << 32 | i as u64);
                }
            }
        }
        waiting.sort_unstable();
        let mut ready: BinaryHeap<Reverse<usize>> =
            (0..n).filter(|&i| unmet[i] == 0).map(Reverse).collect();
        // The objects made so far that the kitchen does not have: a bit
        // for each object of the FOON (objects/8 bytes, once per check)
        // rather than a hash set (docs/decisions.md, a short command's own
        // costs).
        let mut have = Marks::new(p.foon.objects().len());
        let mut done = vec![false; n];
        let mut order = Vec::with_capacity(n);
        while let Some(Reverse(i)) = ready.pop() {
            done[i] = true;
            order.push(units[i]);
            for &o in p.foon.made(units[i]) {
                if p.in_kitchen(o) || !have.insert(o.index()) {
                    continue;
                }
                for j in waiting_for(&waiting, o) {
                    unmet[j] -= 1;
                    if unmet[j] == 0 {
                        ready.push(Reverse(j));
                    }
                }
            }
        }
        let have = |o: ObjId| have.contains(o.index());
        if order.len() == n {
            if p.in_kitchen(self.goal) || have(self.goal) {
                return Verdict::Executable { order };
            }
            return Verdict::Blocked(Blocked {
                unit: None,
                missing: self.goal,
                cause: BlockCause::NotAvailable,
            });
        }
        // Stuck. Name the root cause where there is one: a unit lacking an
        // input that nothing in the tree makes; otherwise the first stuck unit.
        let mut made = Marks::new(p.foon.objects().len());
        for &u in &units {
            for &o in p.foon.made(u) {
                made.insert(o.index());
            }
        }
        let lacks = |i: usize| {
            p.required(units[i])
                .iter()
                .copied()
                .find(|&o| !p.in_kitchen(o) && !have(o))
                .expect("a stuck unit lacks an input")
        };
        let stuck: Vec<usize> = (0..n).filter(|&i| !done[i]).collect();
        let root = stuck.iter().copied().find_map(|i| {
            p.required(units[i])
                .iter()
                .copied()
                .find(|&o| !p.in_kitchen(o) && !made.contains(o.index()))
                .map(|o| (i, o))
        });
        let (i, missing) = root.unwrap_or_else(|| (stuck[0], lacks(stuck[0])));
        let cause = if !made.contains(missing.index()) {
            BlockCause::NotAvailable
        } else if (0..n)
            .filter(|&m| p.foon.made(units[m]).contains(&missing))
            .all(|m| m == i)
        {
            BlockCause::OwnOutput
        } else {
            BlockCause::Cycle
        };
        Verdict::Blocked(Blocked {
            unit: Some(units[i]),
            missing,
            cause,
        })
    }
}

/// The positions waiting for `o` in `sorted`, (object, position) pairs
/// packed as [`TaskTree::check`] packs them.
fn waiting_for(sorted: &[u64], o: ObjId) -> impl Iterator<Item = usize> + '_ {
    let key = u64::from(o.0) << 32;
    let start = sorted.partition_point(|&x| x < key);
    sorted[start..]
        .iter()
        .take_while(move |&&x| x >> 32 == u64::from(o.0))
        .map(|&x| (x & u64::from(u32::MAX)) as usize)
}
