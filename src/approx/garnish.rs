//! What a cook lays on a finished dish besides the named toppings: a jam,
//! jelly, marmalade or other conserve fills or tops the cooked omelette or
//! toast, never cooked inside the raw eggs (session 15's judges, case 66);
//! a lemon or lime cut in slices or wedges goes on a served soup, never
//! fried with its onions and simmered, rind and all (case 107). Both then
//! join as a topping does (`approx::topping::on_top`). Where the dish
//! has no unit after its last heat that may take a topping in (the
//! frittata's last units turn it onto the plate and slice it), the topping
//! is laid on by a unit of its own after the dish is made.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Knife states in which a citrus fruit is a garnish, not a juice or zest.
const GARNISH_CUTS: &[&str] = &["sliced", "slices", "wedge", "wedges", "quartered"];

/// Whether a requested food is laid on the finished dish: a conserve
/// (WordNet's `confiture`: jam, jelly, marmalade, preserves) in any dish,
/// or a citrus fruit asked in slices or wedges where the dish is a soup.
pub fn laid_on(label: &str, states: &[String], dish_type: Option<&str>) -> bool {
    let Some(e) = category::of(label) else {
        return false;
    };
    let conserve = e.sub == "confiture";
    let citrus_slices = e.sub == "citrus"
        && states
            .iter()
            .any(|s| GARNISH_CUTS.contains(&s.trim().to_lowercase().as_str()))
        && dish_type.is_some_and(|t| t.trim().eq_ignore_ascii_case("soup"));
    conserve || citrus_slices
}

/// Whether unit `at` comes after every unit of the tree that heats: a
/// topping's join there is on the finished dish (the topping's own walk
/// may lose the mixture where the dish renames it, and pour the jam into
/// the flour paste the eggs are later cooked with).
pub fn after_the_last_heat(units: &[UnitSpec], at: usize) -> bool {
    units[at..]
        .iter()
        .all(|u| !crate::approx::topping::heats_later(u))
}

/// The units with one more, after the unit that makes `goal`, laying the
/// topping `x` on the finished dish (spread when it is a conserve, else
/// placed), and the dish that unit makes; `None` when the goal is not the
/// last unit's.
pub fn lay_on(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    x: &ObjectSpec,
) -> Option<(Vec<UnitSpec>, ObjectSpec)> {
    let last = units.last()?;
    if !last
        .outputs
        .iter()
        .any(|o| crate::approx::adapt::same(o, goal))
    {
        return None;
    }
    let mut topped = goal.clone();
    if !topped.ingredients.contains(&x.label) {
        topped.ingredients.push(x.label.clone());
    }
    let conserve = category::of(&x.label).is_some_and(|e| e.sub == "confiture");
    let mut out = units.to_vec();
    out.push(UnitSpec {
        motion: if conserve { "spread" } else { "pick-and-place" }.to_string(),
        inputs: vec![goal.clone(), x.clone()],
        outputs: vec![topped.clone()],
    });
    Some((out, topped))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conserves_anywhere_and_citrus_slices_only_on_a_soup() {
        let sliced = vec!["sliced".to_string()];
        let juice = vec!["juice".to_string()];
        assert!(laid_on("jam", &[], Some("omelette")));
        assert!(laid_on("marmalade", &[], Some("bread")));
        assert!(laid_on("lemon", &sliced, Some("soup")));
        assert!(!laid_on("lemon", &juice, Some("soup")));
        assert!(!laid_on("lemon", &sliced, Some("cake")));
        assert!(!laid_on("onion", &sliced, Some("soup")));
        assert!(!laid_on("sugar", &[], Some("omelette")));
    }
}
