//! A requested item the units use on the way that the final dish does not
//! name: the oil a muffin pan is greased with, the water rice boils in and
//! is drained of, the pot's oil the ramen's broth is made in. It reaches the
//! dish through its units (it is no `unreached`), so it is neither missing
//! nor lost; the answer says where it joins and what it does there, so that
//! every requested item is in the dish, in `uncovered` or here.

use crate::approx::adapt::UnitSpec;
use crate::model::object::ObjectSpec;

/// A requested item used in the cooking but not in the dish's ingredients.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsedInCooking {
    /// The requested item.
    pub ingredient: String,
    /// The unit where it first meets another food, as `motion → output`.
    pub joins: String,
    /// What it does there (a frying medium, cooking water...).
    pub why: String,
}

/// The report of each requested item, given as (label, key), whose key
/// `used` says is in the tree and reaches the dish but is not named in it,
/// and that is not in the dish under a longer name of the FOON's either
/// (`egg` as `egg white and yolk`, `lime` as `lime juice`). `key` gives a
/// label's key (the word model's singular form), `is_food` tells a food's
/// label from a utensil's.
pub fn of_items<'a>(
    items: impl Iterator<Item = (&'a str, String)>,
    units: &[UnitSpec],
    goal: &ObjectSpec,
    key: impl Fn(&str) -> String,
    is_food: impl Fn(&str) -> bool,
    used: impl Fn(&String) -> bool,
) -> Vec<UsedInCooking> {
    items
        .filter(|(_, k)| used(k))
        .filter(|(label, _)| {
            let words: Vec<&str> = label.split_whitespace().collect();
            !goal.ingredients.iter().any(|g| {
                let in_g: Vec<&str> = g.split_whitespace().collect();
                in_g.len() > words.len() && words.iter().all(|w| in_g.contains(w))
            })
        })
        .filter_map(|(label, k)| report(label, units, goal, |l| key(l) == k, &is_food))
        .collect()
}

/// Where and why `item` (told by `is_item`, a label test) is used in `units`
/// on the way to `goal`, whose ingredient list does not name it. `is_food`
/// tells a food's label from a utensil's. `None` when no unit takes it with
/// another food.
pub fn report(
    item: &str,
    units: &[UnitSpec],
    goal: &ObjectSpec,
    is_item: impl Fn(&str) -> bool,
    is_food: impl Fn(&str) -> bool,
) -> Option<UsedInCooking> {
    let holds = |o: &ObjectSpec| is_item(&o.label) || o.ingredients.iter().any(|i| is_item(i));
    // Another food beside it: an object of another food, or a vessel that
    // holds one.
    let other_food = |o: &ObjectSpec| {
        (!is_item(&o.label) && is_food(&o.label) && !holds(o))
            || o.ingredients.iter().any(|i| !is_item(i))
    };
    let at = units.iter().position(|u| {
        u.inputs.iter().any(holds) && u.inputs.iter().any(|o| other_food(o) && !is_item(&o.label))
    })?;
    let joined = &units[at];
    let joins = format!(
        "{} → {}",
        joined.motion,
        joined
            .outputs
            .iter()
            .find(|o| !crate::approx::adapt::is_bare(o))
            .map(|o| o.label.as_str())
            .unwrap_or("?")
    );
    let fat = matches!(crate::approx::category::part(item), Some("fat"));
    let mut why: Vec<String> = Vec::new();
    for u in &units[at..] {
        if !u.inputs.iter().any(holds) {
            continue;
        }
        let motion = u.motion.trim_end_matches('*').trim();
        // Drained: a strainer comes out holding the food, the item gone.
        if let Some(s) = u.outputs.iter().find(|o| {
            matches!(o.label.as_str(), "strainer" | "colander" | "sieve")
                && !o.ingredients.is_empty()
                && !o.ingredients.iter().any(|i| is_item(i))
        }) {
            why.push(format!(
                "cooking water: the {} boils in it and is drained",
                s.ingredients.join(", ")
            ));
        } else if motion == "bake" && fat {
            let pan = u
                .inputs
                .iter()
                .find(|o| o.ingredients.iter().any(|i| is_item(i)))
                .map_or("pan", |o| o.label.as_str());
            why.push(format!("it greases the {pan} the dish bakes in"));
        } else if crate::approx::wash_water::washes(motion) {
            why.push("wash water: a food is washed in it".into());
        } else if crate::approx::heated::heats(motion) && !fat {
            // A food cooked in it and taken out as the food alone.
            if let Some(f) = u
                .outputs
                .iter()
                .find(|o| is_food(&o.label) && !holds(o) && o.ingredients.is_empty())
            {
                why.push(format!(
                    "cooking liquid: the {} cooks in it and is taken out",
                    f.label
                ));
            }
        }
        // In a mixture the dish names (the ramen's pot oil in its broth;
        // the water the flour is wetted with, in the bowl of wet flour).
        for o in u.outputs.iter().chain(&u.inputs) {
            let named = goal.ingredients.contains(&o.label) && !is_item(&o.label);
            if named && o.ingredients.iter().any(|i| is_item(i)) {
                why.push(format!("part of the {}, which the dish names", o.label));
            }
        }
        if let Some(f) = wetted(u, holds, goal) {
            why.push(format!("the {f} is wetted with it; the dish names the {f}"));
        }
    }
    // Drained says more than cooked in it.
    if why.iter().any(|w| w.contains("drained")) {
        why.retain(|w| !w.starts_with("cooking liquid"));
    }
    if why.is_empty() && fat {
        why.push("the fat the food is cooked in".into());
    }
    if why.is_empty() {
        why.push("used in the units; the dish's ingredient list does not name it".into());
    }
    let mut seen = Vec::new();
    why.retain(|w| {
        let new = !seen.contains(w);
        seen.push(w.clone());
        new
    });
    Some(UsedInCooking {
        ingredient: item.to_string(),
        joins,
        why: why.join("; "),
    })
}

/// The food of the dish's list that a unit wets with the item: its vessel
/// comes out holding both, and the food itself comes out in a state it did
/// not come in with (`flour` `wet`).
fn wetted(u: &UnitSpec, holds: impl Fn(&ObjectSpec) -> bool, goal: &ObjectSpec) -> Option<String> {
    u.outputs
        .iter()
        .filter(|o| goal.ingredients.contains(&o.label) && !holds(o))
        .find(|o| {
            let before = u.inputs.iter().find(|i| i.label == o.label);
            let vessel = u
                .outputs
                .iter()
                .any(|v| holds(v) && v.ingredients.contains(&o.label) && v.ingredients.len() == 2);
            vessel && before.is_some_and(|b| o.states.iter().any(|s| !b.states.contains(s)))
        })
        .map(|o| o.label.clone())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{object as obj, unit};

    #[test]
    fn rice_water_drained_is_cooking_water() {
        let units = vec![
            unit(
                "pour",
                vec![
                    obj("rice", &["uncooked"], &[], Some("packet")),
                    obj("pot", &[], &["water"], None),
                ],
                vec![
                    obj("pot", &[], &["water", "rice"], None),
                    obj("rice", &["uncooked"], &[], Some("pot")),
                ],
            ),
            unit(
                "pour",
                vec![
                    obj("pot", &[], &["water", "rice"], None),
                    obj("strainer", &[], &[], None),
                ],
                vec![
                    obj("strainer", &[], &["rice"], None),
                    obj("rice", &["cooked"], &[], Some("strainer")),
                ],
            ),
        ];
        let goal = obj("fried rice", &[], &["rice"], Some("bowl"));
        let r = report(
            "water",
            &units,
            &goal,
            |l| l == "water",
            |l| l != "pot" && l != "strainer",
        )
        .unwrap();
        assert_eq!(r.joins, "pour → pot");
        assert!(r.why.contains("drained"), "{}", r.why);
    }

    #[test]
    fn an_item_no_unit_takes_with_food_is_not_reported() {
        let units = vec![unit(
            "pour",
            vec![
                obj("water", &[], &[], Some("bottle")),
                obj("pot", &[], &[], None),
            ],
            vec![obj("pot", &[], &["water"], None)],
        )];
        let goal = obj("soup", &[], &["water"], Some("pot"));
        assert!(report("water", &units, &goal, |l| l == "water", |l| l != "pot").is_none());
    }
}
