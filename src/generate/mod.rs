//! Synthetic universal FOONs of any size, with the shape of the real one
//! (see [`shape::FoonStats`] and `docs/generate.md`): for benchmarks, for
//! tests at scale, and for hostile inputs that are still valid.
//!
//! The output is a function of the options alone: the generator draws from
//! its own random number generator, iterates only over vectors, and writes the units in
//! the order the builder numbered them.

mod recipe;
mod rng;
pub mod shape;
mod vocab;

use crate::error::Result;
use crate::format::foon_text::write_units;
use crate::model::graph::{Foon, FoonBuilder};
use crate::model::object::{ObjectDraft, ObjectSpec};
use crate::util::atomic_write::{is_temporary, write_together};
use rustc_hash::FxHashSet;
use std::path::Path;

/// What to generate: the output is a function of these alone.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// Functional units after duplicates are dropped: the FOON has exactly
    /// this many.
    pub units: usize,
    /// Seed of the generator's random numbers: the same seed gives the same
    /// files, byte for byte.
    pub seed: u64,
}

/// A generated dataset: the five standard files' contents.
pub struct Generated {
    /// The FOON, written as `FOON.txt`.
    pub foon: Foon,
    /// What the kitchen has, written as `kitchen.json`: raw ingredients (all
    /// but the missing ones), tools, vessels (also empty) and some appliances.
    pub kitchen: Vec<ObjectSpec>,
    /// The goals, written as `goal_nodes.json`: up to [`GOALS`] dishes, spread
    /// over the FOON.
    pub goals: Vec<ObjectSpec>,
    /// `motion<TAB>rate` lines.
    pub motions: Vec<(String, f64)>,
    /// Utensil labels, written as `utensils.txt`: every vessel label.
    pub utensils: Vec<String>,
    /// The options it was generated from.
    pub options: Options,
}

/// How many goals `goal_nodes.json` gets, as in the course's list.
pub const GOALS: usize = 25;

/// Generates the dataset that `options` describe, asking `stop` between
/// recipes; `None` when it said stop.
pub fn generate_until(options: Options, stop: &dyn Fn() -> bool) -> Option<Generated> {
    generate_watched(options, &mut |_| {}, stop)
}

/// [`generate_until`], telling `progress` between recipes how many units
/// are made.
pub fn generate_watched(
    options: Options,
    progress: &mut dyn FnMut(usize),
    stop: &dyn Fn() -> bool,
) -> Option<Generated> {
    let mut rng = rng::Rng::new(options.seed);
    let mut builder = FoonBuilder::default();
    builder.add_source("<generated>");
    let vocab = vocab::Vocabulary::new(options.units, &mut rng, &mut builder.names);
    let mut w = recipe::Writer::new(rng, vocab, builder, options.units);
    while !w.done() {
        if stop() {
            return None;
        }
        progress(w.made());
        w.recipe();
    }
    let names = &w.builder.names;
    let v = &w.vocab;
    let spec = |d: &ObjectDraft| d.to_object().to_spec(names);
    let mut kitchen = Vec::new();
    let mut seen = FxHashSet::default();
    let mut have = |d: ObjectDraft| {
        if seen.insert(d.key()) {
            kitchen.push(spec(&d));
        }
    };
    for ing in v.ingredients.iter().filter(|i| !i.missing) {
        for (states, container) in &ing.raw {
            let mut d = ObjectDraft::new(ing.label);
            for &s in states {
                d.add_state(s);
            }
            d.container = *container;
            have(d);
        }
    }
    for &t in &v.tools {
        have(ObjectDraft::new(t));
    }
    for &b in &v.vessels {
        have(ObjectDraft::new(b));
        let mut e = ObjectDraft::new(b);
        e.add_state(v.empty);
        have(e);
    }
    for (&(label, on), &in_kitchen) in v.appliances.iter().zip(&v.appliance_in_kitchen) {
        if in_kitchen {
            let mut d = ObjectDraft::new(label);
            d.add_state(on);
            have(d);
        }
    }
    let n = w.dishes.len();
    let goals = (0..GOALS.min(n))
        .map(|k| spec(&w.dishes[k * n / GOALS.min(n)]))
        .collect();
    let motions = v
        .motions
        .iter()
        .map(|&(_, m, rate)| (names.resolve(m).to_string(), rate))
        .collect();
    let utensils = v
        .vessels
        .iter()
        .map(|&b| names.resolve(b).to_string())
        .collect();
    Some(Generated {
        foon: w.builder.finish(),
        kitchen,
        goals,
        motions,
        utensils,
        options,
    })
}

impl Generated {
    /// The FOON as text in the plain dialect, with a header saying how it
    /// was made.
    pub fn foon_text(&self) -> String {
        let mut out = format!(
            "# synthetic FOON: foon generate --units {} --seed {}\n",
            self.options.units, self.options.seed
        );
        let ids: Vec<_> = self.foon.unit_ids().collect();
        write_units(&self.foon, &ids, &mut out);
        out
    }

    /// Writes FOON.txt, kitchen.json, goal_nodes.json, motion.txt and
    /// utensils.txt into `dir` (created if needed), all five as one: a
    /// reader (or a run killed half-way) sees the old set or the new one.
    pub fn write_dir(&self, dir: &Path) -> Result<()> {
        self.write_dir_until(dir, &|| false)
    }

    /// [`Generated::write_dir`], asking `stop` between files and every MiB
    /// written; when it says stop nothing is written and the error is
    /// [`crate::Error::Interrupted`] ("nothing was written"). Other files
    /// in `dir` are kept (see [`require_empty`] for refusing them).
    pub fn write_dir_until(&self, dir: &Path, stop: &dyn Fn() -> bool) -> Result<()> {
        let json = |v: &[ObjectSpec]| {
            let mut s = serde_json::to_string_pretty(v).expect("serializable");
            s.push('\n');
            s
        };
        let mut motions = String::new();
        for (m, r) in &self.motions {
            motions.push_str(&format!("{m}\t{r:.2}\n"));
        }
        let mut utensils = self.utensils.join("\n");
        utensils.push('\n');
        let foon = self.foon_text();
        let (kitchen, goals) = (json(&self.kitchen), json(&self.goals));
        write_together(
            dir,
            &[
                ("FOON.txt", foon.as_bytes()),
                ("kitchen.json", kitchen.as_bytes()),
                ("goal_nodes.json", goals.as_bytes()),
                ("motion.txt", motions.as_bytes()),
                ("utensils.txt", utensils.as_bytes()),
            ],
            stop,
        )?;
        Ok(())
    }
}

/// Refuses a `dir` that exists and holds anything (but foon's own
/// temporary files): the generator's output would replace a user's files
/// without a word. A missing or empty directory is fine.
pub fn require_empty(dir: &Path) -> Result<()> {
    let shown = dir.display().to_string();
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        // Not a directory: the write says so.
        Err(e)
            if matches!(
                e.kind(),
                std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
            ) =>
        {
            return Ok(());
        }
        Err(e) => return Err(crate::Error::io(&shown, e)),
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !is_temporary(n))
        .collect();
    if names.is_empty() {
        return Ok(());
    }
    names.sort();
    let shown_names = crate::util::words::bounded(&names, 3, ", ");
    Err(crate::Error::Usage(format!(
        "{shown}: not empty ({} entr{}: {shown_names}); the generator writes into a new or empty directory, or give --force to replace its files there (others are kept)",
        names.len(),
        if names.len() == 1 { "y" } else { "ies" },
    )))
}
