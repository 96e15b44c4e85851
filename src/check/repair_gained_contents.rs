//! A vessel that comes to hold foods nothing put in it takes the vessel
//! that held them: a tree that moves the banana into the yogurt's bowl
//! (`bowl {banana, yogurt}`, which no unit takes) and then gives the bowl
//! of blueberries back holding banana and yogurt too, with nothing moved
//! (the judges of `a895b4f`, case 21: "a bowl shuffle"), has the second
//! unit work on the bowl the first one filled. That unit takes it too, so
//! the blueberries join the banana and yogurt.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

fn keys(v: &ObjectSpec) -> Vec<String> {
    v.ingredients.iter().map(|g| phrase_key(g)).collect()
}

/// The first (unit, earlier vessel) to wire: unit `k` gives a vessel
/// holding foods no input vessel of its label held, and an earlier unit
/// gives a vessel of that label that holds them all, holds nothing the
/// given vessel does not, and no unit takes.
fn next(t: &TreeFile) -> Option<(usize, ObjectSpec)> {
    for (k, u) in t.units.iter().enumerate() {
        for o in &u.output_nodes {
            let l = phrase_key(&o.label);
            let held: Vec<String> = u
                .input_nodes
                .iter()
                .filter(|i| phrase_key(&i.label) == l)
                .flat_map(keys)
                .collect();
            let gained: Vec<String> = keys(o).into_iter().filter(|g| !held.contains(g)).collect();
            if gained.is_empty() || held.is_empty() {
                continue;
            }
            let taken = |x: &ObjectSpec| {
                let key = object_key(x);
                t.units
                    .iter()
                    .any(|v| v.input_nodes.iter().any(|i| object_key(i) == key))
            };
            let dead = t.units[..k].iter().rev().find_map(|v| {
                v.output_nodes
                    .iter()
                    .find(|d| {
                        phrase_key(&d.label) == l
                            && gained.iter().all(|g| keys(d).contains(g))
                            && keys(d).iter().all(|g| keys(o).contains(g))
                            && !taken(d)
                    })
                    .cloned()
            });
            if let Some(d) = dead {
                return Some((k, d));
            }
        }
    }
    None
}

/// Wires each such vessel; each only when the tree checked after has no
/// more faults, stays executable when it was, and keeps its goal. Each is
/// a fix in `fixes`; `c` is kept current.
pub fn take_the_filled_vessel(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    // Each wiring makes a dead output taken, so the bound is the outputs.
    let bound = t.units.iter().map(|u| u.output_nodes.len()).sum::<usize>();
    for _ in 0..bound {
        let Some((k, d)) = next(t) else {
            return;
        };
        let mut after = t.clone();
        after.units[k].input_nodes.push(d.clone());
        let check_after = check(&after, rc.cx);
        if !check_after.no_worse_keeping_goal(c) {
            return;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix: format!("unit {} takes {} too", k + 1, describe(&d)),
            reason: format!(
                "unit {} ({}) gives a {} holding foods no input of it held, which an earlier unit put into {}, and no unit takes that",
                k + 1,
                t.units[k].motion_node,
                d.label,
                describe(&d)
            ),
        });
        *t = after;
        *c = check_after;
    }
}

/// The first (unit, output, input) where unit `k` gives a vessel holding
/// foods no input vessel of its label held, which another output of the
/// unit holds (the yogurt went into the bowl, not onto the board), and no
/// other unit makes the vessel so: the output is the input vessel of that
/// label as it came. Nothing given in the vessel is, or holds, one of those
/// foods (the milk in the blender's smoothie). Not one of
/// `tried`.
fn next_kept(t: &TreeFile, tried: &[(usize, usize)]) -> Option<(usize, usize, ObjectSpec)> {
    for (k, u) in t.units.iter().enumerate() {
        for (oi, o) in u.output_nodes.iter().enumerate() {
            if o.container.is_some() || tried.contains(&(k, oi)) {
                continue;
            }
            let l = phrase_key(&o.label);
            let mut same_label = u
                .input_nodes
                .iter()
                .filter(|i| phrase_key(&i.label) == l && i.container.is_none());
            let (Some(came), None) = (same_label.next(), same_label.next()) else {
                continue;
            };
            let had = keys(came);
            let gained: Vec<String> = keys(o).into_iter().filter(|g| !had.contains(g)).collect();
            if gained.is_empty() || !had.iter().all(|g| keys(o).contains(g)) {
                continue;
            }
            let here = |g: &String| {
                u.output_nodes.iter().any(|x| {
                    (&phrase_key(&x.label) == g || keys(x).contains(g))
                        && x.container.as_deref().map(phrase_key).as_deref() == Some(l.as_str())
                })
            };
            let elsewhere = !gained.iter().any(here)
                && u.output_nodes.iter().enumerate().any(|(b, v)| {
                    b != oi
                        && phrase_key(&v.label) != l
                        && gained.iter().all(|g| keys(v).contains(g))
                });
            let key = object_key(o);
            let made_elsewhere = t
                .units
                .iter()
                .enumerate()
                .any(|(j, v)| j != k && v.output_nodes.iter().any(|x| object_key(x) == key));
            if elsewhere && !made_elsewhere {
                return Some((k, oi, came.clone()));
            }
        }
    }
    None
}

/// Writes each such vessel as it came, in the unit and in the later units
/// that take it; each only when the tree checked after has no more
/// faults, stays executable when it was, and keeps its goal. Each is a
/// fix in `fixes`; `c` is kept current.
pub fn keep_the_vessel_as_it_came(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let bound = t.units.iter().map(|u| u.output_nodes.len()).sum::<usize>();
    let mut tried = Vec::new();
    for _ in 0..bound {
        let Some((k, oi, came)) = next_kept(t, &tried) else {
            return;
        };
        tried.push((k, oi));
        let old = t.units[k].output_nodes[oi].clone();
        let key = object_key(&old);
        let mut after = t.clone();
        after.units[k].output_nodes[oi] = came.clone();
        for v in &mut after.units[k + 1..] {
            for i in &mut v.input_nodes {
                if object_key(i) == key {
                    *i = came.clone();
                }
            }
        }
        let check_after = check(&after, rc.cx);
        if !check_after.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix: format!(
                "unit {} gives {} as it took it, and the later units take it so",
                k + 1,
                describe(&came)
            ),
            reason: format!(
                "unit {} ({}) gives {} holding foods it did not hold, which another output of the unit holds: nothing put them there",
                k + 1,
                t.units[k].motion_node,
                describe(&old)
            ),
        });
        *t = after;
        *c = check_after;
    }
}
