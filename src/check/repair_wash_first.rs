//! A food is washed before it is worked: a tree that peels and cuts a
//! banana and then rinses the pieces in their bowl, with no water, does a
//! step no cook does (the judges of `d5319c8`, case 06). A wash (a motion
//! every one of whose FOON units takes water) of a food an earlier unit of
//! the tree already worked goes where a cook washes: on the food as it
//! came, with water, before the first unit that works it; the later units
//! take the food as the units before the wash left it.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::repair_transfer::bridge_with_place;
use crate::check::repair_wash_water::washes_with_water;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The label water is written with.
const WATER: &str = "water";

/// The state a wash gives, as the FOON writes it.
const WASHED: &str = "washed";

/// Trial checks of the whole tree at most.
const MAX_TRIES: usize = 8;

/// The tree `t` with the wash `w` moved before the first unit that works
/// its food; `None` when the wash is not of a food the tree worked before.
fn washed_first(
    t: &TreeFile,
    w: usize,
    model: &TransitionModel,
) -> Option<(TreeFile, usize, ObjectSpec, Option<String>)> {
    let u = &t.units[w];
    let keys_in: Vec<_> = u.input_nodes.iter().map(object_key).collect();
    // One food comes out changed; anything else comes out as it went in.
    let mut foods = u
        .output_nodes
        .iter()
        .filter(|o| !keys_in.contains(&object_key(o)));
    let (Some(food), None) = (foods.next(), foods.next()) else {
        return None;
    };
    if !food.ingredients.is_empty() {
        return None;
    }
    let l = phrase_key(&food.label);
    let is_food = |o: &&ObjectSpec| phrase_key(&o.label) == l && o.ingredients.is_empty();
    // The food as the units before the wash last left it, in its place.
    let before = t.units[..w]
        .iter()
        .flat_map(|v| v.output_nodes.iter())
        .filter(is_food)
        .rfind(|o| o.container == food.container)?
        .clone();
    // The first unit that works the food as it came (made by no unit).
    let (p, xi) = (0..w).find_map(|j| {
        let v = &t.units[j];
        let xi = v.input_nodes.iter().position(|i| {
            is_food(&i)
                && !t.units[..j].iter().any(|e| {
                    e.output_nodes
                        .iter()
                        .any(|o| object_key(o) == object_key(i))
                })
        })?;
        let x = &v.input_nodes[xi];
        v.output_nodes
            .iter()
            .any(|o| is_food(&o) && o.states != x.states)
            .then_some((j, xi))
    })?;
    let mut next = t.clone();
    let gone = object_key(food);
    next.units.remove(w);
    next.lines.remove(w);
    next.defects.remove(w);
    for v in &mut next.units[w..] {
        for o in v.input_nodes.iter_mut().chain(v.output_nodes.iter_mut()) {
            if object_key(o) == gone {
                *o = before.clone();
            }
        }
    }
    let x = next.units[p].input_nodes[xi].clone();
    let mut clean = x.clone();
    if !clean.states.iter().any(|s| phrase_key(s) == WASHED) {
        clean.states.push(WASHED.to_string());
    }
    let water = t
        .units
        .iter()
        .flat_map(|v| v.input_nodes.iter())
        .find(|o| phrase_key(&o.label) == WATER)
        .cloned()
        .unwrap_or_else(|| ObjectSpec {
            label: WATER.to_string(),
            states: vec!["liquid".to_string()],
            ..ObjectSpec::default()
        });
    insert_unit(
        &mut next,
        p,
        ListedUnit {
            input_nodes: vec![x, water],
            motion_node: u.motion_node.clone(),
            output_nodes: vec![clean.clone()],
        },
    );
    next.units[p + 1].input_nodes[xi] = clean.clone();
    // Where the FOON goes from the wash to that work through a move (onto
    // the cutting board), the move is made.
    let bridged = bridge_with_place(&mut next, p + 1, &clean, model);
    Some((next, p, clean, bridged))
}

/// Moves each wash of a food the tree worked before to the food as it
/// came; each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal. Each is a fix in `fixes`;
/// `c` is kept current.
pub fn wash_before_work(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut tries = 0;
    let mut w = 0;
    while w < t.units.len() {
        let m = phrase_key(&motion_of(&t.units[w]));
        if washes_with_water(rc.foon, &m).is_none() {
            w += 1;
            continue;
        }
        let Some((next, p, clean, bridged)) = washed_first(t, w, rc.cx.model) else {
            w += 1;
            continue;
        };
        if tries >= MAX_TRIES {
            return;
        }
        tries += 1;
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            w += 1;
            continue;
        }
        let u = &t.units[w];
        fixes.push(Fix {
            unit: w,
            line: t.lines.get(w).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "moved the {m} to the food as it came, with water, as unit {}, before the first unit that works it, which now takes {}{}; the later units take the food as the units before the {m} left it",
                p + 1,
                describe(&clean),
                bridged.map(|b| format!("; {b}")).unwrap_or_default(),
            ),
            reason: format!(
                "unit {} ({}) washes {}, which earlier units already worked: a cook washes a food before working it",
                w + 1,
                u.motion_node,
                u.output_nodes.first().map(describe).unwrap_or_default(),
            ),
        });
        *t = next;
        *c = d;
        w += 1;
    }
}
