//! Noodles in a soup cook in its broth: they join where the pot holds the
//! soup's liquid, not a pan apart (session 16's judges, case 117: dry
//! noodles poured into the frying pan with the raw chicken and cooked with
//! it, reaching the soup only with the chicken).

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Whether a requested food is a noodle or pasta joining a soup.
pub fn in_soup(label: &str, dish: &ObjectSpec) -> bool {
    let noodle =
        category::of(label).is_some_and(|e| matches!(e.category.as_str(), "noodle" | "pasta"));
    noodle && category::of(&dish.label).is_some_and(|e| e.category == "soup")
}

/// Whether a food is a soup's liquid: a broth, stock or water.
fn liquid(label: &str) -> bool {
    category::of(label).is_some_and(|e| matches!(e.category.as_str(), "soup" | "water"))
}

/// Whether unit `at` puts the anchor in a mixture that holds a liquid.
fn with_liquid(units: &[UnitSpec], at: usize, anchor: &str) -> bool {
    units[at].outputs.iter().any(|o| {
        o.ingredients.iter().any(|i| i == anchor) && o.ingredients.iter().any(|i| liquid(i))
    })
}

/// Where the first join holds no liquid, the first that does (the dish's
/// end apart) comes first; the rest keep their order.
pub fn order(joins: &mut Vec<(usize, String)>, units: &[UnitSpec]) {
    let wet = |j: &(usize, String)| j.1 != "end" && with_liquid(units, j.0, &j.1);
    if joins.first().is_none_or(wet) {
        return;
    }
    if let Some(k) = joins.iter().position(wet) {
        let j = joins.remove(k);
        joins.insert(0, j);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn a_soups_noodles_join_its_broth_not_the_chickens_pan() {
        let units = vec![
            unit(
                "pour",
                vec![obj("chicken", &[])],
                vec![obj("cooking pan", &["olive oil", "chicken"])],
            ),
            unit(
                "pour",
                vec![obj("pot", &["onion", "chicken"])],
                vec![obj("pot", &["onion", "chicken", "chicken broth"])],
            ),
        ];
        let mut joins = vec![(0, "chicken".to_string()), (1, "chicken broth".to_string())];
        order(&mut joins, &units);
        assert_eq!(joins[0].0, 1);
        assert!(in_soup("noodle", &obj("potato soup", &[])));
        assert!(!in_soup("noodle", &obj("raman", &[])));
        assert!(!in_soup("onion", &obj("soup", &[])));
    }
}
