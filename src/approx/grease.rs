//! A cooking spray greases the pan before anything goes in: joined beside
//! its role, it went into the pan with the finished rice (session 15's
//! judges, case 89). It is moved to the first unit that puts food into
//! that vessel while the vessel is empty, and the vessel holds it from
//! there on.

use crate::approx::adapt::UnitSpec;

/// Whether a food is only the grease of a pan (a cooking spray).
pub fn greases(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    l.split_whitespace().any(|w| w == "spray" || w == "grease")
}

/// The units with each grease moved to the first unit that fills the
/// empty vessel it joins; `None` when no grease joins later than that.
pub fn grease_first(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    let mut out = units.to_vec();
    let mut moved = false;
    for at in 0..out.len() {
        let Some(x) = out[at]
            .inputs
            .iter()
            .find(|o| greases(&o.label) && o.ingredients.is_empty())
            .cloned()
        else {
            continue;
        };
        let Some(vessel) = out[at]
            .outputs
            .iter()
            .find(|o| o.ingredients.contains(&x.label) && o.container.as_deref() != Some(&*x.label))
            .map(|o| o.label.clone())
        else {
            continue;
        };
        // The first unit that takes the vessel empty and gives it with food.
        let Some(first) = out[..at].iter().position(|u| {
            u.inputs
                .iter()
                .any(|o| o.label == vessel && o.ingredients.is_empty())
                && u.outputs
                    .iter()
                    .any(|o| o.label == vessel && !o.ingredients.is_empty())
        }) else {
            continue;
        };
        crate::approx::moved_join::move_earlier(&mut out, &x, at, first, &vessel);
        moved = true;
    }
    moved.then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn the_spray_goes_into_the_empty_pan_first() {
        let spray = obj("cooking spray", &[]);
        let units = vec![
            unit(
                "scrape",
                vec![obj("cooking pan", &[]), obj("pea", &[])],
                vec![obj("cooking pan", &["pea"])],
            ),
            unit(
                "pour",
                vec![
                    obj("cooking pan", &["pea"]),
                    obj("rice", &[]),
                    spray.clone(),
                ],
                vec![obj("cooking pan", &["pea", "rice", "cooking spray"])],
            ),
        ];
        let got = grease_first(&units).unwrap();
        assert!(got[0].inputs.contains(&spray));
        assert_eq!(got[0].outputs[0].ingredients, ["pea", "cooking spray"]);
        assert_eq!(got[1].inputs[0].ingredients, ["pea", "cooking spray"]);
        assert!(!got[1].inputs.contains(&spray));
        // Already first: nothing moves.
        assert!(grease_first(&got).is_none());
        assert!(greases("cooking spray") && !greases("oil"));
    }
}
