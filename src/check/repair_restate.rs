//! A unit that moves nothing but says what a vessel holds: a pour that
//! takes the blender and the smoothie in the blender and gives back the
//! blender holding the smoothie tells a cook to pour the blender into
//! itself. The unit that left the vessel so (the blend, giving back the
//! blender beside the smoothie in it) writes the vessel holding them, as the
//! FOON writes a blend (`blender {smoothie}`), and the restating unit goes.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;

/// Folds each such unit into the unit before it, from the last, each only
/// when the tree checked after has no more faults, stays executable when
/// it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept
/// current.
pub fn fold_restatements(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut k = t.units.len();
    while k > 1 {
        k -= 1;
        let Some(v) = restated_vessel(&t.units[k]) else {
            continue;
        };
        let vessel = &t.units[k].input_nodes[v];
        let key = object_key(vessel);
        // The unit that gave the vessel back so, and no other unit takes it.
        let Some(j) = (0..k)
            .rev()
            .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
        else {
            continue;
        };
        let taken =
            t.units.iter().enumerate().any(|(i, u)| {
                i != k && i > j && u.input_nodes.iter().any(|o| object_key(o) == key)
            });
        if taken {
            continue;
        }
        let holding = t.units[k].output_nodes[0].clone();
        let mut with = t.clone();
        let outs = &mut with.units[j].output_nodes;
        outs.retain(|o| object_key(o) != key);
        // The vessel holding them is what the tree makes: first, as the
        // restating unit had it.
        outs.insert(0, holding.clone());
        remove_unit(&mut with, k);
        let d = check(&with, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "dropped unit {} ({}), which pours the {} into itself, and unit {} ({}) gives back {}: what the {} holds after it",
                k + 1,
                t.units[k].motion_node,
                vessel.label,
                j + 1,
                t.units[j].motion_node,
                describe(&holding),
                vessel.label,
            ),
            reason: format!(
                "unit {} ({}) takes the {} and what is in it and gives back only {}: nothing moves",
                k + 1,
                t.units[k].motion_node,
                vessel.label,
                describe(&holding),
            ),
        });
        *t = with;
        *c = d;
    }
}

/// The input of `u` that is a vessel holding nothing and in nothing, when
/// every other input is in that vessel, and the one output is the vessel
/// holding exactly those inputs (by label): the unit moves nothing.
pub(crate) fn restated_vessel(u: &ListedUnit) -> Option<usize> {
    let [out] = u.output_nodes.as_slice() else {
        return None;
    };
    let label = phrase_key(&out.label);
    let v = u.input_nodes.iter().position(|i| {
        phrase_key(&i.label) == label && i.ingredients.is_empty() && i.container.is_none()
    })?;
    let mut inside: Vec<String> = Vec::new();
    for (n, i) in u.input_nodes.iter().enumerate() {
        if n == v {
            continue;
        }
        if i.container.as_deref().map(phrase_key).as_deref() != Some(label.as_str()) {
            return None;
        }
        inside.push(phrase_key(&i.label));
    }
    let mut held: Vec<String> = out.ingredients.iter().map(|i| phrase_key(i)).collect();
    inside.sort();
    inside.dedup();
    held.sort();
    held.dedup();
    (!inside.is_empty() && inside == held && out.container.is_none()).then_some(v)
}
