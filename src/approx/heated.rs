//! Whether what a unit combines is heated later in the dish: the mixture
//! is followed object by object through the units that take it in, so a
//! pot whose contents the dish renames (`pot {garlic, chili}` stirred into
//! `pot {soup broth}`) is still the pot that simmers. Reading only the
//! ingredient lists lost the mixture at the renaming, and a spliced bean
//! was scraped onto the served ramen because its broth "never cooked".

use crate::approx::adapt::{self, UnitSpec};
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// Whether, after unit `at`, a unit whose motion `heats` takes in the
/// mixture unit `at` makes of `anchor` (or anything that mixture becomes).
pub fn after(units: &[UnitSpec], at: usize, anchor: &str, heats: impl Fn(&str) -> bool) -> bool {
    later(units, at, anchor, |u| heats(&u.motion) || cooks(u))
}

/// Whether, after unit `at`, a unit for which `acts` holds takes in the
/// mixture unit `at` makes of `anchor` (or anything that mixture becomes):
/// a strainer that drains the noodles' pot, not the one that later only
/// holds the drained rice poured into the vegetables' pan.
pub fn later(
    units: &[UnitSpec],
    at: usize,
    anchor: &str,
    acts: impl Fn(&UnitSpec) -> bool,
) -> bool {
    let Some(first) = units.get(at) else {
        return false;
    };
    let mut held: Vec<&ObjectSpec> = first
        .outputs
        .iter()
        .filter(|o| o.ingredients.iter().any(|i| i == anchor))
        .collect();
    for u in &units[at + 1..] {
        if !u
            .inputs
            .iter()
            .any(|i| held.iter().any(|h| adapt::same(h, i)))
        {
            continue;
        }
        if acts(u) {
            return true;
        }
        // What the unit makes of it: the vessel and the food in it, not the
        // tools and empty vessels it gives back.
        held.extend(
            u.outputs
                .iter()
                .filter(|o| !o.ingredients.is_empty() || o.container.is_some()),
        );
    }
    false
}

/// Whether a unit leaves a food cooked that came in uncooked, whatever its
/// motion is called: the stir-fried rice's onion is fried by a `stir` in
/// the hot pan, and the vegetables that join before it fry with it.
fn cooks(u: &UnitSpec) -> bool {
    const HEATED: &[&str] = &[
        "fried",
        "cooked",
        "partly cooked",
        "boiled",
        "sauteed",
        "browned",
        "baked",
        "toasted",
        "roasted",
        "simmered",
        "melted",
        "steamed",
    ];
    u.outputs.iter().any(|o| {
        o.states.iter().any(|s| {
            HEATED.contains(&s.as_str())
                && !u
                    .inputs
                    .iter()
                    .any(|i| i.label == o.label && i.states.contains(s))
        })
    })
}

/// Whether a spliced food is one a cook cooks with the dish where the dish
/// cooks (beans in the ramen's broth, butter and flour in the sauce, the
/// sofrito in the rice's pot), not put raw on the finished dish: every
/// food but a seasoning or a cheese, which a cook may add at the end as
/// a garnish where the dish itself adds one.
pub fn cooked_with_the_dish(label: &str) -> bool {
    category::part(label).is_some_and(|p| p != "seasoning")
        && category::of(label).is_some_and(|e| e.category != "cheese")
}

/// A motion that heats what it takes in (a cook, fry, boil, bake...,
/// or turning on the stove under it).
pub fn heats(motion: &str) -> bool {
    let m = motion.trim_end_matches('*').trim();
    m == "turn on"
        || [
            "cook",
            "fry",
            "boil",
            "simmer",
            "bake",
            "heat",
            "toast",
            "broil",
            "roast",
            "grill",
            "steam",
            "saute",
            "stir and fry",
            "press and cook",
            "microwave",
        ]
        .iter()
        .any(|h| m.starts_with(h))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(label: &str, ingredients: &[&str], container: Option<&str>) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: Vec::new(),
            ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
            container: container.map(str::to_string),
        }
    }

    use crate::approx::adapt::unit;

    #[test]
    fn a_renamed_mixture_is_followed_to_the_heat() {
        let garlic_pot = obj("pot", &["garlic", "oil"], None);
        let broth_pot = obj("pot", &["soup broth"], None);
        let units = vec![
            unit(
                "pour",
                vec![obj("pot", &["oil"], None)],
                vec![garlic_pot.clone()],
            ),
            unit("stir", vec![garlic_pot], vec![broth_pot.clone()]),
            unit(
                "cook",
                vec![obj("stove", &[], None), broth_pot.clone()],
                vec![broth_pot],
            ),
        ];
        let heats = |m: &str| m == "cook";
        assert!(after(&units, 0, "garlic", heats));
        // A stir that leaves the onion fried heats it.
        let fried = obj("onion", &[], Some("pan"));
        let mut fried_out = fried.clone();
        fried_out.states.push("fried".into());
        let stir = vec![
            unit(
                "pour",
                vec![obj("pan", &["oil"], None)],
                vec![obj("pan", &["oil", "onion"], None)],
            ),
            unit(
                "stir",
                vec![obj("pan", &["oil", "onion"], None), fried],
                vec![fried_out],
            ),
        ];
        assert!(after(&stir, 0, "onion", |_| false));
        // Nothing after the last unit, and a food the unit did not mix.
        assert!(!after(&units, 2, "soup broth", heats));
        assert!(!after(&units, 0, "salt", heats));
    }

    #[test]
    fn a_seasoning_or_cheese_may_garnish_the_rest_cooks_with_the_dish() {
        assert!(cooked_with_the_dish("bean"));
        assert!(cooked_with_the_dish("flour"));
        assert!(cooked_with_the_dish("butter"));
        assert!(!cooked_with_the_dish("salt"));
        assert!(!cooked_with_the_dish("parmesan cheese"));
    }
}
