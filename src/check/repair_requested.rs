//! A food the recipe asks for that the tree never uses joins the drink: a
//! mango smoothie's tree that blends banana, yogurt, blueberries and milk
//! and never names the mango (the judges of `a895b4f`, cases 09 and 15:
//! "the mango is still in no unit") lacks a step, not a unit's fault. With
//! `--recipe`, each such food is put into the blender before the tree's
//! last blend, by a pick-and-place of its own (the FOON's move), as the
//! recipe gives it; the later units take the blender holding it. Its state
//! is the recipe's where the FOON writes that state (`halved`), else none
//! (`berries` is the recipe's word for the kind, no state); the passes
//! after prepare it (a mango half is scooped out of its skin). Only a tree
//! that ends in a blend of a blender: a salad's missing food has no one
//! place to go.

use crate::check::describe::brief as describe;
use crate::check::recipe_use::unused;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::repair_drink::{blends, is_blender};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The FOON's motion that moves a food from one place into another.
const MOVE: &str = "pick-and-place";

/// The tree's last unit, if it blends a blender holding something: its
/// place and the place of that blender among its inputs.
fn last_blend(t: &TreeFile, rc: RepairContext) -> Option<(usize, usize)> {
    let m = t.units.len().checked_sub(1)?;
    let u = &t.units[m];
    if !blends(&motion_of(u), rc) {
        return None;
    }
    let vi = u
        .input_nodes
        .iter()
        .position(|i| is_blender(&i.label) && !i.ingredients.is_empty())?;
    Some((m, vi))
}

/// `v` holding `food` too.
fn with(v: &ObjectSpec, food: &str) -> ObjectSpec {
    let mut w = v.clone();
    w.ingredients.push(food.to_string());
    w
}

/// Puts each requested food the tree never uses into the blender before
/// its last blend; each only when the tree checked after has no more
/// faults, stays executable when it was, and keeps its goal (the goal
/// written with the food, when it is the blender). Each is a fix in
/// `fixes`; `c` is kept current.
pub fn add_the_requested(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    if rc.wanted.is_empty() {
        return;
    }
    let names: Vec<String> = rc.wanted.iter().map(|w| w.label.clone()).collect();
    for at in unused(&names, t) {
        let Some((m, vi)) = last_blend(t, rc) else {
            return;
        };
        let asked = &rc.wanted[at];
        let food = ObjectSpec {
            label: asked.label.clone(),
            states: asked
                .states
                .iter()
                .filter(|s| rc.cx.model.writes_state(&phrase_key(s)))
                .cloned()
                .collect(),
            ingredients: Vec::new(),
            container: None,
        };
        let vessel = t.units[m].input_nodes[vi].clone();
        let filled = with(&vessel, &food.label);
        let placed = ObjectSpec {
            container: Some(vessel.label.clone()),
            ..food.clone()
        };
        let mut after = t.clone();
        // The blend takes the blender holding the food, and gives it back
        // holding it too where it gave the blender as it took it.
        let old = object_key(&vessel);
        for o in after.units[m].output_nodes.iter_mut() {
            if object_key(o) == old {
                *o = filled.clone();
            } else if !o.ingredients.is_empty()
                && (phrase_key(&o.label) == phrase_key(&vessel.label)
                    || o.container.as_deref().map(phrase_key) == Some(phrase_key(&vessel.label)))
            {
                // The blender as the blend gives it, or its product.
                o.ingredients.push(food.label.clone());
            }
        }
        after.units[m].input_nodes[vi] = filled.clone();
        after.units[m].input_nodes.push(placed.clone());
        insert_unit(
            &mut after,
            m,
            ListedUnit {
                input_nodes: vec![vessel.clone(), food.clone()],
                motion_node: MOVE.to_string(),
                output_nodes: vec![filled.clone(), placed.clone()],
            },
        );
        let d = check(&after, rc.cx);
        // The goal is the blender: it now holds the food too.
        let goal_kept = |a: &ObjectSpec, b: &ObjectSpec| {
            object_key(a) == object_key(b) || object_key(&with(a, &food.label)) == object_key(b)
        };
        if !d.no_worse_than(c, goal_kept) {
            continue;
        }
        fixes.push(Fix {
            unit: m,
            line: 0,
            kind: FaultKind::Conservation,
            fix: format!(
                "inserted before unit {} ({}) a {MOVE} of {} into the {}, which the blend now takes",
                m + 1,
                t.units[m].motion_node,
                describe(&food),
                vessel.label
            ),
            reason: format!(
                "the recipe asks for {}, which no unit of the tree uses",
                asked.label
            ),
        });
        if let (Some(a), Some(b)) = (&c.goal, &d.goal)
            && object_key(a) != object_key(b)
        {
            renamed.push((a.clone(), b.clone()));
        }
        *t = after;
        *c = d;
    }
}
