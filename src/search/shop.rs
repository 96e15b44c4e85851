//! The shopping list: the cheapest objects to add to the kitchen so that
//! every goal of a meal can be made, and the tree that then makes them.
//!
//! The meal's delete-free task ([`crate::model::problem::Served`]) gets one
//! purchase per object a kitchen could stock — an object no unit makes, or
//! one on a cycle of objects that cannot be made, never a goal or the meal
//! (the rule of [`crate::search::cannot_make`]) — at its price in
//! thousandths, and every unit costs nothing. Its optimal plan
//! ([`minimal_plan_within`], exact within [`SHOP_BUDGET`], else the cheapest
//! found) buys a cheapest list. The tree is then the
//! optimal one (fewest units, [`crate::search::exact::optimal`]) for every
//! goal with that list in the kitchen. Between two lists of the same price
//! the one found is not chosen for the smaller tree: a tie-break by units
//! inside the first search (units at a tiny cost) made it prove the fewest
//! units among all cheapest lists, a far longer search.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::cannot_make::{ADDITIONS_LIMIT, closure_reaches_goal, on_unreachable_cycle};
use crate::search::exact::cost::Free;
use crate::search::exact::optimal::minimal_plan_within;
use crate::search::reachability::Reachability;
use crate::search::relaxed::RelaxedTask;

/// What to buy, and the tree that makes the meal with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Purchase {
    /// The objects to add to the kitchen, in id order.
    pub buy: Vec<ObjId>,
    /// The price of each, in thousandths.
    pub prices: Vec<u64>,
    /// Their total price, in thousandths.
    pub price: u64,
    /// The tree's units (the serve unit left out), as a search lists them:
    /// checking the tree with the purchases in the kitchen gives their
    /// execution order.
    pub units: Vec<UnitId>,
    /// Whether the list is proven cheapest: false when the search ran out
    /// of its budget of work ([`SHOP_BUDGET`]) first, and the list is the
    /// cheapest it had found.
    pub proven: bool,
}

/// Steps of the exact search for the cheapest list (counted as
/// [`minimal_plan_within`] counts them) before it settles for the cheapest
/// found so far: ten times the budget of "cannot be made"'s additions; the
/// goals of the shared data take at most 230,000. A set cover (40
/// intermediates, each made by 20 units from 3 of 60 raw objects, an empty
/// kitchen) ran for more than five minutes without it, and stops after
/// 0.07 s with it (release).
pub const SHOP_BUDGET: u64 = 400_000_000;

/// The answer of `cheapest_additions`.
#[derive(Clone, Debug, PartialEq)]
pub enum Shopping {
    /// The cheapest list and its tree.
    Buy(Purchase),
    /// No list of stockable objects makes every goal possible (a goal no
    /// unit makes and the kitchen lacks, for one).
    Impossible,
    /// More than `ADDITIONS_LIMIT` units are relevant to the goals: not
    /// sought.
    TooLarge,
}

/// The cheapest objects to add to `p`'s kitchen so that every goal of
/// `goals` can be made, with `price(o)` the price of `o` in thousandths,
/// and the tree that uses them. Exact: no cheaper list exists, and no tree
/// for every goal with that list has fewer units; unless the search for the
/// list runs past [`SHOP_BUDGET`], when the list is the cheapest found and
/// [`Purchase::proven`] says so.
pub fn cheapest_additions(p: &Problem, goals: &[ObjId], price: &dyn Fn(ObjId) -> u64) -> Shopping {
    let served = p.with_serve(goals);
    let sp = &served.problem;
    let reach = Reachability::compute(sp);
    let Some(mut task) =
        RelaxedTask::build_within(sp, served.meal, |_| true, &Free, ADDITIONS_LIMIT)
    else {
        // The meal is never in the kitchen, so only size gives up.
        return Shopping::TooLarge;
    };
    let real = task.n_actions();
    let on_cycle = on_unreachable_cycle(&task, &reach);
    let buyable: Vec<bool> = task
        .facts
        .iter()
        .enumerate()
        .map(|(f, &o)| {
            o != served.meal
                && !served.goals.contains(&o)
                && (on_cycle[f] || sp.foon.producers(o).is_empty())
        })
        .collect();
    task.add_purchases(0.0, &buyable);
    for (f, &o) in task.facts.iter().enumerate() {
        if buyable[f] {
            task.cost[real + f] = price(o) as f64;
        }
    }
    if !closure_reaches_goal(&task) {
        return Shopping::Impossible;
    }
    let (plan, _, proven) = minimal_plan_within(&task, SHOP_BUDGET);
    let buy = task.purchased(&plan);
    // The tree: the fewest units with the list in the kitchen.
    let stocked = sp.stocked_with(&buy);
    let sreach = Reachability::compute(&stocked);
    let tree = crate::search::exact::optimal::solve(
        &stocked,
        &sreach,
        served.meal,
        &crate::search::exact::cost::UnitCount,
    )
    .expect("the list makes every goal possible");
    let units = served.without_serve(&tree.tree.units);
    let prices: Vec<u64> = buy.iter().map(|&o| price(o)).collect();
    Shopping::Buy(Purchase {
        price: prices.iter().sum(),
        prices,
        buy,
        units,
        proven,
    })
}
