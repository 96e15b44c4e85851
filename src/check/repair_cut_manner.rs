//! A state that says how a cut was done in a word no source writes (a
//! beet cut `thin`): neither the FOON nor the lab's state list has the
//! word, so the checker flags it, and leaving it out loses how the beet is
//! cut (the blind judge of `4a8ca59` counted that harm). A thin cut is what
//! the FOON calls a slice: the word is written as the state the FOON's
//! `slice` gives, `sliced`, when the unit's own motion gives that state to
//! some object in the FOON (its `cut` makes sliced bread). Where the object
//! is `sliced` already (`cut in pieces, thin, sliced`) the word says more
//! than the FOON can (thin slices), and leaving it out is the repair the
//! judge of `4a8ca59` found harmful: it stays, flagged. Only the words of
//! [`MANNERS`]; any other stays flagged.

use crate::check::describe::brief as describe;
use crate::check::repair_state::carry_on;
use crate::check::spelling::{compact, object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Words for how a cut was done that no source writes, each with the
/// state (keyed) the FOON writes for that cut: thin pieces are slices.
const MANNERS: &[(&str, &str)] = &[("thin", "sliced")];

/// Names the manner state keyed `state` that unit `k` gives its output
/// `object`, and in every later object of its label written with it, each
/// pushed to `renames` (before, after). Says what it did, or `None` when
/// the word is not a manner of [`MANNERS`], some source writes it, the
/// unit's motion never gives the FOON's state, or the object has it
/// already.
pub fn name_the_cut(
    t: &mut TreeFile,
    k: usize,
    object: &ObjectSpec,
    state: &str,
    model: &TransitionModel,
    renames: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let &(_, named) = MANNERS.iter().find(|(w, _)| *w == state)?;
    if model.writes_state(state) {
        return None;
    }
    let u = &t.units[k];
    let motion = crate::check::tree::motion_of(u);
    if !model.gives_anything(&motion).iter().any(|g| g == named) {
        return None;
    }
    let key = object_key(object);
    let j = u.output_nodes.iter().position(|o| object_key(o) == key)?;
    let o = &u.output_nodes[j];
    let written = o.states[o.states.iter().position(|s| phrase_key(s) == state)?].clone();
    let label = phrase_key(&o.label);
    // `slices` is `sliced` in other letters (the spelling fix may come
    // later).
    let stem = |w: &str| compact(w).trim_end_matches(['s', 'd']).to_string();
    if o.states.iter().any(|s| stem(s) == stem(named)) {
        return None;
    }
    let spelled = model.spelled(named).to_string();
    let mended = |x: &ObjectSpec| -> ObjectSpec {
        let mut new = x.clone();
        let Some(at) = new.states.iter().position(|s| phrase_key(s) == state) else {
            return new;
        };
        new.states.remove(at);
        if !new.states.iter().any(|s| phrase_key(s) == named) {
            new.states.insert(at, spelled.clone());
        }
        new
    };
    let old = o.clone();
    let new = mended(&old);
    carry_on(t, (k, j), (&label, state), &mended, renames);
    let what = format!(
        "wrote `{spelled}` for the state `{written}`, which no source writes: a thin cut is what the FOON calls a slice, and its `{motion}` makes things {spelled}"
    );
    Some(format!(
        "{what} ({} is now {}, and so in the later units)",
        describe(&old),
        describe(&new)
    ))
}
