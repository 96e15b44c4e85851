//! Water run from the tap is no food made from nothing: the faucet is its
//! source, as the kitchen is every other ingredient's. Once a dish keeps
//! its base (the rice cooker's water, the flour's), the unit that draws it
//! stays, and is not counted among the units making food from nothing.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Whether every food `u` puts out is water (or a vessel of water alone),
/// so that the unit draws the base rather than makes a food from nothing.
pub fn draws_water(u: &UnitSpec, food: impl Fn(&ObjectSpec) -> bool) -> bool {
    let water = |l: &str| category::of(l).is_some_and(|e| e.category == "water");
    let mut foods = u.outputs.iter().filter(|o| food(o)).peekable();
    foods.peek().is_some()
        && foods.all(|o| {
            if o.ingredients.is_empty() {
                water(&o.label)
            } else {
                o.ingredients.iter().all(|i| water(i))
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::approx::adapt::made_of as obj;

    #[test]
    fn a_tap_draws_water_and_a_spoon_makes_no_coffee() {
        let food =
            |o: &ObjectSpec| !o.ingredients.is_empty() || o.label == "water" || o.label == "coffee";
        let tap = UnitSpec {
            motion: "turn on".into(),
            inputs: vec![obj("faucet", &[])],
            outputs: vec![obj("faucet", &[]), obj("water", &[])],
        };
        let spoon = UnitSpec {
            motion: "stir".into(),
            inputs: vec![obj("spoon", &[])],
            outputs: vec![obj("bowl", &["coffee"])],
        };
        assert!(draws_water(&tap, food));
        assert!(!draws_water(&spoon, food));
    }
}
