//! A fresh fruit or vegetable is no preserved one: a recipe's tomato
//! (`whole veg`) is not the FOON's sun-dried tomato, a cook would not dry
//! one for an omelette. A dish's food in a preserved state (sun-dried,
//! dried, canned, pickled, candied) does not stand for produce the recipe
//! asks in no such state, and such a FOON object is not spliced for it.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;

/// Whether a state is a preserved food's.
fn preserving(state: &str) -> bool {
    let s = state.trim().replace(['-', ' '], "");
    [
        "sundried",
        "dried",
        "dehydrated",
        "canned",
        "tinned",
        "pickled",
        "candied",
    ]
    .contains(&s.as_str())
}

/// Whether `label` is produce (fruit or vegetable) that `asked` (the
/// recipe's states) wants fresh: no state of it is a preserved one, and
/// WordNet does not file it as a dried fruit (a raisin).
fn fresh_produce(label: &str, asked: &[String]) -> bool {
    category::of(label).is_some_and(|e| {
        matches!(e.category.as_str(), "vegetable" | "edible_fruit")
            && !e.kinds.iter().any(|k| k == "dried fruit")
    }) && !asked
        .iter()
        .any(|s| s.split_whitespace().any(preserving) || preserving(s))
}

/// Whether a FOON object in `states` is a preserved one where the item is
/// asked fresh.
pub fn preserved_for_fresh(label: &str, asked: &[String], states: &[&str]) -> bool {
    fresh_produce(label, asked) && states.iter().any(|s| preserving(s))
}

/// Whether the dish's food `food` may stand for `label` asked `asked`: not
/// when the dish's units give it a preserved state the recipe did not ask.
/// Asked of the item's own label, whether any food may: where the dish has
/// the item itself preserved (its sun-dried tomato), no other of its foods
/// (its sweet pepper) stands for it either; it is spliced fresh.
pub fn donor_fits(label: &str, asked: &[String], food: &str, units: &[UnitSpec]) -> bool {
    !fresh_produce(label, asked)
        || !units
            .iter()
            .flat_map(|u| u.inputs.iter().chain(&u.outputs))
            .filter(|o| o.label == food)
            .any(|o| o.states.iter().any(|s| preserving(s)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fresh_tomato_is_no_sun_dried_one() {
        let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert!(preserved_for_fresh(
            "tomato",
            &v(&["whole veg"]),
            &["sundried"]
        ));
        assert!(preserved_for_fresh("tomato", &[], &["sun-dried"]));
        assert!(!preserved_for_fresh(
            "tomato",
            &v(&["sun dried"]),
            &["sundried"]
        ));
        assert!(!preserved_for_fresh(
            "tomato",
            &v(&["whole veg"]),
            &["diced"]
        ));
        assert!(!preserved_for_fresh("basil", &v(&["leaves"]), &["dried"]));
        assert!(!preserved_for_fresh("raisin", &v(&["whole"]), &["dried"]));
    }
}
