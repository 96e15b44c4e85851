//! `foon stats`: what a FOON holds. Counts of units, objects, motions and
//! states, and the most frequent of each, where
//!
//! * an object's frequency is the number of units it appears in (as input or
//!   output, once per unit);
//! * a motion's is the number of units performing it;
//! * a state's is the number of object nodes carrying it;
//! * producers of an object are its candidate units ([`Foon::producers`]);
//!   consumers are the units that list it as an input.
//!
//! Ties go to the earlier object, motion or state (order of first appearance).

use crate::model::graph::Foon;
use crate::util::intern::Sym;
use serde::Serialize;

/// What `foon stats` reports: the counts, then the most frequent objects,
/// motions and states (the top N of each ranking, most first).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Stats {
    /// The level of detail the FOON was read at: 1, 2 or 3.
    pub level: u8,
    /// Units as written, duplicates included.
    pub units_read: usize,
    /// Units after duplicates are dropped.
    pub units: usize,
    /// Units dropped as repeats of an earlier unit.
    pub duplicates: usize,
    /// Distinct object nodes.
    pub objects: usize,
    /// Distinct labels among the object nodes.
    pub labels: usize,
    /// Distinct motion names among the units.
    pub motions: usize,
    /// Distinct state words carried by the object nodes.
    pub states: usize,
    /// Objects by the number of units they appear in (as input or output, once
    /// per unit).
    pub top_objects: Vec<Count>,
    /// Motions by the number of units performing them.
    pub top_motions: Vec<Count>,
    /// States by the number of object nodes carrying them.
    pub top_states: Vec<Count>,
    /// Objects by their number of candidate units.
    pub most_producers: Vec<Count>,
    /// Objects by the number of units listing them as an input.
    pub most_consumers: Vec<Count>,
}

/// One entry of a ranking: what is counted and how often it occurs.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Count {
    /// The object described on one line (`onion (chopped)`), or the motion or
    /// state word.
    pub name: String,
    /// Its frequency in the ranking's terms: units, or object nodes for states.
    pub count: usize,
}

/// The memory [`stats`] takes, in bytes, at most: per object two counts, a
/// mark and a ranking entry (28 bytes, and a second ranking), per symbol
/// two counts, a flag and a list entry (37); with a fifth more.
pub fn bytes_for(f: &Foon) -> u64 {
    let (objects, names) = (f.objects().len() as u64, f.names.len() as u64);
    (36 * objects + 40 * names) * 6 / 5
}

/// The first `top` of `v` sorted by `key`. The keys are distinct (ties by
/// id), so the `top` smallest, found in linear time and then sorted, are
/// the first `top` of the whole list sorted: at 200k units a full sort was
/// most of `stats`.
fn first_sorted<T, K: Ord>(mut v: Vec<T>, top: usize, key: impl Fn(&T) -> K + Copy) -> Vec<T> {
    if top < v.len() {
        v.select_nth_unstable_by_key(top, key);
        v.truncate(top);
    }
    v.sort_unstable_by_key(key);
    v
}

/// Counts and rankings of `f`, keeping the `top` most frequent of each ranking;
/// ties go to what appeared first.
pub fn stats(f: &Foon, top: usize) -> Stats {
    let n_obj = f.objects().len();
    let mut uses = vec![0usize; n_obj];
    let mut consumers = vec![0usize; n_obj];
    let mut seen = vec![u32::MAX; n_obj];
    for u in f.unit_ids() {
        for &o in f.inputs(u) {
            if seen[o.index()] != u.0 {
                consumers[o.index()] += 1;
                uses[o.index()] += 1;
                seen[o.index()] = u.0;
            }
        }
        for &o in f.outputs(u) {
            if seen[o.index()] != u.0 {
                uses[o.index()] += 1;
                seen[o.index()] = u.0;
            }
        }
    }
    // Symbols are numbered in order of first appearance, so ordering ties by
    // symbol is ordering them by first appearance.
    let mut motions: Vec<(Sym, usize)> = Vec::new();
    let mut motion_count = vec![0usize; f.names.len()];
    for unit in f.units() {
        if motion_count[unit.motion.index()] == 0 {
            motions.push((unit.motion, 0));
        }
        motion_count[unit.motion.index()] += 1;
    }
    for m in &mut motions {
        m.1 = motion_count[m.0.index()];
    }
    let mut state_count = vec![0usize; f.names.len()];
    let mut states: Vec<Sym> = Vec::new();
    let mut label_seen = vec![false; f.names.len()];
    let mut labels = 0;
    for o in f.objects() {
        for &s in o.states() {
            if state_count[s.index()] == 0 {
                states.push(s);
            }
            state_count[s.index()] += 1;
        }
        if !std::mem::replace(&mut label_seen[o.label().index()], true) {
            labels += 1;
        }
    }
    let objects_by = |counts: &[usize]| -> Vec<Count> {
        let ids: Vec<usize> = (0..n_obj).filter(|&i| counts[i] > 0).collect();
        first_sorted(ids, top, |&i| (std::cmp::Reverse(counts[i]), i))
            .into_iter()
            .map(|i| Count {
                name: f.describe(crate::ObjId(i as u32)),
                count: counts[i],
            })
            .collect()
    };
    let producers: Vec<usize> = (0..n_obj)
        .map(|i| f.producers(crate::ObjId(i as u32)).len())
        .collect();
    let named = |v: Vec<(Sym, usize)>| -> Vec<Count> {
        first_sorted(v, top, |&(s, c)| (std::cmp::Reverse(c), s))
            .into_iter()
            .map(|(s, count)| Count {
                name: f.names.resolve(s).to_string(),
                count,
            })
            .collect()
    };
    Stats {
        level: f.level().number(),
        units_read: f.units_read(),
        units: f.units().len(),
        duplicates: f.duplicates().len(),
        objects: n_obj,
        labels,
        motions: motions.len(),
        states: states.len(),
        top_objects: objects_by(&uses),
        top_motions: named(motions),
        top_states: named(
            states
                .iter()
                .map(|&s| (s, state_count[s.index()]))
                .collect(),
        ),
        most_producers: objects_by(&producers),
        most_consumers: objects_by(&consumers),
    }
}
