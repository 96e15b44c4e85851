//! A food is taken from the vessel it is kept in: the avocado shake pours
//! `vanilla (liquid; in [spraybottle])`, and nobody keeps vanilla in a
//! spray bottle (the judges of `4e7ae6e`, case 11: substitution). A food at
//! hand (no unit makes it) in a vessel the kitchen (given, else what the
//! FOON buys: the objects no unit of it makes) keeps only one kind of
//! food in (the spray bottle: olive oil and vegetable oil, oils), none of
//! them this food, is written in the one vessel the kitchen keeps this food
//! in: its own label's objects, else those whose name begins with it
//! (`vanilla extract`), of a state the food has or of none; only when that
//! is one vessel (the bottle).

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{compact, object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::{ObjId, ObjectSpec};

/// A food's name as words: lower-cased, in order (`vanilla extract`).
fn name(s: &str) -> String {
    s.to_lowercase()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

fn last_word(s: &str) -> String {
    name(s).rsplit(' ').next().unwrap_or_default().to_string()
}

/// A vessel as one word: `spray bottle` and `spraybottle` are one.
fn vessel(o: &ObjectSpec) -> Option<String> {
    o.container.as_deref().map(compact)
}

/// The one kind of food the kitchen keeps in vessel `v` (compacted), the
/// last word every food it keeps there ends in (`oil`); `None` when it
/// keeps none there, foods of several kinds, or `food` itself.
fn dedicated_to_others(kitchen: &[ObjectSpec], v: &str, food: &str) -> Option<String> {
    let kept: Vec<String> = kitchen
        .iter()
        .filter(|o| o.ingredients.is_empty() && vessel(o).as_deref() == Some(v))
        .map(|o| name(&o.label))
        .collect();
    let kind = last_word(kept.first()?);
    (kept.iter().all(|l| last_word(l) == kind) && !kept.iter().any(|l| l == food)).then_some(kind)
}

/// The one vessel the kitchen keeps food `x` in, as the kitchen writes it,
/// and the name it keeps the food under.
fn kept_in(kitchen: &[ObjectSpec], x: &ObjectSpec) -> Option<(String, String)> {
    let food = name(&x.label);
    let states: Vec<String> = x.states.iter().map(|s| phrase_key(s)).collect();
    let fits = |o: &&ObjectSpec| {
        o.ingredients.is_empty()
            && o.container.is_some()
            && (o.states.is_empty() || o.states.iter().any(|s| states.contains(&phrase_key(s))))
    };
    let own: Vec<&ObjectSpec> = kitchen
        .iter()
        .filter(|o| name(&o.label) == food)
        .filter(fits)
        .collect();
    let named: Vec<&ObjectSpec> = if own.is_empty() {
        let head = format!("{food} ");
        kitchen
            .iter()
            .filter(|o| name(&o.label).starts_with(&head))
            .filter(fits)
            .collect()
    } else {
        own
    };
    let first = named.first()?.container.clone()?;
    let one = named.iter().all(|o| vessel(o) == Some(compact(&first)));
    one.then(|| (first, named[0].label.clone()))
}

/// The FOON's objects no unit of it makes: what its kitchen buys (the
/// kitchen the checks run from when none is given).
fn bought(rc: RepairContext) -> Vec<ObjectSpec> {
    let f = rc.foon;
    let mut made = vec![false; f.objects().len()];
    for u in f.unit_ids() {
        for o in f.outputs(u) {
            made[o.index()] = true;
        }
    }
    (0..f.objects().len())
        .filter(|&i| !made[i])
        .map(|i| f.object(ObjId(i as u32)).to_spec(&f.names))
        .collect()
}

/// Writes each such food in its vessel, first to last; each only when the
/// tree checked after has no more faults, stays executable when it was,
/// and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn take_from_its_vessel(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let foon_kitchen;
    let kitchen = match rc.cx.kitchen {
        Some(k) => k,
        None => {
            foon_kitchen = bought(rc);
            &foon_kitchen[..]
        }
    };
    for k in 0..t.units.len() {
        for xi in 0..t.units[k].input_nodes.len() {
            let x = t.units[k].input_nodes[xi].clone();
            let Some(v) = vessel(&x) else {
                continue;
            };
            let key = object_key(&x);
            let made = t
                .units
                .iter()
                .any(|u| u.output_nodes.iter().any(|o| object_key(o) == key));
            if made || !x.ingredients.is_empty() {
                continue;
            }
            let Some(kind) = dedicated_to_others(kitchen, &v, &name(&x.label)) else {
                continue;
            };
            let Some((w, kept_as)) = kept_in(kitchen, &x) else {
                continue;
            };
            let fixed = ObjectSpec {
                container: Some(w.clone()),
                ..x.clone()
            };
            let mut next = t.clone();
            for u in &mut next.units {
                for i in &mut u.input_nodes {
                    if object_key(i) == key {
                        *i = fixed.clone();
                    }
                }
            }
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "unit {} takes {} from the {w}, the one vessel the kitchen keeps {kept_as} in",
                    k + 1,
                    describe(&fixed)
                ),
                reason: format!(
                    "unit {} ({}) takes {}: the kitchen keeps only {kind} in a {}, never {}",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&x),
                    x.container.as_deref().unwrap_or_default(),
                    x.label
                ),
            });
            *t = next;
            *c = d;
        }
    }
}
