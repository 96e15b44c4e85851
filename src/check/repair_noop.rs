//! Units that change nothing, wired around: a unit each of whose outputs is
//! one of its inputs as it came in (a pour from the blender into the same
//! blender, a pick-and-place that leaves the beet where it was) tells a
//! cook to do a step that does nothing. The later units take the same
//! objects from where they already were, so the unit goes, unless it is
//! the step the dish needs: a unit of a motion that turns contents into a
//! product (a blend, a mix) stays when no other such unit changes anything
//! (a blend that never blends is wrong, but the blend is still the step),
//! and so does the only unit of a motion other than those the FOON moves
//! things with (the salad's only toss), or the only one of its motion that
//! works on objects where they are (the remove of the avocado's stone).

use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

use super::repair::{Fix, RepairContext};

/// Whether every output of `u` is one of its inputs, up to spelling; an
/// output written with no place is the input it otherwise is, wherever that
/// was (a pour's `avocado (slit)` out of the `avocado (slit; in
/// [cuttingboard])` it took: no step puts it nowhere).
pub fn changes_nothing(u: &ListedUnit) -> bool {
    !u.output_nodes.is_empty()
        && u.output_nodes.iter().all(|o| {
            let k = object_key(o);
            u.input_nodes.iter().any(|i| {
                let ki = object_key(i);
                ki == k || (k.3.is_none() && (&ki.0, &ki.1, &ki.2) == (&k.0, &k.1, &k.2))
            })
        })
}

/// Whether `u` is a second pour: one of its outputs is a vessel it took
/// holding something, as it came (the glass that already holds the
/// blended drink), and each other output is another vessel it took, now
/// emptied (the blender). The contents were already where the pour puts
/// them, so it moves nothing a cook would see.
pub fn pours_again(u: &ListedUnit) -> bool {
    let same = |o: &ObjectSpec, i: &ObjectSpec| object_key(o) == object_key(i);
    let kept =
        |o: &ObjectSpec| !o.ingredients.is_empty() && u.input_nodes.iter().any(|i| same(o, i));
    let emptied = |o: &ObjectSpec| {
        o.ingredients.is_empty()
            && u.input_nodes.iter().any(|i| {
                !i.ingredients.is_empty()
                    && phrase_key(&i.label) == phrase_key(&o.label)
                    && i.container == o.container
            })
    };
    u.output_nodes.iter().any(kept) && u.output_nodes.iter().all(|o| kept(o) || emptied(o))
}

/// Whether `u`, the tree's last unit, takes only the dish as served: one
/// object holding at most one thing (the glass of the drink), given back
/// as it was. Nothing is there to combine, so its motion (a `drink`) is
/// what follows the dish, not the dish's work; the salad's last toss of a
/// bowl of several things is the combining, and is not this.
fn only_takes_the_served_dish(t: &TreeFile, k: usize) -> bool {
    let u = &t.units[k];
    k + 1 == t.units.len()
        && u.input_nodes.len() == 1
        && u.input_nodes[0].ingredients.len() <= 1
        && changes_nothing(u)
}

/// Whether `u` works on objects where they are rather than moving them: not
/// a pick-and-place, no output a container holding something, and no
/// output of an input's label in another place than that input (a remove
/// of the avocado's stone, not a pour into the blender). Such a unit that
/// changes nothing by the tree's words still does its work, so it stays.
pub fn works_in_place(u: &ListedUnit) -> bool {
    motion_of(u) != "pick-and-place"
        && u.output_nodes.iter().all(|o| {
            let label = phrase_key(&o.label);
            o.ingredients.is_empty()
                && (o.container.is_none()
                    || u.input_nodes.iter().any(|i| {
                        phrase_key(&i.label) == label
                            && i.container.as_deref().map(phrase_key)
                                == o.container.as_deref().map(phrase_key)
                    }))
        })
}

/// Drops the units that change nothing, from the last, each only when the
/// tree checked without it has no more faults, stays executable when it
/// was, and keeps its goal; each drop is a fix in `fixes`. `c` is the check
/// of `t`, kept current.
pub fn wire_around(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let model = rc.cx.model;
    let mut k = t.units.len();
    while k > 0 {
        k -= 1;
        let again = !changes_nothing(&t.units[k])
            && rc.cx.model.moves_things(&motion_of(&t.units[k]))
            && pours_again(&t.units[k]);
        if t.units.len() < 2 || !(changes_nothing(&t.units[k]) || again) {
            continue;
        }
        if let Some(why) = hand_back_state(t, k, rc) {
            let d = check(t, rc.cx);
            fixes.push(handed_back(t, k, why));
            *c = d;
            continue;
        }
        let u = &t.units[k];
        let m = motion_of(u);
        // The only unit of its motion is the step the recipe names (the
        // salad's only toss), unless the motion is one the FOON moves
        // things with (a pour, a pick-and-place).
        let alone = t.units.iter().filter(|v| motion_of(v) == m).count() == 1;
        if alone
            && !model.makes_products(&m)
            && (!model.moves_things(&m) || works_in_place(u))
            && !only_takes_the_served_dish(t, k)
        {
            continue;
        }
        if model.makes_products(&m) {
            // Another unit does the blending: one of the same kind, or a
            // later one that takes this unit's vessel and changes it (the
            // pulse after a blend that gave the blender back as it was),
            // but not a move that only adds to it (the mango put in after
            // the blend: the blend would be gone, the drink never blended).
            let vessels: Vec<_> = u
                .output_nodes
                .iter()
                .filter(|o| !o.ingredients.is_empty())
                .map(object_key)
                .collect();
            let other = t.units.iter().enumerate().any(|(j, v)| {
                j != k
                    && !changes_nothing(v)
                    && (model.makes_products(&motion_of(v))
                        || (j > k
                            && !model.mostly_moves(&motion_of(v))
                            && v.input_nodes
                                .iter()
                                .any(|i| vessels.contains(&object_key(i)))))
            });
            if !other {
                continue;
            }
        }
        let mut without = t.clone();
        super::repair::remove_unit(&mut without, k);
        let d = check(&without, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: crate::check::tree::FaultKind::Flow,
            fix: format!(
                "dropped unit {} ({}): it changes nothing, and the later units take its objects from where they already were",
                k + 1,
                u.motion_node
            ),
            reason: if again {
                format!(
                    "unit {} ({}) pours into a vessel that already holds what it pours",
                    k + 1,
                    u.motion_node
                )
            } else {
                format!(
                    "unit {} ({}) gives back each object as it took it",
                    k + 1,
                    u.motion_node
                )
            },
        });
        *t = without;
        *c = d;
    }
}

/// Gives each unit that changes nothing the state an earlier unit wrote for
/// it (below), from the last; before the other fixes, so that they see the
/// unit doing its work (a peel taking the washed beet). Each is a fix in
/// `fixes`; `c` is kept current.
pub fn hand_back_states(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut changed = false;
    for k in (0..t.units.len()).rev() {
        if !changes_nothing(&t.units[k]) {
            continue;
        }
        if let Some(why) = hand_back_state(t, k, rc) {
            fixes.push(handed_back(t, k, why));
            changed = true;
        }
    }
    if changed {
        *c = check(t, rc.cx);
    }
}

/// The fix that gave unit `k` back the state its motion makes.
fn handed_back(t: &TreeFile, k: usize, why: String) -> Fix {
    Fix {
        unit: k,
        line: t.lines.get(k).copied().unwrap_or(0),
        kind: crate::check::tree::FaultKind::Transition,
        fix: why,
        reason: format!(
            "unit {} ({}) gives back each object as it took it",
            k + 1,
            t.units[k].motion_node
        ),
    }
}

/// Unit `k` changes nothing because an earlier unit already wrote the
/// state that `k`'s motion makes (a rinse that leaves the beet `peeled`
/// before the peel with the tree's knife): the state goes back to the step
/// that does it. The earlier unit, whose motion never gives the label that
/// state in the FOON, no longer writes it, and unit `k` makes it. Says
/// what it did, or `None`. Not for a motion that moves things or makes
/// products (a restated pour, a blend: those are wired around).
fn hand_back_state(t: &mut TreeFile, k: usize, rc: RepairContext) -> Option<String> {
    let model = rc.cx.model;
    let mk = motion_of(&t.units[k]);
    if model.mostly_moves(&mk) || model.makes_products(&mk) || !model.knows_motion(&mk) {
        return None;
    }
    let gives = |m: &str, label: &str| model.gives(m, label).0;
    for x in t.units[k].input_nodes.clone() {
        let key = object_key(&x);
        let Some(j) = (0..k)
            .rev()
            .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
        else {
            continue;
        };
        let mj = motion_of(&t.units[j]);
        let label = phrase_key(&x.label);
        let had: Vec<String> = t.units[j]
            .input_nodes
            .iter()
            .filter(|i| phrase_key(&i.label) == label)
            .flat_map(|i| i.states.iter().map(|s| phrase_key(s)))
            .collect();
        let Some(at) = x.states.iter().position(|s| {
            let s = phrase_key(s);
            gives(&mk, &label).contains(&s) && !gives(&mj, &label).contains(&s) && !had.contains(&s)
        }) else {
            continue;
        };
        let state = x.states[at].clone();
        let mut before = x.clone();
        before.states.remove(at);
        let swap = |o: &mut ObjectSpec| {
            if object_key(o) == key {
                *o = before.clone();
            }
        };
        t.units[j].output_nodes.iter_mut().for_each(swap);
        for v in &mut t.units[j + 1..k] {
            v.input_nodes.iter_mut().for_each(swap);
            v.output_nodes.iter_mut().for_each(swap);
        }
        t.units[k].input_nodes.iter_mut().for_each(swap);
        return Some(format!(
            "unit {} ({}) no longer writes {} `{state}`, which `{mj}` never makes it in the FOON: unit {} ({}) does, and now takes {} and makes it `{state}`",
            j + 1,
            t.units[j].motion_node,
            x.label,
            k + 1,
            t.units[k].motion_node,
            crate::check::describe::brief(&before)
        ));
    }
    None
}
