//! A blend's product made of part of what the blender holds: the berry
//! smoothie's mixture of yogurt, blueberries and blackberries, the honey
//! poured in before left out and staying in the blender (the judges of
//! `a895b4f`, case 20). A cook's blend blends all the jar holds; the
//! product is made of it all, and what the tree then fills with the
//! product (the glass) holds it all too.

use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// In each unit of a motion that makes products, whose product is in a
/// vessel the unit gives back and holds part of what the vessel holds,
/// writes the product (and each later object holding just what it held) as
/// holding all of it. Each only when the tree checked after has no more
/// faults, stays executable when it was, and keeps its goal (as
/// rewritten). Each is a fix in `fixes`; `c` is kept current.
pub fn blend_all_held(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    for k in 0..t.units.len() {
        if !rc.cx.model.makes_products(&motion_of(&t.units[k])) {
            continue;
        }
        let Some((pi, left)) = left_out(t, k) else {
            continue;
        };
        let mut next = t.clone();
        let old = next.units[k].output_nodes[pi].clone();
        let held: FxHashSet<String> = old.ingredients.iter().map(|s| phrase_key(s)).collect();
        let mut new = old.clone();
        new.ingredients.extend(left.iter().cloned());
        next.units[k].output_nodes[pi] = new.clone();
        let mut pairs = vec![(old.clone(), new.clone())];
        let key = object_key(&old);
        for u in &mut next.units[k + 1..] {
            for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
                if object_key(o) == key {
                    *o = new.clone();
                } else if o.container.is_none()
                    && o.ingredients.len() == held.len()
                    && o.ingredients.iter().all(|s| held.contains(&phrase_key(s)))
                {
                    let before = o.clone();
                    o.ingredients.extend(left.iter().cloned());
                    pairs.push((before, o.clone()));
                }
            }
        }
        let d = check(&next, rc.cx);
        let goal_kept = |a: &ObjectSpec, b: &ObjectSpec| {
            let mut ka = object_key(a);
            for (x, y) in &pairs {
                if object_key(x) == ka {
                    ka = object_key(y);
                }
            }
            ka == object_key(b)
        };
        if !d.no_worse_than(c, goal_kept) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix: format!(
                "the {} is made of {} too, and what it fills later holds {} too",
                new.label,
                left.join(", "),
                left.join(", ")
            ),
            reason: format!(
                "unit {} ({}) makes {} of part of what the {} holds and leaves out {}",
                k + 1,
                t.units[k].motion_node,
                old.label,
                old.container.as_deref().unwrap_or_default(),
                left.join(", ")
            ),
        });
        renamed.extend(pairs);
        *t = next;
        *c = d;
    }
}

/// The product of unit `k` in a vessel the unit gives back holding it and
/// foods the product is not made of (taken in by the unit in the vessel):
/// the product's output index and those foods.
fn left_out(t: &TreeFile, k: usize) -> Option<(usize, Vec<String>)> {
    let u = &t.units[k];
    u.output_nodes.iter().enumerate().find_map(|(pi, p)| {
        let v = phrase_key(p.container.as_deref()?);
        if p.ingredients.is_empty() {
            return None;
        }
        let vin = u
            .input_nodes
            .iter()
            .find(|i| phrase_key(&i.label) == v && !i.ingredients.is_empty())?;
        let made: FxHashSet<String> = p.ingredients.iter().map(|s| phrase_key(s)).collect();
        let left: Vec<String> = vin
            .ingredients
            .iter()
            .filter(|s| {
                let s = phrase_key(s);
                s != phrase_key(&p.label) && !made.contains(&s)
            })
            .cloned()
            .collect();
        (!left.is_empty()).then_some((pi, left))
    })
}
