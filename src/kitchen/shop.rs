//! The shopping list: the cheapest objects to add so that every goal can
//! be made, and the tree that then makes them.

use crate::model::object::{ObjId, ObjectSpec};
use crate::model::prices::Prices;
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::meal::meal_verdict;
use crate::search::shop::{Shopping, cheapest_additions};
use std::time::Instant;

/// A shopping list for some goals.
#[derive(Clone, Debug)]
pub struct ShopList {
    /// The goals (objects and specs, each once).
    pub goals: Vec<(ObjId, ObjectSpec)>,
    /// The list and its tree, or why there is none.
    pub shopping: Shopping,
    /// The tree checked with the purchases in the kitchen (when there is a
    /// list).
    pub verdict: Option<Verdict>,
    /// Whether every object costs the same (the list is then the shortest).
    pub uniform: bool,
    /// Time of the search and its check, in seconds.
    pub seconds: f64,
}

/// The cheapest list of objects to add to `p`'s kitchen so that every goal
/// of `goals` can be made, priced by `prices`.
pub fn run(p: &Problem, goals: &[(ObjId, ObjectSpec)], prices: &Prices) -> ShopList {
    let start = Instant::now();
    let mut once: Vec<(ObjId, ObjectSpec)> = Vec::new();
    for (g, s) in goals {
        if !once.iter().any(|(h, _)| h == g) {
            once.push((*g, s.clone()));
        }
    }
    let ids: Vec<ObjId> = once.iter().map(|(g, _)| *g).collect();
    let price = prices.resolve(p);
    // One price for every object (only a `*` line, whatever its value) is
    // the fewest objects: a list of them costs that price times their
    // number. Searched at that price itself, `*<TAB>0` made every list
    // equally cheap and the one found was not the fewest (4 objects for 2).
    let uniform = prices.is_uniform();
    let mut shopping = if uniform {
        cheapest_additions(p, &ids, &|_| crate::model::prices::SCALE)
    } else {
        cheapest_additions(p, &ids, &price)
    };
    if uniform && let Shopping::Buy(b) = &mut shopping {
        b.prices = vec![prices.default; b.buy.len()];
        b.price = prices.default * b.buy.len() as u64;
    }
    let verdict = match &shopping {
        Shopping::Buy(b) => Some(meal_verdict(&p.stocked_with(&b.buy), &ids, &b.units)),
        Shopping::Impossible | Shopping::TooLarge => None,
    };
    ShopList {
        goals: once,
        shopping,
        verdict,
        uniform,
        seconds: start.elapsed().as_secs_f64(),
    }
}
