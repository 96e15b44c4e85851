//! A first blend written as the FOON writes a blend. A unit of a motion that
//! makes products (a blend) that gives back each food it blended, each in a
//! new state (`banana (cut in pieces, mixedwithmilk)`, `milk (creamy)`),
//! makes no product, though a later unit of the same motion blends those
//! very foods, with more, into the product the tree names (`mixture`). The
//! FOON's blends give the vessel's contents as one product: the first blend
//! makes the product of its own foods, under the name the later blend gives
//! it, and the later blend takes that product in their place. Nothing is
//! dropped: both blends stay, and the product keeps the tree's name.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::same_label_input;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most, per pass: bounded for trees of
/// thousands of units.
const MAX_TRIES: usize = 16;

/// For unit `k`, the later unit that blends its outputs into a product, and
/// the product as unit `k` makes it: `None` unless unit `k`'s motion makes
/// products in the FOON, its outputs are at least two foods all in one
/// vessel, each an input's label (no product made), and exactly one later
/// unit takes any of them, a unit of the same motion that takes them all and
/// gives a product (a new label, in that vessel, holding each of them).
fn first_blend(t: &TreeFile, k: usize, rc: RepairContext) -> Option<(usize, ObjectSpec)> {
    let u = &t.units[k];
    let motion = motion_of(u);
    if !rc.cx.model.makes_products(&motion) || u.output_nodes.len() < 2 {
        return None;
    }
    let vessel = phrase_key(u.output_nodes[0].container.as_deref()?);
    let input_labels: Vec<String> = u.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
    for o in &u.output_nodes {
        let label = phrase_key(&o.label);
        if o.container.as_deref().map(phrase_key).as_deref() != Some(vessel.as_str())
            || !input_labels.contains(&label)
            || !o.ingredients.is_empty()
        {
            return None;
        }
    }
    // Each food takes a state the motion never gives it in the FOON.
    let keyed =
        |x: &ObjectSpec| -> Vec<String> { x.states.iter().map(|s| phrase_key(s)).collect() };
    let ins: Vec<(String, Vec<String>)> = u
        .input_nodes
        .iter()
        .map(|i| (phrase_key(&i.label), keyed(i)))
        .collect();
    for o in &u.output_nodes {
        let label = phrase_key(&o.label);
        let out = keyed(o);
        let before = same_label_input(
            (&label, &out),
            ins.iter().map(|i| (&i.1, i.0.as_str(), i.1.as_slice())),
        )?;
        let (gives, _) = rc.cx.model.gives(&motion, &label);
        if !out
            .iter()
            .any(|s| !before.contains(s) && !gives.contains(s))
        {
            return None;
        }
    }
    let keys: Vec<_> = u.output_nodes.iter().map(object_key).collect();
    let takes = |v: &crate::format::unit_list::ListedUnit| {
        v.input_nodes.iter().any(|i| keys.contains(&object_key(i)))
    };
    let mut later = (k + 1..t.units.len()).filter(|&i| takes(&t.units[i]));
    let k2 = later.next()?;
    if later.next().is_some() {
        return None;
    }
    let v = &t.units[k2];
    if motion_of(v) != motion
        || !keys
            .iter()
            .all(|key| v.input_nodes.iter().any(|i| object_key(i) == *key))
    {
        return None;
    }
    let v_labels: Vec<String> = v.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
    let product = v.output_nodes.iter().find(|p| {
        let held: Vec<String> = p.ingredients.iter().map(|s| phrase_key(s)).collect();
        !v_labels.contains(&phrase_key(&p.label))
            && p.container.as_deref().map(phrase_key).as_deref() == Some(vessel.as_str())
            && u.output_nodes
                .iter()
                .all(|o| held.contains(&phrase_key(&o.label)))
    })?;
    let mut made = product.clone();
    made.ingredients = u.output_nodes.iter().map(|o| o.label.clone()).collect();
    made.ingredients.dedup();
    Some((k2, made))
}

/// Writes each such first blend as making its product, each only when the
/// tree checked after has fewer faults, stays executable when it was, and
/// keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn blend_into_the_product(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut tries = 0;
    for k in 0..t.units.len() {
        if tries >= MAX_TRIES {
            break;
        }
        let Some((k2, made)) = first_blend(t, k, rc) else {
            continue;
        };
        tries += 1;
        let mut next = t.clone();
        let old = std::mem::replace(&mut next.units[k].output_nodes, vec![made.clone()]);
        let keys: Vec<_> = old.iter().map(object_key).collect();
        let ins = &mut next.units[k2].input_nodes;
        let Some(at) = ins.iter().position(|i| keys.contains(&object_key(i))) else {
            continue;
        };
        ins.retain(|i| !keys.contains(&object_key(i)));
        ins.insert(at.min(ins.len()), made.clone());
        let d = check(&next, rc.cx);
        if d.faults.len() >= c.faults.len() || !d.no_worse_keeping_goal(c) {
            continue;
        }
        let gave: Vec<String> = old.iter().map(describe).collect();
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "unit {} ({}) makes {}, the product unit {} ({}) names, of what it blends; unit {} takes it in their place",
                k + 1,
                t.units[k].motion_node,
                describe(&made),
                k2 + 1,
                t.units[k2].motion_node,
                k2 + 1,
            ),
            reason: format!(
                "unit {} ({}) gives back {}, each in a state `{}` never gives in the FOON, and makes no product, as the FOON's units of `{}` do",
                k + 1,
                t.units[k].motion_node,
                gave.join(" and "),
                motion_of(&t.units[k]),
                motion_of(&t.units[k]),
            ),
        });
        *t = next;
        *c = d;
    }
}
