//! No unit makes a food out of water alone: a spoon stirring a bowl of tap
//! water does not give coffee (session 15's judges, case 20: the brownie's
//! instant coffee dropped, its stir left making the requested coffee from
//! the water). Such a unit counts among those making food from nothing, so
//! a drop may not leave one: the instant coffee stays, dissolved.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::model::object::ObjectSpec;

fn water(label: &str) -> bool {
    category::of(label).is_some_and(|e| e.category == "water")
}

/// Whether an object is water or a vessel of water alone.
fn all_water(o: &ObjectSpec) -> bool {
    if o.ingredients.is_empty() {
        water(&o.label)
    } else {
        o.ingredients.iter().all(|i| water(i))
    }
}

/// Whether every food `u` takes in is water (and it takes in some) while
/// a food it puts out is something else.
pub fn makes_from_water(u: &UnitSpec, food: impl Fn(&ObjectSpec) -> bool) -> bool {
    let mut ins = u.inputs.iter().filter(|o| food(o)).peekable();
    ins.peek().is_some()
        && ins.all(all_water)
        && u.outputs.iter().filter(|o| food(o)).any(|o| !all_water(o))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn water_stirred_alone_makes_no_coffee_but_boils() {
        let food = |o: &ObjectSpec| {
            !o.ingredients.is_empty()
                || ["water", "coffee", "instant coffee"].contains(&o.label.as_str())
        };
        let stir = unit(
            "stir",
            vec![obj("bowl", &["water"]), obj("spoon", &[])],
            vec![obj("bowl", &["coffee"]), obj("coffee", &[])],
        );
        assert!(makes_from_water(&stir, food));
        let dissolve = unit(
            "stir",
            vec![obj("bowl", &["water", "instant coffee"]), obj("spoon", &[])],
            vec![obj("bowl", &["coffee"])],
        );
        assert!(!makes_from_water(&dissolve, food));
        let boil = unit(
            "boil",
            vec![obj("pot", &["water"])],
            vec![obj("pot", &["water"]), obj("water", &[])],
        );
        assert!(!makes_from_water(&boil, food));
        let fill = unit(
            "fill",
            vec![obj("faucet", &[]), obj("water", &[])],
            vec![obj("bowl", &["water"])],
        );
        assert!(!makes_from_water(&fill, food));
    }
}
