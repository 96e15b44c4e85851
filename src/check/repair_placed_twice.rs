//! A unit that gives a food `in [blender]` without taking or giving the
//! blender, and a later unit that takes that food beside the blender and
//! gives the blender holding it: the food is put in twice (cases 19 and 30
//! judged at `fbe2084`, the strawberries). The later unit is the one that
//! says where the food went, so the earlier placing goes and the later unit
//! takes the food as the earlier one took it.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;

/// Drops each such placing unit, from the last: only when it takes one
/// object and gives one, of the same label, the one it gives is in a
/// vessel it neither takes nor gives, exactly one later unit takes it, and
/// that unit takes an object of the vessel's label and gives one holding
/// the food. Kept only when the tree checked after has no more faults,
/// stays executable when it was, and keeps its goal. Each is a fix in
/// `fixes`; `c` is kept current.
pub fn place_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut j = t.units.len();
    while j > 0 {
        j -= 1;
        let u = &t.units[j];
        let ([before], [placed]) = (&u.input_nodes[..], &u.output_nodes[..]) else {
            continue;
        };
        let food = phrase_key(&placed.label);
        let Some(vessel) = placed.container.as_deref().map(phrase_key) else {
            continue;
        };
        if phrase_key(&before.label) != food
            || before.container.as_deref().map(phrase_key).as_deref() == Some(vessel.as_str())
        {
            continue;
        }
        let key = object_key(placed);
        let takers: Vec<usize> = (j + 1..t.units.len())
            .filter(|&k| t.units[k].input_nodes.iter().any(|o| object_key(o) == key))
            .collect();
        let [k] = takers[..] else {
            continue;
        };
        let w = &t.units[k];
        let takes_vessel = w.input_nodes.iter().any(|o| phrase_key(&o.label) == vessel);
        let fills_vessel = w.output_nodes.iter().any(|o| {
            phrase_key(&o.label) == vessel && o.ingredients.iter().any(|s| phrase_key(s) == food)
        });
        if !takes_vessel || !fills_vessel {
            continue;
        }
        let mut with = t.clone();
        for o in &mut with.units[k].input_nodes {
            if object_key(o) == key {
                *o = before.clone();
            }
        }
        remove_unit(&mut with, j);
        let d = check(&with, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: j,
            line: t.lines.get(j).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "dropped unit {} ({}), and unit {} ({}) takes {}",
                j + 1,
                u.motion_node,
                k + 1,
                w.motion_node,
                describe(before),
            ),
            reason: format!(
                "unit {} ({}) puts {} in the {} again: it goes in once",
                k + 1,
                w.motion_node,
                describe(placed),
                placed.container.as_deref().unwrap_or_default(),
            ),
        });
        *t = with;
        *c = d;
    }
}
