//! A substitute keeps the body of what it stands for: a food the FOON has
//! only thin and liquid (vinegar) is not stood for by one the dish gives
//! creamy, thick or as a paste (the potato salad's mustard, squeezed from
//! its bottle as "vinegar"). The item is then spliced as itself.

use crate::approx::adapt::UnitSpec;

/// Whether a state says a food is thick: creamy, a paste, a thick sauce.
fn thick(state: &str) -> bool {
    let s = state.trim();
    s.starts_with("cream") || s.starts_with("thick") || s == "paste"
}

/// Whether the dish's food `food` may stand for an item whose FOON objects
/// have the states `item_states` (all of them, over the item's label): not
/// when the item is only ever liquid there and the dish gives the food a
/// thick state.
pub fn donor_fits(item_states: &[String], food: &str, units: &[UnitSpec]) -> bool {
    let thin_only =
        item_states.iter().any(|s| s == "liquid") && !item_states.iter().any(|s| thick(s));
    !thin_only
        || !units
            .iter()
            .flat_map(|u| u.inputs.iter().chain(&u.outputs))
            .filter(|o| o.label == food)
            .any(|o| o.states.iter().any(|s| thick(s)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::object::ObjectSpec;

    #[test]
    fn vinegar_is_no_creamy_mustard_but_may_be_soy_sauce() {
        let unit = |label: &str, state: &str| UnitSpec {
            motion: "pour".into(),
            inputs: vec![ObjectSpec {
                label: label.into(),
                states: vec![state.into()],
                ingredients: Vec::new(),
                container: Some("bottle".into()),
            }],
            outputs: Vec::new(),
        };
        let vinegar = vec!["liquid".to_string(), "empty".to_string()];
        assert!(!donor_fits(
            &vinegar,
            "mustard",
            &[unit("mustard", "creamy")]
        ));
        assert!(donor_fits(
            &vinegar,
            "soy sauce",
            &[unit("soy sauce", "liquid")]
        ));
        let mayo = vec!["liquid".to_string(), "creamy".to_string()];
        assert!(donor_fits(&mayo, "mustard", &[unit("mustard", "creamy")]));
        assert!(donor_fits(&[], "mustard", &[unit("mustard", "creamy")]));
    }
}
