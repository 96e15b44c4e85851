//! Makers of the same shape: units that the schedule cannot tell apart.
//!
//! Two units have the same shape when they take the same inputs that are
//! not in the kitchen, make the same objects (kitchen ones aside), take the
//! same time and succeed at the same rate on every agent, and handle the
//! same containers in every tree (the same places of their objects, and the
//! same labels among the FOON's places). Swapping two such units in a tree
//! gives a tree, and the same instance up to the order of its units: the
//! same schedules. So where several units not yet in a partial tree could
//! make an open object, trying one of each shape reaches, for every tree,
//! one of the same makespan (the swap keeps the partial tree, which holds
//! neither); the others are not walked (`trees.rs`).

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::util::intern::Sym;
use rustc_hash::{FxHashMap, FxHashSet};
use std::cell::RefCell;

/// What the schedule reads of a unit.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct Key {
    /// Duration on each agent.
    dur: Vec<u64>,
    /// Success rate on each agent (its bits: compared exactly).
    rate: Vec<u64>,
    /// Required inputs not in the kitchen, sorted.
    needs: Vec<ObjId>,
    /// Objects made not in the kitchen, sorted.
    made: Vec<ObjId>,
    /// The places its objects are in, sorted.
    places: Vec<Sym>,
    /// Its objects' labels that are places anywhere in the FOON, sorted.
    holders: Vec<Sym>,
}

/// Each unit's shape, looked up once.
pub struct Shapes<'a> {
    p: &'a Problem,
    agents: usize,
    dur: &'a dyn Fn(UnitId, usize) -> u64,
    rate: &'a dyn Fn(UnitId, usize) -> f64,
    /// Every place an object of the FOON is in: a tree's places are among
    /// them.
    every_place: FxHashSet<Sym>,
    ids: RefCell<FxHashMap<UnitId, u32>>,
    keys: RefCell<FxHashMap<Key, u32>>,
}

impl<'a> Shapes<'a> {
    /// Shapes over `agents` agents, `dur` and `rate` giving each unit's
    /// duration and success rate on each.
    pub fn new(
        p: &'a Problem,
        agents: usize,
        dur: &'a dyn Fn(UnitId, usize) -> u64,
        rate: &'a dyn Fn(UnitId, usize) -> f64,
    ) -> Shapes<'a> {
        let every_place = p
            .foon
            .objects()
            .iter()
            .filter_map(|o| o.container())
            .collect();
        Shapes {
            p,
            agents,
            dur,
            rate,
            every_place,
            ids: RefCell::default(),
            keys: RefCell::default(),
        }
    }

    /// The shape of `u`: equal for two units exactly when they have the
    /// same shape.
    pub fn of(&self, u: UnitId) -> u32 {
        if let Some(&s) = self.ids.borrow().get(&u) {
            return s;
        }
        let key = self.key(u);
        let mut keys = self.keys.borrow_mut();
        let next = keys.len() as u32;
        let s = *keys.entry(key).or_insert(next);
        self.ids.borrow_mut().insert(u, s);
        s
    }

    fn key(&self, u: UnitId) -> Key {
        let p = self.p;
        let sorted = |mut v: Vec<ObjId>| {
            v.sort_unstable();
            v.dedup();
            v
        };
        let objects = || {
            p.foon
                .inputs(u)
                .iter()
                .chain(p.foon.outputs(u))
                .map(|&o| p.foon.object(o))
        };
        let mut places: Vec<Sym> = objects().filter_map(|o| o.container()).collect();
        places.sort_unstable();
        places.dedup();
        let mut holders: Vec<Sym> = objects()
            .map(|o| o.label())
            .filter(|l| self.every_place.contains(l))
            .collect();
        holders.sort_unstable();
        holders.dedup();
        Key {
            dur: (0..self.agents).map(|a| (self.dur)(u, a)).collect(),
            rate: (0..self.agents)
                .map(|a| (self.rate)(u, a).to_bits())
                .collect(),
            needs: sorted(
                p.required(u)
                    .iter()
                    .copied()
                    .filter(|&o| !p.in_kitchen(o))
                    .collect(),
            ),
            made: sorted(
                p.foon
                    .made(u)
                    .iter()
                    .copied()
                    .filter(|&o| !p.in_kitchen(o))
                    .collect(),
            ),
            places,
            holders,
        }
    }
}
