//! Which FOON a tree or a recipe is judged against: the labels it names
//! that the FOON has no object of. A check against the embedded example
//! (three dishes) of a tree about beets says little, and the commands say
//! so ([`crate::emit::reference`]).

use crate::check::reference::Reference;
use crate::check::spelling::phrase_key;
use crate::load::{Dataset, TreeFile};
use rustc_hash::FxHashSet;

impl Dataset {
    /// The labels among `labels` the FOON has no object of (up to
    /// spelling), each once, in order; and how many distinct ones there were.
    pub fn reference<'a>(
        &self,
        example: bool,
        labels: impl IntoIterator<Item = &'a str>,
    ) -> Reference {
        let f = &self.problem.foon;
        let known: FxHashSet<String> = f
            .objects()
            .iter()
            .map(|o| phrase_key(f.names.resolve(o.label())))
            .collect();
        let mut seen = FxHashSet::default();
        let mut unknown = Vec::new();
        for l in labels {
            let k = phrase_key(l);
            if k.is_empty() || !seen.insert(k.clone()) {
                continue;
            }
            if !known.contains(&k) {
                unknown.push(l.trim().to_string());
            }
        }
        Reference {
            foon: self.name.clone(),
            example,
            labels: seen.len(),
            unknown,
        }
    }
}

/// Every label a tree's units name, inputs and outputs, in order.
pub fn tree_labels(t: &TreeFile) -> impl Iterator<Item = &str> {
    t.units.iter().flat_map(|u| {
        u.input_nodes
            .iter()
            .chain(&u.output_nodes)
            .map(|o| o.label.as_str())
    })
}
