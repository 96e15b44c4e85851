//! A state that says only that the unit was done (`mango (halved)` cut to
//! `mango (cut)`), when the FOON's units of the motion give the label more
//! than one state and so do not say which the unit made: written as the
//! state the lab's state list takes the object's state to, among those the
//! motion gives some object in the FOON, the most often given (a cut halved
//! mango: `chopped`, before `sliced` and `cut with slits`). Both sources
//! must know the step; no state is taken from the word's likeness.

use crate::check::describe::brief as describe;
use crate::check::repair_state::carry_on;
use crate::check::spelling::{compact, object_key, phrase_key};
use crate::check::transitions::{TransitionModel, same_label_input};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Whether the state (keyed) names the motion and nothing else: `cut` by
/// a cut, `sliced` by a slice.
fn says_the_motion(state: &str, motion: &str) -> bool {
    let (s, m) = (compact(state), compact(motion));
    !m.is_empty() && (s == m || s == format!("{m}d") || s == format!("{m}ed"))
}

/// Names the state keyed `state` that unit `k` gives its output `object`
/// (the fault's object), and in every later object of its label written
/// with it, each pushed to `renames` (before, after). Says what it did, or
/// `None` when the state says more than the motion, or the lab and the FOON
/// know no such step from the object's state.
pub fn name_by_the_lab(
    t: &mut TreeFile,
    k: usize,
    object: &ObjectSpec,
    state: &str,
    model: &TransitionModel,
    renames: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let u = &t.units[k];
    let motion = crate::check::tree::motion_of(u);
    if !says_the_motion(state, &motion) {
        return None;
    }
    let key = object_key(object);
    let j = u.output_nodes.iter().position(|o| object_key(o) == key)?;
    let o = &u.output_nodes[j];
    let label = phrase_key(&o.label);
    let keys = |x: &ObjectSpec| -> Vec<String> { x.states.iter().map(|s| phrase_key(s)).collect() };
    let out = keys(o);
    let ins: Vec<(String, Vec<String>)> = u
        .input_nodes
        .iter()
        .map(|i| (phrase_key(&i.label), keys(i)))
        .collect();
    let before = same_label_input(
        (&label, &out),
        ins.iter().map(|i| (&i.1, i.0.as_str(), i.1.as_slice())),
    )?;
    let known = model.gives_anything(&motion).into_iter().find(|g| {
        !before.contains(g) && !out.contains(g) && before.iter().any(|b| model.lab_takes(b, g))
    })?;
    let from = before
        .iter()
        .find(|b| model.lab_takes(b, &known))
        .map(|b| model.spelled(b).to_string())
        .unwrap_or_default();
    let named = model.spelled(&known).to_string();
    let written = o.states[o.states.iter().position(|s| phrase_key(s) == state)?].clone();
    let mended = |x: &ObjectSpec| -> ObjectSpec {
        let mut new = x.clone();
        if let Some(at) = new.states.iter().position(|s| phrase_key(s) == state) {
            new.states[at] = named.clone();
        }
        new
    };
    let old = o.clone();
    let new = mended(&old);
    carry_on(t, (k, j), (&label, state), &mended, renames);
    Some(format!(
        "wrote `{named}` for the state `{written}`, which says no more than that the unit was done: the FOON's `{motion}` makes things {named}, and the lab's state list takes {from} to {named} ({} is now {}, and so in the later units)",
        describe(&old),
        describe(&new)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_motion_s_own_word_says_the_motion() {
        assert!(says_the_motion("cut", "cut"));
        assert!(says_the_motion("sliced", "slice"));
        assert!(says_the_motion("peeled", "peel"));
        assert!(!says_the_motion("halved", "cut"));
        assert!(!says_the_motion("thin", "cut"));
    }
}
