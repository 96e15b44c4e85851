//! A food the dish makes of a requested ingredient is that ingredient, not
//! an extra to drop: the egg's yolk and white where the dish cracks the
//! egg, and the watermelon juice the lemonade's food processor makes of
//! its watermelon. Dropping the juice took the watermelon's whole sub-tree
//! with it, and the recipe's watermelon went into the pitcher whole.

use crate::approx::adapt::UnitSpec;

/// Whether a food's name says it is the juice or purée of `item`
/// (`watermelon juice`).
pub fn juice_of(food: &str, item: &str) -> bool {
    food.strip_prefix(item)
        .and_then(|rest| rest.strip_prefix(' '))
        .is_some_and(|rest| JUICES.contains(&rest))
}

/// What a fruit or vegetable is pressed, blended or sieved into.
const JUICES: [&str; 4] = ["juice", "puree", "purée", "pulp"];

/// Whether the dish's food `food` is made of the requested `item` by one
/// of `units`: a part of it put out by a unit that takes the item in (the
/// egg's yolk and white), or its juice, also held in a vessel (`food
/// processor bowl {watermelon juice}`).
pub fn made_of(food: &str, item: &str, units: &[UnitSpec]) -> bool {
    food.starts_with(&format!("{item} "))
        && units.iter().any(|u| {
            u.inputs.iter().any(|o| o.label == item)
                && u.outputs.iter().any(|o| {
                    o.label == food
                        || juice_of(food, item) && o.ingredients.iter().any(|i| i == food)
                })
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    fn obj(label: &str, ings: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: vec![],
            ingredients: ings.iter().map(|s| s.to_string()).collect(),
            container: None,
        }
    }

    #[test]
    fn a_juice_held_in_the_bowl_that_blends_the_fruit_is_made_of_it() {
        let blend = UnitSpec {
            motion: "blend".into(),
            inputs: vec![
                obj("watermelon", &[]),
                obj("food processor bowl", &["watermelon"]),
            ],
            outputs: vec![
                obj("food processor bowl", &["watermelon juice"]),
                obj("watermelon", &[]),
            ],
        };
        assert!(made_of(
            "watermelon juice",
            "watermelon",
            std::slice::from_ref(&blend)
        ));
        assert!(!made_of(
            "lemon juice",
            "watermelon",
            std::slice::from_ref(&blend)
        ));
        assert!(!made_of("watermelon juice", "melon", &[blend]));
        let crack = UnitSpec {
            motion: "crack".into(),
            inputs: vec![obj("egg", &[])],
            outputs: vec![obj("bowl", &["egg white and yolk"])],
        };
        assert!(!made_of("egg white and yolk", "egg", &[crack]));
        assert!(juice_of("watermelon juice", "watermelon"));
        assert!(!juice_of("watermelon", "watermelon"));
    }
}
