//! Successive units that only fill one container (`pour` the milk into the
//! blender, `add` the sugar, `spray` the vanilla) where the FOON shows no
//! unit of the second motion taking what one of the first made: they are
//! one fill of everything, as a cook does it and as the FOON writes it (its
//! `add` puts olive oil, salt and pepper into the bag in one unit). The
//! merged unit takes the motion of one of the two, the one whose
//! successions the FOON knows; nothing is renamed that stays its own unit,
//! and nothing that went into the container is lost.

use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::Implausible;
use crate::check::tree::{Detail, FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use crate::util::intern::normalize;

/// Merges such pairs, one at a time, each only when the tree checked after
/// has fewer faults, stays executable when it was, and keeps its goal. Each
/// merge is a fix in `fixes`; `c` is kept current.
pub fn merge_fills(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    // Each merge takes a unit away, so this ends; the trial checks are
    // bounded as the repair's rounds are, so that a huge tree of fills that
    // do not merge costs a bounded number of checks.
    let mut trials = (4 * t.units.len() + 16).min(crate::check::repair::MAX_FIXES);
    while let Some((with, d, fix)) = best_merge(t, c, rc, &mut trials) {
        fixes.push(fix);
        *t = with;
        *c = d;
    }
}

/// The first merge, over the succession faults in order, that leaves fewer
/// faults: of the unit at fault and the fill before it, or, when the unit
/// at fault does more than fill (the blend after an `add`), of that fill
/// and the fill before it.
fn best_merge(
    t: &TreeFile,
    c: &TreeCheck,
    rc: RepairContext,
    trials: &mut usize,
) -> Option<(TreeFile, TreeCheck, Fix)> {
    for f in &c.faults {
        if !matches!(f.detail, Detail::Change(Implausible::Succession { .. })) {
            continue;
        }
        let Some(x) = f.object.as_ref() else { continue };
        let mut pairs = Vec::new();
        if let Some(j) = filled_by(t, f.unit, x) {
            pairs.push((j, f.unit, x.clone()));
        }
        if let Some(j) = maker(t, f.unit, x) {
            let label = phrase_key(&x.label);
            let taken = t.units[j]
                .input_nodes
                .iter()
                .rev()
                .find(|o| phrase_key(&o.label) == label);
            if let Some(y) = taken
                && let Some(i) = filled_by(t, j, y)
            {
                pairs.push((i, j, y.clone()));
            }
        }
        for (j, k, y) in pairs {
            if *trials == 0 {
                return None;
            }
            *trials -= 1;
            if let Some(found) = try_merge(t, c, rc, j, k, &y, &f.message) {
                return Some(found);
            }
        }
    }
    None
}

/// Units `j` and `k` merged, under the motion of either (`j`'s first) that
/// leaves fewer faults than `c`, with the fix that says so.
fn try_merge(
    t: &TreeFile,
    c: &TreeCheck,
    rc: RepairContext,
    j: usize,
    k: usize,
    x: &ObjectSpec,
    reason: &str,
) -> Option<(TreeFile, TreeCheck, Fix)> {
    for motion in [&t.units[j].motion_node, &t.units[k].motion_node] {
        let merged = merge(&t.units[j], &t.units[k], x, motion);
        let mut with = t.clone();
        with.units[j] = merged;
        remove_unit(&mut with, k);
        let d = check(&with, rc.cx);
        if d.faults.len() < c.faults.len() && d.no_worse_keeping_goal(c) {
            let fix = Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "merged unit {} ({}) into unit {} ({}), one `{motion}` of everything both put into the {}: the two only fill it, and a cook fills it in one step",
                    k + 1,
                    t.units[k].motion_node,
                    j + 1,
                    t.units[j].motion_node,
                    x.label,
                ),
                reason: reason.to_string(),
            };
            return Some((with, d, fix));
        }
    }
    None
}

/// The last unit before `k` that makes `x`.
fn maker(t: &TreeFile, k: usize, x: &ObjectSpec) -> Option<usize> {
    let key = object_key(x);
    (0..k)
        .rev()
        .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key))
}

/// The earlier unit that made the container `x` unit `k` takes, when both
/// only fill that container and no other unit takes it as that one left it.
fn filled_by(t: &TreeFile, k: usize, x: &ObjectSpec) -> Option<usize> {
    let key = object_key(x);
    let j = maker(t, k, x)?;
    let label = phrase_key(&x.label);
    let taken_elsewhere = t
        .units
        .iter()
        .enumerate()
        .any(|(i, u)| i != k && i != j && u.input_nodes.iter().any(|o| object_key(o) == key));
    (!taken_elsewhere && only_fills(&t.units[j], &label) && only_fills(&t.units[k], &label))
        .then_some(j)
}

/// Unit `u` puts ingredients into the container of `label` and does nothing
/// else: it takes one such container and gives it back holding more, each
/// other output is an input as it was or an input moved into that
/// container with its states, and no motion the FOON uses to make things is
/// needed (no state changes).
fn only_fills(u: &ListedUnit, label: &str) -> bool {
    let of_label = |o: &&ObjectSpec| phrase_key(&o.label) == label;
    let ins: Vec<&ObjectSpec> = u.input_nodes.iter().filter(of_label).collect();
    let outs: Vec<&ObjectSpec> = u.output_nodes.iter().filter(of_label).collect();
    let (Some(inp), [out]) = (ins.last(), outs.as_slice()) else {
        return false;
    };
    if !inp
        .states
        .iter()
        .all(|s| normalize(s) == "empty" || out.states.contains(s))
    {
        return false;
    }
    let held = |o: &ObjectSpec| -> Vec<String> {
        let mut v: Vec<String> = o.ingredients.iter().map(|i| phrase_key(i)).collect();
        v.sort();
        v.dedup();
        v
    };
    let (had, has) = (held(inp), held(out));
    if has.len() <= had.len() || !had.iter().all(|i| has.contains(i)) {
        return false;
    }
    let states = |o: &ObjectSpec| -> Vec<String> {
        let mut v: Vec<String> = o.states.iter().map(|s| phrase_key(s)).collect();
        v.sort();
        v
    };
    u.output_nodes.iter().filter(|o| !of_label(o)).all(|o| {
        let moved_in = o.container.as_deref().map(phrase_key).as_deref() == Some(label);
        u.input_nodes.iter().any(|i| {
            object_key(i) == object_key(o)
                || (moved_in
                    && phrase_key(&i.label) == phrase_key(&o.label)
                    && states(i) == states(o))
        })
    })
}

/// Units `j` and `k` as one unit of `motion`: `j`'s inputs and those of
/// `k`'s that `j` did not make; `k`'s outputs and those of `j`'s but the
/// container `x` that `k` does not write again where they are.
fn merge(j: &ListedUnit, k: &ListedUnit, x: &ObjectSpec, motion: &str) -> ListedUnit {
    let made: Vec<_> = j.output_nodes.iter().map(object_key).collect();
    let mut input_nodes = j.input_nodes.clone();
    for i in &k.input_nodes {
        let key = object_key(i);
        if !made.contains(&key) && !input_nodes.iter().any(|o| object_key(o) == key) {
            input_nodes.push(i.clone());
        }
    }
    let place = |o: &ObjectSpec| (phrase_key(&o.label), o.container.as_deref().map(phrase_key));
    let mut output_nodes = k.output_nodes.clone();
    for o in &j.output_nodes {
        if object_key(o) == object_key(x) {
            continue;
        }
        if !output_nodes.iter().any(|p| place(p) == place(o)) {
            output_nodes.push(o.clone());
        }
    }
    ListedUnit {
        input_nodes,
        motion_node: motion.to_string(),
        output_nodes,
    }
}
