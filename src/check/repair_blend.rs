//! A blend that blends nothing, made to blend: a unit of a motion the FOON
//! uses to turn a container's contents into a product (a blend, a pulse)
//! whose outputs are its inputs as they came in leaves the drink unmade. The
//! FOON writes such a unit `blender {strawberry, milk}` → `blender
//! {smoothie}` with the smoothie in the blender, made of the contents; the
//! product is named by what the tree's later units (or its goal) take from
//! that container, never guessed from the motion's name. With no such name
//! the unit is left as it is.

use crate::check::spelling::object_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use crate::util::intern::normalize;

use super::repair::{Fix, RepairContext};
use super::repair_noop::changes_nothing;

/// Blends tried at most, each with a check of the whole tree.
const MAX_TRIES: usize = 16;

/// The product a later unit or the goal takes from `vessel` holding
/// `contents`: an object in the vessel, or one made of the contents, that is
/// neither the vessel nor one of the contents.
fn named_product(
    t: &TreeFile,
    k: usize,
    vessel: &ObjectSpec,
    contents: &[String],
    goal: Option<&ObjectSpec>,
) -> Option<ObjectSpec> {
    let vessel_label = normalize(&vessel.label).into_owned();
    let held: Vec<String> = contents.iter().map(|s| normalize(s).into_owned()).collect();
    let later = t.units[k + 1..]
        .iter()
        .flat_map(|u| u.input_nodes.iter().chain(&u.output_nodes));
    later.chain(goal).find_map(|o| {
        let label = normalize(&o.label).into_owned();
        if label == vessel_label || held.contains(&label) {
            return None;
        }
        let inside = o
            .container
            .as_deref()
            .is_some_and(|c| normalize(c) == vessel_label);
        let made_of = o
            .ingredients
            .iter()
            .any(|i| held.contains(&normalize(i).into_owned()));
        // A vessel the contents are poured into is not their product.
        (inside || (made_of && o.container.is_some())).then(|| o.clone())
    })
}

/// Gives each blend that changes nothing the product its container's
/// contents become, when a later unit or the goal names it, and takes the
/// container so written into the later units; each only when the tree
/// checked so has no more faults and stays executable. `c` is the check of
/// `t`, kept current; the container so rewritten stays the goal.
pub fn make_blends_blend(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    // Each try checks the whole tree again: bounded, for trees of thousands
    // of units.
    let mut tries = 0;
    for k in 0..t.units.len() {
        if tries >= MAX_TRIES {
            break;
        }
        let u = &t.units[k];
        if !rc.cx.model.makes_products(&motion_of(u)) || !changes_nothing(u) {
            continue;
        }
        let Some(vi) = u
            .output_nodes
            .iter()
            .position(|o| !o.ingredients.is_empty())
        else {
            continue;
        };
        let vessel = u.output_nodes[vi].clone();
        let Some(named) = named_product(t, k, &vessel, &vessel.ingredients, c.goal.as_ref()) else {
            continue;
        };
        let product = ObjectSpec {
            label: named.label.clone(),
            states: named.states.clone(),
            ingredients: if named.ingredients.is_empty() {
                vessel.ingredients.clone()
            } else {
                named.ingredients.clone()
            },
            container: Some(vessel.label.clone()),
        };
        let blended = ObjectSpec {
            ingredients: vec![product.label.clone()],
            ..vessel.clone()
        };
        tries += 1;
        let old = object_key(&vessel);
        let mut next = t.clone();
        let outs = &mut next.units[k].output_nodes;
        outs.retain(|o| object_key(o) == old);
        outs[0] = blended.clone();
        outs.push(product.clone());
        // The later units take the blender, and the product, as the blend
        // left them.
        let named_key = object_key(&named);
        for v in &mut next.units[k + 1..] {
            for o in &mut v.input_nodes {
                if object_key(o) == old {
                    *o = blended.clone();
                } else if object_key(o) == named_key {
                    *o = product.clone();
                }
            }
        }
        let d = check(&next, rc.cx);
        let goal_kept = |a: &ObjectSpec, b: &ObjectSpec| {
            let (a, b) = (object_key(a), object_key(b));
            a == b || (a == old && (b == object_key(&blended) || b == object_key(&product)))
        };
        if !d.no_worse_than(c, goal_kept) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "wrote the output {} {{{}}} as {} {{{}}} with the {} in it, made of its contents, as the FOON's units of {} write their product (a later unit takes the {})",
                vessel.label,
                vessel.ingredients.join(", "),
                vessel.label,
                product.label,
                product.label,
                u.motion_node,
                product.label
            ),
            reason: format!(
                "unit {} ({}) gives back the {} as it took it: the contents are never blended",
                k + 1,
                u.motion_node,
                vessel.label
            ),
        });
        renamed.push((vessel, blended));
        *t = next;
        *c = d;
    }
}
