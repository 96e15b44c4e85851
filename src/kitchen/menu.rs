//! Every dish the kitchen can make, with its optimal tree, and the dishes
//! it cannot make, with the fewest objects whose addition would make each
//! possible.

use crate::error::GoalError;
use crate::model::goal;
use crate::model::graph::UnitId;
use crate::model::lists::Utensils;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::search::cannot_make::{CannotMake, cannot_make};
use crate::search::exact::cost::UnitCount;
use crate::search::exact::optimal;
use crate::search::reachability::Reachability;
use std::time::Instant;

/// Which dishes a menu considers.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum Dishes {
    /// The goals of the goal list.
    #[default]
    Goals,
    /// Every finished dish of the FOON: an object some unit makes and no
    /// unit requires (the rule `--goal LABEL` uses to find a dish).
    Finished,
}

/// One dish of a menu.
#[derive(Clone, Debug)]
pub struct Dish {
    /// The dish as asked for (a goal list entry, or the FOON's object).
    pub goal: ObjectSpec,
    /// What the kitchen can do about it.
    pub outcome: DishOutcome,
    /// Time of its search, in seconds.
    pub seconds: f64,
}

/// What the kitchen can do about a dish.
#[derive(Clone, Debug)]
pub enum DishOutcome {
    /// It can be made: its optimal tree (fewest units, proven).
    Makeable {
        /// The dish's object.
        goal: ObjId,
        /// The optimal tree's units, as the search lists them.
        units: Vec<UnitId>,
        /// The tree's success probability.
        probability: f64,
    },
    /// It cannot be made, and why, with the fewest additions.
    CannotMake {
        /// The dish's object.
        goal: ObjId,
        /// The derivation and the fewest additions.
        why: Box<CannotMake>,
    },
    /// A goal of the list that the FOON does not have.
    NotInFoon(GoalError),
}

impl Dish {
    /// Whether the kitchen can make it.
    pub fn makeable(&self) -> bool {
        matches!(self.outcome, DishOutcome::Makeable { .. })
    }

    /// Units of its optimal tree, when it can be made.
    pub fn units(&self) -> Option<usize> {
        match &self.outcome {
            DishOutcome::Makeable { units, .. } => Some(units.len()),
            _ => None,
        }
    }

    /// Its tree's success probability, when it can be made.
    pub fn probability(&self) -> Option<f64> {
        match &self.outcome {
            DishOutcome::Makeable { probability, .. } => Some(*probability),
            _ => None,
        }
    }

    /// The fewest additions, when it cannot be made and they were found.
    pub fn additions(&self) -> Option<&[ObjId]> {
        match &self.outcome {
            DishOutcome::CannotMake { why, .. } => why.additions.as_deref(),
            _ => None,
        }
    }
}

/// A menu: the dishes that can be made, fewest units first (then the more
/// likely, then by label); then those that cannot, fewest additions first
/// (those without additions last); then goals the FOON does not have.
#[derive(Clone, Debug, Default)]
pub struct Menu {
    /// Every dish, in the menu's order.
    pub dishes: Vec<Dish>,
}

impl Menu {
    /// The dishes that can be made.
    pub fn makeable(&self) -> impl Iterator<Item = &Dish> {
        self.dishes.iter().filter(|d| d.makeable())
    }

    /// The dishes that cannot be made (or are not in the FOON).
    pub fn not_makeable(&self) -> impl Iterator<Item = &Dish> {
        self.dishes.iter().filter(|d| !d.makeable())
    }
}

/// Every finished dish of `p`: objects some unit makes and no unit
/// requires, in id order; not a container or a tool (a label some object
/// is in, or one of `utensils`): a cutting board left on the surface is
/// made by a unit and used by none, but it is no dish.
pub fn finished_dishes(p: &Problem, utensils: &Utensils) -> Vec<ObjId> {
    let f = &p.foon;
    let containers: rustc_hash::FxHashSet<_> =
        f.objects().iter().filter_map(|o| o.container()).collect();
    (0..f.objects().len() as u32)
        .map(ObjId)
        .filter(|&o| !f.producers(o).is_empty() && p.consumers(o).is_empty())
        .filter(|&o| {
            let label = f.object(o).label();
            !containers.contains(&label) && !utensils.labels.contains(f.names.resolve(label))
        })
        .collect()
}

/// The menu of `dishes` from `p`'s kitchen; `goals` is the goal list.
pub fn menu(
    p: &Problem,
    goals: &[ObjectSpec],
    dishes: Dishes,
    utensils: &Utensils,
    progress: &mut dyn FnMut(usize, usize, &str),
) -> Menu {
    let reach = Reachability::compute(p);
    let asked: Vec<(ObjectSpec, Result<ObjId, GoalError>)> = match dishes {
        Dishes::Goals => goals
            .iter()
            .map(|g| (g.clone(), goal::find(p, g)))
            .collect(),
        Dishes::Finished => finished_dishes(p, utensils)
            .into_iter()
            .map(|o| (p.foon.object(o).to_spec(&p.foon.names), Ok(o)))
            .collect(),
    };
    let mut seen = rustc_hash::FxHashSet::default();
    let mut out: Vec<Dish> = Vec::with_capacity(asked.len());
    let total = asked.len();
    for (done, (spec, id)) in asked.into_iter().enumerate() {
        progress(done, total, &spec.label);
        let start = Instant::now();
        let outcome = match id {
            Err(e) => DishOutcome::NotInFoon(e),
            Ok(g) if !seen.insert(g) => continue,
            Ok(g) if p.in_kitchen(g) || reach.can_make(g) => {
                let o = optimal::solve(p, &reach, g, &UnitCount).expect("the dish can be made");
                DishOutcome::Makeable {
                    goal: g,
                    probability: o.tree.probability(p),
                    units: o.tree.units,
                }
            }
            Ok(g) => DishOutcome::CannotMake {
                goal: g,
                why: Box::new(cannot_make(p, &reach, g)),
            },
        };
        out.push(Dish {
            goal: spec,
            outcome,
            seconds: start.elapsed().as_secs_f64(),
        });
    }
    let rank = |d: &Dish| match &d.outcome {
        DishOutcome::Makeable { units, .. } => (0, units.len()),
        DishOutcome::CannotMake { why, .. } => {
            (1, why.additions.as_ref().map_or(usize::MAX, Vec::len))
        }
        DishOutcome::NotInFoon(_) => (2, 0),
    };
    out.sort_by(|a, b| {
        rank(a)
            .cmp(&rank(b))
            .then(
                b.probability()
                    .unwrap_or(0.0)
                    .total_cmp(&a.probability().unwrap_or(0.0)),
            )
            .then_with(|| a.goal.label.cmp(&b.goal.label))
    });
    Menu { dishes: out }
}
