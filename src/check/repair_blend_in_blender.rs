//! A blend needs the blender: the fruit smoothie "blends" the sliced
//! banana where it lies in its bowl, taking nothing to blend it with, and
//! pours the cream into the blender that blends the drink later (the
//! judges of `4e7ae6e`, case 15: "the motion cannot do this without the
//! blender; at best a redundant pre-blend"). Every blend of the FOON takes
//! the appliance or vessel it works in; one that takes only foods lying in
//! a vessel it does not take, whose product a later unit moves into a
//! vessel that a later blend blends, is the later blend's work. The move
//! takes the foods themselves, the product is written as them wherever it
//! went, and the early blend goes: the one blend in the blender does the
//! work. Nothing put in is dropped.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::repair_drink::blends;
use crate::check::spelling::{ObjectKey, object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

fn place(o: &ObjectSpec) -> Option<String> {
    o.container.as_deref().map(phrase_key)
}

/// Unit `k` blends with nothing to blend in: it takes only foods, each
/// holding nothing and lying in one vessel `V` it does not take, and makes
/// one object of a new label in `V` (the product). Its index among the
/// outputs, and `V`.
fn bare_blend(t: &TreeFile, k: usize, rc: RepairContext) -> Option<(usize, String)> {
    let u = &t.units[k];
    if !blends(&motion_of(u), rc) || u.input_nodes.is_empty() {
        return None;
    }
    let v = place(&u.input_nodes[0])?;
    let foods_only = u
        .input_nodes
        .iter()
        .all(|i| i.ingredients.is_empty() && place(i).as_deref() == Some(&v))
        && !u.input_nodes.iter().any(|i| phrase_key(&i.label) == v);
    if !foods_only {
        return None;
    }
    let labels: Vec<String> = u.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
    let mut new = u
        .output_nodes
        .iter()
        .enumerate()
        .filter(|(_, o)| !labels.contains(&phrase_key(&o.label)));
    let (pi, p) = new.next()?;
    (new.next().is_none() && place(p).as_deref() == Some(&v)).then_some((pi, v))
}

/// After unit `k`: the unit that moves the product (key `p`, label `l`)
/// into another vessel than `v`, the key of the product there, and that
/// vessel; only when a later unit of a blending motion takes that vessel
/// holding it.
fn moved_to_blend(
    t: &TreeFile,
    k: usize,
    p: &ObjectKey,
    l: &str,
    v: &str,
    rc: RepairContext,
) -> Option<(usize, ObjectKey, String)> {
    let j = (k + 1..t.units.len())
        .find(|&j| t.units[j].input_nodes.iter().any(|i| &object_key(i) == p))?;
    let u = &t.units[j];
    if !rc.cx.model.mostly_moves(&motion_of(u)) {
        return None;
    }
    let there = u
        .output_nodes
        .iter()
        .find(|o| phrase_key(&o.label) == l && place(o).is_some_and(|w| w != v))?;
    let w = place(there)?;
    let blended_later = t.units[j + 1..].iter().any(|b| {
        blends(&motion_of(b), rc)
            && b.input_nodes.iter().any(|i| {
                phrase_key(&i.label) == w && i.ingredients.iter().any(|g| phrase_key(g) == l)
            })
    });
    blended_later.then(|| {
        (
            j,
            object_key(there),
            there.container.clone().unwrap_or_default(),
        )
    })
}

/// Folds each such blend into the later one, first to last; each only when
/// the tree checked after has no more faults, stays executable when it
/// was, and keeps its goal (its product written as the foods). Each is a
/// fix in `fixes`, each object rewritten in `renamed`; `c` is kept current.
pub fn blend_in_the_blender(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let mut k = 0;
    while k < t.units.len() {
        let Some((pi, v)) = bare_blend(t, k, rc) else {
            k += 1;
            continue;
        };
        let product = t.units[k].output_nodes[pi].clone();
        let (p, l) = (object_key(&product), phrase_key(&product.label));
        let Some((j, there, w)) = moved_to_blend(t, k, &p, &l, &v, rc) else {
            k += 1;
            continue;
        };
        let foods = t.units[k].input_nodes.clone();
        let food_labels: Vec<String> = foods.iter().map(|f| f.label.clone()).collect();
        let in_w: Vec<ObjectSpec> = foods
            .iter()
            .map(|f| ObjectSpec {
                container: Some(w.clone()),
                ..f.clone()
            })
            .collect();
        let mut next = t.clone();
        let mut pairs: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
        let ins = &mut next.units[j].input_nodes;
        if let Some(at) = ins.iter().position(|i| object_key(i) == p) {
            ins.splice(at..=at, foods.iter().cloned());
        }
        for u in &mut next.units[j..] {
            for side in [&mut u.input_nodes, &mut u.output_nodes] {
                let mut out = Vec::with_capacity(side.len());
                for o in side.drain(..) {
                    if object_key(&o) == there {
                        out.extend(in_w.iter().cloned());
                        continue;
                    }
                    if !o.ingredients.iter().any(|g| phrase_key(g) == l) {
                        out.push(o);
                        continue;
                    }
                    let mut new = o.clone();
                    new.ingredients.clear();
                    for g in &o.ingredients {
                        let add: Vec<&String> = if phrase_key(g) == l {
                            food_labels.iter().collect()
                        } else {
                            vec![g]
                        };
                        for a in add {
                            if !new
                                .ingredients
                                .iter()
                                .any(|h| phrase_key(h) == phrase_key(a))
                            {
                                new.ingredients.push(a.clone());
                            }
                        }
                    }
                    pairs.push((o, new.clone()));
                    out.push(new);
                }
                *side = out;
            }
        }
        remove_unit(&mut next, k);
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
            k += 1;
            continue;
        }
        let u = &t.units[k];
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "unit {} ({}) moves {} into the {w} itself, and the blend there makes the drink of it: dropped unit {} ({}), whose {} is written as the food it was made of",
                j + 1,
                t.units[j].motion_node,
                named(&foods),
                k + 1,
                u.motion_node,
                product.label
            ),
            reason: format!(
                "unit {} ({}) blends {} in the {v} with nothing to blend it with (every blend of the FOON takes its appliance), and the {w} it is moved to is blended later",
                k + 1,
                u.motion_node,
                named(&foods)
            ),
        });
        renamed.extend(pairs);
        *t = next;
        *c = d;
    }
}

fn named(v: &[ObjectSpec]) -> String {
    v.iter().map(describe).collect::<Vec<_>>().join(", ")
}
