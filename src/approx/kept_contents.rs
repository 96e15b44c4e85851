//! What a vessel held stays in it when more is poured in. The FOON's own
//! units sometimes lose it (a ramen's pot of hot oil, the garlic poured in,
//! holds only the garlic after), and a dropped food can leave a pour that
//! moves nothing but still writes the vessel out empty (the oil "poured
//! off" into the bowl the dropped garlic came in): the requested oil never
//! reaches the dish. Here the empty pour goes, and each vessel that is
//! poured into keeps what it held; what a mixture is made of follows.

use crate::approx::adapt::{UnitSpec, is_bare, same};
use crate::model::object::ObjectSpec;

/// Motions that move food from one vessel into another.
fn transfer(motion: &str) -> bool {
    matches!(
        motion.trim_end_matches('*'),
        "pour"
            | "sprinkle"
            | "scoop and pour"
            | "scrape"
            | "pour and scrape"
            | "scrape and pour"
            | "pour and mix"
            | "put inside"
            | "pick-and-place"
            | "add"
            | "drizzle"
    )
}

fn holds_all(o: &ObjectSpec, items: &[String]) -> bool {
    items.iter().all(|i| o.ingredients.contains(i))
}

/// The units with each poured-into vessel keeping its contents, and the
/// goal as it then is; `None` when nothing was lost.
pub fn keep_contents(units: &[UnitSpec], goal: &ObjectSpec) -> Option<(Vec<UnitSpec>, ObjectSpec)> {
    let mut out: Vec<UnitSpec> = Vec::with_capacity(units.len());
    // Each object as written (before) to the object it now is (after).
    let mut map: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
    let mut changed = false;
    for u in units {
        let mut u = u.clone();
        // What each remapped input gained: its old contents, and the extra.
        let mut gained: Vec<(Vec<String>, Vec<String>)> = Vec::new();
        for o in u.inputs.iter_mut() {
            if let Some((_, to)) = map.iter().rev().find(|(from, _)| same(from, o)) {
                let extra: Vec<String> = to
                    .ingredients
                    .iter()
                    .filter(|i| !o.ingredients.contains(i))
                    .cloned()
                    .collect();
                if !extra.is_empty() {
                    gained.push((o.ingredients.clone(), extra));
                }
                *o = to.clone();
            }
        }
        if transfer(&u.motion) {
            // A pour that moves nothing: every output but a tool is an
            // input's vessel holding no more than it did. It goes, the vessels going on as
            // they were.
            let pairs: Option<Vec<(ObjectSpec, ObjectSpec)>> = u
                .outputs
                .iter()
                .filter(|o| !is_bare(o))
                .map(|o| {
                    u.inputs
                        .iter()
                        .find(|i| {
                            i.label == o.label
                                && i.container == o.container
                                && i.states.iter().all(|s| o.states.contains(s))
                                && o.states.iter().all(|s| i.states.contains(s))
                                && holds_all(i, &o.ingredients)
                        })
                        .map(|i| (o.clone(), i.clone()))
                })
                .collect();
            let moves_nothing = pairs.as_ref().is_some_and(|p| {
                !p.is_empty()
                    && p.iter()
                        .all(|(o, i)| o.ingredients.len() <= i.ingredients.len())
            });
            if moves_nothing && let Some(pairs) = pairs {
                changed |= pairs.iter().any(|(o, i)| !same(o, i));
                map.extend(pairs);
                continue;
            }
            // A vessel that gains food keeps what it held, unless that went
            // into another output.
            let outputs = u.outputs.clone();
            for o in u.outputs.iter_mut() {
                let Some(held) = u
                    .inputs
                    .iter()
                    .find(|i| i.label == o.label && i.container == o.container)
                else {
                    continue;
                };
                let gains = o.ingredients.iter().any(|x| !held.ingredients.contains(x));
                let lost: Vec<String> = held
                    .ingredients
                    .iter()
                    .filter(|x| !o.ingredients.contains(x))
                    .filter(|x| {
                        !outputs
                            .iter()
                            .any(|p| p.label == **x || p.ingredients.contains(x))
                    })
                    .cloned()
                    .collect();
                if gains && !lost.is_empty() {
                    let before = o.clone();
                    o.ingredients.extend(lost);
                    map.push((before, o.clone()));
                    changed = true;
                }
            }
        }
        // A mixture made of what an input held is made of its gains too.
        for o in u.outputs.iter_mut() {
            for (old, extra) in &gained {
                if !old.is_empty() && holds_all(o, old) {
                    let missing: Vec<String> = extra
                        .iter()
                        .filter(|x| !o.ingredients.contains(x))
                        .cloned()
                        .collect();
                    if !missing.is_empty() {
                        let before = o.clone();
                        o.ingredients.extend(missing);
                        map.push((before, o.clone()));
                    }
                }
            }
        }
        out.push(u);
    }
    let goal = map
        .iter()
        .rev()
        .find(|(from, _)| same(from, goal))
        .map(|(_, to)| to.clone())
        .unwrap_or_else(|| goal.clone());
    changed.then_some((out, goal))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(label: &str, ings: &[&str], c: Option<&str>) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: vec![],
            ingredients: ings.iter().map(|s| s.to_string()).collect(),
            container: c.map(str::to_string),
        }
    }

    use crate::approx::adapt::unit;

    #[test]
    fn the_oil_a_pour_empties_into_nothing_stays_in_the_pot_and_the_soup() {
        let units = vec![
            unit(
                "pour",
                vec![o("pot", &["oil"], Some("stove"))],
                vec![o("pot", &[], Some("stove")), o("bowl", &[], None)],
            ),
            unit(
                "pour",
                vec![
                    o("pot", &[], Some("stove")),
                    o("scallion", &[], Some("bowl")),
                ],
                vec![
                    o("pot", &["scallion"], Some("stove")),
                    o("scallion", &[], Some("pot")),
                ],
            ),
            unit(
                "stir",
                vec![
                    o("pot", &["scallion"], Some("stove")),
                    o("spoon", &[], None),
                ],
                vec![o("broth", &["scallion"], Some("pot"))],
            ),
        ];
        let goal = o("broth", &["scallion"], Some("pot"));
        let (out, goal) = keep_contents(&units, &goal).unwrap();
        assert_eq!(out.len(), 2, "the empty pour goes");
        assert_eq!(out[0].inputs[0].ingredients, vec!["oil"]);
        assert_eq!(out[0].outputs[0].ingredients, vec!["scallion", "oil"]);
        assert_eq!(goal.ingredients, vec!["scallion", "oil"]);
    }

    #[test]
    fn water_drained_with_its_food_into_a_strainer_is_left_as_it_is() {
        let units = vec![unit(
            "pour",
            vec![
                o("pot", &["water", "rice"], Some("stove")),
                o("strainer", &[], None),
            ],
            vec![o("strainer", &["rice"], None), o("pot", &[], None)],
        )];
        assert!(keep_contents(&units, &o("strainer", &["rice"], None)).is_none());
    }
}
