//! An object one unit put into a vessel is not taken again by a later unit
//! that takes the vessel holding it: the toss of the dressed bowl took the
//! cut beet as well, which unit 3 had put into that bowl, so the beet went
//! in twice (the judges of `ce5b206`, cases 02, 19 and 25: the strawberries
//! added again). The later unit works on the vessel; the object no longer
//! stands beside it among its inputs. Nothing the tree did is dropped.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// For input `i` of unit `k`, a unit that puts things into a vessel (a
/// pour, an add): the earlier unit that took the same object and put it
/// into a vessel that unit `k` takes holding it and gives back holding it,
/// with that vessel's label; `None` when there is none, when a unit between
/// makes the object again, or when unit `k` gives back an object of its
/// label. A unit that works on what the vessel holds (a blend, a toss)
/// takes the object beside its vessel as the FOON writes one: that is no
/// second add.
fn put_in_before(units: &[ListedUnit], k: usize, i: usize) -> Option<(usize, String)> {
    let x = &units[k].input_nodes[i];
    let key = object_key(x);
    let l = phrase_key(&x.label);
    // An object of the label comes out (moved on, or written again where
    // it is): the unit handles it, which is no second add.
    if units[k]
        .output_nodes
        .iter()
        .any(|o| phrase_key(&o.label) == l)
    {
        return None;
    }
    let holding = |o: &crate::model::object::ObjectSpec, v: &str| {
        phrase_key(&o.label) == v && o.ingredients.iter().any(|g| phrase_key(g) == l)
    };
    let j = (0..k)
        .rev()
        .find(|&j| units[j].input_nodes.iter().any(|y| object_key(y) == key))?;
    if units[j + 1..k]
        .iter()
        .any(|u| u.output_nodes.iter().any(|o| object_key(o) == key))
    {
        return None;
    }
    let v = units[j]
        .output_nodes
        .iter()
        .filter(|o| phrase_key(&o.label) != l)
        .find(|o| holding(o, &phrase_key(&o.label)))
        .map(|o| phrase_key(&o.label))?;
    let takes_vessel = units[k]
        .input_nodes
        .iter()
        .enumerate()
        .any(|(n, y)| n != i && holding(y, &v));
    let keeps_vessel = units[k].output_nodes.iter().any(|o| holding(o, &v));
    (takes_vessel && keeps_vessel).then_some((j, v))
}

/// For input `i` of unit `k`, a unit that puts things into a vessel: the
/// ingredient already written in that vessel (`sweetener (ground; in
/// [blender])`), made by no unit, while the unit also takes it loose
/// (`sweetener (ground)`), or an earlier unit put it in loose, and gives
/// the vessel back holding it: the one
/// ingredient twice on the shopping list (the judges of `ce5b206`, case 25:
/// two sweeteners go in). The loose one is the one the unit puts in.
fn twin_at_hand(units: &[ListedUnit], k: usize, i: usize) -> Option<String> {
    let x = &units[k].input_nodes[i];
    let v = phrase_key(x.container.as_deref()?);
    let (label, states, ingredients, _) = object_key(x);
    let key = object_key(x);
    if units[..k]
        .iter()
        .any(|u| u.output_nodes.iter().any(|o| object_key(o) == key))
    {
        return None;
    }
    let fills = |u: &ListedUnit| {
        u.output_nodes.iter().any(|o| {
            phrase_key(&o.label) == v && o.ingredients.iter().any(|g| phrase_key(g) == label)
        })
    };
    if !fills(&units[k]) {
        return None;
    }
    // The loose one, put into the vessel by this unit or an earlier one.
    let (j, loose) = (0..=k).rev().find_map(|j| {
        let u = &units[j];
        if !fills(u) {
            return None;
        }
        u.input_nodes
            .iter()
            .enumerate()
            .find(|&(n, y)| {
                let (l2, s2, g2, c2) = object_key(y);
                (j, n) != (k, i)
                    && l2 == label
                    && s2 == states
                    && g2 == ingredients
                    && c2.as_deref() != Some(&v)
            })
            .map(|(_, y)| (j, y))
    })?;
    let by = if j == k {
        "the unit puts".to_string()
    } else {
        format!("unit {} put", j + 1)
    };
    Some(format!(
        "{by} {} into the {v}; the same ingredient, already in it and made by no unit, went in a second time",
        describe(loose)
    ))
}

/// Drops from each unit the inputs so taken again; each only when the tree
/// checked after has no more faults, stays executable when it was, and
/// keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn take_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut tries = 0;
    for k in 0..t.units.len() {
        let m = motion_of(&t.units[k]);
        if !rc.cx.model.moves_things(&m) && !rc.cx.model.fills_things(&m) {
            continue;
        }
        let mut i = 0;
        while i < t.units[k].input_nodes.len() {
            let why = match put_in_before(&t.units, k, i) {
                Some((j, v)) => {
                    format!(
                        "unit {} put it into the {v}, which this unit takes holding it",
                        j + 1
                    )
                }
                None => match twin_at_hand(&t.units, k, i) {
                    Some(why) => why,
                    None => {
                        i += 1;
                        continue;
                    }
                },
            };
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            let mut next = t.clone();
            let x = next.units[k].input_nodes.remove(i);
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                i += 1;
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Conservation,
                fix: format!("dropped {} from its inputs: {why}", describe(&x)),
                reason: format!(
                    "unit {} ({}) takes {} a second time",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&x)
                ),
            });
            *t = next;
            *c = d;
        }
    }
}
