//! A unit that takes a vessel's contents as they were before an earlier
//! unit blended them (the serving pour taking `blender contains {avocado,
//! milk, …}` while the blend before it made the shake of them) serves the
//! raw ingredients: it takes the blend's product instead, so the drink the
//! blend made reaches the glass. The FOON's pours take the blender with the
//! drink, never the record from before the blend.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// Rewires each such input, from the first unit; each only when the tree
/// checked after has no more faults, stays executable when it was, and
/// keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn take_the_product(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    for k in 0..t.units.len() {
        // A unit that only restates its inputs is wired around later.
        if changes_nothing(&t.units[k]) {
            continue;
        }
        for a in 0..t.units[k].input_nodes.len() {
            let Some((j, product)) = blended_before(t, k, a, rc) else {
                continue;
            };
            let old = t.units[k].input_nodes[a].clone();
            let mut with = t.clone();
            with.units[k].input_nodes[a] = product.clone();
            let d = check(&with, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Flow,
                fix: format!(
                    "unit {} takes {} from unit {} ({}) instead of {}: unit {} made that into the product, and this is what it serves",
                    k + 1,
                    describe(&product),
                    j + 1,
                    t.units[j].motion_node,
                    describe(&old),
                    j + 1,
                ),
                reason: format!(
                    "unit {} ({}) takes {} as it was before unit {} ({}) turned it into {}",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&old),
                    j + 1,
                    t.units[j].motion_node,
                    describe(&product),
                ),
            });
            *t = with;
            *c = d;
        }
    }
}

/// Unit `k`'s input `a` is a vessel's contents (`blender contains {…}`)
/// that an earlier unit `j`, after the unit that made it, took and turned
/// into one product without giving it back: a unit of a motion the FOON
/// makes products with (a blend), changing something, whose output is the
/// product in that vessel (`mixture (contains {…}; in [blender])`) or the
/// vessel holding the product (`blender contains {shake}`). Returns `j`
/// and that output.
fn blended_before(
    t: &TreeFile,
    k: usize,
    a: usize,
    rc: RepairContext,
) -> Option<(usize, ObjectSpec)> {
    let x = &t.units[k].input_nodes[a];
    if x.ingredients.is_empty() {
        return None;
    }
    let key = object_key(x);
    // The unit that made it, past any that only restated it.
    let made = (0..k).rev().find(|&p| {
        !changes_nothing(&t.units[p])
            && t.units[p].output_nodes.iter().any(|o| object_key(o) == key)
    })?;
    let vessel = phrase_key(&x.label);
    let held: FxHashSet<String> = x.ingredients.iter().map(|s| phrase_key(s)).collect();
    (made + 1..k).find_map(|j| {
        let u = &t.units[j];
        if !rc
            .cx
            .model
            .makes_products(&crate::check::tree::motion_of(u))
            || changes_nothing(u)
            || !u.input_nodes.iter().any(|i| object_key(i) == key)
            || u.output_nodes.iter().any(|o| object_key(o) == key)
        {
            return None;
        }
        let product = u.output_nodes.iter().find(|o| {
            if t.units[k].input_nodes.contains(o) {
                return false;
            }
            let keys: FxHashSet<String> = o.ingredients.iter().map(|s| phrase_key(s)).collect();
            let in_vessel = o.container.as_deref().map(phrase_key) == Some(vessel.clone())
                && !o.ingredients.is_empty()
                && held.iter().all(|h| keys.contains(h));
            let holds_product = phrase_key(&o.label) == vessel
                && o.ingredients.len() == 1
                && !held.contains(&phrase_key(&o.ingredients[0]));
            in_vessel || holds_product
        })?;
        Some((j, product.clone()))
    })
}
