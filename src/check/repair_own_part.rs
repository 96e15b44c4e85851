//! A part taken out of a food, bought beside it: `2/08f04b3cb4.json`'s
//! `remove` takes the halved avocado and a `seed` from the shopping list
//! and gives both back as it took them (the judge of `a895b4f`, case 11: a
//! unit that claims work and does none). The seed a cook takes out of an
//! avocado is the avocado's own: the food holds the part from where it is
//! bought up to the unit, and comes out of the unit without it, the part
//! beside it. Only a unit that changes nothing at all, and only a part that
//! is a food of the sources' (a knife given back is the unit's tool).

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::repair_not_food::{food_words, names_a_food};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::Implausible;
use crate::check::tree::{Detail, Fault, FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;

/// Wires each such part, from the first unit: a unit whose outputs are its
/// inputs, as they came, with exactly two foods among them, one (the part)
/// holding nothing, in no container, that no unit gives and no other unit
/// takes, the other (the food) an earlier unit's output. Kept only when the
/// tree checked after has no more faults, stays executable when it was,
/// and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn part_of_the_food(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut words = None;
    for k in 1..t.units.len() {
        let u = &t.units[k];
        let mut ins: Vec<_> = u.input_nodes.iter().map(object_key).collect();
        let mut outs: Vec<_> = u.output_nodes.iter().map(object_key).collect();
        ins.sort();
        outs.sort();
        if ins != outs {
            continue;
        }
        let words = words.get_or_insert_with(|| food_words(rc.foon));
        let foods: Vec<usize> = (0..u.input_nodes.len())
            .filter(|&i| names_a_food(&u.input_nodes[i].label, words))
            .collect();
        let [a, b] = foods[..] else {
            continue;
        };
        let made_before = |i: usize| {
            let key = object_key(&u.input_nodes[i]);
            t.units[..k]
                .iter()
                .any(|w| w.output_nodes.iter().any(|o| object_key(o) == key))
        };
        let part_like = |i: usize| {
            let o = &u.input_nodes[i];
            let l = phrase_key(&o.label);
            o.ingredients.is_empty()
                && o.container.is_none()
                && !t.units.iter().enumerate().any(|(j, w)| {
                    w.output_nodes
                        .iter()
                        .any(|x| phrase_key(&x.label) == l && j != k)
                        || (j != k && w.input_nodes.iter().any(|x| phrase_key(&x.label) == l))
                })
        };
        let (part, food) = match (
            part_like(a) && made_before(b),
            part_like(b) && made_before(a),
        ) {
            (true, false) => (a, b),
            (false, true) => (b, a),
            _ => continue,
        };
        let part_obj = u.input_nodes[part].clone();
        let food_obj = u.input_nodes[food].clone();
        let food_label = phrase_key(&food_obj.label);
        let food_key = object_key(&food_obj);
        let mut with = t.clone();
        // Every writing of the food up to the unit holds the part.
        for w in &mut with.units[..k] {
            for o in w.input_nodes.iter_mut().chain(w.output_nodes.iter_mut()) {
                if phrase_key(&o.label) == food_label && !o.ingredients.contains(&part_obj.label) {
                    o.ingredients.push(part_obj.label.clone());
                }
            }
        }
        let w = &mut with.units[k];
        w.input_nodes.remove(part);
        for o in &mut w.input_nodes {
            if object_key(o) == food_key {
                o.ingredients.push(part_obj.label.clone());
            }
        }
        let d = check(&with, rc.cx);
        if !no_worse_but_the_next_step(&d, c, k, &motion_of(&t.units[k])) {
            continue;
        }
        let motion = &t.units[k].motion_node;
        let unknown_next = if d.faults.len() > c.faults.len() {
            format!(
                "; the FOON shows no unit taking what a `{motion}` made as unit {} does, left flagged",
                k + 2
            )
        } else {
            String::new()
        };
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "the {} unit {} ({motion}) takes out is the {}'s own: the {} holds it from where it is bought, and unit {} gives {} without it, the {} beside it{unknown_next}",
                part_obj.label,
                k + 1,
                food_obj.label,
                food_obj.label,
                k + 1,
                describe(&food_obj),
                part_obj.label,
            ),
            reason: format!(
                "unit {} ({motion}) takes {} from the shopping list beside {} and gives both back as it took them: it changes nothing",
                k + 1,
                describe(&part_obj),
                describe(&food_obj),
            ),
        });
        *t = with;
        *c = d;
    }
}

/// Whether unit `k`'s fault of succession is this one: the unit after takes
/// what a unit of `motion` made.
fn next_takes(f: &Fault, k: usize, motion: &str) -> bool {
    matches!(&f.detail, Detail::Change(Implausible::Succession { before })
        if f.unit == k + 1 && crate::util::intern::normalize(before) == motion)
}

/// [`TreeCheck::no_worse_keeping_goal`], but for one fault more: the unit
/// after unit `k` taking the food from a unit of `motion` (a `peel` of
/// what a `remove` made), which the FOON never shows once the unit does
/// the work it claimed. Every other fault was there before, in words.
fn no_worse_but_the_next_step(d: &TreeCheck, c: &TreeCheck, k: usize, motion: &str) -> bool {
    let others = d
        .faults
        .iter()
        .filter(|f| !next_takes(f, k, motion))
        .count();
    let goal_kept = match (&c.goal, &d.goal) {
        (Some(a), Some(b)) => object_key(a) == object_key(b),
        (None, _) => true,
        _ => false,
    };
    others <= c.faults.len()
        && d.faults.len() <= c.faults.len() + 1
        && (!c.executable() || d.executable())
        && goal_kept
}
