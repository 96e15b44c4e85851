//! A thing put into the dish that is no food: `3/08f04b3cb4.json`
//! siphons a `straw (whipped)` into the avocado shake's blender, a
//! drinking straw written where the model meant whipped cream (the judge
//! of `a895b4f`, case 17: a tool never stands for a food). The tree gives
//! no food to put in its place, so the thing leaves the dish: the unit no
//! longer takes it, no vessel or product holds it, and a unit left moving
//! nothing goes. A thing is no food when neither the FOON (its objects and
//! what they hold) nor WordNet's food table names it, not even as a word
//! it is written with (`proteinpowder`: powder) or one letter or two apart
//! (`vanill`: vanilla); a food the sources do not know stays.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{compact, object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::goal::bounded_distance;
use crate::model::graph::Foon;
use rustc_hash::FxHashSet;

/// Fewest letters of a food word found inside a label for the label to
/// name it (`cream` in `creamyyogurt`; not `ice` in `slice`).
const WORD_INSIDE: usize = 4;

/// Most things tried for taking out, each a check of the whole tree: a
/// written tree puts a few non-foods into a dish, and a unit of thousands
/// of unknown ingredients must not cost thousands of checks.
const MAX_TRIALS: usize = 16;

/// The food words the sources write, compacted (`olive oil`: `oliveoil`),
/// with the last word of each that has several (`baking powder`: `powder`).
pub(crate) fn food_words(foon: &Foon) -> FxHashSet<String> {
    let mut words = FxHashSet::default();
    let mut add = |w: &str| {
        let key = phrase_key(w);
        if let Some(head) = key.rsplit(' ').next() {
            words.insert(compact(head));
        }
        words.insert(compact(&key));
    };
    for o in foon.objects() {
        add(foon.names.resolve(o.label()));
        for &i in o.ingredients() {
            add(foon.names.resolve(i));
        }
    }
    for lemma in crate::similar::category::table().keys() {
        add(lemma);
    }
    words.remove("");
    words
}

/// Whether `label` names a food of `words`: one of them, one written
/// inside it, or one at most two letters (a fifth of its letters) apart.
pub(crate) fn names_a_food(label: &str, words: &FxHashSet<String>) -> bool {
    let c = compact(&phrase_key(label));
    if c.is_empty() || words.contains(&c) {
        return true;
    }
    let chars: Vec<char> = c.chars().collect();
    let near = (chars.len() / 5).clamp(1, 2);
    words.iter().any(|w| {
        (w.len() >= WORD_INSIDE && c.contains(w.as_str()))
            || bounded_distance(&chars, w, near).is_some()
    })
}

/// Takes out of the dish each such thing, from the first unit: an input
/// holding nothing, that no unit gives, no object is in, that an output
/// of the same unit holds, and that [`names_a_food`] does not take for a
/// food, at most [`MAX_TRIALS`] of them. Kept only when the tree checked after has
/// no more faults, stays executable when it was, and keeps its goal. Each
/// is a fix in `fixes`; `c` is kept current.
pub fn take_out_non_foods(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut words: Option<FxHashSet<String>> = None;
    let mut trials = 0;
    let mut k = 0;
    while k < t.units.len() && trials < MAX_TRIALS {
        let mut taken = false;
        for i in 0..t.units[k].input_nodes.len() {
            let thing = t.units[k].input_nodes[i].clone();
            let label = phrase_key(&thing.label);
            let is_label = |l: &str| phrase_key(l) == label;
            let given = t
                .units
                .iter()
                .any(|u| u.output_nodes.iter().any(|o| is_label(&o.label)));
            let a_vessel = t.units.iter().any(|u| {
                u.input_nodes
                    .iter()
                    .chain(&u.output_nodes)
                    .any(|o| o.container.as_deref().is_some_and(is_label))
            });
            let put_in = t.units[k]
                .output_nodes
                .iter()
                .any(|o| o.ingredients.iter().any(|s| is_label(s)));
            if !thing.ingredients.is_empty() || given || a_vessel || !put_in {
                continue;
            }
            let words = words.get_or_insert_with(|| food_words(rc.foon));
            if names_a_food(&thing.label, words) {
                continue;
            }
            if trials == MAX_TRIALS {
                break;
            }
            trials += 1;
            let mut with = t.clone();
            with.units[k].input_nodes.remove(i);
            for u in &mut with.units[k..] {
                for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
                    o.ingredients.retain(|s| !is_label(s));
                }
            }
            let u = &with.units[k];
            let mut ins: Vec<_> = u.input_nodes.iter().map(object_key).collect();
            let mut outs: Vec<_> = u.output_nodes.iter().map(object_key).collect();
            ins.sort();
            outs.sort();
            let idle = ins == outs;
            let motion = u.motion_node.clone();
            if idle {
                remove_unit(&mut with, k);
            }
            let d = check(&with, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            let and_unit = if idle {
                format!(", and unit {} ({motion}), left moving nothing, goes", k + 1)
            } else {
                String::new()
            };
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Conservation,
                fix: format!(
                    "took {} out of the dish: unit {} ({motion}) no longer puts it in and no vessel or product holds it{and_unit}",
                    describe(&thing),
                    k + 1,
                ),
                reason: format!(
                    "unit {} ({motion}) puts {} into the dish, a thing neither the FOON nor WordNet's food table names as a food",
                    k + 1,
                    thing.label,
                ),
            });
            *t = with;
            *c = d;
            taken = true;
            break;
        }
        if !taken {
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::names_a_food;
    use rustc_hash::FxHashSet;

    #[test]
    fn a_food_is_named_whole_inside_a_word_or_misspelt() {
        let words: FxHashSet<String> = ["vanilla", "powder", "milk", "strawberry", "cream"]
            .iter()
            .map(|w| w.to_string())
            .collect();
        assert!(names_a_food("milk", &words));
        assert!(names_a_food("proteinpowder", &words));
        assert!(names_a_food("vanill", &words));
        assert!(names_a_food("creamyyogurt", &words));
        // A word inside a food's is not that food.
        assert!(!names_a_food("straw", &words));
        assert!(!names_a_food("spoon", &words));
    }
}
