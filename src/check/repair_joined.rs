//! An ingredient that appears from no input (`proteinpowder`) while an
//! input at hand is that ingredient written as a label and a state
//! (`protein (powder)`): the input is that ingredient, written as the output
//! writes it, rather than a second protein powder bought beside it. The
//! judges of `ce5b206` (case 14) found the powder added beside
//! `protein (powder)` harmful: it went in twice. The converse of
//! [`crate::check::repair_fused`] (a label fused with a state, `liquidmilk`).

use crate::check::describe::brief as describe;
use crate::check::spelling::object_key;
use crate::format::unit_list::ListedUnit;

/// Letters only, lower case: `Protein Powder` and `proteinpowder` alike.
fn letters(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

/// Rewrites, in every unit, the at-hand input of unit `k` whose label and
/// one of its states, joined in either order, spell one of `appearing`, as
/// that ingredient without that state; `None` when no input is so written.
pub fn join_label_and_state(
    units: &mut [ListedUnit],
    k: usize,
    appearing: &[String],
) -> Option<String> {
    let (i, ing, s) = appearing.iter().find_map(|ing| {
        let want = letters(ing);
        if want.is_empty() {
            return None;
        }
        units[k]
            .input_nodes
            .iter()
            .enumerate()
            .find_map(|(i, inp)| {
                let label = letters(&inp.label);
                // The label alone is not the ingredient (that one is there).
                if label.is_empty() || label == want {
                    return None;
                }
                inp.states
                    .iter()
                    .position(|st| {
                        let st = letters(st);
                        !st.is_empty()
                            && (format!("{label}{st}") == want || format!("{st}{label}") == want)
                    })
                    .map(|s| (i, ing.clone(), s))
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
    new.states.remove(s);
    for u in units.iter_mut() {
        for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if object_key(o) == key {
                *o = new.clone();
            }
        }
    }
    Some(format!(
        "wrote {} as {}: its label and its state `{}` spell the {ing} the output holds",
        describe(&old),
        describe(&new),
        old.states[s]
    ))
}
