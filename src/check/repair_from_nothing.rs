//! A unit that gives a food none of its inputs is: a sprinkle of oregano
//! taking bowls and the oregano that gives a seasoned beet, the beet being
//! no input of it. A cook cannot season a beet that is not there; the tree
//! had the beet, made by an earlier unit (the cut). That unit's beet, as
//! the tree last gave it before this unit, becomes an input: the earlier
//! output is wired, and nothing is bought.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Wires, from the first unit, each food a unit gives from nothing: an
/// output holding nothing, of a label that is no input's and no vessel of
/// the tree's (no object is in it), by a motion that does not make
/// products (a blend's smoothie is made of its contents), in a unit before
/// the last. The food wired is
/// the latest earlier output of that label; each only when the tree checked
/// after has no more faults, stays executable when it was and keeps its
/// goal. Each is a fix in `fixes`; `c` is kept current.
pub fn wire_what_it_works(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let vessels: Vec<String> = t
        .units
        .iter()
        .flat_map(|u| u.input_nodes.iter().chain(&u.output_nodes))
        .filter_map(|o| o.container.as_deref().map(phrase_key))
        .collect();
    for k in 1..t.units.len().saturating_sub(1) {
        let m = motion_of(&t.units[k]);
        if rc.cx.model.makes_products(&m) {
            continue;
        }
        let labels: Vec<String> = t.units[k]
            .input_nodes
            .iter()
            .map(|i| phrase_key(&i.label))
            .collect();
        let from_nothing: Vec<ObjectSpec> = t.units[k]
            .output_nodes
            .iter()
            .filter(|o| o.ingredients.is_empty())
            .filter(|o| {
                let l = phrase_key(&o.label);
                !labels.contains(&l) && !vessels.contains(&l)
            })
            .cloned()
            .collect();
        for made in from_nothing {
            let label = phrase_key(&made.label);
            let Some((j, food)) = latest_output(t, k, &label) else {
                continue;
            };
            // A food given back as the tree last had it, out of a vessel
            // the unit takes holding it (the beet of the bowl of beet a pour
            // adds oil to), is where it was: the unit claims no work on it.
            // A move's food from nothing somewhere else than the tree had
            // it is the serving of what a vessel holds (the milkshake's
            // avocado poured into the glass), which the later fixes pour as
            // the product: not a food to wire in.
            let moved = rc.cx.model.moves_things(&m)
                && made.container.as_deref().map(phrase_key)
                    != food.container.as_deref().map(phrase_key);
            if moved {
                continue;
            }
            // The food as the unit gives it keeps every state the tree last
            // wrote for it (the cut beet, now also seasoned): plainly that
            // food, worked on. A food written otherwise (a rinse's `washed`
            // banana after the cut pieces) may be another one.
            let kept = food
                .states
                .iter()
                .all(|s| made.states.iter().any(|m| phrase_key(m) == phrase_key(s)));
            if !kept {
                continue;
            }
            let held = t.units[k]
                .input_nodes
                .iter()
                .any(|i| i.ingredients.iter().any(|x| phrase_key(x) == label));
            if held && object_key(&made) == object_key(&food) {
                continue;
            }
            let mut with = t.clone();
            with.units[k].input_nodes.push(food.clone());
            let d = check(&with, rc.cx);
            if !no_worse_but_its_own_change(&d, c, k) {
                continue;
            }
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Flow,
                fix: format!(
                    "unit {} ({}) takes {}, which unit {} ({}) gives",
                    k + 1,
                    t.units[k].motion_node,
                    describe(&food),
                    j + 1,
                    t.units[j].motion_node
                ),
                reason: format!(
                    "unit {} ({}) gives a {} and takes none",
                    k + 1,
                    t.units[k].motion_node,
                    food.label
                ),
            });
            *t = with;
            *c = d;
        }
    }
}

/// The latest output of `label` among the units before `k`, with its unit.
fn latest_output(t: &TreeFile, k: usize, label: &str) -> Option<(usize, ObjectSpec)> {
    (0..k).rev().find_map(|j| {
        t.units[j]
            .output_nodes
            .iter()
            .find(|o| phrase_key(&o.label) == label)
            .map(|o| (j, o.clone()))
    })
}

/// Whether `d`, the check with the food wired into unit `k`, is no worse
/// than `c` but for transition faults of unit `k`: the change the unit
/// makes to the food it now takes is judged only once the food is there
/// (the beet seasoned by a sprinkle), so those faults were hidden, not
/// made; the later fixes mend them as any other. Executable and the goal
/// kept, as for every trial fix.
fn no_worse_but_its_own_change(d: &TreeCheck, c: &TreeCheck, k: usize) -> bool {
    let others = |t: &TreeCheck| {
        t.faults
            .iter()
            .filter(|f| !(f.unit == k && f.kind == FaultKind::Transition))
            .count()
    };
    let goal_kept = match (&c.goal, &d.goal) {
        (Some(a), Some(b)) => object_key(a) == object_key(b),
        (None, _) => true,
        _ => false,
    };
    others(d) <= others(c) && (!c.executable() || d.executable()) && goal_kept
}
