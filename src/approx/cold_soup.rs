//! A soup of raw fruit is served cold. Where every food the request asks
//! is fruit or a seasoning (a melon soup with cilantro, salt and hot
//! sauce) and none is asked cooked, the purée is not heated: the units
//! after the last blend that work at a stove or oven (onto the stove,
//! heat, cook and stir, simmer) go, and what they gave is, after them,
//! what they took.

use crate::approx::adapt::{UnitSpec, same};
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Sources of heat a unit may work at.
const HEAT: &[&str] = &["stove", "oven", "microwave", "burner", "grill"];

/// Whether the requested foods, as `(label, states)`, make a raw fruit soup.
pub fn raw_fruit<'a>(items: impl IntoIterator<Item = (&'a str, &'a [String])>) -> bool {
    let mut fruit = false;
    for (label, states) in items {
        let cooked = states.iter().any(|s| {
            let s = s.to_lowercase();
            ["cook", "bak", "boil", "fri", "roast", "stew", "simmer"]
                .iter()
                .any(|c| s.contains(c))
        });
        if cooked {
            return false;
        }
        let e = category::of(label);
        if e.is_some_and(|e| e.category == "edible_fruit") {
            fruit = true;
        } else if !matches!(category::part(label), Some("seasoning"))
            && !e.is_some_and(|e| matches!(e.category.as_str(), "water" | "juice"))
        {
            return false;
        }
    }
    fruit
}

fn at_heat(u: &UnitSpec) -> bool {
    u.inputs
        .iter()
        .chain(&u.outputs)
        .any(|o| HEAT.contains(&o.label.as_str()))
}

/// The units without the heating after the last blend; `None` when there
/// is no blend or no heating after it.
pub fn unheated(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    let blend = units
        .iter()
        .rposition(|u| matches!(u.motion.trim_end_matches('*'), "blend" | "puree"))?;
    let mut out: Vec<UnitSpec> = units[..=blend].to_vec();
    let mut map: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
    let mut changed = false;
    for u in &units[blend + 1..] {
        let mut u = u.clone();
        for o in u.inputs.iter_mut() {
            if let Some((_, to)) = map.iter().rev().find(|(from, _)| same(from, o)) {
                *o = to.clone();
            }
        }
        if !at_heat(&u) {
            out.push(u);
            continue;
        }
        for o in &u.outputs {
            // The same object as it was taken, or the food it renamed in
            // the same vessel (the simmer's soup made `tomato soup`).
            let took = u.inputs.iter().find(|i| i.label == o.label).or_else(|| {
                u.inputs.iter().find(|i| {
                    i.container.is_some()
                        && i.container == o.container
                        && i.ingredients.len() == o.ingredients.len()
                        && i.ingredients.iter().all(|x| o.ingredients.contains(x))
                })
            });
            if let Some(i) = took {
                map.push((o.clone(), i.clone()));
            }
        }
        changed = true;
    }
    changed.then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::approx::adapt::object as obj;

    #[test]
    fn a_melon_soup_is_not_heated_a_vegetable_soup_is_raw_fruit_no() {
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        let (whole, leaves, none) = (s(&["whole fruit"]), s(&["leaves"]), s(&[]));
        assert!(raw_fruit([
            ("melon", whole.as_slice()),
            ("cilantro", leaves.as_slice()),
            ("salt", none.as_slice())
        ]));
        assert!(!raw_fruit([
            ("melon", whole.as_slice()),
            ("onion", none.as_slice())
        ]));
        assert!(!raw_fruit([("salt", none.as_slice())]));
        let baked = s(&["baked"]);
        assert!(!raw_fruit([("apple", baked.as_slice())]));

        let jar = obj("blender jar", &[], &["melon"], Some("blender"));
        let blend = UnitSpec {
            motion: "blend".into(),
            inputs: vec![jar.clone()],
            outputs: vec![obj(
                "mixture",
                &["blended"],
                &["melon"],
                Some("blender jar"),
            )],
        };
        let pot = obj("pot", &[], &["melon"], None);
        let soup = obj("soup", &["uncooked"], &["melon"], Some("pot"));
        let pour = UnitSpec {
            motion: "pour".into(),
            inputs: vec![obj(
                "mixture",
                &["blended"],
                &["melon"],
                Some("blender jar"),
            )],
            outputs: vec![pot.clone(), soup.clone()],
        };
        let on_stove = obj("pot", &[], &["melon"], Some("stove"));
        let place = UnitSpec {
            motion: "pick-and-place".into(),
            inputs: vec![pot.clone(), obj("stove", &["off"], &[], None)],
            outputs: vec![on_stove.clone(), obj("stove", &["off"], &[], Some("pot"))],
        };
        let hot = obj("tomato soup", &["cooked"], &["melon"], Some("pot"));
        let simmer = UnitSpec {
            motion: "simmer".into(),
            inputs: vec![
                obj("stove", &["on"], &[], Some("pot")),
                on_stove.clone(),
                soup.clone(),
            ],
            outputs: vec![on_stove.clone(), hot.clone()],
        };
        let serve = UnitSpec {
            motion: "scoop and pour".into(),
            inputs: vec![on_stove.clone(), hot.clone(), obj("ladle", &[], &[], None)],
            outputs: vec![obj("tomato soup", &[], &["melon"], Some("bowl"))],
        };
        let out = unheated(&[blend, pour, place, simmer, serve]).unwrap();
        assert_eq!(out.len(), 3);
        assert!(
            same(&out[2].inputs[0], &pot),
            "ladled from the pot off the stove"
        );
        assert!(same(&out[2].inputs[1], &soup), "the raw purée");
    }
}
