//! A fruit is opened before its stone comes out. A tree that slits an
//! avocado, takes the stone out of it (`remove`) and puts it into the
//! blender serves the skin in the drink (the judges of `d5319c8`, case 11);
//! the FOON's own preparation (pull apart, peel, slice) inserted before the
//! move would open the fruit after its stone was out (judged harmful at
//! seed 2836). Here the FOON's steps are split where the fruit is opened:
//! those that open it (pull apart) go before the tree's own work on it,
//! which then takes the opened fruit, and those that take the skin off and
//! cut it go before the move, as a cook does them.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::repair_skin::{
    in_halves, left_in_skin, prepared, state_set, step_unit, way_out_of_the_skin,
    worked_on_in_place,
};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most.
const MAX_TRIES: usize = 8;

/// The index, among the move's inputs, of the fruit it puts into a vessel:
/// a food holding nothing that an output of another label holds.
fn moved_fruit(u: &ListedUnit) -> Option<usize> {
    u.input_nodes.iter().position(|x| {
        let l = phrase_key(&x.label);
        x.ingredients.is_empty()
            && u.output_nodes.iter().any(|o| {
                phrase_key(&o.label) != l && o.ingredients.iter().any(|g| phrase_key(g) == l)
            })
    })
}

/// The latest unit before `m` that gives back `x` as it took it (the
/// stone's removal).
fn worker(t: &TreeFile, m: usize, x: &ObjectSpec) -> Option<usize> {
    let key = object_key(x);
    (0..m).rev().find(|&j| {
        let u = &t.units[j];
        u.output_nodes.iter().any(|o| object_key(o) == key)
            && u.input_nodes.iter().any(|i| object_key(i) == key)
    })
}

/// Opens each fruit the tree works on in its skin before the work, and
/// peels and cuts it before the move into the blender; each only when the
/// tree checked after has no more faults, stays executable when it was,
/// and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn open_before_the_work(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let f = rc.foon;
    let mut tries = 0;
    loop {
        let mut done = false;
        for s in left_in_skin(t, rc) {
            let m = s.unit;
            let Some(xi) = moved_fruit(&t.units[m]) else {
                continue;
            };
            let x = t.units[m].input_nodes[xi].clone();
            let from = state_set(&x.states);
            if in_halves(&from) || !worked_on_in_place(t, m, &x) {
                continue;
            }
            let Some(r) = worker(t, m, &x) else {
                continue;
            };
            let Some(way) = way_out_of_the_skin(f, &phrase_key(&x.label), &from) else {
                continue;
            };
            // The steps up to the fruit in halves open it.
            let Some(open) = way
                .iter()
                .position(|st| in_halves(&state_set(&st.made.states)))
                .map(|p| p + 1)
            else {
                continue;
            };
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            let mut next = t.clone();
            let mut fruit = x.clone();
            let mut lines = Vec::new();
            for (j, st) in way[..open].iter().enumerate() {
                let (unit, made) = step_unit(f, st, &fruit, &x.container);
                lines.push(format!(
                    "{} ({})",
                    f.motion_written(st.unit),
                    f.locate(st.unit)
                ));
                insert_unit(&mut next, r + j, unit);
                fruit = made;
            }
            // The work and the units up to the move take the opened fruit.
            let key = object_key(&x);
            let m2 = m + open;
            for u in &mut next.units[r + open..=m2] {
                for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
                    if object_key(o) == key {
                        *o = fruit.clone();
                    }
                }
            }
            let (next, k, flesh, rest) = prepared(&next, m2, xi, &way[open..], f);
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: r,
                line: t.lines.get(r).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "inserted before it the FOON's own opening of {}: {}, so that unit {} ({}) works on {}; and before the move into the blender the rest of the FOON's preparation: {}; unit {} ({}) now moves {} into the blender",
                    describe(&x),
                    lines.join(", then "),
                    r + open + 1,
                    t.units[r].motion_node,
                    describe(&fruit),
                    rest.join(", then "),
                    k + 1,
                    t.units[m].motion_node,
                    describe(&flesh),
                ),
                reason: format!(
                    "unit {} ({}) puts {} into the blender in its skin, and unit {} ({}) works on it before, closed",
                    m + 1,
                    t.units[m].motion_node,
                    describe(&x),
                    r + 1,
                    t.units[r].motion_node,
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
