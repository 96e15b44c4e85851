//! A unit that works on what a vessel holds (a toss of the dressed bowl:
//! `bowl {beet, garlic, oil, …}` in, `beet (diced; contains {garlic, …};
//! in [bowl])` out), where an ingredient of the vessel reaches no output
//! (the oil): the worked food keeps it, as a tossed salad keeps its oil.
//! Dropping the vessel from the unit's inputs instead (it seemed left as it
//! was) cut the toss off from the dressed bowl, and the seasonings were
//! then bought a second time for it: the judges of `ce5b206` (case 02)
//! found that harmful.

use crate::check::describe::brief as describe;
use crate::check::spelling::{ObjectKey, object_key, phrase_key};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Keeps the ingredients of unit `k`'s input vessel `input` that no output
/// holds in the output that is food of that vessel, in that vessel, already
/// holding some of its ingredients; and so in the later units that take
/// that output. `None` when no output is such worked food.
pub fn keep_in_worked_food(
    t: &mut TreeFile,
    k: usize,
    input: usize,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let u = &t.units[k];
    let vessel = u.input_nodes.get(input)?.clone();
    let v = phrase_key(&vessel.label);
    let held: Vec<String> = vessel.ingredients.iter().map(|s| phrase_key(s)).collect();
    let j = u.output_nodes.iter().position(|o| {
        o.container.as_deref().map(phrase_key).as_deref() == Some(v.as_str())
            && held.contains(&phrase_key(&o.label))
            && o.ingredients.iter().any(|g| held.contains(&phrase_key(g)))
    })?;
    let outs = &u.output_nodes;
    let in_outputs: Vec<String> = outs
        .iter()
        .flat_map(|o| o.ingredients.iter().chain(std::iter::once(&o.label)))
        .map(|s| phrase_key(s))
        .collect();
    let kept: Vec<String> = vessel
        .ingredients
        .iter()
        .filter(|g| {
            let key = phrase_key(g);
            key != v && !in_outputs.contains(&key)
        })
        .cloned()
        .collect();
    if kept.is_empty() {
        return None;
    }
    let old = outs[j].clone();
    let mut new = old.clone();
    new.ingredients.extend(kept.iter().cloned());
    t.units[k].output_nodes[j] = new.clone();
    renamed.push((old.clone(), new.clone()));
    let key: ObjectKey = object_key(&old);
    for w in &mut t.units[k + 1..] {
        for i in &mut w.input_nodes {
            if object_key(i) == key {
                *i = new.clone();
            }
        }
    }
    Some(format!(
        "kept {} in the output {}, the food it works in {}, and in the later units that take it",
        kept.join(", "),
        describe(&new),
        describe(&vessel)
    ))
}
