//! A last unit that moves nothing, after a unit that worked in the very
//! vessel it moves: a pour that takes the bowl and the beet tossed in it and
//! gives back the bowl as it came. The toss before it took that bowl and
//! worked the beet in it, so the dish is already made there; a cook pours
//! nothing more. The toss hands back the bowl it took (first, so the goal,
//! the last unit's first output, stays the same object) and the pour goes.
//! [`crate::check::repair_last_noop`] drops such a unit only when the unit
//! before already gives everything it gives; here the unit before took it.

use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::object_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;

/// Drops the last unit when it changes nothing, its motion is one the FOON
/// moves things with and not one that makes a product, and each object it
/// gives is one the unit before gives or takes; the unit before then gives
/// each one it took (the goal first). Only when the tree checked without it
/// has no more faults, keeps the goal and stays executable when it was. A
/// fix in `fixes`; `c` is kept current.
pub fn hand_back_and_drop(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let n = t.units.len();
    if n < 2 || c.goal.is_none() {
        return;
    }
    let (last, before) = (&t.units[n - 1], &t.units[n - 2]);
    let m = motion_of(last);
    if !changes_nothing(last) || !rc.cx.model.moves_things(&m) || rc.cx.model.makes_products(&m) {
        return;
    }
    let gives = |o| {
        let k = object_key(o);
        before.output_nodes.iter().any(|b| object_key(b) == k)
    };
    let takes = |o| {
        let k = object_key(o);
        before.input_nodes.iter().any(|b| object_key(b) == k)
    };
    // Each object handed back is one the unit before took; none that it
    // neither took nor gave (that one the last unit would make).
    let handed: Vec<_> = last
        .output_nodes
        .iter()
        .filter(|o| !gives(o))
        .cloned()
        .collect();
    if handed.is_empty() || !handed.iter().all(takes) {
        return;
    }
    let mut without = t.clone();
    remove_unit(&mut without, n - 1);
    let outs = &mut without.units[n - 2].output_nodes;
    for o in handed.iter().rev() {
        outs.insert(0, o.clone());
    }
    // The dish the dropped unit gave first comes first, so the goal is the
    // same object.
    if let Some(g) = last.output_nodes.first()
        && let Some(at) = outs.iter().position(|o| object_key(o) == object_key(g))
    {
        let dish = outs.remove(at);
        outs.insert(0, dish);
    }
    let d = check(&without, rc.cx);
    if !d.no_worse_keeping_goal(c) {
        return;
    }
    let names: Vec<String> = handed.iter().map(|o| o.label.clone()).collect();
    fixes.push(Fix {
        unit: n - 1,
        line: t.lines.get(n - 1).copied().unwrap_or(0),
        kind: FaultKind::Flow,
        fix: format!(
            "dropped unit {} ({}): unit {} ({}) hands back the {} it took and worked in",
            n,
            last.motion_node,
            n - 1,
            before.motion_node,
            names.join(", ")
        ),
        reason: format!(
            "unit {} ({}), the last, gives back each object as it took it",
            n, last.motion_node
        ),
    });
    *t = without;
    *c = d;
}
