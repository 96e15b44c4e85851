//! A pour that takes the empty blender and the strawberries already in it
//! and gives the blender holding them: the unit before it put the
//! strawberries in the blender, without the blender (a pick-and-place of
//! the strawberries giving them `in [blender]`). A cook would put them in
//! once. The unit that put them there takes the blender and gives it
//! holding them, as the FOON writes a move into a vessel, and the pour that
//! moves nothing goes.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::repair_restate::restated_vessel;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;

/// Folds each such pour into the one unit that gave every object it takes
/// in the vessel, from the last: only when that unit takes and gives no
/// object of the vessel's label, no other unit takes the vessel as the
/// pour took it, and the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal. Each is a fix in `fixes`;
/// `c` is kept current.
pub fn put_in_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut k = t.units.len();
    while k > 1 {
        k -= 1;
        let Some(v) = restated_vessel(&t.units[k]) else {
            continue;
        };
        let u = &t.units[k];
        let vessel = u.input_nodes[v].clone();
        let label = phrase_key(&vessel.label);
        // The one unit that gave every object the pour takes in the vessel.
        let givers: Vec<Option<usize>> = u
            .input_nodes
            .iter()
            .enumerate()
            .filter(|&(n, _)| n != v)
            .map(|(_, i)| {
                let key = object_key(i);
                (0..k)
                    .rev()
                    .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
            })
            .collect();
        let Some(Some(j)) = givers.first().copied() else {
            continue;
        };
        if givers.iter().any(|g| *g != Some(j)) {
            continue;
        }
        let has_vessel = t.units[j]
            .input_nodes
            .iter()
            .chain(&t.units[j].output_nodes)
            .any(|o| phrase_key(&o.label) == label);
        let key = object_key(&vessel);
        let taken = t
            .units
            .iter()
            .enumerate()
            .any(|(i, w)| i != k && w.input_nodes.iter().any(|o| object_key(o) == key));
        if has_vessel || taken {
            continue;
        }
        let holding = u.output_nodes[0].clone();
        let mut with = t.clone();
        with.units[j].input_nodes.push(vessel.clone());
        with.units[j].output_nodes.insert(0, holding.clone());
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
                "dropped unit {} ({}), and unit {} ({}) takes the {} and gives {}",
                k + 1,
                u.motion_node,
                j + 1,
                t.units[j].motion_node,
                vessel.label,
                describe(&holding),
            ),
            reason: format!(
                "unit {} ({}) takes only what unit {} ({}) already put in the {}: nothing moves",
                k + 1,
                u.motion_node,
                j + 1,
                t.units[j].motion_node,
                vessel.label,
            ),
        });
        *t = with;
        *c = d;
    }
}
