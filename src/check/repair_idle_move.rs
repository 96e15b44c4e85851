//! A move that moves nothing: the smoothie's pick-and-place takes the
//! sliced banana on the cutting board and a `container`, and gives the
//! banana where it was and the board holding it; the container vanishes
//! (the judges of `4e7ae6e`, case 21: "a pick-and-place that moves
//! nothing"). It only says what the cut left: the cut that put the banana
//! on the board gives the board holding it, as the FOON writes a vessel
//! with its contents, and the move goes.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The vessel unit `k` only restates, and the earlier unit that made what
/// it holds: each output of `k` is one of its inputs as it came, or a
/// vessel in nothing that `k` does not take, holding exactly the labels of
/// the foods `k` gives back in it; and the latest earlier unit that gives
/// those foods so takes that vessel empty and gives none of its label.
fn restated(t: &TreeFile, k: usize) -> Option<(ObjectSpec, usize)> {
    let u = &t.units[k];
    let passes = |o: &ObjectSpec| {
        let key = object_key(o);
        u.input_nodes.iter().any(|i| object_key(i) == key)
    };
    let mut vessels = u.output_nodes.iter().filter(|o| !passes(o));
    let (Some(v), None) = (vessels.next(), vessels.next()) else {
        return None;
    };
    let place = phrase_key(&v.label);
    if v.container.is_some() || u.input_nodes.iter().any(|i| phrase_key(&i.label) == place) {
        return None;
    }
    let foods: Vec<&ObjectSpec> = u
        .output_nodes
        .iter()
        .filter(|o| passes(o) && o.container.as_deref().map(phrase_key).as_deref() == Some(&place))
        .collect();
    let mut held: Vec<String> = v.ingredients.iter().map(|g| phrase_key(g)).collect();
    let mut labels: Vec<String> = foods.iter().map(|f| phrase_key(&f.label)).collect();
    held.sort();
    labels.sort();
    if foods.is_empty() || held != labels {
        return None;
    }
    let keys: Vec<_> = foods.iter().map(|f| object_key(f)).collect();
    let j = (0..k).rev().find(|&j| {
        t.units[j]
            .output_nodes
            .iter()
            .any(|o| keys.contains(&object_key(o)))
    })?;
    let maker = &t.units[j];
    let gives_all = keys
        .iter()
        .all(|key| maker.output_nodes.iter().any(|o| &object_key(o) == key));
    let takes_empty = maker.input_nodes.iter().any(|i| {
        phrase_key(&i.label) == place && i.container.is_none() && i.ingredients.is_empty()
    });
    let gives_vessel = maker
        .output_nodes
        .iter()
        .any(|o| phrase_key(&o.label) == place);
    (gives_all && takes_empty && !gives_vessel).then(|| (v.clone(), j))
}

/// Folds each such move into the unit that made what it restates; each
/// only when the tree checked after has no more faults, stays executable
/// when it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept
/// current.
pub fn fold_idle_moves(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut k = t.units.len();
    while k > 0 {
        k -= 1;
        // The last unit is the dish; it is never folded away.
        if k + 1 == t.units.len() {
            continue;
        }
        let Some((v, j)) = restated(t, k) else {
            continue;
        };
        let mut after = t.clone();
        after.units[j].output_nodes.insert(0, v.clone());
        remove_unit(&mut after, k);
        let check_after = check(&after, rc.cx);
        if !check_after.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Flow,
            fix: format!(
                "unit {} ({}) gives {}, and unit {} goes",
                j + 1,
                t.units[j].motion_node,
                describe(&v),
                k + 1
            ),
            reason: format!(
                "unit {} ({}) moves nothing: it gives back what it took where it was, and only writes {}",
                k + 1,
                t.units[k].motion_node,
                describe(&v)
            ),
        });
        *t = after;
        *c = check_after;
    }
}
