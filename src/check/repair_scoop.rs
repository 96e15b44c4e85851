//! The flesh of an opened fruit is scooped out of its skin: a tree that
//! halves or slits an avocado (or a mango), takes the stone out and puts
//! the halves into the blender serves the skin in the drink (the judges of
//! `d5319c8`, cases 11, 21 and 23). Where the FOON's own preparation could
//! not be inserted (`repair_skin` left the fruit, with why), a cook scoops
//! the flesh with a spoon: a `scoop` is inserted before the move, written
//! as the FOON writes one (the food into the spoon, with the spoon as its
//! tool), and the move puts the flesh in from the spoon.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::repair_skin::left_in_skin;
use crate::check::spelling::phrase_key;
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The motion that takes a food out with a spoon, as the FOON writes it.
const SCOOP: &str = "scoop";

/// The tool the FOON's scoops take (29 of its 35 units).
const SPOON: &str = "spoon";

/// Trial checks of the whole tree at most.
const MAX_TRIES: usize = 8;

/// Whether a state says the fruit is opened but still in its skin: halved,
/// a half, slit (a whole fruit is not scooped; it is opened first).
fn opened_in_skin(state: &str) -> bool {
    let s = phrase_key(state);
    s == "slit" || s.starts_with("half") || s.starts_with("halve")
}

/// Whether a state says only that the skin is still on.
fn skin_on(state: &str) -> bool {
    opened_in_skin(state) || phrase_key(state) == "unpeeled"
}

/// The index, among unit `m`'s inputs, of the fruit it moves into a vessel
/// opened in its skin: a food holding nothing, written halved or slit,
/// that an output of another label holds; with that vessel's label.
fn opened_fruit(u: &ListedUnit) -> Option<(usize, String)> {
    u.input_nodes.iter().enumerate().find_map(|(xi, x)| {
        let l = phrase_key(&x.label);
        if !x.ingredients.is_empty() || !x.states.iter().any(|s| opened_in_skin(s)) {
            return None;
        }
        u.output_nodes
            .iter()
            .find(|o| phrase_key(&o.label) != l && o.ingredients.iter().any(|g| phrase_key(g) == l))
            .map(|o| (xi, o.label.clone()))
    })
}

/// The tree's own spoon, as first written; else a plain one (at hand).
fn the_spoon(t: &TreeFile) -> ObjectSpec {
    t.units
        .iter()
        .flat_map(|u| u.input_nodes.iter())
        .find(|o| phrase_key(&o.label) == SPOON && o.ingredients.is_empty())
        .map(|o| ObjectSpec {
            container: None,
            ..o.clone()
        })
        .unwrap_or_else(|| ObjectSpec {
            label: SPOON.to_string(),
            ..ObjectSpec::default()
        })
}

/// The tree `t` with a scoop of `t.units[m]`'s input `xi` inserted before
/// unit `m`, which then moves the scooped flesh; the later units that
/// write the fruit in the vessel as the move put it there write the flesh.
/// Returns the tree and the flesh.
fn scooped(t: &TreeFile, m: usize, xi: usize) -> (TreeFile, ObjectSpec) {
    let x = t.units[m].input_nodes[xi].clone();
    let l = phrase_key(&x.label);
    let spoon = the_spoon(t);
    let flesh = ObjectSpec {
        states: x.states.iter().filter(|s| !skin_on(s)).cloned().collect(),
        container: Some(spoon.label.clone()),
        ..x.clone()
    };
    let unit = ListedUnit {
        input_nodes: vec![x.clone(), spoon.clone()],
        motion_node: SCOOP.to_string(),
        output_nodes: vec![
            ObjectSpec {
                ingredients: vec![x.label.clone()],
                ..spoon.clone()
            },
            flesh.clone(),
        ],
    };
    let mut next = t.clone();
    insert_unit(&mut next, m, unit);
    let k = m + 1;
    next.units[k].input_nodes[xi] = flesh.clone();
    for u in &mut next.units[k..] {
        for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if phrase_key(&o.label) == l
                && o.ingredients.is_empty()
                && o.states == x.states
                && o.container != x.container
            {
                o.states = flesh.states.clone();
            }
        }
    }
    (next, flesh)
}

/// Scoops each fruit the repaired tree still blends opened in its skin;
/// each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal. Each is a fix in `fixes`;
/// `c` is kept current.
pub fn scoop_the_flesh(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut tries = 0;
    loop {
        let left = left_in_skin(t, rc);
        let mut done = false;
        for s in left {
            let m = s.unit;
            let Some((xi, vessel)) = opened_fruit(&t.units[m]) else {
                continue;
            };
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            let x = t.units[m].input_nodes[xi].clone();
            let (next, flesh) = scooped(t, m, xi);
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: m,
                line: t.lines.get(m).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "inserted before it a `{SCOOP}` of the flesh out of the skin with a {SPOON} (the FOON's scoops take a food into a spoon); unit {} ({}) now moves {} into the {}",
                    m + 2,
                    t.units[m].motion_node,
                    describe(&flesh),
                    vessel,
                ),
                reason: format!(
                    "unit {} ({}) puts {} into the {} opened but in its skin, and the FOON's own preparation could not be inserted",
                    m + 1,
                    t.units[m].motion_node,
                    describe(&x),
                    vessel,
                ),
            });
            *t = next;
            *c = d;
            done = true;
            break;
        }
        if !done {
            return;
        }
    }
}
