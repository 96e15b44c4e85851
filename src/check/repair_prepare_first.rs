//! A food is prepared before it joins the blend: a tree that puts the whole
//! apple from the cutting board into the blender and then slices it there
//! has a cook slicing among the spinach in the jar. The FOON's units of a
//! knife's motion work on the board; the slice works where the apple was
//! before the move, and the move puts the sliced apple in. The same two
//! steps, in the order a cook does them: nothing is invented or dropped.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, move_unit};
use crate::check::spelling::phrase_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// A knife's work done in a vessel: unit `s` (a motion that needs a tool,
/// whose FOON units work in another place than the vessel) takes `x` in
/// vessel `v`, which unit `m` (a move, the last unit before `s` that puts
/// something of `x`'s label into `v`) put there from another place as `y`,
/// in the states `x` has, and no unit between takes anything of that label.
/// Returns (`m`, index of `y` among `m`'s inputs, index of `x` among `s`'s
/// inputs).
fn prepared_in_the_vessel(
    t: &TreeFile,
    s: usize,
    rc: RepairContext,
) -> Option<(usize, usize, usize)> {
    let model = rc.cx.model;
    let u = &t.units[s];
    let ms = motion_of(u);
    model.tool(&ms)?;
    u.input_nodes.iter().enumerate().find_map(|(xi, x)| {
        let v = phrase_key(x.container.as_deref()?);
        if model.works_in(&ms).is_some_and(|w| phrase_key(w) == v) {
            return None;
        }
        let l = phrase_key(&x.label);
        let m = (0..s).rev().find(|&j| {
            t.units[j].output_nodes.iter().any(|o| {
                phrase_key(&o.label) == v && o.ingredients.iter().any(|g| phrase_key(g) == l)
            })
        })?;
        if !model.mostly_moves(&motion_of(&t.units[m])) {
            return None;
        }
        let between = t.units[m + 1..s]
            .iter()
            .any(|w| w.input_nodes.iter().any(|o| phrase_key(&o.label) == l));
        let yi = t.units[m].input_nodes.iter().position(|y| {
            phrase_key(&y.label) == l
                && y.container.as_deref().is_some_and(|c| phrase_key(c) != v)
                && y.states == x.states
        })?;
        (!between).then_some((m, yi, xi))
    })
}

/// Does each such slice before the move, on the object where it was; each
/// only when the tree checked after has no more faults, stays executable
/// when it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept
/// current.
pub fn prepare_first(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut tries = 0;
    for s in 1..t.units.len() {
        let Some((m, yi, xi)) = prepared_in_the_vessel(t, s, rc) else {
            continue;
        };
        let y: ObjectSpec = t.units[m].input_nodes[yi].clone();
        let x = t.units[s].input_nodes[xi].clone();
        let v = x.container.clone();
        let in_v =
            |o: &ObjectSpec| o.container.as_deref().map(phrase_key) == v.as_deref().map(phrase_key);
        let l = phrase_key(&x.label);
        // The work, where the object was: the unit's own inputs and
        // outputs but the vessel, with the object in its place.
        let mut work = t.units[s].clone();
        work.input_nodes[xi] = y.clone();
        work.input_nodes.retain(|o| {
            !(o.container.is_none() && v.as_deref().map(phrase_key) == Some(phrase_key(&o.label)))
        });
        let mut made = None;
        for o in &mut work.output_nodes {
            if phrase_key(&o.label) == l && in_v(o) {
                o.container = y.container.clone();
                made = Some(o.clone());
            }
        }
        let Some(made) = made else {
            continue;
        };
        // The move, of what the work made, into the vessel.
        let mut moved = t.units[m].clone();
        moved.input_nodes[yi] = made.clone();
        let inside = ObjectSpec {
            container: v.clone(),
            ..made.clone()
        };
        if !moved
            .output_nodes
            .iter()
            .any(|o| phrase_key(&o.label) == l && in_v(o))
        {
            moved.output_nodes.push(inside.clone());
        }
        if tries >= MAX_TRIES {
            return;
        }
        tries += 1;
        let mut next = t.clone();
        next.units[m] = moved;
        next.units[s] = work;
        move_unit(&mut next, s, m);
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: s,
            line: t.lines.get(s).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "unit {} ({}) works on {} before unit {} ({}) moves it, which now moves {} into the {}",
                s + 1,
                t.units[s].motion_node,
                describe(&y),
                m + 1,
                t.units[m].motion_node,
                describe(&made),
                v.as_deref().unwrap_or_default(),
            ),
            reason: format!(
                "unit {} ({}) works on {} in the {}, where unit {} ({}) put it {}; the FOON's units of {} work elsewhere",
                s + 1,
                t.units[s].motion_node,
                x.label,
                v.as_deref().unwrap_or_default(),
                m + 1,
                t.units[m].motion_node,
                y.states.join(", "),
                t.units[s].motion_node,
            ),
        });
        *t = next;
        *c = d;
    }
}
