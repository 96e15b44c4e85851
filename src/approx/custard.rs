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
