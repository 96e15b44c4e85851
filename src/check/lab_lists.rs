//! The lab's three hand-built transition lists (`motion_transitions.json`,
//! `physical_state_transitions.json`, `location_transitions.json`), taken as
//! knowledge beside the model learned from the FOON: a step one of them
//! lists (two consecutive items of a sequence) is a change the lab knows,
//! so the checker does not call it implausible.

use crate::check::spelling::phrase_key;
use crate::check::transitions::LabLists;
use rustc_hash::FxHashSet;

/// The steps of the lab's lists, words keyed as the model keys them.
#[derive(Clone, Debug, Default)]
pub struct LabSteps {
    /// (motion, next motion).
    pub motions: FxHashSet<(String, String)>,
    /// (state left, state taken).
    pub states: FxHashSet<(String, String)>,
    /// (container before, container after).
    pub places: FxHashSet<(String, String)>,
    /// Every motion the motion list names.
    pub motion_names: FxHashSet<String>,
}

fn steps(seqs: &[Vec<String>], key: impl Fn(&str) -> String) -> FxHashSet<(String, String)> {
    let mut out = FxHashSet::default();
    for s in seqs {
        for w in s.windows(2) {
            out.insert((key(&w[0]), key(&w[1])));
        }
    }
    out
}

impl LabSteps {
    /// The steps of `lists`.
    pub fn of(lists: &LabLists) -> LabSteps {
        // Motions are keyed as the checker keys a unit's motion (normalised
        // only); states and containers as objects' words.
        let motion = |m: &str| crate::util::intern::normalize(m).into_owned();
        LabSteps {
            motions: steps(&lists.motion, motion),
            states: steps(&lists.state, phrase_key),
            places: steps(&lists.location, phrase_key),
            motion_names: lists.motion.iter().flatten().map(|m| motion(m)).collect(),
        }
    }

    /// Whether a list has the step (a, b).
    pub fn has(set: &FxHashSet<(String, String)>, a: &str, b: &str) -> bool {
        // Few lookups per unit; the pair is built for the lookup.
        set.contains(&(a.to_string(), b.to_string()))
    }
}
