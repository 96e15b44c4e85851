//! A meal: one tree that makes several goals, a unit shared by two dishes
//! counted once. Every single-goal search runs unchanged on the derived
//! problem of [`Problem::with_serve`] — one synthetic "serve" unit whose
//! inputs are the goals and whose one output is the meal — and the serve
//! unit is dropped from its answer.
//!
//! Every tree for the meal holds the serve unit exactly once (it alone
//! makes the meal), at cost 1 for `optimal` (success rate 1, so no
//! tie-break), 0 for `max-success` (−ln 1), and its motion's cost for
//! `min-cost` — the same constant in every tree, so minimising over the
//! derived problem minimises over the goals' union, exactly; the reported
//! cost is that of the tree without it. Depths lose the serve unit's level.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::{BlockCause, Blocked, TaskTree, Verdict};
use crate::search::cannot_make::{CannotMake, cannot_make};
use crate::search::exact::cost::MotionCosts;
use crate::search::reachability::Reachability;
use crate::search::registry::{Family, Objective, Spec};
use crate::search::shop::{Shopping, cheapest_additions};
use crate::search::{Mode, Retrieval, retrieve_spec};

/// What a search found for a meal.
#[derive(Clone, Debug)]
pub struct MealFound {
    /// The goals, each once, in the order given.
    pub goals: Vec<ObjId>,
    /// The tree's units (the serve unit left out), as the search listed
    /// them: [`meal_verdict`] gives their execution order.
    pub units: Vec<UnitId>,
    /// For IDS, the least depth of a tree that makes every goal.
    pub depth: Option<u32>,
    /// For the exact searches, the optimum over the goals' union (units,
    /// −ln probability, or the user's cost).
    pub cost: Option<f64>,
    /// The strict search had to answer (see [`crate::search::Found`]).
    pub strict: bool,
}

/// Why a meal cannot be made.
#[derive(Clone, Debug)]
pub struct MealCannotMake {
    /// The goals, each once, in the order given.
    pub goals: Vec<ObjId>,
    /// For each goal that cannot be made, in the goals' order, why.
    pub failing: Vec<CannotMake>,
    /// The fewest objects whose addition makes every goal possible
    /// together, when that was cheap to find.
    pub additions: Option<Vec<ObjId>>,
}

/// The answer of a meal's search.
#[derive(Clone, Debug)]
pub enum MealRetrieval {
    /// One tree for every goal.
    Tree(MealFound),
    /// Some goal cannot be made, and why.
    CannotMake(MealCannotMake),
}

/// Runs the sound (or exact) search `spec` for every goal of `goals` at
/// once. `reach` is `p`'s.
pub fn retrieve_meal(
    p: &Problem,
    reach: &Reachability,
    goals: &[ObjId],
    spec: &Spec,
    costs: Option<&MotionCosts>,
) -> MealRetrieval {
    let served = p.with_serve(goals);
    if let Some(why) = why_not(p, reach, &served.goals) {
        return MealRetrieval::CannotMake(why);
    }
    let sp = &served.problem;
    let sreach = Reachability::compute(sp);
    let found = match retrieve_spec(sp, &sreach, served.meal, spec, Mode::Sound, costs) {
        Retrieval::Tree(found) => found,
        Retrieval::CannotMake(_) => unreachable!("every goal can be made, so the meal can"),
    };
    let units = served.without_serve(&found.tree.units);
    let cost = found.cost.map(|_| match (spec.family, costs) {
        (Family::Exact(Objective::Probability), _) => {
            0.0 - units.iter().map(|&u| p.success(u)).product::<f64>().ln()
        }
        (Family::Exact(Objective::UserCost), Some(c)) => units.iter().map(|&u| c.of(p, u)).sum(),
        _ => units.len() as f64,
    });
    MealRetrieval::Tree(MealFound {
        goals: served.goals,
        units,
        depth: found.depth.map(|d| d.saturating_sub(1)),
        cost,
        strict: found.strict,
    })
}

/// Why the meal of `goals` (each once) cannot be made, or `None` when
/// every goal can be: each failing goal's own reason, and the fewest
/// additions for all of them together — the failing goal's own when only
/// one fails (the others need nothing, and additions never hurt), so that
/// a meal and its goal say the same.
pub fn why_not(p: &Problem, reach: &Reachability, goals: &[ObjId]) -> Option<MealCannotMake> {
    let failing: Vec<CannotMake> = goals
        .iter()
        .filter(|&&g| !p.in_kitchen(g) && !reach.can_make(g))
        .map(|&g| cannot_make(p, reach, g))
        .collect();
    if failing.is_empty() {
        return None;
    }
    let additions = match &failing[..] {
        [one] => one.additions.clone(),
        _ => match cheapest_additions(p, goals, &|_| 1) {
            Shopping::Buy(b) => Some(b.buy),
            Shopping::Impossible | Shopping::TooLarge => None,
        },
    };
    Some(MealCannotMake {
        goals: goals.to_vec(),
        failing,
        additions,
    })
}

/// Checks a meal's tree: executable when its units run from the kitchen in
/// some order and every goal is in the kitchen or made by one of them. The
/// order is the one [`TaskTree::check`] gives.
pub fn meal_verdict(p: &Problem, goals: &[ObjId], units: &[UnitId]) -> Verdict {
    let Some(&first) = goals.first() else {
        return TaskTree {
            goal: ObjId(0),
            units: units.to_vec(),
        }
        .check(p);
    };
    let v = TaskTree {
        goal: first,
        units: units.to_vec(),
    }
    .check(p);
    let Verdict::Executable { order } = &v else {
        return v;
    };
    for &g in goals {
        let made = p.in_kitchen(g) || order.iter().any(|&u| p.foon.made(u).contains(&g));
        if !made {
            return Verdict::Blocked(Blocked {
                unit: None,
                missing: g,
                cause: BlockCause::NotAvailable,
            });
        }
    }
    v
}
