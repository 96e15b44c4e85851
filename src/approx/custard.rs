//! The egg a bread soaks in is beaten with the liquids first. The FOON's
//! toasts put a cracked egg into the pan beside the bread and pour the
//! milk, cream and vanilla on after, one by one; a cook beats them together
//! in the egg's bowl and pours that custard over the bread.

use crate::approx::adapt::UnitSpec;
use crate::model::object::ObjectSpec;

const EGG: &str = "egg";
const BREAD: &str = "bread";

fn drop_item(o: &mut ObjectSpec, item: &str) {
    o.ingredients.retain(|i| i != item);
}

/// The units with the egg beaten in its bowl with what is later poured
/// over the bread, and poured on as one custard; `None` when no unit
/// places a cracked egg beside bread in a vessel that is poured into later.
pub fn beat_into_egg(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    // The unit placing the egg, the egg as it comes, and the vessel.
    let (at, egg, vessel) = units.iter().enumerate().find_map(|(at, u)| {
        let vessel = u.outputs.iter().find(|o| {
            o.ingredients.iter().any(|i| i == EGG) && o.ingredients.iter().any(|i| i == BREAD)
        })?;
        let egg = u.inputs.iter().find(|o| {
            o.label == EGG
                && o.states.iter().any(|s| s == "cracked")
                && o.container.as_deref() != Some(vessel.label.as_str())
        })?;
        Some((at, egg.clone(), vessel.label.clone()))
    })?;
    let in_vessel = |o: &ObjectSpec| o.label == vessel || o.container.as_deref() == Some(&*vessel);
    // The later pour of foods into that vessel.
    let pour = (at + 1..units.len()).find(|&i| {
        let u = &units[i];
        u.motion.trim_end_matches('*') == "pour"
            && u.inputs.iter().any(|o| o.label == vessel)
            && u.inputs.iter().any(|o| !in_vessel(o))
    })?;
    let poured: Vec<ObjectSpec> = units[pour]
        .inputs
        .iter()
        .filter(|o| !in_vessel(o))
        .cloned()
        .collect();
    let mut out: Vec<UnitSpec> = Vec::with_capacity(units.len() + 2);
    for (i, u) in units.iter().enumerate() {
        let mut u = u.clone();
        if i == at {
            u.inputs.retain(|o| o != &egg);
        }
        if (at..pour).contains(&i) {
            for o in u.inputs.iter_mut().chain(u.outputs.iter_mut()) {
                if in_vessel(o) {
                    drop_item(o, EGG);
                }
            }
        }
        if i == pour {
            let mut with = egg.clone();
            for p in &poured {
                if !with.ingredients.contains(&p.label) {
                    with.ingredients.push(p.label.clone());
                }
            }
            let mut beaten = with.clone();
            beaten.states.retain(|s| s != "cracked");
            beaten.states.insert(0, "beaten".to_string());
            let mut inputs = vec![egg.clone()];
            inputs.extend(poured.iter().cloned());
            out.push(UnitSpec {
                motion: "pour".to_string(),
                inputs,
                outputs: vec![with.clone()],
            });
            out.push(UnitSpec {
                motion: "mix".to_string(),
                inputs: vec![with],
                outputs: vec![beaten.clone()],
            });
            u.inputs.retain(|o| in_vessel(o));
            for o in u.inputs.iter_mut() {
                drop_item(o, EGG);
            }
            u.inputs.push(beaten);
        }
        out.push(u);
    }
    Some(out)
}

/// Whether a food belongs in a toast's egg soak: milk, cream, an extract,
/// a spice, salt, flour or a starch. A whipped cream or topping is laid on
/// the finished toast and stays there.
fn soaks(o: &ObjectSpec) -> bool {
    let l = o.label.trim().to_lowercase();
    if l.contains("whipped") || o.states.iter().any(|s| s.contains("whipped")) {
        return false;
    }
    l.ends_with("extract")
        || crate::approx::category::of(&l).is_some_and(|e| {
            matches!(
                e.category.as_str(),
                "milk" | "cream" | "flavorer" | "spice" | "salt" | "flour" | "starch"
            ) || (e.category == "dairy_product" && e.kinds.iter().any(|k| k == "milk"))
        })
}

/// The units with everything a toast soaks in beaten into its egg first:
/// where a unit brings an egg to bread in a vessel, the milk, extract,
/// spices and flour that any unit puts into that vessel (before or after,
/// the milk poured again on the finished toast too) are poured into the
/// egg in its bowl, a whole egg cracked first, and beaten; a unit left
/// bringing nothing hands its result to the unit before it. `None` when no
/// unit brings an egg to bread or nothing else soaks.
pub fn soak_in_egg(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    let (at, egg, vessel) = units.iter().enumerate().find_map(|(at, u)| {
        let vessel = u.outputs.iter().find(|o| {
            o.ingredients.iter().any(|i| i == EGG) && o.ingredients.iter().any(|i| i == BREAD)
        })?;
        let egg = u
            .inputs
            .iter()
            .find(|o| o.label == EGG && o.container.as_deref() != Some(vessel.label.as_str()))?;
        Some((at, egg.clone(), vessel.label.clone()))
    })?;
    let in_vessel = |o: &ObjectSpec| o.label == vessel || o.container.as_deref() == Some(&*vessel);
    // Each food that a unit puts into the vessel and that soaks, first seen.
    let joins = |u: &UnitSpec, x: &ObjectSpec| {
        !in_vessel(x)
            && x.label != EGG
            && soaks(x)
            && u.outputs
                .iter()
                .any(|o| in_vessel(o) && o.ingredients.contains(&x.label))
    };
    let mut soaked: Vec<ObjectSpec> = Vec::new();
    for u in units {
        for x in &u.inputs {
            // What the egg already holds, poured again, only goes.
            if joins(u, x)
                && !egg.ingredients.contains(&x.label)
                && !soaked.iter().any(|s| s.label == x.label)
            {
                soaked.push(x.clone());
            }
        }
    }
    if soaked.is_empty() {
        return None;
    }
    let labels: Vec<String> = soaked.iter().map(|s| s.label.clone()).collect();
    let holding = |o: &ObjectSpec| {
        let mut o = o.clone();
        for l in &labels {
            if !o.ingredients.contains(l) {
                o.ingredients.push(l.clone());
            }
        }
        o
    };
    // An egg beaten before it meets the bread takes the soak before that
    // beating, not a second one after it.
    let beaten_at = (0..at).rev().find(|&k| {
        units[k].motion.trim_end_matches('*') != "pour"
            && units[k].outputs.contains(&egg)
            && units[k].inputs.iter().any(|o| o.label == EGG)
    });
    let mut out: Vec<UnitSpec> = Vec::with_capacity(units.len() + 3);
    for (i, u) in units.iter().enumerate() {
        let mut u = u.clone();
        let removed = u.inputs.len();
        u.inputs.retain(|x| !joins(units.get(i).unwrap(), x));
        let removed = removed - u.inputs.len();
        // The vessel holds the soak from the egg's unit on, not before.
        let fix = |o: &mut ObjectSpec, after: bool| {
            if !in_vessel(o) {
                return;
            }
            if after {
                if o.ingredients.iter().any(|l| l == EGG || labels.contains(l)) {
                    for l in &labels {
                        if !o.ingredients.contains(l) {
                            o.ingredients.push(l.clone());
                        }
                    }
                }
            } else {
                o.ingredients.retain(|l| !labels.contains(l));
            }
        };
        for o in u.inputs.iter_mut() {
            fix(o, i > at);
        }
        for o in u.outputs.iter_mut() {
            fix(o, i >= at);
        }
        if Some(i) == beaten_at {
            let before = u.inputs.iter().position(|o| o.label == EGG)?;
            let raw = u.inputs[before].clone();
            let mut inputs = vec![raw.clone()];
            inputs.extend(soaked.iter().cloned());
            out.push(UnitSpec {
                motion: "pour".to_string(),
                inputs,
                outputs: vec![holding(&raw)],
            });
            u.inputs[before] = holding(&raw);
            for o in u.outputs.iter_mut() {
                if *o == egg {
                    *o = holding(&egg);
                }
            }
        }
        if i == at && beaten_at.is_some() {
            for x in u.inputs.iter_mut() {
                if *x == egg {
                    *x = holding(&egg);
                }
            }
        }
        if i == at && beaten_at.is_none() {
            let mut cracked = egg.clone();
            let whole = !egg
                .states
                .iter()
                .any(|s| s == "cracked" || s == "beaten" || s.starts_with("whisk"));
            if whole {
                cracked.states = vec!["cracked".to_string()];
                cracked.container = Some("bowl".to_string());
                out.push(UnitSpec {
                    motion: "crack".to_string(),
                    inputs: vec![
                        ObjectSpec {
                            label: "bowl".to_string(),
                            states: vec!["empty".to_string()],
                            ..Default::default()
                        },
                        ObjectSpec {
                            label: EGG.to_string(),
                            states: vec!["uncracked".to_string()],
                            ..Default::default()
                        },
                    ],
                    outputs: vec![
                        ObjectSpec {
                            label: "bowl".to_string(),
                            ingredients: vec![EGG.to_string()],
                            ..Default::default()
                        },
                        cracked.clone(),
                    ],
                });
            }
            let mut with = cracked.clone();
            for l in &labels {
                if !with.ingredients.contains(l) {
                    with.ingredients.push(l.clone());
                }
            }
            let mut beaten = with.clone();
            beaten.states.retain(|s| s != "cracked" && s != "beaten");
            beaten.states.insert(0, "beaten".to_string());
            let mut inputs = vec![cracked];
            inputs.extend(soaked.iter().cloned());
            out.push(UnitSpec {
                motion: "pour".to_string(),
                inputs,
                outputs: vec![with.clone()],
            });
            out.push(UnitSpec {
                motion: "mix".to_string(),
                inputs: vec![with],
                outputs: vec![beaten.clone()],
            });
            for x in u.inputs.iter_mut() {
                if *x == egg {
                    *x = beaten.clone();
                }
            }
        }
        // A unit that now brings nothing into the vessel: what it gives
        // is what the unit before it gives.
        if removed > 0 && u.inputs.iter().all(&in_vessel) {
            let prev = out.last_mut()?;
            let same = u
                .inputs
                .iter()
                .all(|x| prev.outputs.iter().any(|p| p.label == x.label));
            if !same {
                return None;
            }
            prev.outputs
                .retain(|p| !u.inputs.iter().any(|x| x.label == p.label));
            prev.outputs.extend(u.outputs);
            continue;
        }
        out.push(u);
    }
    Some(out)
}
