//! A spread with nothing to spread goes (a fat spread over a pan is
//! spread itself): once the donor's butter is dropped,
//! the toast's "spread" takes in the toast alone and gives it back, a knife
//! claiming work it cannot do (session 15's judges, case 03). The units
//! after it take the food as it came to the spread (still toasted).

use crate::approx::adapt::{self, UnitSpec};
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// The foods a unit takes in: each food's label, a vessel's contents.
fn foods_in(u: &UnitSpec, food: &impl Fn(&ObjectSpec) -> bool) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for o in u.inputs.iter().filter(|o| food(o)) {
        let held: Vec<String> = if o.ingredients.is_empty() {
            vec![o.label.clone()]
        } else {
            o.ingredients.clone()
        };
        for h in held {
            if !out.contains(&h) {
                out.push(h);
            }
        }
    }
    out
}

/// Whether a food is itself what a cook spreads: a fat or a seasoning
/// (butter, mustard, jam's kin), as `joining` lets such a food join a spread.
fn spreadable(label: &str) -> bool {
    matches!(category::part(label), Some("fat" | "seasoning"))
}

/// The units without each spread that takes in one food only, the later
/// units (and the goal) taking in that food as the spread found it.
pub fn bypass_idle_spreads(
    units: Vec<UnitSpec>,
    goal: &ObjectSpec,
    food: impl Fn(&ObjectSpec) -> bool,
) -> (Vec<UnitSpec>, ObjectSpec) {
    adapt::bypass(units, goal, |u| {
        let spread = u.motion.trim_end_matches('*').contains("spread");
        let foods = foods_in(u, &food);
        // Butter spread over a hot pan is the spread itself, not idle.
        spread && foods.len() == 1 && !spreadable(&foods[0])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(label: &str, states: &[&str], ingredients: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
            container: None,
        }
    }

    #[test]
    fn a_spread_of_the_toast_alone_goes_a_buttered_one_stays() {
        let food = |o: &ObjectSpec| {
            !o.ingredients.is_empty() || ["bread", "butter"].contains(&o.label.as_str())
        };
        let toast = obj("bread", &["toasted"], &[]);
        let idle = UnitSpec {
            motion: "spread".into(),
            inputs: vec![
                obj("plate", &[], &["bread"]),
                toast.clone(),
                obj("knife", &[], &[]),
            ],
            outputs: vec![obj("bread", &[], &[])],
        };
        let next = UnitSpec {
            motion: "pick-and-place".into(),
            inputs: vec![obj("bread", &[], &[]), obj("pan", &["empty"], &[])],
            outputs: vec![obj("pan", &[], &["bread"])],
        };
        let goal = obj("pan", &[], &["bread"]);
        let (u, g) = bypass_idle_spreads(vec![idle.clone(), next], &goal, food);
        assert_eq!(u.len(), 1);
        assert!(u[0].inputs.contains(&toast));
        assert_eq!(g, goal);
        let mut buttered = idle;
        buttered.inputs.push(obj("butter", &[], &[]));
        let (u, _) = bypass_idle_spreads(vec![buttered], &goal, food);
        assert_eq!(u.len(), 1);
        // Butter spread over the hot pan alone is no idle spread.
        let melt = UnitSpec {
            motion: "spread".into(),
            inputs: vec![obj("butter", &["cubed"], &[])],
            outputs: vec![obj("butter", &["melted"], &[])],
        };
        let (u, _) = bypass_idle_spreads(vec![melt], &goal, food);
        assert_eq!(u.len(), 1);
    }
}
