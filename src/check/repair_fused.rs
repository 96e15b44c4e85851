//! A label the model fused with a state (`liquidmilk`) that names the
//! ingredient an output holds (`milk`): the input is that ingredient in that
//! state, written apart (`milk (liquid)`), rather than a second milk bought
//! beside it. The judge of `3d01146` (case 11) found the bare milk added
//! beside `liquidmilk` harmful: the milk went in twice.

use crate::check::describe::brief as describe;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::format::unit_list::ListedUnit;

/// Rewrites, in every unit, the at-hand input of unit `k` whose label is one
/// of `appearing` fused with a state the FOON writes, as that ingredient in
/// that state; `None` when no input is so fused.
pub fn split_fused_label(
    units: &mut [ListedUnit],
    k: usize,
    appearing: &[String],
    model: &TransitionModel,
) -> Option<String> {
    let (i, ing, state) = appearing.iter().find_map(|ing| {
        let want = ing.trim().to_lowercase();
        if want.is_empty() || !want.chars().all(|c| c.is_alphabetic()) {
            return None;
        }
        units[k]
            .input_nodes
            .iter()
            .enumerate()
            .find_map(|(i, inp)| {
                let label = inp.label.trim().to_lowercase();
                let state = label
                    .strip_prefix(want.as_str())
                    .or_else(|| label.strip_suffix(want.as_str()))?;
                // A word of its own (`liquid`, not `butter` in `buttermilk`,
                // which is another food), written by the FOON as a state.
                (state.len() >= 3
                    && state.chars().all(|c| c.is_alphabetic())
                    && model.writes_state(&phrase_key(state)))
                .then(|| {
                    (
                        i,
                        ing.clone(),
                        model.spelled(&phrase_key(state)).to_string(),
                    )
                })
            })
    })?;
    let old = units[k].input_nodes[i].clone();
    let key = object_key(&old);
    // Only an object at hand: one an earlier unit makes is that unit's to name.
    if units[..k]
        .iter()
        .any(|u| u.output_nodes.iter().any(|o| object_key(o) == key))
    {
        return None;
    }
    let mut new = old.clone();
    new.label = ing.clone();
    if !new
        .states
        .iter()
        .any(|s| phrase_key(s) == phrase_key(&state))
    {
        new.states.insert(0, state.clone());
    }
    for u in units.iter_mut() {
        for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if object_key(o) == key {
                *o = new.clone();
            }
        }
    }
    Some(format!(
        "wrote {} as {}: its label is the {ing} the output holds, fused with the state `{state}`",
        describe(&old),
        describe(&new)
    ))
}
