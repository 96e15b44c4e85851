//! A raw meat or fish joined to a dish that never heats it is served raw
//! (sliced bacon laid in a sandwich, chopped chicken tossed in a salad): a
//! cook means it cooked. Such an item is spliced from the FOON's cooked
//! object of it where the FOON cooks it.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;

/// Whether `label`, asked in `states`, is a raw meat or fish that the
/// dish's `units` would serve unheated: meat, poultry, fish or seafood
/// not asked cooked, and no unit of the dish heats a mixture.
pub fn served_cold(label: &str, states: &[String], units: &[UnitSpec]) -> bool {
    let meat = category::of(label)
        .is_some_and(|e| matches!(e.category.as_str(), "meat" | "poultry" | "seafood" | "fish"));
    meat && !states.iter().any(|s| asked_cooked(s))
        && !units.iter().any(|u| {
            crate::approx::heated::heats(&u.motion)
                && u.inputs.iter().any(|o| !o.ingredients.is_empty())
        })
}

fn asked_cooked(state: &str) -> bool {
    let s = state.trim();
    [
        "cook", "fri", "fry", "bak", "roast", "grill", "smok", "cure", "boil", "brown",
    ]
    .iter()
    .any(|c| s.starts_with(c))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    fn unit(motion: &str, holds: &[&str]) -> UnitSpec {
        UnitSpec {
            motion: motion.into(),
            inputs: vec![ObjectSpec {
                label: "pan".into(),
                states: vec![],
                ingredients: holds.iter().map(|s| s.to_string()).collect(),
                container: None,
            }],
            outputs: vec![],
        }
    }

    #[test]
    fn meat_is_served_cold_only_where_nothing_heats_the_dish() {
        let salad = [unit("mix", &["lettuce"])];
        let stir_fry = [unit("fry", &["rice"])];
        assert!(served_cold("chicken", &[], &salad));
        assert!(!served_cold("chicken", &[], &stir_fry));
        assert!(!served_cold("chicken", &["cooked".into()], &salad));
        assert!(!served_cold("lettuce", &[], &salad));
    }
}
