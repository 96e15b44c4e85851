//! The choice of tree: every tree that makes the goals (one maker chosen
//! for each object a chosen unit needs, among the units already chosen
//! that make it and new ones), searched depth first, each
//! complete tree scheduled below the best makespan so far. A partial tree
//! is cut when the units it already holds cannot be scheduled in less
//! (the lower bound of their own instance, `solve.rs`). The fewest units
//! is not the aim:
//! three short steps on two agents can beat two long ones.

use super::shapes::Shapes;
use super::solve::{Budget, CANNOT};
use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::reachability::Reachability;
use rustc_hash::FxHashMap;

/// A tree as the choice search holds it: its units and which of them makes
/// each needed object.
#[derive(Clone, Debug, Default)]
pub struct Choice {
    /// The units, in the order chosen.
    pub units: Vec<UnitId>,
    /// The maker chosen for each object the units (or the goals) need.
    pub maker: FxHashMap<ObjId, UnitId>,
}

/// The earliest time (fastest pace, any number of agents) each object can
/// be had, over every tree: 0 in the kitchen, else the soonest of its
/// makers, a maker ready when its last required input is. A lower bound on
/// every tree's schedule; also the order in which makers are tried.
pub fn earliest(
    p: &Problem,
    reach: &Reachability,
    fastest: &dyn Fn(UnitId) -> u64,
) -> FxHashMap<ObjId, u64> {
    let mut t: FxHashMap<ObjId, u64> = FxHashMap::default();
    // Bellman-Ford over the runnable units: the values only fall, and each
    // pass fixes at least one more object, so passes end.
    let units: Vec<UnitId> = p
        .foon
        .unit_ids()
        .filter(|&u| reach.unit_can_run(u) && fastest(u) != CANNOT)
        .collect();
    loop {
        let mut changed = false;
        for &u in &units {
            let mut ready = 0u64;
            let mut ok = true;
            for &o in p.required(u) {
                if p.in_kitchen(o) {
                    continue;
                }
                match t.get(&o) {
                    Some(&v) => ready = ready.max(v),
                    None => {
                        ok = false;
                        break;
                    }
                }
            }
            if !ok {
                continue;
            }
            let done = ready.saturating_add(fastest(u));
            for &o in p.foon.made(u) {
                if p.in_kitchen(o) {
                    continue;
                }
                let e = t.entry(o).or_insert(CANNOT);
                if done < *e {
                    *e = done;
                    changed = true;
                }
            }
        }
        if !changed {
            return t;
        }
    }
}

/// Enumerates the trees that make `goals`, calling `visit` on each
/// complete one; `cut(choice)` true prunes a partial tree. Stops when the
/// budget is spent or `visit` returns false. Returns whether every tree
/// was seen (not counting those cut).
#[allow(clippy::too_many_arguments)]
pub fn each_tree(
    p: &Problem,
    reach: &Reachability,
    goals: &[ObjId],
    order: &FxHashMap<ObjId, u64>,
    fastest: &dyn Fn(UnitId) -> u64,
    shapes: &Shapes,
    budget: &mut Budget,
    cut: &mut dyn FnMut(&Choice) -> bool,
    visit: &mut dyn FnMut(&Choice, &mut Budget) -> bool,
) -> bool {
    let mut c = Choice::default();
    let open: Vec<ObjId> = goals
        .iter()
        .copied()
        .filter(|&g| !p.in_kitchen(g))
        .collect();
    let mut stop = false;
    let w = Walk {
        p,
        reach,
        order,
        fastest,
        shapes,
    };
    w.walk(&mut c, open, budget, cut, visit, &mut stop);
    !stop && !budget.stopped
}

/// The walk's fixed inputs.
struct Walk<'a> {
    p: &'a Problem,
    reach: &'a Reachability,
    order: &'a FxHashMap<ObjId, u64>,
    fastest: &'a dyn Fn(UnitId) -> u64,
    shapes: &'a Shapes<'a>,
}

impl Walk<'_> {
    /// The open object to give a maker next: the one that can be had
    /// latest (the longest chain still open), so that the partial tree
    /// holds the recipe's spine before its side dishes and its bound cuts
    /// it high up (ties: the last opened). Every order reaches every tree;
    /// this one only decides which are cut sooner.
    fn next_open(&self, c: &Choice, open: &mut Vec<ObjId>) -> Option<ObjId> {
        open.retain(|o| !c.maker.contains_key(o));
        let mut best: Option<(u64, usize)> = None;
        for k in (0..open.len()).rev() {
            let t = self.order.get(&open[k]).copied().unwrap_or(CANNOT);
            if best.is_none_or(|(b, _)| t > b) {
                best = Some((t, k));
            }
        }
        best.map(|(_, k)| open.swap_remove(k))
    }

    fn walk(
        &self,
        c: &mut Choice,
        mut open: Vec<ObjId>,
        budget: &mut Budget,
        cut: &mut dyn FnMut(&Choice) -> bool,
        visit: &mut dyn FnMut(&Choice, &mut Budget) -> bool,
        stop: &mut bool,
    ) {
        if *stop || !budget.step() {
            return;
        }
        let Some(o) = self.next_open(c, &mut open) else {
            if !visit(c, budget) {
                *stop = true;
            }
            return;
        };
        let (p, reach, order, fastest) = (self.p, self.reach, self.order, self.fastest);
        // One more unit would pass the bound: the walk and the schedule's
        // search go one call deeper per unit, so the stack bounds the tree.
        if c.units.len() >= super::MAX_UNITS {
            budget.too_large = true;
            budget.stopped = true;
            *stop = true;
            return;
        }
        if cut(c) {
            return;
        }
        // A unit already chosen that also makes `o` may be its maker: a side
        // output (the baking tray the rib ends in) is not bound to the unit
        // that brought it, or the tree whose tray comes from the first
        // pick-and-place would be missed for one that needs itself.
        let have: Vec<UnitId> = c
            .units
            .iter()
            .copied()
            .filter(|&u| p.foon.made(u).contains(&o) && !p.required(u).contains(&o))
            .collect();
        for u in have {
            c.maker.insert(o, u);
            self.walk(c, open.clone(), budget, cut, visit, stop);
            c.maker.remove(&o);
            if *stop || budget.stopped {
                return;
            }
        }
        // Makers that can run, soonest first (ties: fewer inputs).
        let mut makers: Vec<(u64, usize, UnitId)> = p
            .foon
            .producers(o)
            .iter()
            .copied()
            .filter(|&u| {
                reach.unit_can_run(u)
                    && fastest(u) != CANNOT
                    && !c.units.contains(&u)
                    && p.foon.made(u).contains(&o)
            })
            .map(|u| {
                let ready = p
                    .required(u)
                    .iter()
                    .filter(|&&i| !p.in_kitchen(i))
                    .map(|i| order.get(i).copied().unwrap_or(CANNOT))
                    .max()
                    .unwrap_or(0);
                (ready.saturating_add(fastest(u)), p.required(u).len(), u)
            })
            .filter(|&(t, _, _)| t != CANNOT)
            .collect();
        makers.sort_unstable();
        // One new maker of each shape: another of the same shape gives
        // trees of the same schedules (`shapes.rs`).
        let mut shapes_tried: Vec<u32> = Vec::new();
        for (_, _, u) in makers {
            // A unit that needs what it makes is no maker of it.
            if p.required(u).contains(&o) {
                continue;
            }
            let shape = self.shapes.of(u);
            if shapes_tried.contains(&shape) {
                continue;
            }
            shapes_tried.push(shape);
            c.maker.insert(o, u);
            c.units.push(u);
            let mut next = open.clone();
            next.extend(
                p.required(u)
                    .iter()
                    .copied()
                    .filter(|&i| !p.in_kitchen(i) && !c.maker.contains_key(&i)),
            );
            self.walk(c, next, budget, cut, visit, stop);
            c.units.pop();
            c.maker.remove(&o);
            if *stop || budget.stopped {
                return;
            }
        }
    }
}
