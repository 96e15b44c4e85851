//! A pour that moves nothing: the beet salad's last pour takes the dressed
//! bowl and the beet in it and gives both back, the beet only now writing
//! among its contents the vinegar the bowl has held since the vinegar's own
//! pour (the judges of `8c6b9c1`, case 22: "there is nothing to pour; a
//! cook would skip it"). The unit goes; the later unit that takes the food
//! (the toss) takes it as the pour took it, with the vessel it is in, so
//! that its work spreads what the vessel holds over the food.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// For unit `k`, a move: the food it only restates (index of its input
/// and of its output) and the vessel it is in, when every input comes back
/// as it came but that food, which comes back the same but for contents
/// its vessel (an input) already held.
fn restated_food(t: &TreeFile, k: usize) -> Option<(usize, usize, usize)> {
    let u = &t.units[k];
    let keys: Vec<_> = u.input_nodes.iter().map(object_key).collect();
    let mut changed = u
        .output_nodes
        .iter()
        .enumerate()
        .filter(|(_, o)| !keys.contains(&object_key(o)));
    let (Some((oi, o)), None) = (changed.next(), changed.next()) else {
        return None;
    };
    let place = o.container.as_deref().map(phrase_key)?;
    let ingredients = |x: &ObjectSpec| {
        x.ingredients
            .iter()
            .map(|g| phrase_key(g))
            .collect::<Vec<_>>()
    };
    let states = |x: &ObjectSpec| {
        let mut s: Vec<String> = x.states.iter().map(|s| phrase_key(s)).collect();
        s.sort();
        s
    };
    let vi = u
        .input_nodes
        .iter()
        .position(|v| phrase_key(&v.label) == place && v.container.is_none())?;
    let held = ingredients(&u.input_nodes[vi]);
    let fi = u.input_nodes.iter().position(|i| {
        phrase_key(&i.label) == phrase_key(&o.label)
            && i.container.as_deref().map(phrase_key).as_deref() == Some(place.as_str())
            && states(i) == states(o)
            && ingredients(i).iter().all(|g| ingredients(o).contains(g))
    })?;
    let was = ingredients(&u.input_nodes[fi]);
    let gained: Vec<String> = ingredients(o)
        .into_iter()
        .filter(|g| !was.contains(g))
        .collect();
    let only_restates = !gained.is_empty()
        && gained.iter().all(|g| held.contains(g))
        // Every input comes back (nothing poured out of it).
        && u.input_nodes.iter().enumerate().all(|(i, x)| {
            i == fi || u.output_nodes.iter().any(|y| object_key(y) == object_key(x))
        });
    only_restates.then_some((fi, oi, vi))
}

/// Drops each such move, from the last, the one later unit that takes the
/// restated food taking it as the move took it, beside its vessel; each
/// only when the tree checked after has no more faults, stays executable
/// when it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept
/// current.
pub fn drop_pours_of_nothing(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut k = t.units.len();
    while k > 0 {
        k -= 1;
        let m = motion_of(&t.units[k]);
        if !rc.cx.model.moves_things(&m) || rc.cx.model.makes_products(&m) {
            continue;
        }
        let Some((fi, oi, vi)) = restated_food(t, k) else {
            continue;
        };
        let (food, given, vessel) = (
            t.units[k].input_nodes[fi].clone(),
            t.units[k].output_nodes[oi].clone(),
            t.units[k].input_nodes[vi].clone(),
        );
        let gkey = object_key(&given);
        let takers: Vec<usize> = (k + 1..t.units.len())
            .filter(|&j| t.units[j].input_nodes.iter().any(|i| object_key(i) == gkey))
            .collect();
        let [j] = takers[..] else {
            continue;
        };
        let mut after = t.clone();
        let next = &mut after.units[j];
        for i in next.input_nodes.iter_mut() {
            if object_key(i) == gkey {
                *i = food.clone();
            }
        }
        let vkey = object_key(&vessel);
        if !next.input_nodes.iter().any(|i| object_key(i) == vkey) {
            next.input_nodes.insert(0, vessel.clone());
        }
        if !next.output_nodes.iter().any(|o| object_key(o) == vkey) {
            next.output_nodes.push(vessel.clone());
        }
        remove_unit(&mut after, k);
        let d = check(&after, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "dropped unit {} ({}); unit {} ({}) takes {} as it took it, with {}",
                k + 1,
                t.units[k].motion_node,
                j + 1,
                t.units[j].motion_node,
                describe(&food),
                describe(&vessel)
            ),
            reason: format!(
                "unit {} ({}) moves nothing: it gives back what it took, and only writes into {} what {} already held",
                k + 1,
                t.units[k].motion_node,
                describe(&given),
                describe(&vessel)
            ),
        });
        *t = after;
        *c = d;
    }
}
