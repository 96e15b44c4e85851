//! The foods an earlier unit put into a vessel, put in again after the
//! vessel's contents were made one product: the berry smoothie pours the
//! washed blueberries and blackberries into the blender, blends them, and
//! then pours the same berries, from the same bowls, into the blender
//! again (the judges of `d5319c8`, case 08: the berries added twice, after
//! the drink is done). The later unit takes the very objects the earlier
//! one took, and no unit made them again between: they are in the
//! product already. They no longer stand among its inputs; a unit left
//! moving nothing goes, and when it was the last, the vessel holding the
//! product is the dish. Only when the tree checked after has no more
//! faults and stays executable.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// For unit `k` (a move or a fill): the inputs it takes again (their
/// indices), the earlier units that took them, the unit that made the
/// product they are in, and that product, made in the vessel `k` takes.
fn taken_again(
    t: &TreeFile,
    k: usize,
    rc: RepairContext,
) -> Option<(Vec<usize>, Vec<usize>, usize, ObjectSpec)> {
    let model = rc.cx.model;
    let u = &t.units[k];
    let m = motion_of(u);
    if !model.moves_things(&m) && !model.fills_things(&m) {
        return None;
    }
    for v in &u.input_nodes {
        let vl = phrase_key(&v.label);
        for p in &v.ingredients {
            let pl = phrase_key(p);
            // The unit that made the product, in this vessel.
            let Some(b) = (0..k).rev().find(|&b| {
                t.units[b]
                    .output_nodes
                    .iter()
                    .any(|o| object_key(o) == object_key(v))
                    && t.units[b]
                        .output_nodes
                        .iter()
                        .any(|o| phrase_key(&o.label) == pl)
            }) else {
                continue;
            };
            let Some(product) = t.units[b]
                .output_nodes
                .iter()
                .find(|o| phrase_key(&o.label) == pl && !o.ingredients.is_empty())
                .cloned()
            else {
                continue;
            };
            let within: Vec<String> = product.ingredients.iter().map(|g| phrase_key(g)).collect();
            // Earlier units, before the product, that put them into this
            // vessel; no unit between made them again.
            let mut again = Vec::new();
            let mut by = Vec::new();
            for (i, x) in u.input_nodes.iter().enumerate() {
                if phrase_key(&x.label) == vl {
                    continue;
                }
                let key = object_key(x);
                let put = (0..b).rev().find(|&j| {
                    let w = &t.units[j];
                    w.output_nodes.iter().any(|o| phrase_key(&o.label) == vl)
                        && w.input_nodes.iter().any(|y| object_key(y) == key)
                });
                let Some(j) = put else { continue };
                if t.units[j + 1..k]
                    .iter()
                    .any(|z| z.output_nodes.iter().any(|o| object_key(o) == key))
                {
                    continue;
                }
                again.push(i);
                if !by.contains(&j) {
                    by.push(j);
                }
            }
            // The foods among them are in the product.
            let foods_in = again.iter().any(|&i| {
                let x = &u.input_nodes[i];
                x.ingredients.is_empty() && within.contains(&phrase_key(&x.label))
            });
            if foods_in {
                by.sort_unstable();
                return Some((again, by, b, product));
            }
        }
    }
    None
}

/// Drops the inputs so taken again, and a unit then moving nothing; each
/// is a fix in `fixes`, the dish rewritten so in `renamed`; `c` is kept
/// current.
pub fn pour_once(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let mut tries = 0;
    let mut k = 0;
    while k < t.units.len() {
        let Some((again, by, b, product)) = taken_again(t, k, rc) else {
            k += 1;
            continue;
        };
        if tries >= MAX_TRIES {
            return;
        }
        tries += 1;
        let dropped: Vec<ObjectSpec> = again
            .iter()
            .map(|&i| t.units[k].input_nodes[i].clone())
            .collect();
        let loose: Vec<String> = dropped
            .iter()
            .filter(|x| x.ingredients.is_empty())
            .map(|x| phrase_key(&x.label))
            .collect();
        let mut with = t.clone();
        let u = &mut with.units[k];
        u.input_nodes = u
            .input_nodes
            .iter()
            .enumerate()
            .filter(|(i, _)| !again.contains(i))
            .map(|(_, x)| x.clone())
            .collect();
        // The loose foods it gave back go with them: they are in the
        // product.
        let taken: Vec<String> = u.input_nodes.iter().map(|x| phrase_key(&x.label)).collect();
        u.output_nodes.retain(|o| {
            !loose.contains(&phrase_key(&o.label)) || taken.contains(&phrase_key(&o.label))
        });
        let idle = moves_nothing(&with.units[k], &product);
        let last = k + 1 == with.units.len();
        let motion = with.units[k].motion_node.clone();
        if idle {
            remove_unit(&mut with, k);
        }
        let d = check(&with, rc.cx);
        // The last unit gone, the vessel holding the product is the dish.
        let same_dish = |a: &ObjectSpec, z: &ObjectSpec| {
            object_key(a) == object_key(z)
                || (last && idle && phrase_key(&a.label) == phrase_key(&z.label))
        };
        if !d.no_worse_than(c, same_dish) {
            k += 1;
            continue;
        }
        let names: Vec<String> = dropped.iter().map(describe).collect();
        let mut fix = format!(
            "dropped {} from its inputs: {} put them in, and unit {} made {} of them",
            names.join(crate::util::words::OBJECT_SEP),
            units_named(&by),
            b + 1,
            describe(&product)
        );
        if idle {
            fix.push_str(&format!(
                "; it then moves nothing, and goes{}",
                if last {
                    "; the vessel holding the product is the dish"
                } else {
                    ""
                }
            ));
        }
        if let (Some(a), Some(z)) = (c.goal.clone(), d.goal.clone())
            && object_key(&a) != object_key(&z)
        {
            renamed.push((a, z));
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix,
            reason: format!(
                "unit {} ({motion}) puts in again what {} put in",
                k + 1,
                units_named(&by)
            ),
        });
        *t = with;
        *c = d;
        if !idle {
            k += 1;
        }
    }
}

/// Whether the unit gives nothing it does not take, the foods of the
/// `product` aside: each output is an input of its label holding no more
/// than it held and the product holds, or the product itself again.
fn moves_nothing(u: &crate::format::unit_list::ListedUnit, product: &ObjectSpec) -> bool {
    let pl = phrase_key(&product.label);
    let within: Vec<String> = product.ingredients.iter().map(|g| phrase_key(g)).collect();
    u.output_nodes.iter().all(|o| {
        let l = phrase_key(&o.label);
        l == pl
            || u.input_nodes.iter().any(|i| {
                phrase_key(&i.label) == l
                    && o.ingredients.iter().all(|g| {
                        let g = phrase_key(g);
                        within.contains(&g) || i.ingredients.iter().any(|h| phrase_key(h) == g)
                    })
            })
    })
}

/// `unit 2`, `units 2, 3`.
fn units_named(by: &[usize]) -> String {
    let n: Vec<String> = by.iter().map(|j| (j + 1).to_string()).collect();
    format!(
        "{} {}",
        if n.len() == 1 { "unit" } else { "units" },
        n.join(", ")
    )
}
