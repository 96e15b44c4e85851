//! A grain cooked in its water takes its sauces and salt with that water:
//! a sofrito or tomato sauce poured onto the finished rice, and its salt
//! after the cooking (session 15's judges, case 80), is no step a cook
//! makes; the cook stirs them into the pot with the water the rice then
//! simmers in.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Whether a food is a sauce or salt that seasons a grain's cooking water.
fn seasons_the_water(label: &str) -> bool {
    category::of(label).is_some_and(|e| matches!(e.category.as_str(), "sauce" | "salt"))
}

/// The units with every sauce or salt that joins after the tree's last
/// heat moved to the unit that pours water into a vessel holding a grain
/// (which the tree heats later); `None` when nothing moves.
pub fn with_the_water(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    let heats = crate::approx::topping::heats_later;
    let last_heat = units.iter().rposition(heats)?;
    let grain = |o: &ObjectSpec| {
        o.ingredients
            .iter()
            .any(|i| category::of(i).is_some_and(|e| e.category == "grain"))
    };
    // The unit that pours water into the grain's vessel, before the heat.
    let (water_at, vessel) = units[..last_heat].iter().enumerate().find_map(|(k, u)| {
        let v = u.outputs.iter().find(|o| {
            grain(o)
                && o.ingredients.iter().any(|i| i == "water")
                && !u
                    .inputs
                    .iter()
                    .any(|i| i.label == o.label && i.ingredients.iter().any(|x| x == "water"))
        })?;
        Some((k, v.label.clone()))
    })?;
    let mut out = units.to_vec();
    let mut moved = false;
    for at in last_heat + 1..out.len() {
        let xs: Vec<ObjectSpec> = out[at]
            .inputs
            .iter()
            .filter(|o| o.ingredients.is_empty() && seasons_the_water(&o.label))
            .cloned()
            .collect();
        for x in xs {
            crate::approx::moved_join::move_earlier(&mut out, &x, at, water_at, &vessel);
            moved = true;
        }
    }
    moved.then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn the_sauce_goes_in_with_the_rices_water() {
        let sauce = obj("tomato sauce", &[]);
        let units = vec![
            unit(
                "pour",
                vec![obj("pot", &["rice"]), obj("water", &[])],
                vec![obj("pot", &["rice", "water"])],
            ),
            unit(
                "simmer",
                vec![obj("pot", &["rice", "water"])],
                vec![obj("pot", &["rice"])],
            ),
            unit(
                "pour",
                vec![obj("pot", &["rice"]), sauce.clone()],
                vec![obj("garlic rice", &["rice", "tomato sauce"])],
            ),
        ];
        let got = with_the_water(&units).unwrap();
        assert!(got[0].inputs.contains(&sauce) && !got[2].inputs.contains(&sauce));
        assert_eq!(
            got[1].inputs[0].ingredients,
            ["rice", "water", "tomato sauce"]
        );
        assert_eq!(got[2].inputs[0].ingredients, ["rice", "tomato sauce"]);
        assert!(with_the_water(&got).is_none());
    }
}
