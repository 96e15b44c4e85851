//! Choosing a piece of a FOON to look at: a range of unit ids, or the units
//! within some steps of an object.

use crate::error::{Error, Result};
use crate::model::graph::{Foon, UnitId};
use rustc_hash::FxHashSet;

/// Units `A-B` (inclusive, as unit ids are printed in messages) or a single
/// unit `A`.
pub fn unit_range(f: &Foon, range: &str) -> Result<Vec<UnitId>> {
    let bad = || {
        Error::Usage(format!(
            "--unit-range `{range}`: expected START-END (unit ids, inclusive) or one unit id"
        ))
    };
    let (a, b) = match range.split_once('-') {
        Some((a, b)) => (a.trim(), b.trim()),
        None => (range.trim(), range.trim()),
    };
    let a: u32 = a.parse().map_err(|_| bad())?;
    let b: u32 = b.parse().map_err(|_| bad())?;
    let n = f.units().len() as u32;
    if a > b {
        return Err(Error::Usage(format!(
            "--unit-range {range}: the start, {a}, is after the end, {b}: expected START-END with START <= END"
        )));
    }
    if b >= n {
        return Err(Error::Usage(format!(
            "--unit-range {range}: the FOON has units 0-{}",
            n.saturating_sub(1)
        )));
    }
    Ok((a..=b).map(UnitId).collect())
}

/// The units within `radius` steps of any object labelled `label`: radius 1
/// is the units that use or make such an object, radius 2 adds the units
/// that use or make any object of those, and so on. In unit id order.
pub fn around(f: &Foon, label: &str, radius: u32) -> Result<Vec<UnitId>> {
    let q = crate::util::intern::normalize(label);
    let sym = f
        .names
        .get(&q)
        .filter(|&s| f.objects().iter().any(|o| o.label() == s))
        .ok_or_else(|| {
            let close = crate::model::goal::closest_labels_in(f, &q, 5);
            let mut m = format!("--around: no object of the FOON is labelled `{q}`");
            if !close.is_empty() {
                m.push_str(&format!("\nclosest labels: {}", close.join(", ")));
            }
            Error::Usage(m)
        })?;
    let mut objects: FxHashSet<u32> = (0..f.objects().len() as u32)
        .filter(|&o| f.objects()[o as usize].label() == sym)
        .collect();
    let mut taken = vec![false; f.units().len()];
    for _ in 0..radius {
        let mut reached = Vec::new();
        for u in f.unit_ids() {
            if taken[u.index()] {
                continue;
            }
            let touches = f
                .inputs(u)
                .iter()
                .chain(f.outputs(u))
                .any(|o| objects.contains(&o.0));
            if touches {
                taken[u.index()] = true;
                reached.push(u);
            }
        }
        if reached.is_empty() {
            break;
        }
        for u in reached {
            objects.extend(f.inputs(u).iter().chain(f.outputs(u)).map(|o| o.0));
        }
    }
    Ok(f.unit_ids().filter(|u| taken[u.index()]).collect())
}
