//! A vessel emptied into another is not put inside it: the berry smoothie
//! pick-and-places the bowl of blueberries into the blender and gives back
//! the blender holding them and the bowl `in [blender]` still holding them,
//! and every later addition lands in both (the judges of `4e7ae6e`, case
//! 20: "a cook empties the bowl into the blender and sets it aside"). The
//! unit that moves what vessel A holds into vessel B gives A back empty and
//! in no place, B stands in no place of A's label, and the later units that
//! carry A along inside B, holding nothing B does not hold, no longer take
//! or give it. Nothing the tree adds is dropped: what went into A is in B.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Whether every ingredient of `a` is among `b`'s.
fn held_by(a: &ObjectSpec, b: &ObjectSpec) -> bool {
    a.ingredients
        .iter()
        .all(|g| b.ingredients.iter().any(|h| phrase_key(h) == phrase_key(g)))
}

fn place(o: &ObjectSpec) -> Option<String> {
    o.container.as_deref().map(phrase_key)
}

/// In unit `u`, of a motion that mostly moves things: (output index of A
/// in B, the label of A, the label of B) where an input A holds foods and
/// is in no B, an output B holds all of them, and an output A is `in [B]`
/// still holding them.
fn emptied_into(u: &ListedUnit) -> Option<(usize, String, String)> {
    for a0 in &u.input_nodes {
        if a0.ingredients.is_empty() {
            continue;
        }
        let a = phrase_key(&a0.label);
        for (oi, a1) in u.output_nodes.iter().enumerate() {
            let Some(b) = place(a1) else { continue };
            if phrase_key(&a1.label) != a || b == a || place(a0).as_deref() == Some(&b) {
                continue;
            }
            let b_takes = u.input_nodes.iter().any(|x| phrase_key(&x.label) == b);
            let b_holds = u
                .output_nodes
                .iter()
                .any(|x| phrase_key(&x.label) == b && held_by(a0, x));
            if b_takes && b_holds && held_by(a0, a1) {
                return Some((oi, a, b));
            }
        }
    }
    None
}

/// The tree with unit `k`'s vessel A (output `oi`) given back empty, the
/// vessel B out of A, and A no longer carried along inside B after.
fn emptied(t: &TreeFile, k: usize, oi: usize, a: &str, b: &str) -> TreeFile {
    let mut next = t.clone();
    let a1 = &mut next.units[k].output_nodes[oi];
    *a1 = ObjectSpec {
        label: a1.label.clone(),
        states: vec!["empty".to_string()],
        ingredients: Vec::new(),
        container: None,
    };
    // B as the tree had it inside A, wherever it is written (one object).
    let inside: Vec<_> = t.units[k]
        .input_nodes
        .iter()
        .filter(|x| phrase_key(&x.label) == b && place(x).as_deref() == Some(a))
        .map(object_key)
        .collect();
    for u in &mut next.units {
        for x in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if inside.contains(&object_key(x)) {
                x.container = None;
            }
        }
    }
    for u in &mut next.units[k + 1..] {
        let carried = |x: &ObjectSpec, side: &[ObjectSpec]| {
            phrase_key(&x.label) == a
                && place(x).as_deref() == Some(b)
                && side
                    .iter()
                    .any(|y| phrase_key(&y.label) == b && held_by(x, y))
        };
        let ins = u.input_nodes.clone();
        let outs = u.output_nodes.clone();
        if !ins.iter().any(|x| carried(x, &ins)) {
            continue;
        }
        u.input_nodes.retain(|x| !carried(x, &ins));
        u.output_nodes.retain(|x| !carried(x, &outs));
    }
    next
}

/// Mends each such unit, first to last; each only when the tree checked
/// after has no more faults, stays executable when it was, and keeps its
/// goal. Each is a fix in `fixes`; `c` is kept current.
pub fn empty_into(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    for k in 0..t.units.len() {
        let u = &t.units[k];
        if !rc.cx.model.mostly_moves(&motion_of(u)) {
            continue;
        }
        let Some((oi, a, b)) = emptied_into(u) else {
            continue;
        };
        let next = emptied(t, k, oi, &a, &b);
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        let was = &t.units[k].output_nodes[oi];
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix: format!(
                "unit {} gives the {a} back empty, in no place, and the later units that carried it along inside the {b} no longer take it: what it held is in the {b}",
                k + 1
            ),
            reason: format!(
                "unit {} ({}) moves what the {a} holds into the {b} and gives {}: the {a} put inside the {b}, its food counted in both",
                k + 1,
                t.units[k].motion_node,
                describe(was)
            ),
        });
        *t = next;
        *c = d;
    }
}
