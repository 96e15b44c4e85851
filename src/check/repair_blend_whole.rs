//! A blend blends all its vessel holds: a cook who blends the jar blends
//! everything in it. A unit of a motion that makes products (a blend; or a
//! motion the FOON never writes, a `pulse`, when the unit itself makes a
//! product) that turns part of the vessel's contents into a new ingredient
//! and leaves the rest raw beside it (`blender {mango, banana, milk}` →
//! `blender {blendedmango, banana, milk}`) serves the banana unblended. The
//! FOON writes the vessel holding the product alone, made of all it held.
//! And a food a unit left in the vessel that nothing takes (the `milk
//! (creamy)` of a first blend) goes into the later blend whose product names
//! it. Nothing is invented: the product keeps the name the tree gave it.

use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// Trial checks of the whole tree at most, per pass: bounded for trees of
/// thousands of units.
const MAX_TRIES: usize = 16;

/// Whether unit `u` makes products: its motion does in the FOON, or the
/// FOON never writes the motion and the unit's vessel gains an ingredient.
fn makes_products(u: &ListedUnit, rc: RepairContext) -> bool {
    let m = motion_of(u);
    rc.cx.model.makes_products(&m) || !rc.cx.model.knows_motion(&m)
}

/// A part blended: unit `u`'s output `o` is a vessel it took as `i`, now
/// holding one new ingredient (the product) beside at least one it held
/// unchanged, having lost at least one. Returns (input index, output index,
/// product label).
fn part_blended(u: &ListedUnit) -> Option<(usize, usize, String)> {
    let labels: FxHashSet<String> = u.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
    u.output_nodes.iter().enumerate().find_map(|(oi, o)| {
        if o.ingredients.is_empty() {
            return None;
        }
        let (ii, i) = u.input_nodes.iter().enumerate().find(|(_, i)| {
            !i.ingredients.is_empty() && phrase_key(&i.label) == phrase_key(&o.label)
        })?;
        let held: FxHashSet<String> = i.ingredients.iter().map(|s| phrase_key(s)).collect();
        let now: FxHashSet<String> = o.ingredients.iter().map(|s| phrase_key(s)).collect();
        let new: Vec<&String> = o
            .ingredients
            .iter()
            .filter(|s| !held.contains(&phrase_key(s)) && !labels.contains(&phrase_key(s)))
            .collect();
        let kept = now.iter().filter(|s| held.contains(*s)).count();
        let lost = held.iter().filter(|s| !now.contains(*s)).count();
        (new.len() == 1 && kept >= 1 && lost >= 1).then(|| (ii, oi, new[0].clone()))
    })
}

/// Writes each part blend as blending the whole vessel, and has each later
/// blend take the food an earlier unit left in its vessel that nothing
/// takes; each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal (as renamed). Each is a fix in
/// `fixes`; `c` is kept current.
pub fn blend_the_whole(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let mut tries = 0;
    for k in 0..t.units.len() {
        if tries >= MAX_TRIES {
            break;
        }
        if !makes_products(&t.units[k], rc) {
            continue;
        }
        if let Some((ii, oi, p)) = part_blended(&t.units[k]) {
            tries += 1;
            let mut next = t.clone();
            let (pairs, product) = blend_all(&mut next, k, ii, oi, &p);
            let d = check(&next, rc.cx);
            let goal_kept = |a: &ObjectSpec, b: &ObjectSpec| {
                let mut key = object_key(a);
                for (x, y) in &pairs {
                    if object_key(x) == key {
                        key = object_key(y);
                    }
                }
                key == object_key(b)
            };
            if d.no_worse_than(c, goal_kept) {
                let u = &t.units[k];
                let i = &u.input_nodes[ii];
                let raw: Vec<&str> = u.output_nodes[oi]
                    .ingredients
                    .iter()
                    .filter(|s| phrase_key(s) != phrase_key(&p))
                    .map(String::as_str)
                    .collect();
                fixes.push(Fix {
                    unit: k,
                    line: t.lines.get(k).copied().unwrap_or(0),
                    kind: FaultKind::Transition,
                    fix: format!(
                        "unit {} ({}) blends all the {} holds: it gives back {} {{{}}}, the {} made of {}, as the FOON's blends turn a vessel's contents into one product; the later units take it so",
                        k + 1,
                        u.motion_node,
                        i.label,
                        i.label,
                        product.label,
                        product.label,
                        i.ingredients.join(", "),
                    ),
                    reason: format!(
                        "unit {} ({}) makes {} of part of what the {} holds and leaves {} in it unblended",
                        k + 1,
                        u.motion_node,
                        product.label,
                        i.label,
                        raw.join(", "),
                    ),
                });
                renamed.extend(pairs);
                *t = next;
                *c = d;
            }
        }
        tries += take_what_was_left(t, c, rc, fixes, k);
    }
}

/// Rewrites unit `k` of `t` to blend all its input `ii` holds into the
/// product `p`, in output `oi`, and the later units to take it so. Returns
/// the objects rewritten (before, after) and the product.
fn blend_all(
    t: &mut TreeFile,
    k: usize,
    ii: usize,
    oi: usize,
    p: &str,
) -> (Vec<(ObjectSpec, ObjectSpec)>, ObjectSpec) {
    let vessel_in = t.units[k].input_nodes[ii].clone();
    let vessel_out = t.units[k].output_nodes[oi].clone();
    let v = phrase_key(&vessel_out.label);
    let pk = phrase_key(p);
    let all = vessel_in.ingredients.clone();
    let held: FxHashSet<String> = vessel_out
        .ingredients
        .iter()
        .map(|s| phrase_key(s))
        .collect();
    let raw: FxHashSet<String> = held.iter().filter(|s| **s != pk).cloned().collect();
    let in_vessel =
        |o: &ObjectSpec| o.container.as_deref().map(phrase_key).as_deref() == Some(v.as_str());
    // The product as the tree writes it (here or where a later unit takes
    // it from the vessel), made of all the vessel held.
    let named = t.units[k..]
        .iter()
        .flat_map(|u| u.output_nodes.iter().chain(&u.input_nodes))
        .find(|o| phrase_key(&o.label) == pk && in_vessel(o))
        .cloned();
    let product = ObjectSpec {
        ingredients: all.clone(),
        ..named.clone().unwrap_or(ObjectSpec {
            label: p.to_string(),
            states: Vec::new(),
            ingredients: Vec::new(),
            container: Some(vessel_out.label.clone()),
        })
    };
    let vessel = ObjectSpec {
        ingredients: vec![p.to_string()],
        ..vessel_out.clone()
    };
    let mut pairs = vec![(vessel_out.clone(), vessel.clone())];
    let outs = &mut t.units[k].output_nodes;
    outs[oi] = vessel.clone();
    outs.retain(|o| !(in_vessel(o) && raw.contains(&phrase_key(&o.label))));
    match outs
        .iter()
        .position(|o| phrase_key(&o.label) == pk && in_vessel(o))
    {
        Some(n) => outs[n] = product.clone(),
        None => outs.push(product.clone()),
    }
    let old_vessel = object_key(&vessel_out);
    let named_key = named.as_ref().map(object_key);
    for u in &mut t.units[k + 1..] {
        let mut filled: FxHashSet<String> = FxHashSet::default();
        // The raw foods are in the product now: no later unit takes them
        // from the vessel.
        u.input_nodes
            .retain(|o| !(in_vessel(o) && raw.contains(&phrase_key(&o.label))));
        for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            let key = object_key(o);
            if key == old_vessel {
                *o = vessel.clone();
            } else if Some(&key) == named_key.as_ref() {
                *o = product.clone();
            } else if !o.ingredients.is_empty()
                && o.ingredients.len() == held.len()
                && o.ingredients.iter().all(|s| held.contains(&phrase_key(s)))
            {
                // What the pour out of the vessel filled (the glass).
                let before = o.clone();
                filled.insert(phrase_key(&o.label));
                o.ingredients = vec![p.to_string()];
                pairs.push((before, o.clone()));
            } else if phrase_key(&o.label) == pk && o.ingredients.is_empty() {
                o.ingredients = all.clone();
            }
        }
        // Nor does a pour put them, raw, where it put the product.
        u.output_nodes.retain(|o| {
            let into = o.container.as_deref().map(phrase_key);
            !(into.is_some_and(|c| c == v || filled.contains(&c))
                && raw.contains(&phrase_key(&o.label)))
        });
    }
    (pairs, product)
}

/// Unit `k` makes a product in a vessel that lists a food (`mixture
/// (contains {banana, blueberries, milk}; in [blender])`), and an earlier
/// unit left that food in the vessel (`milk (creamy; in [blender])`) with
/// nothing taking it: unit `k` takes it. Each only when the tree checked
/// after is no worse and keeps its goal. Returns the trials made.
fn take_what_was_left(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    k: usize,
) -> usize {
    let u = &t.units[k];
    let Some(product) = u
        .output_nodes
        .iter()
        .find(|o| o.container.is_some() && !o.ingredients.is_empty())
        .cloned()
    else {
        return 0;
    };
    let v = product.container.as_deref().map(phrase_key);
    let names: FxHashSet<String> = product.ingredients.iter().map(|s| phrase_key(s)).collect();
    // What the unit takes, loose or listed in the vessel it takes.
    let taken: FxHashSet<String> = u
        .input_nodes
        .iter()
        .flat_map(|i| {
            let listed = (i.container.is_none() && Some(phrase_key(&i.label)) == v)
                .then_some(&i.ingredients);
            std::iter::once(&i.label).chain(listed.into_iter().flatten())
        })
        .map(|s| phrase_key(s))
        .collect();
    let used: FxHashSet<_> = t
        .units
        .iter()
        .flat_map(|u| u.input_nodes.iter().map(object_key))
        .collect();
    let left: Vec<(usize, ObjectSpec)> = (0..k)
        .flat_map(|j| t.units[j].output_nodes.iter().map(move |o| (j, o)))
        .filter(|(_, o)| {
            let l = phrase_key(&o.label);
            o.container.as_deref().map(phrase_key) == v
                && names.contains(&l)
                && !taken.contains(&l)
                && !used.contains(&object_key(o))
        })
        .map(|(j, o)| (j, o.clone()))
        .collect();
    let tries = left.len();
    for (j, x) in left {
        let mut next = t.clone();
        next.units[k].input_nodes.push(x.clone());
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "unit {} ({}) takes {} from unit {}: it is in the {} the unit blends, and its {} is made of it",
                k + 1,
                t.units[k].motion_node,
                crate::check::describe::brief(&x),
                j + 1,
                x.container.as_deref().unwrap_or_default(),
                product.label,
            ),
            reason: format!(
                "unit {} ({}) leaves {} in the {} and nothing takes it",
                j + 1,
                t.units[j].motion_node,
                crate::check::describe::brief(&x),
                x.container.as_deref().unwrap_or_default(),
            ),
        });
        *t = next;
        *c = d;
    }
    tries
}
