//! "Cannot be made because…": for a goal the kitchen cannot lead to, a short
//! derivation a person can follow, in the manner of pubgrub's reports —
//! causes first, each numbered, the conclusion last — the objects on which
//! every route fails, and the fewest objects whose addition to the kitchen
//! would make the goal possible.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::exact::cost::UnitCost;
use crate::search::exact::optimal::minimal_plan;
use crate::search::reachability::Reachability;
use crate::search::relaxed::RelaxedTask;
use rustc_hash::{FxHashMap, FxHashSet};

/// Why a goal cannot be made. Structure only: `emit::why_not` words it.
#[derive(Clone, Debug)]
pub struct CannotMake {
    /// The goal that cannot be made.
    pub goal: ObjId,
    /// The derivation, causes first: each cause cites only earlier ones, and
    /// the last is the goal's.
    pub causes: Vec<Cause>,
    /// Objects that cannot be made whose causes are left out (beyond
    /// [`MAX_CAUSES`]).
    pub hidden: usize,
    /// Objects on which every route fails: not in the kitchen and made by
    /// no unit, or where a cycle closes, and the kitchen additions.
    pub blockers: Vec<ObjId>,
    /// The fewest objects to add to the kitchen for the goal to become
    /// possible, when that was cheap to find.
    pub additions: Option<Vec<ObjId>>,
}

/// Why one object cannot be made.
#[derive(Clone, Debug)]
pub struct Cause {
    /// The object that cannot be made.
    pub object: ObjId,
    /// The units that make it, each with the first required input it
    /// lacks; empty when no unit makes it.
    pub units: Vec<Lack>,
}

/// A unit that makes the object being explained, and the first required input
/// it lacks.
#[derive(Clone, Debug)]
pub struct Lack {
    /// A unit that makes the object.
    pub unit: UnitId,
    /// Its first required input that cannot be made.
    pub input: ObjId,
    /// How that input is accounted for.
    pub cite: Cite,
}

/// How a lacking input is accounted for.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Cite {
    /// It is the object being explained: the unit needs its own output.
    Itself,
    /// By the cause at this index of `causes`.
    Cause(usize),
    /// It needs, in turn, the object being explained: a cycle.
    Cycle,
    /// Among the hidden causes.
    Hidden,
}

/// At most this many causes are kept; the rest are counted.
pub const MAX_CAUSES: usize = 12;

/// Explains why `goal`, which the kitchen cannot lead to, cannot be made.
pub fn cannot_make(p: &Problem, reach: &Reachability, goal: ObjId) -> CannotMake {
    // Post-order walk over the objects that cannot be made, from the goal:
    // each object is explained after the objects its explanation cites.
    let mut place: FxHashMap<ObjId, Option<usize>> = FxHashMap::default();
    let mut on_stack: FxHashSet<ObjId> = FxHashSet::default();
    let mut causes: Vec<Cause> = Vec::new();
    let mut blockers = Vec::new();
    let mut hidden = 0usize;
    let mut stack: Vec<(ObjId, bool)> = vec![(goal, false)];
    while let Some((o, expanded)) = stack.pop() {
        if place.contains_key(&o) {
            continue;
        }
        let failing = failing_units(p, reach, o);
        if !expanded {
            on_stack.insert(o);
            stack.push((o, true));
            for &(_, lacks) in failing.iter().rev() {
                if !place.contains_key(&lacks) && !on_stack.contains(&lacks) {
                    stack.push((lacks, false));
                }
            }
            continue;
        }
        on_stack.remove(&o);
        let units: Vec<Lack> = failing
            .iter()
            .map(|&(unit, input)| Lack {
                unit,
                input,
                cite: if input == o {
                    Cite::Itself
                } else {
                    match place.get(&input) {
                        Some(Some(i)) => Cite::Cause(*i),
                        Some(None) => Cite::Hidden,
                        None => Cite::Cycle,
                    }
                },
            })
            .collect();
        // No unit makes it, or every route leads back to it (or to an
        // object still being explained above it): a cycle closes here.
        if units
            .iter()
            .all(|l| matches!(l.cite, Cite::Itself | Cite::Cycle))
        {
            blockers.push(o);
        }
        if causes.len() < MAX_CAUSES || o == goal {
            place.insert(o, Some(causes.len()));
            causes.push(Cause { object: o, units });
        } else {
            hidden += 1;
            place.insert(o, None);
        }
    }
    let additions = kitchen_additions(p, reach, goal);
    // Each object of the fewest additions blocks some route the derivation,
    // which follows only the first missing input of each unit, may not show.
    for &o in additions.iter().flatten() {
        if !blockers.contains(&o) {
            blockers.push(o);
        }
    }
    CannotMake {
        goal,
        causes,
        hidden,
        blockers,
        additions,
    }
}

/// The producers of `o` with the first required input each lacks.
fn failing_units(p: &Problem, reach: &Reachability, o: ObjId) -> Vec<(UnitId, ObjId)> {
    p.foon
        .producers(o)
        .iter()
        .filter_map(|&u| {
            let lacks = p
                .required(u)
                .iter()
                .copied()
                .find(|&i| !reach.can_make(i))?;
            Some((u, lacks))
        })
        .collect()
}

/// Beyond this many units relevant to the goal, additions are not sought.
pub const ADDITIONS_LIMIT: usize = 5_000;

/// The fewest kitchen additions that make `goal` possible: the optimal plan
/// of the delete-free task in which every unit is free and putting an
/// object in the kitchen costs 1 (a tie-break towards fewer units, units at
/// 1e-6, made the search prove the fewest units among all the fewest
/// additions: 180 ms for two dishes of the shared FOON instead of 1 ms). What may be put there: objects that no
/// unit makes, and objects that can only be made from themselves (they lie
/// on a cycle of objects that cannot be made) — things a kitchen could
/// stock, not the goal or a half-made dish, either of which would trivially
/// do.
fn kitchen_additions(p: &Problem, reach: &Reachability, goal: ObjId) -> Option<Vec<ObjId>> {
    struct NearlyFree;
    impl UnitCost for NearlyFree {
        fn cost(&self, _: &Problem, _: UnitId) -> f64 {
            0.0
        }
    }
    let mut task = RelaxedTask::build_within(p, goal, |_| true, &NearlyFree, ADDITIONS_LIMIT)?;
    let real = task.n_actions();
    let on_cycle = on_unreachable_cycle(&task, reach);
    let buyable: Vec<bool> = task
        .facts
        .iter()
        .enumerate()
        .map(|(f, &o)| o != goal && (on_cycle[f] || p.foon.producers(o).is_empty()))
        .collect();
    task.add_purchases(1.0, &buyable);
    if !closure_reaches_goal(&task) {
        return None;
    }
    let (plan, _) = minimal_plan(&task);
    let mut bought: Vec<ObjId> = plan
        .iter()
        .filter(|&&a| a as usize >= real)
        .map(|&a| task.facts[a as usize - real])
        .collect();
    bought.sort();
    Some(bought)
}

/// Which facts lie on a cycle of facts that cannot be made (each needs,
/// through the units that make it, another fact of the cycle): Tarjan's
/// strongly connected components ([`crate::util::scc`]).
pub(crate) fn on_unreachable_cycle(task: &RelaxedTask, reach: &Reachability) -> Vec<bool> {
    let n = task.n_facts();
    let dead = |f: u32| !reach.can_make(task.facts[f as usize]);
    // Edges fact -> the unmakeable facts its makers need.
    let mut pairs = Vec::new();
    for a in 0..task.units.len() {
        for &f in task.add.row(a) {
            if dead(f) {
                for &g in task.pre.row(a) {
                    if dead(g) {
                        pairs.push((f, g));
                    }
                }
            }
        }
    }
    crate::util::scc::on_cycle(&crate::util::csr::Csr::from_pairs(n, &pairs))
}

pub(crate) fn closure_reaches_goal(task: &RelaxedTask) -> bool {
    let mut c = crate::search::relaxed::Closure::new(task);
    for a in 0..task.n_actions() as u32 {
        c.allow(a, true);
    }
    c.goal_reached()
}
