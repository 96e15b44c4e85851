//! A topping takes its own share: the berry smoothie tops the glass with
//! `blackberries (whole; in [bowl])`, the very object unit 3 put into the
//! blender, and with the blueberries of the bowl unit 2 emptied into it
//! (the judges of `4e7ae6e`, case 20: "added twice, with no share set
//! aside"). A unit that moves a food on (it gives an object of the food's
//! label back) after an earlier unit put that same food into another
//! vessel takes a share of its own: the food as bought, in the states the
//! tree has it, in no vessel (a second purchase on the shopping list).
//! The step is kept; only where its food comes from changes.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

fn holds(o: &ObjectSpec, l: &str) -> bool {
    o.ingredients.iter().any(|g| phrase_key(g) == l)
}

/// Whether unit `u`, of a motion that mostly moves things, put the food
/// `x` (label `l`, in vessel `v`) into another vessel: it took `x` itself,
/// or the vessel `v` holding it and gave no `v` holding it back; and an
/// output of another label than `l` and `v` holds it.
fn put_away(u: &ListedUnit, x: &ObjectSpec, l: &str, v: &str, model: &TransitionModel) -> bool {
    let key = object_key(x);
    let took_it = u.input_nodes.iter().any(|i| object_key(i) == key);
    let emptied_its_vessel = u
        .input_nodes
        .iter()
        .any(|i| phrase_key(&i.label) == v && holds(i, l))
        && !u
            .output_nodes
            .iter()
            .any(|o| phrase_key(&o.label) == v && holds(o, l));
    model.mostly_moves(&motion_of(u))
        && (took_it || emptied_its_vessel)
        && !u.output_nodes.iter().any(|o| phrase_key(&o.label) == l)
        && u.output_nodes.iter().any(|o| {
            let w = phrase_key(&o.label);
            w != l && w != v && holds(o, l)
        })
}

/// The first (unit, input, earlier unit) at or after `from` where the unit
/// moves on a food an earlier unit put away, with no unit between making
/// it again.
fn taken_again(
    t: &TreeFile,
    from: usize,
    model: &TransitionModel,
) -> Option<(usize, usize, usize)> {
    for k in from..t.units.len() {
        let u = &t.units[k];
        if !model.mostly_moves(&motion_of(u)) {
            continue;
        }
        for (xi, x) in u.input_nodes.iter().enumerate() {
            let Some(v) = x.container.as_deref().map(phrase_key) else {
                continue;
            };
            let l = phrase_key(&x.label);
            if !x.ingredients.is_empty()
                || !u.output_nodes.iter().any(|o| phrase_key(&o.label) == l)
            {
                continue;
            }
            let key = object_key(x);
            let made_at = (0..k)
                .rev()
                .find(|&j| t.units[j].output_nodes.iter().any(|o| object_key(o) == key));
            let after = made_at.map_or(0, |j| j + 1);
            if let Some(j) = (after..k).find(|&j| put_away(&t.units[j], x, &l, &v, model)) {
                return Some((k, xi, j));
            }
        }
    }
    None
}

/// Gives each such unit its own share; each only when the tree checked
/// after has no more faults, stays executable when it was, and keeps its
/// goal. Each is a fix in `fixes`; `c` is kept current.
pub fn take_own_share(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut from = 0;
    for _ in 0..MAX_TRIES {
        let Some((k, xi, j)) = taken_again(t, from, rc.cx.model) else {
            return;
        };
        from = k + 1;
        let mut next = t.clone();
        let x = next.units[k].input_nodes[xi].clone();
        let fresh = ObjectSpec {
            container: None,
            ..x.clone()
        };
        next.units[k].input_nodes[xi] = fresh.clone();
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "unit {} takes a share of its own, {} as bought, instead of {}",
                k + 1,
                describe(&fresh),
                describe(&x)
            ),
            reason: format!(
                "unit {} ({}) takes {}, which unit {} ({}) already put into another vessel: one food added twice, with no share set aside",
                k + 1,
                t.units[k].motion_node,
                describe(&x),
                j + 1,
                t.units[j].motion_node
            ),
        });
        *t = next;
        *c = d;
    }
}
