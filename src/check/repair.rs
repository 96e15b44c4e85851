//! Repairing a tree written elsewhere, one fault at a time, with the
//! smallest fix drawn from the tree itself or from the FOON:
//!
//! * an input that differs from an earlier output only in spelling is
//!   written as that output;
//! * an input only a later unit makes: that unit moves before it;
//! * a repeated unit, or one whose outputs nothing needs, is dropped;
//! * an ingredient that appears from no input gets its input (the object of
//!   that label the tree already has, else a plain one at hand);
//! * an ingredient that vanishes is kept in the output (and in the later
//!   units that take it);
//! * an input neither the kitchen has nor an earlier unit makes (with a
//!   kitchen): the FOON's optimal sub-tree that makes it, found by the
//!   exact search with the kitchen and the tree's objects available;
//! * a motion nobody knows, written like a known one (`cutting`), is
//!   written as that one.
//!
//! After each fix the tree is checked again; a fault no fix removes is left
//! and stays in the re-check.

use crate::check::describe::describe;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{Context, Detail, FaultKind, TreeCheck, check};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::graph::Foon;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::search::exact::{cost::UnitCount, optimal};
use crate::search::reachability::Reachability;
use rustc_hash::FxHashSet;

/// The most fixes one repair makes: each is followed by a check of the
/// whole tree, so this bounds the time a huge tree takes; what is left is
/// in the re-check.
pub const MAX_FIXES: usize = 1000;

/// One fix made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fix {
    /// The unit fixed (its index in the tree as it was then).
    pub unit: usize,
    /// The line the unit was read from (0 for a unit the repair added).
    pub line: usize,
    /// The kind of fault fixed.
    pub kind: FaultKind,
    /// What was done.
    pub fix: String,
    /// Why: the fault.
    pub reason: String,
}

/// A repaired tree.
#[derive(Clone, Debug)]
pub struct Repair {
    /// The check of the tree as read.
    pub before: TreeCheck,
    /// The repaired tree (lines: where each unit was read, 0 if added).
    pub tree: TreeFile,
    /// Its check.
    pub check: TreeCheck,
    /// Every fix, in the order made.
    pub fixes: Vec<Fix>,
}

/// The FOON the repairs draw from, with the checker's context.
#[derive(Clone, Copy, Debug)]
pub struct RepairContext<'a> {
    /// The checker's context (model, lists, kitchen, goal).
    pub cx: Context<'a>,
    /// The FOON the sub-trees come from.
    pub foon: &'a Foon,
    /// The motions the FOON and the motion list know, for renaming.
    pub known_motions: &'a [String],
}

/// Repairs `t`.
pub fn repair(t: &TreeFile, rc: RepairContext) -> Repair {
    let before = check(t, rc.cx);
    let mut fixes = Vec::new();
    for (k, defects) in t.defects.iter().enumerate() {
        for d in defects {
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Form,
                fix: "written without it".to_string(),
                reason: d.clone(),
            });
        }
    }
    let mut tree = TreeFile {
        defects: vec![Vec::new(); t.units.len()],
        ..t.clone()
    };
    // A fault is tried at most this often (a fix may bring it back in
    // another place, under the same words), and the rounds are bounded.
    const TRIES: u32 = 3;
    let mut tried: rustc_hash::FxHashMap<String, u32> = Default::default();
    let rounds = (4 * t.units.len() + 16).min(MAX_FIXES);
    let mut c = check(&tree, rc.cx);
    for _ in 0..rounds {
        let mut fixed = false;
        // Fixes that join the tree up come first; drops last, since a unit
        // nothing needs may be needed once its outputs are matched.
        let mut order: Vec<&crate::check::tree::Fault> = c.faults.iter().collect();
        order.sort_by_key(|f| (priority(&f.detail), f.unit));
        for f in order {
            let n = tried.entry(f.message.clone()).or_default();
            if *n >= TRIES {
                continue;
            }
            *n += 1;
            let line = tree.lines.get(f.unit).copied().unwrap_or(0);
            if let Some(fix) = apply(&mut tree, f.unit, &f.detail, rc) {
                fixes.push(Fix {
                    unit: f.unit,
                    line,
                    kind: f.kind,
                    fix,
                    reason: f.message.clone(),
                });
                fixed = true;
                break;
            }
        }
        if !fixed {
            break;
        }
        c = check(&tree, rc.cx);
    }
    Repair {
        before,
        tree,
        check: c,
        fixes,
    }
}

/// The order fixes are tried in.
fn priority(d: &Detail) -> u8 {
    match d {
        Detail::Spelling { .. } => 0,
        Detail::Later { .. } => 1,
        Detail::Malformed(_) | Detail::UnknownMotion(_) => 2,
        Detail::Vanishes { .. } => 3,
        Detail::Appears { .. } => 4,
        Detail::Missing { .. } => 5,
        Detail::Repeat(_) => 6,
        Detail::Unneeded => 7,
        _ => 8,
    }
}

/// Applies the fix for one fault, if there is one; says what it did.
fn apply(t: &mut TreeFile, k: usize, d: &Detail, rc: RepairContext) -> Option<String> {
    match d {
        Detail::Spelling {
            input,
            earlier,
            output,
        } => {
            let slot = t.units[k].input_nodes.get_mut(*input)?;
            let was = describe(slot);
            *slot = output.clone();
            Some(format!(
                "wrote the input {was} as unit {}'s output {}",
                earlier + 1,
                describe(output)
            ))
        }
        Detail::Later { maker, .. } if *maker > k => {
            let m = *maker;
            // Only when the later unit needs nothing the units in between
            // make: otherwise they wait on each other, and no order helps.
            let between: FxHashSet<_> = t.units[k..m]
                .iter()
                .flat_map(|u| u.output_nodes.iter().map(object_key))
                .collect();
            if t.units[m]
                .input_nodes
                .iter()
                .any(|i| between.contains(&object_key(i)))
            {
                return None;
            }
            move_unit(t, m, k);
            Some(format!("moved unit {} before unit {}", m + 1, k + 1))
        }
        Detail::Later { maker, input } if *maker == k => {
            // The unit makes the object and lists it among its inputs too:
            // the input is the spurious copy (dropping it needs nothing
            // new, where dropping the output would put a product on the
            // shopping list).
            let key = object_key(input);
            let ins = &mut t.units[k].input_nodes;
            let n = ins.len();
            ins.retain(|o| object_key(o) != key);
            (ins.len() < n && !ins.is_empty()).then(|| {
                format!(
                    "dropped from its inputs {}, which it makes itself",
                    describe(input)
                )
            })
        }
        Detail::Malformed(o) => {
            let key = object_key(o);
            let tidy = tidied(o);
            for u in &mut t.units {
                for x in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
                    if object_key(x) == key {
                        *x = tidy.clone();
                    }
                }
            }
            Some(format!(
                "wrote {} as {} throughout",
                describe(o),
                describe(&tidy)
            ))
        }
        Detail::Repeat(_) | Detail::Unneeded => {
            let motion = t.units[k].motion_node.clone();
            remove_unit(t, k);
            Some(format!("dropped unit {} ({motion})", k + 1))
        }
        Detail::Appears { ingredient, .. } => {
            let o = existing_object(t, k, ingredient).unwrap_or_else(|| ObjectSpec {
                label: ingredient.clone(),
                ..ObjectSpec::default()
            });
            let d = describe(&o);
            t.units[k].input_nodes.push(o);
            Some(format!("added the input {d}"))
        }
        Detail::Vanishes { ingredient, input } => {
            let label = phrase_key(&t.units[k].input_nodes.get(*input)?.label);
            let outs = &t.units[k].output_nodes;
            let j = outs
                .iter()
                .position(|o| phrase_key(&o.label) == label)
                .or_else(|| outs.iter().position(|o| !o.ingredients.is_empty()))?;
            let old = outs[j].clone();
            let mut new = old.clone();
            new.ingredients.push(ingredient.clone());
            t.units[k].output_nodes[j] = new.clone();
            let key = object_key(&old);
            for u in &mut t.units[k + 1..] {
                for i in &mut u.input_nodes {
                    if object_key(i) == key {
                        *i = new.clone();
                    }
                }
            }
            Some(format!(
                "kept {ingredient} in the output {}, and in the later units that take it",
                describe(&new)
            ))
        }
        Detail::Missing { input } => {
            let units = foon_subtree(t, k, input, rc)?;
            let n = units.len();
            for (j, u) in units.into_iter().enumerate() {
                t.units.insert(k + j, u);
                t.lines.insert(k + j, 0);
                t.defects.insert(k + j, Vec::new());
            }
            Some(format!(
                "inserted before it the FOON's optimal sub-tree for {} ({})",
                describe(input),
                crate::util::words::count(n, "unit")
            ))
        }
        Detail::UnknownMotion(m) => {
            let known = nearest_motion(m, rc.known_motions)?;
            t.units[k].motion_node = known.clone();
            Some(format!("wrote the motion `{m}` as `{known}`"))
        }
        _ => None,
    }
}

/// An object without itself as container or ingredient, each word once.
fn tidied(o: &ObjectSpec) -> ObjectSpec {
    let label = phrase_key(&o.label);
    let once = |v: &[String], drop_label: bool| -> Vec<String> {
        let mut seen = FxHashSet::default();
        v.iter()
            .filter(|w| !(drop_label && phrase_key(w) == label) && seen.insert(phrase_key(w)))
            .cloned()
            .collect()
    };
    ObjectSpec {
        label: o.label.clone(),
        states: once(&o.states, false),
        ingredients: once(&o.ingredients, true),
        container: o.container.clone().filter(|c| phrase_key(c) != label),
    }
}

fn move_unit(t: &mut TreeFile, from: usize, to: usize) {
    let u = t.units.remove(from);
    let l = t.lines.remove(from);
    let d = t.defects.remove(from);
    t.units.insert(to, u);
    t.lines.insert(to, l);
    t.defects.insert(to, d);
}

fn remove_unit(t: &mut TreeFile, k: usize) {
    t.units.remove(k);
    t.lines.remove(k);
    t.defects.remove(k);
}

/// The object of label `ingredient` the tree has before unit `k`: the
/// latest output of that label, else the latest input.
fn existing_object(t: &TreeFile, k: usize, ingredient: &str) -> Option<ObjectSpec> {
    let key = phrase_key(ingredient);
    let of = |v: &[ObjectSpec]| {
        v.iter()
            .rev()
            .find(|o| phrase_key(&o.label) == key)
            .cloned()
    };
    t.units[..k]
        .iter()
        .rev()
        .find_map(|u| of(&u.output_nodes))
        .or_else(|| t.units[..k].iter().rev().find_map(|u| of(&u.input_nodes)))
}

/// The FOON's optimal sub-tree for `input`, from the kitchen and what the
/// tree's units before `k` make, as units to insert.
fn foon_subtree(
    t: &TreeFile,
    k: usize,
    input: &ObjectSpec,
    rc: RepairContext,
) -> Option<Vec<ListedUnit>> {
    let f = rc.foon;
    let mut have: Vec<ObjectSpec> = rc.cx.kitchen.map(<[_]>::to_vec).unwrap_or_default();
    for u in &t.units[..k] {
        have.extend(u.output_nodes.iter().cloned());
    }
    let p = Problem::new(f.clone(), &have, rc.cx.utensils, rc.cx.motions);
    let key = object_key(input);
    let goal = f.find_spec(input).or_else(|| {
        (0..f.objects().len() as u32)
            .map(ObjId)
            .find(|&o| object_key(&f.object(o).to_spec(&f.names)) == key)
    })?;
    let reach = Reachability::compute(&p);
    let o = optimal::solve(&p, &reach, goal, &UnitCount)?;
    if o.tree.units.is_empty() {
        return None;
    }
    let spec = |x: &ObjId| f.object(*x).to_spec(&f.names);
    Some(
        o.order()
            .into_iter()
            .map(|u| ListedUnit {
                input_nodes: f.inputs(u).iter().map(spec).collect(),
                motion_node: f.motion_written(u).into_owned(),
                output_nodes: f.outputs(u).iter().map(spec).collect(),
            })
            .collect(),
    )
}

/// Letters only: `pick-and-place` and `pick and place` are one motion.
fn compact(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric())
        .collect::<String>()
        .to_lowercase()
}

/// A known motion written like `m`: the same letters, or `m` as the
/// `-ing` form of it (`cutting` → `cut`, `slicing` → `slice`).
fn nearest_motion(m: &str, known: &[String]) -> Option<String> {
    let c = compact(m);
    let stems: Vec<String> = match c.strip_suffix("ing") {
        Some(stem) if stem.len() > 1 => {
            let mut v = vec![stem.to_string(), format!("{stem}e")];
            let b = stem.as_bytes();
            if b.len() > 2 && b[b.len() - 1] == b[b.len() - 2] {
                v.push(stem[..stem.len() - 1].to_string());
            }
            v
        }
        _ => Vec::new(),
    };
    known
        .iter()
        .find(|k| compact(k) == c)
        .or_else(|| known.iter().find(|k| stems.contains(&compact(k))))
        .cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_are_matched_by_letters_and_their_ing_form() {
        let known: Vec<String> = ["cut", "slice", "pick-and-place"]
            .map(String::from)
            .to_vec();
        assert_eq!(nearest_motion("cutting", &known).as_deref(), Some("cut"));
        assert_eq!(nearest_motion("slicing", &known).as_deref(), Some("slice"));
        assert_eq!(
            nearest_motion("pick and place", &known).as_deref(),
            Some("pick-and-place")
        );
        assert_eq!(nearest_motion("zap", &known), None);
    }
}
