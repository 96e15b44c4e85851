//! A food poured in is not taken again from where it was: a tree that pours
//! the milk from its cup into the bowl and later blends with `milk (liquid;
//! in [cup])` among the blend's inputs takes the milk twice (the judges of
//! `d5319c8`, case 21). An object no unit makes, which an earlier unit of a
//! motion that mostly moves things took and put into another vessel (its
//! output vessel holds the label, and the unit gives the object back
//! nowhere), is dropped from the inputs of a later
//! unit that gives no object of its label back either: the food is used up.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{ObjectKey, object_key, phrase_key};
use crate::check::transitions::TransitionModel;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most.
const MAX_TRIES: usize = 8;

/// Whether unit `u`, of a motion that mostly moves things, takes `x` (key
/// `key`, label `l`) and puts it into another vessel: an output of another
/// label than `x`'s place holds `l`, and no output is of label `l`.
fn puts_in(
    u: &ListedUnit,
    x: &ObjectSpec,
    key: &ObjectKey,
    l: &str,
    model: &TransitionModel,
) -> bool {
    let place = x.container.as_deref().map(phrase_key);
    model.mostly_moves(&motion_of(u))
        && u.input_nodes.iter().any(|i| &object_key(i) == key)
        && !u.output_nodes.iter().any(|o| phrase_key(&o.label) == l)
        && u.output_nodes.iter().any(|o| {
            Some(phrase_key(&o.label)) != place && o.ingredients.iter().any(|g| phrase_key(g) == l)
        })
}

/// The first (unit, input) that takes again an object used up before.
fn taken_again(
    t: &TreeFile,
    from: usize,
    model: &TransitionModel,
) -> Option<(usize, usize, usize)> {
    for k in from..t.units.len() {
        let u = &t.units[k];
        for (xi, x) in u.input_nodes.iter().enumerate() {
            let key = object_key(x);
            let l = phrase_key(&x.label);
            if !x.ingredients.is_empty() || u.output_nodes.iter().any(|o| phrase_key(&o.label) == l)
            {
                continue;
            }
            let made = t.units[..k]
                .iter()
                .any(|v| v.output_nodes.iter().any(|o| object_key(o) == key));
            if made {
                continue;
            }
            if let Some(j) = (0..k).find(|&j| puts_in(&t.units[j], x, &key, &l, model)) {
                return Some((k, xi, j));
            }
        }
    }
    None
}

/// Drops each such input; each only when the tree checked after has no
/// more faults, stays executable when it was, and keeps its goal. Each is
/// a fix in `fixes`; `c` is kept current.
pub fn take_once(t: &mut TreeFile, c: &mut TreeCheck, rc: RepairContext, fixes: &mut Vec<Fix>) {
    let mut from = 0;
    for _ in 0..MAX_TRIES {
        let Some((k, xi, j)) = taken_again(t, from, rc.cx.model) else {
            return;
        };
        let mut next = t.clone();
        let x = next.units[k].input_nodes.remove(xi);
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            from = k + 1;
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!("no longer takes {}", describe(&x)),
            reason: format!(
                "unit {} ({}) takes {}, which unit {} ({}) already put in",
                k + 1,
                t.units[k].motion_node,
                describe(&x),
                j + 1,
                t.units[j].motion_node,
            ),
        });
        *t = next;
        *c = d;
        from = k;
    }
}
