//! Which objects can be made at all from the kitchen, and at which earliest
//! level: one forward pass over required inputs with a counter of unmet
//! inputs per unit, as relaxed-planning heuristics do. Linear in the FOON.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;

/// Level of each object (0 = in the kitchen) and of each unit (the level its
/// outputs get); `u32::MAX` where unreachable.
#[derive(Clone, Debug)]
pub struct Reachability {
    object_level: Vec<u32>,
    unit_level: Vec<u32>,
}

/// The level of an object or unit that the kitchen cannot lead to.
pub const UNREACHABLE: u32 = u32::MAX;

impl Reachability {
    /// The levels of every object and unit of `p`, from its kitchen.
    pub fn compute(p: &Problem) -> Reachability {
        let f = &p.foon;
        let mut object_level = vec![UNREACHABLE; f.objects().len()];
        let mut unit_level = vec![UNREACHABLE; f.units().len()];
        let mut unmet: Vec<u32> = f.unit_ids().map(|u| p.required(u).len() as u32).collect();
        let mut frontier: Vec<ObjId> = Vec::new();
        for (i, level) in object_level.iter_mut().enumerate() {
            if p.in_kitchen(ObjId(i as u32)) {
                *level = 0;
                frontier.push(ObjId(i as u32));
            }
        }
        let mut ready: Vec<UnitId> = f.unit_ids().filter(|u| unmet[u.index()] == 0).collect();
        let mut level = 0u32;
        loop {
            // Objects that became available release the units waiting on them.
            for &o in &frontier {
                for &u in p.consumers(o) {
                    unmet[u.index()] -= 1;
                    if unmet[u.index()] == 0 {
                        ready.push(u);
                    }
                }
            }
            frontier.clear();
            if ready.is_empty() {
                break;
            }
            level += 1;
            for &u in &ready {
                unit_level[u.index()] = level;
                for &o in f.made(u) {
                    if object_level[o.index()] == UNREACHABLE {
                        object_level[o.index()] = level;
                        frontier.push(o);
                    }
                }
            }
            ready.clear();
        }
        Reachability {
            object_level,
            unit_level,
        }
    }

    /// Whether `o` is in the kitchen or can be made from it.
    pub fn can_make(&self, o: ObjId) -> bool {
        self.object_level[o.index()] != UNREACHABLE
    }

    /// 0 for kitchen objects, n for objects first made by a unit whose inputs
    /// are all of level < n.
    pub fn object_level(&self, o: ObjId) -> u32 {
        self.object_level[o.index()]
    }

    /// The earliest level at which unit `u` can run (1 when the kitchen has all
    /// it requires), or `UNREACHABLE`.
    pub fn unit_level(&self, u: UnitId) -> u32 {
        self.unit_level[u.index()]
    }

    /// Whether unit `u` can run at all, starting from the kitchen.
    pub fn unit_can_run(&self, u: UnitId) -> bool {
        self.unit_level[u.index()] != UNREACHABLE
    }
}
