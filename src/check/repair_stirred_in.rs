//! A food stirred into a vessel's product and then worked in that product
//! again: the beet salad stirs the whole bowl, beet and all, into a
//! `dressing` of beet, oil and seasonings, and the toss then takes the cut
//! beet beside the bowl of dressing and gives it covered in dressing (the
//! judges of `d5319c8`, case 16: the beet joins twice). The later unit
//! says what the tree means: the beet is worked in the product, not part
//! of it. So the product is made of the rest (the dressing of oil and
//! seasonings, around the beet), the vessel holds it and the food, and the
//! later unit takes the vessel so, without the food a second time beside
//! it. Nothing is dropped or bought; only when the tree checked after has
//! no more faults and keeps its goal.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// A food found so: unit `k` takes input `food` beside input `vessel`;
/// unit `maker` gave that vessel holding its output `product`, made of the
/// food's label among others.
struct StirredIn {
    k: usize,
    food: usize,
    maker: usize,
    vessel: usize,
    product: usize,
}

fn find(t: &TreeFile, k: usize, rc: RepairContext) -> Vec<StirredIn> {
    let model = rc.cx.model;
    let u = &t.units[k];
    let m = motion_of(u);
    if model.moves_things(&m) || model.fills_things(&m) {
        return Vec::new();
    }
    let mut found = Vec::new();
    for (food, x) in u.input_nodes.iter().enumerate() {
        let l = phrase_key(&x.label);
        if !x.ingredients.is_empty() || !u.output_nodes.iter().any(|o| phrase_key(&o.label) == l) {
            continue;
        }
        for (vi, v) in u.input_nodes.iter().enumerate() {
            if vi == food || v.ingredients.iter().any(|g| phrase_key(g) == l) {
                continue;
            }
            let key = object_key(v);
            let Some(maker) = (0..k)
                .rev()
                .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
            else {
                continue;
            };
            let w = &t.units[maker];
            let Some(vessel) = w.output_nodes.iter().position(|o| object_key(o) == key) else {
                continue;
            };
            let vl = phrase_key(&v.label);
            // The maker took the vessel holding the food: it was stirred in.
            let held = w.input_nodes.iter().any(|i| {
                phrase_key(&i.label) == vl && i.ingredients.iter().any(|g| phrase_key(g) == l)
            });
            let product = w.output_nodes.iter().position(|p| {
                v.ingredients
                    .iter()
                    .any(|g| phrase_key(g) == phrase_key(&p.label))
                    && p.ingredients.iter().any(|g| phrase_key(g) == l)
            });
            if let (true, Some(product)) = (held, product) {
                found.push(StirredIn {
                    k,
                    food,
                    maker,
                    vessel,
                    product,
                });
            }
        }
    }
    found
}

/// Makes each product so found of the rest; each is a fix in `fixes`, and
/// `c` is kept current.
pub fn work_it_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut tries = 0;
    let mut k = 0;
    while k < t.units.len() {
        let Some(s) = find(t, k, rc).into_iter().next() else {
            k += 1;
            continue;
        };
        if tries >= MAX_TRIES {
            return;
        }
        tries += 1;
        let food = t.units[s.k].input_nodes[s.food].clone();
        let l = phrase_key(&food.label);
        let old_vessel = t.units[s.maker].output_nodes[s.vessel].clone();
        let old_product = t.units[s.maker].output_nodes[s.product].clone();
        let mut vessel = old_vessel.clone();
        vessel.ingredients.push(food.label.clone());
        let mut product = old_product.clone();
        product.ingredients.retain(|g| phrase_key(g) != l);
        let mut with = t.clone();
        let (vk, pk) = (object_key(&old_vessel), object_key(&old_product));
        for v in &mut with.units[s.maker..] {
            for x in v.input_nodes.iter_mut().chain(v.output_nodes.iter_mut()) {
                let key = object_key(x);
                if key == vk {
                    *x = vessel.clone();
                } else if key == pk {
                    *x = product.clone();
                }
            }
        }
        with.units[s.k].input_nodes.remove(s.food);
        let d = check(&with, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            k += 1;
            continue;
        }
        fixes.push(Fix {
            unit: s.k,
            line: t.lines.get(s.k).copied().unwrap_or(0),
            kind: FaultKind::Conservation,
            fix: format!(
                "unit {} now makes {} around the {}, giving {}, and this unit takes the {} so, without {} beside it: the unit works the {} in the {}, not as part of it",
                s.maker + 1,
                describe(&product),
                food.label,
                describe(&vessel),
                vessel.label,
                describe(&food),
                food.label,
                product.label
            ),
            reason: format!(
                "unit {} ({}) takes {} again, which unit {} ({}) had made part of {}",
                s.k + 1,
                t.units[s.k].motion_node,
                describe(&food),
                s.maker + 1,
                t.units[s.maker].motion_node,
                describe(&old_product)
            ),
        });
        *t = with;
        *c = d;
        k += 1;
    }
}
