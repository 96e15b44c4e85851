//! A food blended into a product is not put in again: a tree that blends
//! the sliced banana in its bowl into a creamy `mixedfood`, pours that into
//! the blender, and at the last pulse takes the sliced banana from the bowl
//! again, adding `banana` to the blender beside the `mixedfood` made of
//! it, puts the banana in twice (the judges of `a895b4f`, case 15: "the
//! sliced banana, already mashed in unit 4, … into the blender again").
//! The later unit no longer takes the food, and the vessel it gives holds
//! no more of it than the vessel it took.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The first (unit, input, blend) where unit `k` takes again the very
/// object an earlier unit of a motion that makes products took and gave
/// no object of its label back (it made a new one of it), and unit `k`
/// gives no object of that label either.
fn taken_again(t: &TreeFile, rc: RepairContext) -> Option<(usize, usize, usize)> {
    for (k, u) in t.units.iter().enumerate() {
        for (xi, x) in u.input_nodes.iter().enumerate() {
            let (key, l) = (object_key(x), phrase_key(&x.label));
            let of_label = |v: &[ObjectSpec]| v.iter().any(|o| phrase_key(&o.label) == l);
            if !x.ingredients.is_empty() || of_label(&u.output_nodes) {
                continue;
            }
            let j = (0..k).find(|&j| {
                let v = &t.units[j];
                let labels: Vec<String> =
                    v.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
                rc.cx.model.makes_products(&motion_of(v))
                    && v.input_nodes.iter().any(|i| object_key(i) == key)
                    && !of_label(&v.output_nodes)
                    && v.output_nodes
                        .iter()
                        .any(|o| !labels.contains(&phrase_key(&o.label)))
            });
            if let Some(j) = j {
                return Some((k, xi, j));
            }
        }
    }
    None
}

/// `v` without `food` among what it holds.
fn without(v: &ObjectSpec, food: &str) -> ObjectSpec {
    let mut w = v.clone();
    w.ingredients.retain(|g| phrase_key(g) != food);
    w
}

/// Takes each such food out of the later unit; each only when the tree
/// checked after has no more faults, stays executable when it was, and
/// keeps its goal (the goal written without the food, when it is the
/// vessel). Each is a fix in `fixes`; `c` is kept current; `renamed`
/// records a goal so rewritten.
pub fn blend_once(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let Some((k, xi, j)) = taken_again(t, rc) else {
        return;
    };
    let mut after = t.clone();
    let x = after.units[k].input_nodes.remove(xi);
    let l = phrase_key(&x.label);
    let held: Vec<String> = after.units[k]
        .input_nodes
        .iter()
        .filter(|i| i.ingredients.iter().any(|g| phrase_key(g) == l))
        .map(|i| phrase_key(&i.label))
        .collect();
    for o in after.units[k].output_nodes.iter_mut() {
        if !held.contains(&phrase_key(&o.label)) {
            *o = without(o, &l);
        }
    }
    let d = check(&after, rc.cx);
    let goal_kept = |a: &ObjectSpec, b: &ObjectSpec| {
        object_key(a) == object_key(b) || object_key(&without(a, &l)) == object_key(b)
    };
    if !d.no_worse_than(c, goal_kept) {
        return;
    }
    fixes.push(Fix {
        unit: k,
        line: t.lines.get(k).copied().unwrap_or(0),
        kind: FaultKind::Conservation,
        fix: format!(
            "no longer takes {} nor puts {} into what it gives",
            describe(&x),
            x.label
        ),
        reason: format!(
            "unit {} ({}) takes {}, which unit {} ({}) already made into its product",
            k + 1,
            t.units[k].motion_node,
            describe(&x),
            j + 1,
            t.units[j].motion_node
        ),
    });
    if let (Some(a), Some(b)) = (&c.goal, &d.goal)
        && object_key(a) != object_key(b)
    {
        renamed.push((a.clone(), b.clone()));
    }
    *t = after;
    *c = d;
}
