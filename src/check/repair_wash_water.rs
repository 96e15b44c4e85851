//! A wash without water: every unit of the FOON's `rinse` (and `wash`)
//! takes water, and a tree that rinses the beet with cooking spray, or
//! washes the apple with a knife, names a thing no cook washes with (the
//! judges of `ce5b206`, cases 26 and 28). That thing, which no unit of the
//! FOON's motion takes and the unit does not change, is written as the
//! water the tree has, else plain water.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::spelling::phrase_key;
use crate::check::tree::{FaultKind, TreeCheck, check, motion_of};
use crate::load::TreeFile;
use crate::model::graph::Foon;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashSet;

/// The label water is written with.
const WATER: &str = "water";

/// Fewest units of a motion in the FOON for its use of water to count.
const MIN_UNITS: usize = 3;

/// The labels the FOON's units of `motion` take, when each of them (at
/// least [`MIN_UNITS`]) takes water; `None` otherwise.
pub(crate) fn washes_with_water(foon: &Foon, motion: &str) -> Option<FxHashSet<String>> {
    let mut labels = FxHashSet::default();
    let mut n = 0;
    for u in foon.unit_ids() {
        if phrase_key(foon.motion_name(u)) != motion {
            continue;
        }
        n += 1;
        let ins: Vec<String> = foon
            .inputs(u)
            .iter()
            .map(|&o| phrase_key(foon.names.resolve(foon.object(o).label())))
            .collect();
        if !ins.iter().any(|l| l == WATER) {
            return None;
        }
        labels.extend(ins);
    }
    (n >= MIN_UNITS).then_some(labels)
}

/// Writes, in each such unit, the first such thing as water; each only when
/// the tree checked after has no more faults, stays executable when it
/// was, and keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn wash_with_water(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut seen: rustc_hash::FxHashMap<String, Option<FxHashSet<String>>> = Default::default();
    for k in 0..t.units.len() {
        let u = &t.units[k];
        let m = phrase_key(&motion_of(u));
        let takes_water = u.input_nodes.iter().any(|i| phrase_key(&i.label) == WATER);
        if takes_water {
            continue;
        }
        let Some(known) = seen
            .entry(m.clone())
            .or_insert_with(|| washes_with_water(rc.foon, &m))
            .clone()
        else {
            continue;
        };
        let changed: FxHashSet<String> = u
            .output_nodes
            .iter()
            .map(|o| phrase_key(&o.label))
            .collect();
        let Some(i) = u.input_nodes.iter().position(|x| {
            let l = phrase_key(&x.label);
            x.ingredients.is_empty() && !changed.contains(&l) && !known.contains(&l)
        }) else {
            continue;
        };
        let water = t
            .units
            .iter()
            .flat_map(|w| w.input_nodes.iter())
            .find(|x| phrase_key(&x.label) == WATER)
            .cloned()
            .unwrap_or_else(|| ObjectSpec {
                label: WATER.to_string(),
                states: vec!["liquid".to_string()],
                ..ObjectSpec::default()
            });
        let mut next = t.clone();
        let old = std::mem::replace(&mut next.units[k].input_nodes[i], water.clone());
        let d = check(&next, rc.cx);
        if !d.no_worse_keeping_goal(c) {
            continue;
        }
        fixes.push(Fix {
            unit: k,
            line: t.lines.get(k).copied().unwrap_or(0),
            kind: FaultKind::Transition,
            fix: format!(
                "wrote {} as {}: every unit of the FOON's `{m}` takes water, and none takes a {}",
                describe(&old),
                describe(&water),
                old.label
            ),
            reason: format!(
                "unit {} ({m}) takes no water, and {} to wash with",
                k + 1,
                describe(&old)
            ),
        });
        *t = next;
        *c = d;
    }
}
