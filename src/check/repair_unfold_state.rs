//! A move that also does the work: a pick-and-place that puts the peeled
//! beet into the bowl `chopped`, where the tree has no chop. The FOON never
//! chops with a pick-and-place; it chops, then moves. The work the tree
//! wrote is kept as its own unit before the move, under a motion the FOON
//! gives that state with (its tool too, the tree's own knife when it has
//! one), one the FOON shows after the unit before and before the move; the
//! move takes what that unit made. The dish is the same; the step a cook
//! does anyway is written.

use crate::check::describe::brief as describe;
use crate::check::repair::{RepairContext, insert_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{check, is_tool, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Unit `k`, of a motion that mostly moves things, gives its output
/// `object` the `state`, which its motion never gives: a unit of a motion
/// that does give it goes before, when the tree checked after has fewer
/// faults and stays executable. Says what it did, or `None`.
pub fn unfold_the_work(
    t: &mut TreeFile,
    k: usize,
    object: &ObjectSpec,
    state: &str,
    rc: RepairContext,
) -> Option<String> {
    let model = rc.cx.model;
    let mk = motion_of(&t.units[k]);
    if !model.mostly_moves(&mk) {
        return None;
    }
    let label = phrase_key(&object.label);
    let has = |o: &ObjectSpec| o.states.iter().any(|s| phrase_key(s) == state);
    // The object as it came in, without the state.
    let a = t.units[k]
        .input_nodes
        .iter()
        .position(|i| phrase_key(&i.label) == label && !has(i) && i.ingredients.is_empty())?;
    let came = t.units[k].input_nodes[a].clone();
    let key = object_key(&came);
    let before = (0..k)
        .rev()
        .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
        .map(|j| motion_of(&t.units[j]));
    let c = check(t, rc.cx);
    for m in model.motions_giving(&label, state) {
        if model.mostly_moves(&m)
            || !model.follows(&m, &mk)
            || before.as_ref().is_some_and(|b| !model.follows(b, &m))
        {
            continue;
        }
        let mut done = came.clone();
        let written = object
            .states
            .iter()
            .find(|s| phrase_key(s) == state)
            .cloned()
            .unwrap_or_else(|| state.to_string());
        done.states.push(written);
        let mut input_nodes = vec![came.clone()];
        if let Some((tool, _, _)) = model.tool(&m) {
            let own = t
                .units
                .iter()
                .flat_map(|u| u.input_nodes.iter())
                .find(|o| is_tool(&o.label, tool) && o.ingredients.is_empty())
                .cloned();
            input_nodes.push(own.unwrap_or_else(|| ObjectSpec {
                label: tool.to_string(),
                ..ObjectSpec::default()
            }));
        }
        let work = ListedUnit {
            input_nodes,
            motion_node: model.spelled(&m).to_string(),
            output_nodes: vec![done.clone()],
        };
        let mut with = t.clone();
        with.units[k].input_nodes[a] = done.clone();
        insert_unit(&mut with, k, work);
        let d = check(&with, rc.cx);
        if d.faults.len() < c.faults.len() && (!c.executable() || d.executable()) {
            let motion = with.units[k].motion_node.clone();
            *t = with;
            return Some(format!(
                "a new unit {} ({motion}) takes {} and gives {}, which unit {} ({}) then moves: the FOON's `{}` makes nothing `{}`, and its `{motion}` does",
                k + 1,
                describe(&came),
                describe(&done),
                k + 2,
                t.units[k + 1].motion_node,
                t.units[k + 1].motion_node,
                state
            ));
        }
    }
    None
}
