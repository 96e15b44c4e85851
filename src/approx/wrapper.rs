//! A food the dish is wrapped or held in is part of its form: the
//! onigiri's seaweed, a burrito's tortilla. Dropped, it leaves the rice
//! ball "in seaweed" and a wrap with nothing to wrap it in, a unit
//! claiming what its inputs cannot give; so, like the dish's base (flour,
//! water), it is kept and named in `kept`.

use crate::approx::adapt::UnitSpec;

/// Whether `food` is what some object of the dish's `units` is in.
pub fn holds_the_dish(food: &str, units: &[UnitSpec]) -> bool {
    units
        .iter()
        .flat_map(|u| u.inputs.iter().chain(&u.outputs))
        .any(|o| o.label != food && o.container.as_deref() == Some(food))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    #[test]
    fn the_seaweed_a_rice_ball_is_in_holds_the_dish() {
        let ball = ObjectSpec {
            label: "rice ball".into(),
            states: vec!["wrapped".into()],
            ingredients: vec!["rice".into()],
            container: Some("seaweed".into()),
        };
        let u = [UnitSpec {
            motion: "wrap".into(),
            inputs: vec![],
            outputs: vec![ball],
        }];
        assert!(holds_the_dish("seaweed", &u));
        assert!(!holds_the_dish("salmon", &u));
    }
}
