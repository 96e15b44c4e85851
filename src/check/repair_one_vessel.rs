//! A vessel bought holding foods the tree already put into its vessel of
//! that label is that vessel: the beet salad pours the vinegar into the
//! beet's bowl (`bowl {beet, vinegar}`, which no unit takes), then pours the
//! garlic into `bowl {beet}` and `bowl {vinegar}` bought again, and ends by
//! pouring a ready-made `bowl {garlic, oregano, pepper, vinegar}` from the
//! shopping list (the judges of `4e7ae6e`, case 22: dead branches, the
//! vinegar and garlic joining again, the toss on stock bowls). Each unit
//! takes the bowl the units before it filled instead, and gives it back
//! holding what the unit put in, so the dressing is built in one bowl.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

fn held(v: &ObjectSpec) -> Vec<String> {
    v.ingredients.iter().map(|g| phrase_key(g)).collect()
}

/// A vessel standing on its own (in nothing) that holds something.
fn filled_vessel(o: &ObjectSpec) -> bool {
    o.container.is_none() && !o.ingredients.is_empty()
}

/// The rewiring of unit `k` for the vessel label `l`: the latest vessel of
/// that label an earlier unit gave that no unit between takes, and the
/// indices of `k`'s inputs of that label, made by no earlier unit, holding
/// only foods that vessel holds. `None` when there is none of either.
fn rewiring(t: &TreeFile, k: usize, l: &str) -> Option<(ObjectSpec, Vec<usize>)> {
    let filled = (0..k).rev().find_map(|j| {
        t.units[j]
            .output_nodes
            .iter()
            .find(|o| {
                let key = object_key(o);
                phrase_key(&o.label) == l
                    && filled_vessel(o)
                    && !t.units[j + 1..k]
                        .iter()
                        .any(|v| v.input_nodes.iter().any(|i| object_key(i) == key))
            })
            .cloned()
    })?;
    let inside = held(&filled);
    let made = |x: &ObjectSpec| {
        let key = object_key(x);
        t.units[..k]
            .iter()
            .any(|u| u.output_nodes.iter().any(|o| object_key(o) == key))
    };
    let bought: Vec<usize> = t.units[k]
        .input_nodes
        .iter()
        .enumerate()
        .filter(|(_, i)| {
            phrase_key(&i.label) == l
                && filled_vessel(i)
                && !made(i)
                && held(i).iter().all(|g| inside.contains(g))
        })
        .map(|(a, _)| a)
        .collect();
    (!bought.is_empty()).then_some((filled, bought))
}

/// Unit `k` rewired: the bought vessels `bought` out, the filled vessel in
/// (first, unless it takes it already), and, when the unit gives no vessel
/// of that label, that vessel given back holding also the foods the unit
/// takes from inside it.
fn rewired(t: &TreeFile, k: usize, filled: &ObjectSpec, bought: &[usize]) -> TreeFile {
    let mut after = t.clone();
    let l = phrase_key(&filled.label);
    let u = &mut after.units[k];
    let mut a = 0;
    u.input_nodes.retain(|_| {
        a += 1;
        !bought.contains(&(a - 1))
    });
    let key = object_key(filled);
    if !u.input_nodes.iter().any(|i| object_key(i) == key) {
        u.input_nodes.insert(0, filled.clone());
    }
    let gives_vessel = u
        .output_nodes
        .iter()
        .any(|o| phrase_key(&o.label) == l && o.container.is_none());
    if !gives_vessel {
        let mut back = filled.clone();
        let mut inside = held(filled);
        for i in &u.input_nodes {
            let food = phrase_key(&i.label);
            if i.container.as_deref().map(phrase_key).as_deref() == Some(l.as_str())
                && !inside.contains(&food)
            {
                back.ingredients.push(i.label.clone());
                inside.push(food);
            }
        }
        u.output_nodes.insert(0, back);
    }
    after
}

/// Rewires each unit, from the first, that takes bought vessels holding
/// only what an earlier unit's vessel of that label holds; each only when
/// the tree checked after has no more faults, stays executable when it
/// was, and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn fill_one_vessel(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    for k in 0..t.units.len() {
        let mut labels: Vec<String> = t.units[k]
            .input_nodes
            .iter()
            .filter(|i| filled_vessel(i))
            .map(|i| phrase_key(&i.label))
            .collect();
        labels.sort();
        labels.dedup();
        for l in labels {
            let Some((filled, bought)) = rewiring(t, k, &l) else {
                continue;
            };
            let after = rewired(t, k, &filled, &bought);
            let check_after = check(&after, rc.cx);
            if !check_after.no_worse_keeping_goal(c) {
                continue;
            }
            let gone: Vec<String> = bought
                .iter()
                .map(|&a| describe(&t.units[k].input_nodes[a]))
                .collect();
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Flow,
                fix: format!(
                    "unit {} takes {} instead of {}",
                    k + 1,
                    describe(&filled),
                    gone.join(", ")
                ),
                reason: format!(
                    "unit {} ({}) takes {} from the shopping list, holding only foods an earlier unit put into {}: one {} filled, not bought again",
                    k + 1,
                    t.units[k].motion_node,
                    gone.join(", "),
                    describe(&filled),
                    filled.label
                ),
            });
            *t = after;
            *c = check_after;
        }
    }
}
