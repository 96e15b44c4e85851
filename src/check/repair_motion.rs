//! A motion nobody knows (`pulse`, `toss`), written as a known motion only
//! when the FOON's knowledge says which: the unit changes something, and
//!
//! 1. of the motions the FOON uses, those under which the transition model
//!    finds none of this unit's changes implausible (the motions whose
//!    learned effect is the unit's change);
//! 2. of those, the ones whose units in the FOON take the most of this
//!    unit's input labels (what the FOON does to a blender and a banana);
//! 3. when several remain, the nearest in meaning to the unknown word
//!    (GloVe cosine, [`crate::similar`]) among them; when the vectors do not
//!    know the word, none is chosen.
//!
//! Otherwise the motion stays as written, flagged: a name's likeness alone,
//! or the order of names, is no reason to change what the unit does. The
//! choice and its figures go into the fix's text, so a reader sees why.

use crate::check::spelling::phrase_key;
use crate::check::transitions::{Change, TransitionModel, same_label_input};
use crate::format::unit_list::ListedUnit;
use crate::model::graph::Foon;
use crate::model::object::ObjectSpec;
use crate::similar::{Similarity, WordVectors};
use rustc_hash::FxHashSet;
use std::sync::OnceLock;

/// The known motion chosen for an unknown one, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionChoice {
    /// The known motion.
    pub motion: String,
    /// How many of the unit's changes the model finds implausible under it.
    pub implausible: usize,
    /// How many of the unit's input labels the FOON's units of it take.
    pub labels: usize,
    /// How many distinct input labels the unit has.
    pub input_labels: usize,
    /// How many motions the FOON uses were weighed.
    pub weighed: usize,
    /// Its similarity in meaning to the unknown word (0 when the vectors
    /// know either word not).
    pub similarity: f32,
}

/// The embedded word vectors, read once, when an unknown motion is met.
fn similarity() -> &'static Similarity {
    static S: OnceLock<Similarity> = OnceLock::new();
    S.get_or_init(|| Similarity::new(WordVectors::embedded()))
}

/// An object's words as the transition model keys them.
fn keyed(o: &ObjectSpec) -> (String, Vec<String>, Vec<String>, String) {
    (
        phrase_key(&o.label),
        o.states.iter().map(|s| phrase_key(s)).collect(),
        o.ingredients.iter().map(|s| phrase_key(s)).collect(),
        o.container.as_deref().map(phrase_key).unwrap_or_default(),
    )
}

/// The changes a unit makes to its objects (each output against its input
/// of the same label).
fn changes(u: &ListedUnit) -> Vec<Change> {
    let ins: Vec<_> = u.input_nodes.iter().map(keyed).collect();
    u.output_nodes
        .iter()
        .filter_map(|o| {
            let out = keyed(o);
            let i = same_label_input(
                (&out.0, &out.1),
                ins.iter().map(|i| (i, i.0.as_str(), i.1.as_slice())),
            )?;
            Some(Change::between(
                &out.0,
                (&i.1, &i.2, &i.3),
                (&out.1, &out.2, &out.3),
            ))
        })
        .collect()
}

/// The (motion, input label) pairs of `f`'s units that take any of `labels`.
fn motion_labels(f: &Foon, labels: &FxHashSet<String>) -> FxHashSet<(String, String)> {
    let mut out = FxHashSet::default();
    for u in f.unit_ids() {
        for &o in f.inputs(u) {
            let l = phrase_key(f.names.resolve(f.object(o).label()));
            if labels.contains(&l) {
                out.insert((f.motion_name(u).to_string(), l));
            }
        }
    }
    out
}

/// The known motion for `unknown` in unit `u`: the FOON's motions (those
/// of `known` the model uses; all of `known` if it uses none) by fewest
/// implausible changes, then by most input labels the FOON's units of the
/// motion take, then by meaning. `None` when nothing is known.
pub fn nearest_by_meaning(
    u: &ListedUnit,
    unknown: &str,
    known: &[String],
    model: &TransitionModel,
    foon: &Foon,
) -> Option<MotionChoice> {
    let labels: FxHashSet<String> = u.input_nodes.iter().map(|o| phrase_key(&o.label)).collect();
    let taken = motion_labels(foon, &labels);
    let used: Vec<&String> = known
        .iter()
        .filter(|m| !m.ends_with('*') && model.knows_motion(m))
        .collect();
    let pool: Vec<&String> = if used.is_empty() {
        known.iter().collect()
    } else {
        used
    };
    let cs = changes(u);
    if !cs
        .iter()
        .any(|c| !c.taken.is_empty() || c.moved.is_some() || !c.gained.is_empty())
    {
        // A unit that changes nothing shows no effect to match.
        return None;
    }
    let sim = similarity();
    let word = sim.phrase(unknown);
    let mut best: Option<MotionChoice> = None;
    // Whether another motion ties with the best on every ground.
    let mut tied = false;
    for m in &pool {
        let implausible: usize = cs.iter().map(|c| model.judge(m, c).len()).sum();
        if implausible > 0 {
            continue;
        }
        let shared = labels
            .iter()
            .filter(|l| taken.contains(&(m.to_string(), l.to_string())))
            .count();
        let similarity = sim.score(&word, &sim.phrase(m));
        if let Some(b) = &best
            && shared == b.labels
            && similarity == b.similarity
        {
            tied = true;
        }
        let better = best
            .as_ref()
            .is_none_or(|b| shared > b.labels || (shared == b.labels && similarity > b.similarity));
        if better {
            tied = false;
            best = Some(MotionChoice {
                motion: m.to_string(),
                implausible,
                labels: shared,
                input_labels: labels.len(),
                weighed: pool.len(),
                similarity,
            });
        }
    }
    best.filter(|_| !tied)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(label: &str, states: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ..ObjectSpec::default()
        }
    }

    #[test]
    fn the_motion_that_makes_the_change_wins_then_the_nearest_in_meaning() {
        // The FOON: `chop` makes onions chopped, `slice` makes them sliced,
        // `pour` moves them.
        let foon = "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\n//\nO\tonion\nS\twhole\nO\tknife\nM\tslice\nO\tonion\nS\tsliced\n//\nO\tonion\nS\twhole\nM\tpour\nO\tonion\nS\twhole\nS\tin\t[bowl]\n//\n";
        let f = crate::format::read_foon_str(foon, "f.txt").unwrap();
        let model = TransitionModel::learn(&f);
        let known: Vec<String> = ["chop", "pour", "slice"].map(String::from).to_vec();
        let u = ListedUnit {
            input_nodes: vec![obj("onion", &["whole"]), obj("knife", &[])],
            motion_node: "dice".into(),
            output_nodes: vec![obj("onion", &["chopped"])],
        };
        // Only `chop` makes an onion chopped, whatever the word.
        let c = nearest_by_meaning(&u, "dice", &known, &model, &f).unwrap();
        assert_eq!((c.motion.as_str(), c.implausible), ("chop", 0));
        assert_eq!(c.weighed, 3);
        // A unit that changes nothing shows no effect: no motion is chosen,
        // however near in meaning.
        let same = ListedUnit {
            output_nodes: vec![obj("onion", &["whole"])],
            ..u.clone()
        };
        assert_eq!(nearest_by_meaning(&same, "cut", &known, &model, &f), None);
        // A change no motion of the FOON makes: none is chosen either.
        let odd = ListedUnit {
            output_nodes: vec![obj("onion", &["fried"])],
            ..u
        };
        assert_eq!(nearest_by_meaning(&odd, "zap", &known, &model, &f), None);
    }
}
