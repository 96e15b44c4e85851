//! Produce the recipe asks peeled is peeled before the knife, also where it
//! is the dish's own food: the potato soup places its potato unpeeled on
//! the board and dices it skin and all, and a recipe's peeled potato is no
//! such thing. The FOON's own peel of that food (its motion and tool: the
//! potato's peeler) goes in before the cut.

use crate::approx::adapt::{UnitSpec, write_out};
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;

/// Motions that cut a food: where skin left on goes into the dish.
const CUTS: [&str; 7] = ["chop", "dice", "slice", "cut", "mince", "cube", "grate"];

fn motion(u: &UnitSpec) -> &str {
    u.motion.trim_end_matches('*').trim()
}

/// Whether `o` is the bare food `label` with its skin on (`unpeeled`).
fn skin_on(o: &ObjectSpec, label: &str) -> bool {
    o.label == label && o.ingredients.is_empty() && o.states.iter().any(|s| s == "unpeeled")
}

/// The units with each food of `peeled` (produce asked peeled) that the
/// tree cuts unpeeled peeled first by the FOON's peel of it; `None` when
/// nothing changes (every such food peeled already, or the FOON has no
/// peel of it).
pub fn peel_before_cut(
    p: &Problem,
    peeled: &[&str],
    units: &[UnitSpec],
    tool: impl Fn(&str) -> bool,
) -> Option<Vec<UnitSpec>> {
    let mut out = units.to_vec();
    let mut changed = false;
    for &label in peeled {
        let peeled_already = out.iter().any(|u| {
            (motion(u).starts_with("peel") && u.inputs.iter().any(|o| o.label == label))
                || u.outputs
                    .iter()
                    .any(|o| o.label == label && o.states.iter().any(|s| s == "peeled"))
        });
        if peeled_already {
            continue;
        }
        // The first cut of the food with its skin on.
        let Some((at, o)) = out.iter().enumerate().find_map(|(k, u)| {
            if !CUTS.iter().any(|c| motion(u).starts_with(c)) {
                return None;
            }
            u.inputs
                .iter()
                .find(|o| skin_on(o, label))
                .map(|o| (k, o.clone()))
        }) else {
            continue;
        };
        let Some(peel) = foon_peel(p, label, o.container.as_deref(), &tool) else {
            continue;
        };
        let mut bare = o.clone();
        bare.states.retain(|s| s != "unpeeled" && s != "whole");
        bare.states.insert(0, "peeled".to_string());
        // The peel's tools (not the food, not its board) go in and come out
        // as the FOON's unit has them.
        let tools = |x: &&ObjectSpec| x.label != label && tool(&x.label);
        let mut inputs = vec![o.clone()];
        inputs.extend(peel.inputs.iter().filter(tools).cloned());
        let mut outputs = vec![bare.clone()];
        outputs.extend(peel.outputs.iter().filter(tools).cloned());
        let unit = UnitSpec {
            motion: peel.motion.clone(),
            inputs,
            outputs,
        };
        for x in out[at].inputs.iter_mut() {
            if *x == o {
                *x = bare.clone();
            }
        }
        out.insert(at, unit);
        changed = true;
    }
    changed.then_some(out)
}

/// The FOON's unit peeling the bare food `label`, one on a board like
/// `container` first, then the fewest objects.
fn foon_peel(
    p: &Problem,
    label: &str,
    container: Option<&str>,
    tool: impl Fn(&str) -> bool,
) -> Option<UnitSpec> {
    let f = &p.foon;
    let ids: Vec<_> = f
        .unit_ids()
        .filter(|&u| f.motion_written(u).trim_end_matches('*').trim() == "peel")
        .collect();
    write_out(p, &ids)
        .into_iter()
        .filter(|u| {
            u.inputs
                .iter()
                .any(|o| o.label == label && o.ingredients.is_empty())
                && u.outputs
                    .iter()
                    .any(|o| o.label == label && o.states.iter().any(|s| s == "peeled"))
                // Only the food and its tools: no other food peeled with it.
                && u.inputs
                    .iter()
                    .all(|o| o.label == label || tool(&o.label))
        })
        .min_by_key(|u| {
            let on = u
                .inputs
                .iter()
                .any(|o| o.label == label && o.container.as_deref() == container);
            (!on, u.inputs.len() + u.outputs.len())
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skin_on_is_the_bare_food_unpeeled() {
        let o = |states: &[&str], ings: &[&str]| ObjectSpec {
            label: "potato".into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ings.iter().map(|s| s.to_string()).collect(),
            container: Some("cutting board".into()),
        };
        assert!(skin_on(&o(&["unpeeled", "whole"], &[]), "potato"));
        assert!(!skin_on(&o(&["whole"], &[]), "potato"));
        assert!(!skin_on(&o(&["unpeeled"], &["salt"]), "potato"));
        assert!(!skin_on(&o(&["unpeeled"], &[]), "apple"));
    }
}
