//! Problems derived from a problem: the same FOON with a "serve" unit that
//! turns several goals into one ([`Problem::with_serve`]), and the same
//! kitchen with some objects added ([`Problem::with_kitchen`]).

use super::Problem;
use crate::model::graph::UnitId;
use crate::model::object::ObjId;

/// The motion of the synthetic unit that serves a meal.
pub const SERVE: &str = "serve";

/// A problem with one synthetic unit more, [`SERVE`], whose required inputs
/// are the goals of a meal and whose one output, the meal, is an object no
/// other unit makes. Every tree for the meal holds the serve unit once, and
/// the rest of it makes every goal: searching for the meal is searching for
/// all the goals at once, and a unit shared by two dishes is one unit.
#[derive(Clone, Debug)]
pub struct Served {
    /// The derived problem.
    pub problem: Problem,
    /// The serve unit: success rate 1, required inputs the goals.
    pub unit: UnitId,
    /// The meal object, which only the serve unit makes.
    pub meal: ObjId,
    /// The goals, each once, in the order given.
    pub goals: Vec<ObjId>,
}

impl Served {
    /// Units of a tree of the derived problem without the serve unit: a
    /// tree of the original problem.
    pub fn without_serve(&self, units: &[UnitId]) -> Vec<UnitId> {
        units.iter().copied().filter(|&u| u != self.unit).collect()
    }
}

impl Problem {
    /// The problem with a `SERVE` unit that requires every goal (each
    /// once; the utensil rule does not apply to it) and makes a new meal
    /// object (`meal (served; contains {the goals' labels})`). Its success
    /// rate is 1, so it changes no probability; it costs what any unit of
    /// its motion costs, the same in every tree.
    pub fn with_serve(&self, goals: &[ObjId]) -> Served {
        let mut once: Vec<ObjId> = Vec::with_capacity(goals.len());
        for &g in goals {
            if !once.contains(&g) {
                once.push(g);
            }
        }
        let (foon, unit, meal) = self
            .foon
            .with_unit_to_new_object(SERVE, &once, "meal", "served");
        let mut required = self.required.clone();
        for &g in &once {
            required.push(g);
        }
        required.end_row();
        let consumers = super::consumers_of(&foon, &required);
        let mut in_kitchen = self.in_kitchen.clone();
        in_kitchen.push(false);
        let mut success = self.success.clone();
        success.push(1.0);
        Served {
            problem: Problem {
                foon,
                in_kitchen,
                required,
                consumers,
                success,
                unknown_motions: self.unknown_motions.clone(),
                kitchen_not_in_foon: self.kitchen_not_in_foon,
            },
            unit,
            meal,
            goals: once,
        }
    }

    /// The problem with `objects` added to the kitchen (as they are, by
    /// id; [`Problem::with_kitchen`] matches a whole new kitchen instead).
    pub fn stocked_with(&self, objects: &[ObjId]) -> Problem {
        let mut p = self.clone();
        for &o in objects {
            p.in_kitchen[o.index()] = true;
        }
        p
    }
}
