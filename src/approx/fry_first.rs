//! What a pan fries first: raw meat is browned in the hot fat with the
//! onion before the liquids go in, and a liquid (milk, a cream soup,
//! broth) joins after the fry, not before it. Session 15's judges: raw
//! chicken poured into the pan with the raw eggs after the stir-fry (case
//! 72), raw hamburger stirred into a creamy sauce in which the onion was
//! "fried" (86).

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::approx::heated;

/// States a unit gives a food the pan fries: it came in without.
const FRIED: &[&str] = &["fried", "sauteed", "browned"];

/// Requested states saying the meat comes cooked.
const COOKED: &[&str] = &[
    "cook", "fried", "brown", "bak", "roast", "grill", "smok", "cure", "boil", "precook",
];

/// Whether a unit fries: it puts out a food fried, sauteed or browned that
/// came in without (the stir in the hot pan that fries the onion).
fn fries(u: &UnitSpec) -> bool {
    u.outputs.iter().any(|o| {
        o.states.iter().any(|s| {
            FRIED.contains(&s.as_str())
                && !u
                    .inputs
                    .iter()
                    .any(|i| i.label == o.label && i.states.contains(s))
        })
    })
}

/// Whether, after unit `at`, a unit that fries takes in the mixture unit
/// `at` makes of `anchor`.
pub fn fried_later(units: &[UnitSpec], at: usize, anchor: &str) -> bool {
    heated::later(units, at, anchor, fries)
}

/// Whether, after unit `at`, the first unit that heats the mixture unit
/// `at` makes of `anchor` fries it: what joins there is in the pan while
/// the onion fries (not where the chicken is first cooked in the milk).
pub fn fried_next(units: &[UnitSpec], at: usize, anchor: &str) -> bool {
    let fried = std::cell::Cell::new(false);
    heated::later(units, at, anchor, |u| {
        let heats = heated::heats(&u.motion) || fries(u);
        if heats {
            fried.set(fries(u));
        }
        heats
    }) && fried.get()
}

/// Whether a requested food is raw meat or poultry (a recipe's hamburger
/// is ground beef), browned first.
pub fn raw_meat(label: &str, states: &[String]) -> bool {
    let l = label.trim().to_lowercase();
    let meat = l == "hamburger"
        || l.ends_with(" hamburger")
        || category::of(&l).is_some_and(|e| matches!(e.category.as_str(), "meat" | "poultry"));
    meat && !states.iter().any(|s| {
        let s = s.trim().to_lowercase();
        COOKED.iter().any(|c| s.starts_with(c))
    })
}

/// Whether a requested food is a liquid that goes in after the fry (milk,
/// cream, yogurt, a soup or broth, wine, water), not an oil, a seasoning
/// or a drink's powder (instant coffee). Only where the request has raw
/// meat to brown: without, the stir-fried rice's milk fries with its egg
/// as the FOON's own dish has it.
pub fn liquid(label: &str) -> bool {
    category::part(label) == Some("liquid") && category::dairy(label)
        || category::of(label)
            .is_some_and(|e| matches!(e.category.as_str(), "soup" | "water" | "wine"))
}

/// Orders a food's joins for the pan: raw meat where the mixture is then
/// fried first, a liquid where the next heat fries last; the rest keep
/// their order.
pub fn order(joins: &mut [(usize, String)], units: &[UnitSpec], meat: bool, liquid: bool) {
    if meat {
        joins.sort_by_key(|(at, a)| !fried_later(units, *at, a));
    } else if liquid {
        joins.sort_by_key(|(at, a)| a != "end" && fried_next(units, *at, a));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    fn obj(label: &str, states: &[&str], ingredients: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
            container: None,
        }
    }

    use crate::approx::adapt::unit;

    #[test]
    fn meat_goes_in_before_the_fry_and_milk_after() {
        let pan = obj("pan", &[], &["oil", "onion"]);
        let with_milk = obj("pan", &[], &["oil", "onion", "milk"]);
        let units = vec![
            unit(
                "scrape",
                vec![obj("onion", &["chopped"], &[])],
                vec![pan.clone()],
            ),
            unit(
                "stir",
                vec![pan.clone(), obj("onion", &["chopped"], &[])],
                vec![pan.clone(), obj("onion", &["fried"], &[])],
            ),
            unit("pour", vec![pan.clone()], vec![with_milk]),
        ];
        assert!(fried_later(&units, 0, "onion"));
        assert!(fried_next(&units, 0, "onion"));
        assert!(!fried_later(&units, 2, "onion"));
        let mut joins = vec![(2, "onion".to_string()), (0, "onion".to_string())];
        order(&mut joins, &units, true, false);
        assert_eq!(joins[0].0, 0);
        order(&mut joins, &units, false, true);
        assert_eq!(joins[0].0, 2);
        assert!(raw_meat("hamburger", &[]) || raw_meat("beef", &[]));
        assert!(!raw_meat("beef", &["browned".to_string()]));
        assert!(liquid("milk") && !liquid("olive oil") && !liquid("butter"));
    }
}
