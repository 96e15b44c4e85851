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
use crate::check::repair::{Fix, RepairContext, remove_unit};
use crate::check::repair_drink::blends;
use crate::check::repair_noop::changes_nothing;
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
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
        if !blends(&motion_of(u), rc) || !changes_nothing(u) {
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
