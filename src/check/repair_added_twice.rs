//! An ingredient is not added to a vessel that already holds it: a tree
//! whose blender first appears holding a banana no unit put there
//! (`blender {banana}`, bought so) and which later drops the peeled banana
//! into it has the banana go in twice, once unpeeled from nowhere. The
//! banana the tree prepared is the one that goes in: the vessel is written
//! without it until the unit that adds it. Nothing the tree did is dropped.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::phrase_key;
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// Whether `o` is the vessel `v` holding `l` (keys).
fn holds(o: &ObjectSpec, v: &str, l: &str) -> bool {
    phrase_key(&o.label) == v && o.ingredients.iter().any(|s| phrase_key(s) == l)
}

/// Unit `a` puts a loose object of label `l` into vessel `v` (it does not
/// come out loose), which it takes already holding `l`. Returns (`v`, `l`, the object added) for each.
fn added_again(u: &ListedUnit) -> Vec<(String, String, ObjectSpec)> {
    let mut out = Vec::new();
    for o in &u.output_nodes {
        let v = phrase_key(&o.label);
        if o.ingredients.is_empty() {
            continue;
        }
        // Each set once: a unit may take thousands of objects.
        let now: FxHashSet<String> = o.ingredients.iter().map(|s| phrase_key(s)).collect();
        let taken_holding: FxHashSet<String> = u
            .input_nodes
            .iter()
            .filter(|i| phrase_key(&i.label) == v)
            .flat_map(|i| i.ingredients.iter().map(|s| phrase_key(s)))
            .collect();
        // What comes out loose (a pour out of a bowl of blueberries gives
        // the blueberries back): it did not go in.
        let out_loose: FxHashSet<String> = u
            .output_nodes
            .iter()
            .filter(|y| y.container.as_deref().map(phrase_key) != Some(v.clone()))
            .map(|y| phrase_key(&y.label))
            .collect();
        for x in &u.input_nodes {
            let l = phrase_key(&x.label);
            let loose = l != v && x.container.as_deref().map(phrase_key) != Some(v.clone());
            if loose && taken_holding.contains(&l) && !out_loose.contains(&l) && now.contains(&l) {
                out.push((v.clone(), l, x.clone()));
            }
        }
    }
    out
}

/// The first unit before `a` that takes vessel `v` holding `l`, when no
/// unit before it gives `v` back holding `l`: the vessel came holding it,
/// put there by no step of the tree, and kept holding it up to `a`.
fn held_from_the_start(units: &[ListedUnit], a: usize, v: &str, l: &str) -> Option<usize> {
    let f = (0..a).find(|&j| units[j].input_nodes.iter().any(|i| holds(i, v, l)))?;
    let put_before = units[..f]
        .iter()
        .any(|u| u.output_nodes.iter().any(|o| holds(o, v, l)));
    // It stays in from there to unit `a` (a bowl of blueberries poured
    // out is no longer a bowl of blueberries).
    let stays = units[f..a].iter().all(|u| {
        !u.input_nodes.iter().any(|i| holds(i, v, l))
            || u.output_nodes.iter().any(|o| holds(o, v, l))
    });
    (!put_before && stays).then_some(f)
}

/// Writes each vessel so without the ingredient until the unit that adds
/// it; each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal. Each is a fix in `fixes`;
/// `c` is kept current.
pub fn add_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut tries = 0;
    for a in 0..t.units.len() {
        for (v, l, x) in added_again(&t.units[a]) {
            let Some(f) = held_from_the_start(&t.units, a, &v, &l) else {
                continue;
            };
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            let mut next = t.clone();
            for j in f..=a {
                let u = &mut next.units[j];
                let outs = if j < a {
                    u.output_nodes.iter_mut().collect::<Vec<_>>()
                } else {
                    Vec::new()
                };
                for o in u.input_nodes.iter_mut().chain(outs) {
                    if holds(o, &v, &l) {
                        o.ingredients.retain(|s| phrase_key(s) != l);
                    }
                }
            }
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            let vessel = t.units[f]
                .input_nodes
                .iter()
                .find(|i| holds(i, &v, &l))
                .map(describe)
                .unwrap_or_default();
            let x_vessel = t.units[f]
                .input_nodes
                .iter()
                .find(|i| holds(i, &v, &l))
                .map(|i| i.label.clone())
                .unwrap_or_default();
            fixes.push(Fix {
                unit: a,
                line: t.lines.get(a).copied().unwrap_or(0),
                kind: FaultKind::Conservation,
                fix: format!(
                    "the {} holds no {} from unit {} to unit {}: unit {} ({}) puts {} in, the {} the tree prepared",
                    x_vessel,
                    x.label,
                    f + 1,
                    a,
                    a + 1,
                    t.units[a].motion_node,
                    describe(&x),
                    x.label,
                ),
                reason: format!(
                    "unit {} takes {vessel}, a {} no unit put there, and unit {} ({}) adds {} again",
                    f + 1,
                    x.label,
                    a + 1,
                    t.units[a].motion_node,
                    describe(&x),
                ),
            });
            *t = next;
            *c = d;
        }
    }
}
