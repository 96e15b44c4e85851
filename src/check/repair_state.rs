//! Mending a state a unit gives that its motion never gives in the FOON,
//! as a cook reads the tree: a state that is an ingredient's name
//! (`blender (blender, banana)`) is the ingredient; a state the FOON
//! writes with other letters (`pieces`, the FOON's `cut in piece`) is
//! written the FOON's way; a state beside the change the motion does make
//! (`rinse` making spinach `washed, roughlychopped`), or given to an object
//! the motion changes in no way in the FOON (`pick-and-place` making a
//! banana `creamy`), is not what the motion does and is left out; but beside
//! the change, only a state the FOON makes by some motion (`roughlychopped`,
//! a chop's): one it has no word for (a beet cut `thin`) may say how the
//! change was done, and leaving it out would change the dish. Any other
//! state stays, flagged: the repair does not invent what the recipe does.

use crate::check::describe::brief as describe;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::{TransitionModel, same_label_input};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// What was done to the state.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Mend {
    /// Written among the object's ingredients.
    Ingredient,
    /// Left out: the object's own label.
    OwnLabel,
    /// Written as the FOON writes it.
    Spelled(String),
    /// Left out: the motion does not make it.
    Dropped,
    /// Written as the one state the FOON's units of the motion give the
    /// label: the state written said only that the motion was done (`cut`
    /// by a cut) or what the motion undoes (`whole` by a cut).
    Named(String),
    /// Written as the object came in: a move made it a state it had left
    /// earlier in the tree (the peeled beet `whole` again on the board).
    AsItCame(Vec<String>),
}

/// Letters only, lower case, without a plural or past ending: `pieces` →
/// `piece`, `sliced` → `slic`, `slices` → `slice`.
fn stem(w: &str) -> String {
    let c = crate::check::spelling::compact(w);
    for end in ["ed", "s", "d"] {
        if c.len() > end.len() + 3
            && let Some(s) = c.strip_suffix(end)
        {
            return s.to_string();
        }
    }
    c
}

/// Whether `written` and the FOON's state `known` (a key) are one state in
/// other letters: one's stem holds the other's, or `written` holds a word
/// of `known` (`smallpieces`, `cut in piece`); at least four letters.
fn same_state(written: &str, known: &str) -> bool {
    let (w, k) = (stem(written), stem(known));
    let holds = |a: &str, b: &str| b.len() >= 4 && a.contains(b);
    holds(&w, &k) || holds(&k, &w) || known.split(' ').any(|word| holds(&w, &stem(word)))
}

/// Mends the state keyed `state` that unit `k` gives its output `object`
/// (the fault's object), and in every later object of its label written
/// with it, each pushed to `renames` (before, after). Says what it did, or
/// `None` when the state is kept.
pub fn mend_state(
    t: &mut TreeFile,
    k: usize,
    object: &ObjectSpec,
    state: &str,
    model: &TransitionModel,
    renames: &mut Vec<(ObjectSpec, ObjectSpec)>,
) -> Option<String> {
    let u = &t.units[k];
    let key = object_key(object);
    let j = u.output_nodes.iter().position(|o| object_key(o) == key)?;
    let o = &u.output_nodes[j];
    let at = o.states.iter().position(|s| phrase_key(s) == state)?;
    let written = o.states[at].clone();
    let label_written = o.label.clone();
    let label = phrase_key(&o.label);
    let motion = crate::check::tree::motion_of(u);
    let mend = if state == label {
        Mend::OwnLabel
    } else if names_an_ingredient(t, state) {
        Mend::Ingredient
    } else {
        let (gives, _) = model.gives(&motion, &label);
        if let Some(g) = gives.iter().find(|g| same_state(&written, g)) {
            Mend::Spelled(model.spelled(g).to_string())
        } else if let Some(g) = named_by_the_foon(&written, state, &gives, model, &motion, &label) {
            Mend::Named(g)
        } else if let Some(states) = undone_by_a_move(t, k, o, state, model, &motion) {
            Mend::AsItCame(states)
        } else if drop_it(u, o, &written, state, &gives, model, &motion) {
            Mend::Dropped
        } else {
            return None;
        }
    };
    let mended = |x: &ObjectSpec| -> ObjectSpec {
        let mut new = x.clone();
        let Some(at) = new.states.iter().position(|s| phrase_key(s) == state) else {
            return new;
        };
        new.states.remove(at);
        match &mend {
            Mend::Ingredient => {
                if !new.ingredients.iter().any(|i| phrase_key(i) == state) {
                    new.ingredients.push(written.clone());
                }
            }
            Mend::Spelled(s) | Mend::Named(s) => {
                if !new.states.iter().any(|x| phrase_key(x) == phrase_key(s)) {
                    new.states.insert(at, s.clone());
                }
            }
            Mend::AsItCame(states) => {
                for (n, s) in states.iter().enumerate() {
                    if !new.states.iter().any(|x| phrase_key(x) == phrase_key(s)) {
                        new.states.insert((at + n).min(new.states.len()), s.clone());
                    }
                }
            }
            Mend::OwnLabel | Mend::Dropped => {}
        }
        new
    };
    let old = o.clone();
    let new = mended(&old);
    carry_on(t, (k, j), (&label, state), &mended, renames);
    let what = match &mend {
        Mend::Ingredient => format!(
            "wrote `{written}` among its ingredients: it names an ingredient of the tree, not a state"
        ),
        Mend::OwnLabel => format!("left out the state `{written}`: it is the object's own name"),
        Mend::Spelled(s) => format!(
            "wrote the state `{written}` as `{s}`, as the FOON writes what `{motion}` makes"
        ),
        Mend::Named(s) => format!(
            "wrote `{s}` for the state `{written}`, which says no more than that the unit was done or what `{motion}` undoes: the FOON's `{motion}` makes {} {s}, always",
            cut_a(&label_written)
        ),
        Mend::AsItCame(_) => format!(
            "left out the state `{written}`, which the {label_written} had before an earlier unit changed it: `{motion}` moves it, and does not undo that work"
        ),
        Mend::Dropped => format!(
            "left out the state `{written}`: `{motion}` does not make it in the FOON, and the unit's change is what `{motion}` does"
        ),
    };
    Some(format!(
        "{what} ({} is now {}, and so in the later units)",
        describe(&old),
        describe(&new)
    ))
}
/// The mended object as it goes on: output `j` of unit `k`, then every later
/// object of its label with the state, written by `mended` (the models carry
/// a state on from unit to unit); each rewrite is recorded in `renames`.
pub(crate) fn carry_on(
    t: &mut TreeFile,
    (k, j): (usize, usize),
    (label, state): (&str, &str),
    mended: &dyn Fn(&ObjectSpec) -> ObjectSpec,
    renames: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let mut change = |x: &mut ObjectSpec| {
        if phrase_key(&x.label) == label && x.states.iter().any(|s| phrase_key(s) == state) {
            let y = mended(x);
            renames.push((x.clone(), y.clone()));
            *x = y;
        }
    };
    change(&mut t.units[k].output_nodes[j]);
    for v in &mut t.units[k + 1..] {
        for x in v.input_nodes.iter_mut().chain(v.output_nodes.iter_mut()) {
            change(x);
        }
    }
}

/// The states of the object as unit `k` takes it, when `k`'s motion
/// mostly moves things, never gives `state` in the FOON, and an earlier
/// unit took an object of that label in `state` (which it left since).
fn undone_by_a_move(
    t: &TreeFile,
    k: usize,
    o: &ObjectSpec,
    state: &str,
    model: &TransitionModel,
    motion: &str,
) -> Option<Vec<String>> {
    if !model.mostly_moves(motion)
        || model
            .gives(motion, &phrase_key(&o.label))
            .0
            .iter()
            .any(|g| g == state)
    {
        return None;
    }
    let label = phrase_key(&o.label);
    let u = &t.units[k];
    let came = u
        .input_nodes
        .iter()
        .find(|i| phrase_key(&i.label) == label)?;
    if came.states.iter().any(|s| phrase_key(s) == state) {
        return None;
    }
    let had = t.units[..k].iter().any(|v| {
        v.input_nodes.iter().any(|i| {
            phrase_key(&i.label) == label && i.states.iter().any(|s| phrase_key(s) == state)
        })
    });
    had.then(|| came.states.clone())
}

/// `an avocado`, `a mango`.
fn cut_a(label: &str) -> String {
    let vowel = label
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {label}", if vowel { "an" } else { "a" })
}

/// The one state the FOON's units of `motion` give an object of `label`
/// (keyed), written the FOON's way, when the state written (keyed
/// `state`) names the motion itself (`cut`, `sliced`) or one the motion
/// takes away and never gives (`whole`): the FOON knows what the unit
/// did, the tree's word does not say it. `None` when the FOON gives the
/// label no state or more than one under the motion.
fn named_by_the_foon(
    written: &str,
    state: &str,
    gives: &[String],
    model: &TransitionModel,
    motion: &str,
    label: &str,
) -> Option<String> {
    let (_, own) = model.gives(motion, label);
    if !own || gives.len() != 1 {
        return None;
    }
    let says_the_motion = stem(written) == stem(motion) || state == motion;
    (says_the_motion || model.undoes(motion, state)).then(|| model.spelled(&gives[0]).to_string())
}

/// Whether `state` is the label of an object of the tree that is no
/// vessel (nothing is in it), or an ingredient one holds, as models write
/// an ingredient among the states (`blender (smoothie)`: the blender holds
/// the smoothie).
fn names_an_ingredient(t: &TreeFile, state: &str) -> bool {
    let objects = || {
        t.units
            .iter()
            .flat_map(|u| u.input_nodes.iter().chain(u.output_nodes.iter()))
    };
    // Keying every word of the tree for every state mended was most of the
    // time a long tree took: a word keys like the state only when its
    // length is near and its first letter the same.
    let first = state.chars().next();
    let near = |w: &str| {
        w.len() + 3 >= state.len()
            && w.len() <= state.len() + 4
            && w.chars().next().map(|c| c.to_ascii_lowercase()) == first
            && phrase_key(w) == state
    };
    if objects().any(|x| x.ingredients.iter().any(|i| near(i))) {
        return true;
    }
    // Only when some object has that label is it worth asking whether it
    // is a vessel.
    objects().any(|x| near(&x.label))
        && !objects().any(|x| x.container.as_deref().is_some_and(near))
}

/// Whether the state is left out: the object takes in this unit another
/// state the motion does make, or the FOON takes the object's label
/// through the motion and gives it no state at all.
fn drop_it(
    u: &crate::format::unit_list::ListedUnit,
    o: &ObjectSpec,
    written: &str,
    state: &str,
    gives: &[String],
    model: &TransitionModel,
    motion: &str,
) -> bool {
    let keys = |x: &ObjectSpec| -> Vec<String> { x.states.iter().map(|s| phrase_key(s)).collect() };
    let label = phrase_key(&o.label);
    let out = keys(o);
    let ins: Vec<(String, Vec<String>)> = u
        .input_nodes
        .iter()
        .map(|i| (phrase_key(&i.label), keys(i)))
        .collect();
    let before = same_label_input(
        (&label, &out),
        ins.iter().map(|i| (&i.1, i.0.as_str(), i.1.as_slice())),
    );
    let taken: Vec<&String> = out
        .iter()
        .filter(|s| before.is_none_or(|b| !b.contains(s)) && s.as_str() != state)
        .collect();
    // Beside the motion's own change, a state the FOON has no word for
    // may say how it was done (a beet cut `thin`), and stays.
    if !taken.is_empty() && taken.iter().all(|s| gives.contains(s)) {
        return model.states_made().any(|g| same_state(written, g));
    }
    let (_, own) = model.gives(motion, &label);
    own && gives.is_empty()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_in_other_letters_are_matched_by_their_stems() {
        assert!(same_state("pieces", "cut in piece"));
        assert!(same_state("smallpieces", "cut in piece"));
        assert!(same_state("slices", "sliced"));
        assert!(!same_state("thin", "halved"));
        assert!(!same_state("mixedwithmilk", "juice"));
        // Short words hold too little to tell.
        assert!(!same_state("cut", "cut in piece"));
    }
}
