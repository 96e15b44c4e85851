//! A last unit that changes nothing after the dish is served: a pour that
//! takes the glass holding the smoothie and the smoothie in the glass and
//! gives back the smoothie in the glass. The serving pour before it already
//! made that dish, so a cook would pour nothing more; the unit goes. The
//! pass that drops units that change nothing keeps it, because the goal is
//! read as the last unit's first output and the serving pour writes the
//! glass first; here the serving pour writes the dish first, as the
//! dropped unit gave it, and the goal stays the same object.

use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::object_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;

/// Drops the last unit when it changes nothing, its motion is one the FOON
/// moves things with and not one that makes a product, and
/// the unit before it gives every object it gives (the dish was already
/// served there); only when the tree checked without it has no more
/// faults and stays executable when it was. A fix in `fixes`; `c` is kept
/// current.
pub fn drop_last_restatement(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let n = t.units.len();
    if n < 2 {
        return;
    }
    let (last, before) = (&t.units[n - 1], &t.units[n - 2]);
    // Only a move (a pour, a pick-and-place) that moves nothing: a pulse
    // that gives the blender back as it was is still the blending a cook
    // does (the mango put in after the blend is blended there).
    let m = motion_of(last);
    if !changes_nothing(last) || !rc.cx.model.moves_things(&m) || rc.cx.model.makes_products(&m) {
        return;
    }
    let served = |o| {
        let k = object_key(o);
        before.output_nodes.iter().any(|b| object_key(b) == k)
    };
    if !last.output_nodes.iter().all(served) {
        return;
    }
    let mut without = t.clone();
    remove_unit(&mut without, n - 1);
    // The dish the dropped unit gave first comes first among the serving
    // unit's outputs, so the tree's goal (its last unit's first output) is
    // the same object.
    if let Some(g) = last.output_nodes.first() {
        let outs = &mut without.units[n - 2].output_nodes;
        if let Some(at) = outs.iter().position(|o| object_key(o) == object_key(g)) {
            let dish = outs.remove(at);
            outs.insert(0, dish);
        }
    }
    let d = check(&without, rc.cx);
    if c.goal.is_none() || !d.no_worse_keeping_goal(c) {
        return;
    }
    fixes.push(Fix {
        unit: n - 1,
        line: t.lines.get(n - 1).copied().unwrap_or(0),
        kind: FaultKind::Flow,
        fix: format!(
            "dropped unit {} ({}): unit {} ({}) already gives everything it gives",
            n,
            last.motion_node,
            n - 1,
            before.motion_node
        ),
        reason: format!(
            "unit {} ({}), the last, gives back each object as it took it",
            n, last.motion_node
        ),
    });
    *t = without;
    *c = d;
}
