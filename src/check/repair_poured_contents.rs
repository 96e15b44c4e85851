//! What a pour put into a vessel is there: a tree that pours the bowl of
//! banana and blueberries into the blender, writing only `blender {banana,
//! blueberries}`, and then blends `banana (cut in pieces; in [blender])`
//! and `blueberries (whole; in [blender])` that no unit makes, has those
//! bought a second time from the shopping list (the judges of `a895b4f`,
//! case 06: "a second banana and a second lot of blueberries"). The unit
//! that filled the vessel gives each such food in it too, so that the
//! later units take the foods it poured in. A later unit that writes the
//! poured food with its label and a state the other way round (`liquid
//! (milk; in [blender])` for the pour's `milk (liquid; in [blender])`: the
//! judges of `8c6b9c1`, case 14) takes the food the pour gave.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The food `x` (in a vessel) is one unit `j` put there: `j` takes another
/// vessel holding `x`'s label (the bowl) and no object of that label, gives
/// a vessel of `x`'s place holding the label (the blender, which did not
/// hold it as `j` took it) and no object of that label, and the latest
/// object of the label before `j` is in that other vessel, in the states
/// of `x` (the same food, moved; not another one). Or `j` takes the food
/// itself, in the states of `x`, from another place, and gives the vessel
/// holding it and no object of that label (the milk poured from its bowl
/// written only as `blender {.., milk}`: the judges of `4e7ae6e`, case 01).
fn filled_by(t: &TreeFile, j: usize, x: &ObjectSpec) -> bool {
    let (Some(place), l) = (x.container.as_deref().map(phrase_key), phrase_key(&x.label)) else {
        return false;
    };
    let u = &t.units[j];
    let holding = |o: &ObjectSpec| o.ingredients.iter().any(|g| phrase_key(g) == l);
    let gives = u
        .output_nodes
        .iter()
        .any(|o| phrase_key(&o.label) == place && holding(o));
    let had = u
        .input_nodes
        .iter()
        .any(|i| phrase_key(&i.label) == place && holding(i));
    let of_label = |v: &[ObjectSpec]| v.iter().any(|o| phrase_key(&o.label) == l);
    if !gives || had || of_label(&u.output_nodes) {
        return false;
    }
    let states = |o: &ObjectSpec| o.states.iter().map(|s| phrase_key(s)).collect::<Vec<_>>();
    if of_label(&u.input_nodes) {
        // The pour took the food itself from elsewhere (the milk from its
        // bowl), in the states of `x`, and wrote it only in the vessel.
        return u.input_nodes.iter().any(|i| {
            phrase_key(&i.label) == l
                && i.ingredients.is_empty()
                && i.container
                    .as_deref()
                    .map(phrase_key)
                    .is_some_and(|c| c != place)
                && states(i) == states(x)
        });
    }
    let sources: Vec<String> = u
        .input_nodes
        .iter()
        .filter(|i| phrase_key(&i.label) != place && holding(i))
        .map(|i| phrase_key(&i.label))
        .collect();
    let latest = t.units[..j]
        .iter()
        .rev()
        .flat_map(|v| {
            v.output_nodes
                .iter()
                .rev()
                .chain(v.input_nodes.iter().rev())
        })
        .find(|o| phrase_key(&o.label) == l);
    latest.is_some_and(|o| {
        o.ingredients.is_empty()
            && o.container
                .as_deref()
                .is_some_and(|c| sources.contains(&phrase_key(c)))
            && states(o) == states(x)
    })
}

/// The words of `o`'s label and states, sorted: `liquid (milk)` and `milk
/// (liquid)` have the same.
fn words(o: &ObjectSpec) -> Vec<String> {
    let mut w: Vec<String> = o.states.iter().map(|s| phrase_key(s)).collect();
    w.push(phrase_key(&o.label));
    w.sort();
    w
}

/// The food unit `j` poured into `x`'s place, written as `x` with its
/// label and a state swapped: `j` gives it in that place, and gives the
/// vessel holding its label, which the vessel `j` took did not hold.
fn poured_as(t: &TreeFile, j: usize, x: &ObjectSpec) -> Option<ObjectSpec> {
    let place = x.container.as_deref().map(phrase_key)?;
    let u = &t.units[j];
    let holds = |o: &ObjectSpec, l: &str| {
        phrase_key(&o.label) == place && o.ingredients.iter().any(|g| phrase_key(g) == l)
    };
    u.output_nodes
        .iter()
        .find(|y| {
            let l = phrase_key(&y.label);
            l != phrase_key(&x.label)
                && y.ingredients.is_empty()
                && y.container.as_deref().map(phrase_key).as_deref() == Some(place.as_str())
                && words(y) == words(x)
                && u.output_nodes.iter().any(|o| holds(o, &l))
                && !u.input_nodes.iter().any(|i| holds(i, &l))
        })
        .cloned()
}

/// Each input written so (made by no unit) is taken as the latest earlier
/// unit that poured it in gave it; only when the tree checked after has no
/// more faults, stays executable when it was, and keeps its goal.
fn take_as_poured(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    for k in 0..t.units.len() {
        for xi in 0..t.units[k].input_nodes.len() {
            let x = t.units[k].input_nodes[xi].clone();
            if x.container.is_none() || !x.ingredients.is_empty() {
                continue;
            }
            let key = object_key(&x);
            if t.units
                .iter()
                .any(|v| v.output_nodes.iter().any(|o| object_key(o) == key))
            {
                continue;
            }
            let Some((j, y)) = (0..k)
                .rev()
                .find_map(|j| poured_as(t, j, &x).map(|y| (j, y)))
            else {
                continue;
            };
            let mut after = t.clone();
            after.units[k].input_nodes[xi] = y.clone();
            let d = check(&after, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Flow,
                fix: format!(
                    "unit {} takes {}, which unit {} ({}) poured in, instead of {}",
                    k + 1,
                    describe(&y),
                    j + 1,
                    t.units[j].motion_node,
                    describe(&x)
                ),
                reason: format!(
                    "unit {} ({}) takes {}, which no unit makes: the food unit {} poured in, its label and a state swapped; it would be bought twice",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&x),
                    j + 1
                ),
            });
            *t = after;
            *c = d;
        }
    }
}

/// The first (unit, input, filler) to wire, from unit `from`.
fn next(t: &TreeFile, from: usize) -> Option<(usize, usize, usize)> {
    for k in from..t.units.len() {
        for (xi, x) in t.units[k].input_nodes.iter().enumerate() {
            if x.container.is_none() || !x.ingredients.is_empty() {
                continue;
            }
            let key = object_key(x);
            let made = t
                .units
                .iter()
                .any(|v| v.output_nodes.iter().any(|o| object_key(o) == key));
            if made {
                continue;
            }
            if let Some(j) = (0..k).rev().find(|&j| filled_by(t, j, x)) {
                return Some((k, xi, j));
            }
        }
    }
    None
}

/// Takes each food written with its label and a state swapped as the pour
/// gave it, then wires each other such food from the unit that put it in;
/// each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn give_what_it_put_in(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    take_as_poured(t, c, rc, fixes);
    let mut from = 0;
    // Each wiring makes one object, so the bound is the tree's inputs.
    let bound = t.units.iter().map(|u| u.input_nodes.len()).sum::<usize>();
    for _ in 0..bound {
        let Some((k, xi, j)) = next(t, from) else {
            return;
        };
        let x = t.units[k].input_nodes[xi].clone();
        let mut after = t.clone();
        after.units[j].output_nodes.push(x.clone());
        let d = check(&after, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            from = k + 1;
            continue;
        }
        fixes.push(Fix {
            unit: j,
            line: t.lines.get(j).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "unit {} ({}) gives {} too, which it put in; unit {} takes it from there",
                j + 1,
                t.units[j].motion_node,
                describe(&x),
                k + 1
            ),
            reason: format!(
                "unit {} ({}) takes {}, which no unit makes, though unit {} put it there: the food would be bought twice",
                k + 1,
                t.units[k].motion_node,
                describe(&x),
                j + 1
            ),
        });
        *t = after;
        *c = d;
        from = k;
    }
}
