//! A food moved onto a board only to be moved on into the blender goes
//! straight in: a tree that spoons the yogurt from its bowl onto the
//! cutting board beside the sliced banana, then moves the board's banana
//! and yogurt into the blender, has the yogurt on a cutting board (the
//! judges of `a895b4f`, case 09: "the yogurt is spooned onto the cutting
//! board"). The first move puts the food into the vessel the second fills,
//! as that vessel was, and the second moves only what was on the board.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// `v` holding `food` too.
fn with(v: &ObjectSpec, food: &str) -> ObjectSpec {
    let mut w = v.clone();
    w.ingredients.push(food.to_string());
    w
}

fn place(o: &ObjectSpec) -> Option<String> {
    o.container.as_deref().map(phrase_key)
}

/// The tree with the food unit `j` moves onto a vessel moved straight into
/// the vessel a later move `m` empties that one into; `None` when the
/// units are not so.
fn straight_in(t: &TreeFile, j: usize, rc: RepairContext) -> Option<(TreeFile, String)> {
    let model = rc.cx.model;
    let uj = &t.units[j];
    if !model.mostly_moves(&motion_of(uj)) {
        return None;
    }
    for x_out in &uj.output_nodes {
        let (Some(b), l) = (place(x_out), phrase_key(&x_out.label)) else {
            continue;
        };
        if !x_out.ingredients.is_empty() {
            continue;
        }
        // It came from another vessel, and the board as taken did not hold it.
        let from_elsewhere = uj
            .input_nodes
            .iter()
            .any(|i| phrase_key(&i.label) == l && place(i).is_some_and(|a| a != b));
        let Some(bi) = uj.input_nodes.iter().find(|i| {
            phrase_key(&i.label) == b && !i.ingredients.iter().any(|g| phrase_key(g) == l)
        }) else {
            continue;
        };
        let bo = with(bi, &x_out.label);
        if !from_elsewhere
            || !uj
                .output_nodes
                .iter()
                .any(|o| object_key(o) == object_key(&bo))
        {
            continue;
        }
        let xk = object_key(x_out);
        let bok = object_key(&bo);
        // The later move that takes the board with the food and puts the
        // food into another vessel (it may take the food itself or only
        // the board holding it).
        let Some(m) = (j + 1..t.units.len()).find(|&m| {
            let u = &t.units[m];
            model.mostly_moves(&motion_of(u)) && u.input_nodes.iter().any(|i| object_key(i) == bok)
        }) else {
            continue;
        };
        let um = &t.units[m];
        let Some(x_v) = um
            .output_nodes
            .iter()
            .find(|o| phrase_key(&o.label) == l && place(o).is_some_and(|v| v != b))
            .cloned()
        else {
            continue;
        };
        let v = place(&x_v)?;
        let vi = um
            .input_nodes
            .iter()
            .find(|i| {
                phrase_key(&i.label) == v && !i.ingredients.iter().any(|g| phrase_key(g) == l)
            })?
            .clone();
        // The vessel as the later move took it is there before unit j.
        let vk = object_key(&vi);
        if t.units[j..m]
            .iter()
            .any(|u| u.output_nodes.iter().any(|o| object_key(o) == vk))
        {
            continue;
        }
        let filled = with(&vi, &x_out.label);
        let mut after = t.clone();
        // What unit j gives back on the board as it took it (the banana)
        // stays out of it: unit j no longer works the board.
        let on_board: Vec<_> = uj
            .input_nodes
            .iter()
            .filter(|i| place(i).as_deref() == Some(b.as_str()))
            .filter(|i| {
                uj.output_nodes
                    .iter()
                    .any(|o| object_key(o) == object_key(i))
            })
            .map(object_key)
            .collect();
        let bik = object_key(bi);
        let a = &mut after.units[j];
        a.input_nodes
            .retain(|i| object_key(i) != bik && !on_board.contains(&object_key(i)));
        a.input_nodes.push(vi.clone());
        a.output_nodes.retain(|o| {
            let k = object_key(o);
            k != bok && k != xk && !on_board.contains(&k)
        });
        a.output_nodes.insert(0, filled.clone());
        a.output_nodes.push(x_v.clone());
        let xvk = object_key(&x_v);
        let b2 = &mut after.units[m];
        b2.input_nodes.retain(|i| object_key(i) != xk);
        for i in b2.input_nodes.iter_mut() {
            if object_key(i) == bok {
                *i = bi.clone();
            } else if object_key(i) == vk {
                *i = filled.clone();
            }
        }
        b2.output_nodes.retain(|o| object_key(o) != xvk);
        let why = format!(
            "unit {} ({}) puts {} straight into the {v} ({}), and unit {} ({}) moves only what was on the {b}",
            j + 1,
            uj.motion_node,
            describe(x_out),
            describe(&filled),
            m + 1,
            um.motion_node
        );
        return Some((after, why));
    }
    None
}

/// Moves each such food straight in; each only when the tree checked
/// after has no more faults, stays executable when it was, and keeps its
/// goal. Each is a fix in `fixes`; `c` is kept current.
pub fn move_straight_in(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    for j in 0..t.units.len() {
        let Some((after, why)) = straight_in(t, j, rc) else {
            continue;
        };
        let d = check(&after, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: j,
            line: t.lines.get(j).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: why,
            reason: format!(
                "unit {} ({}) moves a food onto a vessel only for a later unit to move it on: a cook puts it where it goes",
                j + 1,
                t.units[j].motion_node
            ),
        });
        *t = after;
        *c = d;
    }
}
