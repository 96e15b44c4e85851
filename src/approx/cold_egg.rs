//! An egg in a salad that is never heated is hard-boiled: a potato salad's
//! egg is boiled and shelled, never cracked and beaten raw into it. (A
//! cold dish of another kind, the FOON's bread toast that never fries its
//! custard, keeps the egg its tree gives.) Such
//! an egg is spliced from the FOON's hard-boiled egg, shelled first; taken
//! as the recipe gives it, it is at hand hard-boiled.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;

/// Whether `label`, asked in `states`, is an egg the salad `dish`'s
/// `units` never cook: the dish a salad by WordNet, an egg (not a yolk or white alone) not asked raw, beaten or
/// whipped, in a dish where no unit heats a mixture but to boil one food
/// in water (the salad's potatoes) and none blends (a drink's egg is the
/// cook's own choice).
pub fn hard_boiled_wanted(dish: &str, label: &str, states: &[String], units: &[UnitSpec]) -> bool {
    let egg = category::of(label).is_some_and(|e| e.category == "egg")
        && !label.contains("yolk")
        && !label.contains("white");
    let raw_asked = states.iter().any(|s| {
        let s = s.trim();
        s.contains("raw") && !s.contains("whole")
            || s.starts_with("beat")
            || s.starts_with("whip")
            || s.starts_with("whisk")
            || s.starts_with("separat")
    });
    egg && !raw_asked
        && category::of_kind(dish, "salad")
        && !crate::approx::peel::blends(units)
        && !units.iter().any(cooks)
}

/// Whether a unit cooks food other than by boiling one food in water: a
/// heating motion on a mixture or a food (the French toast's bread fried),
/// none of its inputs such a pot.
fn cooks(u: &UnitSpec) -> bool {
    crate::approx::heated::heats(&u.motion)
        && !u
            .inputs
            .iter()
            .any(|o| !o.ingredients.is_empty() && boiled_alone(&o.ingredients))
        && u.inputs
            .iter()
            .any(|o| !o.ingredients.is_empty() || category::of(&o.label).is_some())
}

/// Whether a heated mixture is one food boiled in (salted) water.
fn boiled_alone(ingredients: &[String]) -> bool {
    let of = |l: &str| category::of(l).map(|e| e.category.as_str());
    let water = ingredients.iter().any(|l| of(l) == Some("water"));
    let foods = ingredients
        .iter()
        .filter(|l| !matches!(of(l), Some("water" | "salt")))
        .count();
    water && foods <= 1
}

/// How far an egg object in `states` is from the one such a dish wants:
/// 0 hard-boiled and shelled, 1 hard-boiled, 2 anything else.
pub fn rank(states: &[&str]) -> u8 {
    let boiled = states.iter().any(|s| {
        matches!(
            s.trim(),
            "hardboiled" | "hard-boiled" | "hard boiled" | "boiled"
        )
    });
    match (boiled, states.iter().any(|s| s.trim() == "peeled")) {
        (true, true) => 0,
        (true, false) => 1,
        _ => 2,
    }
}

/// The states of such an egg taken as the recipe gives it.
pub const GIVEN: [&str; 2] = ["hardboiled", "peeled"];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    fn unit(motion: &str, holds: &[&str]) -> UnitSpec {
        UnitSpec {
            motion: motion.into(),
            inputs: vec![ObjectSpec {
                label: "bowl".into(),
                states: vec![],
                ingredients: holds.iter().map(|s| s.to_string()).collect(),
                container: None,
            }],
            outputs: vec![],
        }
    }

    #[test]
    fn a_salads_egg_is_hard_boiled_and_a_fried_dishs_is_not() {
        let salad = [unit("mix", &["potato"])];
        let fried = [unit("fry", &["rice"])];
        let toast = [
            unit("mix", &["egg", "milk"]),
            UnitSpec {
                motion: "fry".into(),
                inputs: vec![ObjectSpec {
                    label: "bread".into(),
                    states: vec![],
                    ingredients: vec![],
                    container: Some("pan".into()),
                }],
                outputs: vec![],
            },
        ];
        assert!(!hard_boiled_wanted("bread toast", "egg", &[], &toast));
        assert!(!hard_boiled_wanted("bread toast", "egg", &[], &salad));
        let boiled = [
            unit("boil", &["potato", "water", "salt"]),
            unit("mix", &["potato"]),
        ];
        assert!(hard_boiled_wanted("coleslaw", "egg", &[], &boiled));
        assert!(!hard_boiled_wanted(
            "coleslaw",
            "egg",
            &[],
            &[unit("boil", &["potato", "onion", "water"])]
        ));
        assert!(hard_boiled_wanted(
            "coleslaw",
            "egg",
            &["baked".into()],
            &salad
        ));
        assert!(!hard_boiled_wanted(
            "coleslaw",
            "egg",
            &["beaten".into()],
            &salad
        ));
        assert!(!hard_boiled_wanted("coleslaw", "egg", &[], &fried));
        assert!(!hard_boiled_wanted("coleslaw", "potato", &[], &salad));
        assert_eq!(rank(&["peeled", "hardboiled", "whole"]), 0);
        assert_eq!(rank(&["whole", "hardboiled"]), 1);
        assert_eq!(rank(&["beaten", "uncooked"]), 2);
    }
}
