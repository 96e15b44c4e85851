//! A blend that blends nothing before the blend that makes the drink: a
//! tree that blends the blender and gives it back as it took it, then adds
//! more (or nothing) and pulses the drink, tells a cook to blend twice,
//! the first time to no effect (the judges of `a895b4f`, cases 09 and 21:
//! "the blend still gives back the blender unchanged, and only the pulse
//! blends"). The idle blend is merged into the later one: it goes, and the
//! foods in the vessel it took that the later blend does not take and no
//! unit between gives again (the milk already in the blender) are taken by
//! the later blend, so that nothing it worked is lost.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit, remove_unit};
use crate::check::repair_drink::blends;
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// The later unit that blends the vessel unit `k` gives back: the first
/// unit after `k` of a blending motion that changes something and takes a
/// vessel of the same label as `k`'s vessel.
fn later_blend(t: &TreeFile, k: usize, vessel: &str, rc: RepairContext) -> Option<usize> {
    (k + 1..t.units.len()).find(|&m| {
        let v = &t.units[m];
        blends(&motion_of(v), rc)
            && !changes_nothing(v)
            && v.input_nodes
                .iter()
                .any(|i| phrase_key(&i.label) == vessel && !i.ingredients.is_empty())
    })
}

/// Merges each idle blend into the later blend, from the last; each only
/// when the tree checked after has no more faults, stays executable when
/// it was, and keeps its goal. Each is a fix in `fixes`; `c` is kept
/// current.
pub fn merge_idle_blends(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut k = t.units.len();
    while k > 0 {
        k -= 1;
        let u = &t.units[k];
        // A blend the FOON knows (a `drop`, which it does not, is the lab's
        // step, kept).
        if !rc.cx.model.makes_products(&motion_of(u)) || !changes_nothing(u) {
            continue;
        }
        let Some(vessel) = u
            .output_nodes
            .iter()
            .find(|o| !o.ingredients.is_empty())
            .map(|o| phrase_key(&o.label))
        else {
            continue;
        };
        let Some(m) = later_blend(t, k, &vessel, rc) else {
            continue;
        };
        // The foods in the vessel the idle blend took, which the later blend
        // does not take, and no unit between gives again in another form.
        let taken: Vec<ObjectSpec> = u
            .input_nodes
            .iter()
            .filter(|i| i.container.as_deref().map(phrase_key).as_deref() == Some(&vessel))
            .filter(|i| {
                let l = phrase_key(&i.label);
                let key = object_key(i);
                !t.units[m].input_nodes.iter().any(|j| object_key(j) == key)
                    && !t.units[k + 1..m].iter().any(|v| {
                        v.output_nodes
                            .iter()
                            .any(|o| phrase_key(&o.label) == l && object_key(o) != key)
                    })
            })
            .cloned()
            .collect();
        let mut after = t.clone();
        after.units[m].input_nodes.extend(taken.iter().cloned());
        remove_unit(&mut after, k);
        let d = check(&after, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        let also = if taken.is_empty() {
            String::new()
        } else {
            format!(
                ", and it takes {} the idle blend took",
                taken.iter().map(describe).collect::<Vec<_>>().join(", ")
            )
        };
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "merged unit {} ({}) into unit {} ({}), which blends the {vessel}{also}",
                k + 1,
                u.motion_node,
                m + 1,
                t.units[m].motion_node
            ),
            reason: format!(
                "unit {} ({}) gives back the {vessel} as it took it, and unit {} ({}) blends it later: a blend that blends nothing",
                k + 1,
                u.motion_node,
                m + 1,
                t.units[m].motion_node
            ),
        });
        *t = after;
        *c = d;
    }
}

/// Whether unit `k`, of a blending motion, only moves: it makes no new
/// object (every output's label is an input's), gives one vessel holding
/// what the vessels of its label held plus foods it takes from elsewhere
/// (the milk from its bowl), and no object in that vessel.
fn only_moves(t: &TreeFile, k: usize, rc: RepairContext) -> Option<String> {
    let u = &t.units[k];
    // A blend the FOON knows (a `drop` or `siphon`, which it does not,
    // is the lab's step, kept).
    if !rc.cx.model.makes_products(&motion_of(u)) || changes_nothing(u) {
        return None;
    }
    let labels: Vec<String> = u.input_nodes.iter().map(|i| phrase_key(&i.label)).collect();
    if u.output_nodes
        .iter()
        .any(|o| !labels.contains(&phrase_key(&o.label)))
    {
        return None;
    }
    let [out] = &u.output_nodes[..] else {
        return None;
    };
    let vessel = phrase_key(&out.label);
    let moved: Vec<&ObjectSpec> = u
        .input_nodes
        .iter()
        .filter(|i| {
            i.ingredients.is_empty()
                && i.container.as_deref().map(phrase_key) != Some(vessel.clone())
        })
        .collect();
    let gained: Vec<String> = out
        .ingredients
        .iter()
        .map(|g| phrase_key(g))
        .filter(|g| {
            !u.input_nodes.iter().any(|i| {
                phrase_key(&i.label) == vessel
                    && i.ingredients.iter().any(|h| phrase_key(h) == *g)
                    && i.ingredients.len() > 1
            })
        })
        .collect();
    let all_moved =
        !moved.is_empty() && moved.iter().all(|x| gained.contains(&phrase_key(&x.label)));
    all_moved.then_some(vessel)
}

/// The motion the tree moves things into `vessel` with (its pour), else
/// the FOON's pick-and-place.
fn move_motion(t: &TreeFile, vessel: &str, rc: RepairContext) -> String {
    t.units
        .iter()
        .find(|u| {
            rc.cx.model.mostly_moves(&motion_of(u))
                && u.output_nodes
                    .iter()
                    .any(|o| phrase_key(&o.label) == vessel && !o.ingredients.is_empty())
        })
        .map_or_else(|| "pick-and-place".to_string(), |u| u.motion_node.clone())
}

/// Writes each blend that only moves foods into the vessel, before a later
/// blend of it, as the move it is: its blending is the later blend's.
/// Each only when the tree checked after has no more faults, stays
/// executable when it was, and keeps its goal; each is a fix in `fixes`;
/// `c` is kept current.
pub fn move_for_the_later_blend(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    for k in 0..t.units.len() {
        let Some(vessel) = only_moves(t, k, rc) else {
            continue;
        };
        let Some(m) = later_blend(t, k, &vessel, rc) else {
            continue;
        };
        let motion = move_motion(t, &vessel, rc);
        let u = &t.units[k];
        let was = u.motion_node.clone();
        // The foods it carried are in the vessel after the move.
        let into = u.output_nodes[0].clone();
        let moved: Vec<ObjectSpec> = u
            .input_nodes
            .iter()
            .filter(|i| {
                i.ingredients.is_empty()
                    && i.container.as_deref().map(phrase_key) != Some(vessel.clone())
            })
            .map(|i| ObjectSpec {
                container: Some(into.label.clone()),
                ..i.clone()
            })
            .collect();
        let mut after = t.clone();
        let mut outputs = u.output_nodes.clone();
        outputs.extend(moved);
        // The blend now takes the vessel the move filled and, blending
        // nothing, is merged into the later blend (below).
        after.units[k] = ListedUnit {
            input_nodes: vec![into.clone()],
            motion_node: was.clone(),
            output_nodes: vec![into.clone()],
        };
        insert_unit(
            &mut after,
            k,
            ListedUnit {
                input_nodes: u.input_nodes.clone(),
                motion_node: motion.clone(),
                output_nodes: outputs,
            },
        );
        let d = check(&after, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "inserted before unit {} ({was}) a `{motion}` of what it carries into the {vessel}; the {was}, left blending nothing, goes into unit {} ({}), which blends the {vessel} later",
                k + 1,
                m + 1,
                t.units[m].motion_node
            ),
            reason: format!(
                "unit {} ({was}) only carries foods into the {vessel}: it makes nothing, and unit {} blends the {vessel} after",
                k + 1,
                m + 1
            ),
        });
        *t = after;
        *c = d;
    }
}
