//! `foon lint`: the defects in a FOON that a researcher should fix.
//!
//! | kind | finding |
//! |---|---|
//! | `self-requiring` | a unit whose required inputs (utensil rule applied) include an object it makes: no task tree can use it |
//! | `duplicate-unit` | a unit written again (same motion, same inputs and outputs); the first is kept |
//! | `unobtainable` | an object some unit requires that no unit makes and the kitchen does not have (needs a kitchen) |
//! | `similar-labels` | object names (labels, ingredients, containers) that are equal once spaces and hyphens are removed, or once a trailing `s` or `es` is dropped |
//! | `unknown-motion` | a motion missing from the motion list (needs one) |
//! | `no-outputs` | a unit with no object after its motion: it makes nothing |
//! | `repeated-object` | a unit listing one object twice on one side (an `O` block written again) |
//!
//! Names are compared after normalization (lower case, trimmed), so labels
//! differing only by case are already one label and are not reported.

use crate::error::{Error, Result};
use crate::format::{self, SuccessRates};
use crate::load::files::FileRead;
use crate::load::{Fallback, File, Inputs};
use crate::model::graph::{Foon, Origin, UnitId};
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::util::intern::Sym;
use crate::util::words;
use rustc_hash::FxHashMap;
use serde::Serialize;

/// What a finding is about; written in kebab case (`self-requiring`) in text
/// and JSON.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// A unit whose required inputs (utensil rule applied) include an object it
    /// makes: no executable task tree can use it.
    SelfRequiring,
    /// A unit written again (same motion, same input and output objects); the
    /// first is kept.
    DuplicateUnit,
    /// An object some unit requires that no unit makes and the kitchen does not
    /// have (checked only with a kitchen).
    Unobtainable,
    /// Object names (labels, ingredients, containers) that are equal once
    /// spaces and hyphens are removed, or once a trailing `s` or `es` is
    /// dropped.
    SimilarLabels,
    /// A motion missing from the motion list (checked only with one).
    UnknownMotion,
    /// A unit with no output object: nothing follows its motion line, so it
    /// makes nothing and no task tree can need it.
    NoOutputs,
    /// A unit that lists one object twice among its inputs or among its
    /// outputs (the same `O` block written again); the object counts once.
    RepeatedObject,
}

impl Kind {
    /// Every kind, in the order findings and counts are listed.
    pub const ALL: [Kind; 7] = [
        Kind::SelfRequiring,
        Kind::DuplicateUnit,
        Kind::Unobtainable,
        Kind::SimilarLabels,
        Kind::UnknownMotion,
        Kind::NoOutputs,
        Kind::RepeatedObject,
    ];

    /// The kind's kebab-case name, as the text and JSON output write it.
    pub fn name(self) -> &'static str {
        match self {
            Kind::SelfRequiring => "self-requiring",
            Kind::DuplicateUnit => "duplicate-unit",
            Kind::Unobtainable => "unobtainable",
            Kind::SimilarLabels => "similar-labels",
            Kind::UnknownMotion => "unknown-motion",
            Kind::NoOutputs => "no-outputs",
            Kind::RepeatedObject => "repeated-object",
        }
    }
}

/// One defect that `foon lint` found.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Finding {
    /// Which check found it.
    pub kind: Kind,
    /// `file:line` of the unit concerned, when there is one.
    pub at: Option<String>,
    /// What is wrong, naming the unit, objects or motion concerned.
    pub message: String,
}

/// What to check against: the kitchen and motion list are optional, and the
/// checks that need them are skipped without them.
pub struct Checks<'a> {
    /// The FOON, with the kitchen, utensils and motion rates, to check.
    pub problem: &'a Problem,
    /// Whether a kitchen was given; without one the unobtainable-object check
    /// is skipped.
    pub has_kitchen: bool,
    /// The motion list, when one was given; without it the unknown-motion check
    /// is skipped.
    pub motions: Option<&'a SuccessRates>,
}

/// Runs every check that `c` allows; the findings come grouped by kind, in
/// [`Kind::ALL`] order.
pub fn lint(c: &Checks) -> Vec<Finding> {
    let p = c.problem;
    let mut out = self_requiring(p);
    out.extend(duplicates(&p.foon));
    if c.has_kitchen {
        out.extend(unobtainable(p));
    }
    out.extend(similar_labels(&p.foon));
    if let Some(m) = c.motions {
        out.extend(unknown_motions(&p.foon, m));
    }
    out.extend(no_outputs(&p.foon));
    out.extend(repeated_objects(&p.foon));
    out
}

/// Units with no output object, each located at its motion line.
pub fn no_outputs(f: &Foon) -> Vec<Finding> {
    f.unit_ids()
        .filter(|&u| f.outputs(u).is_empty())
        .map(|u| Finding {
            kind: Kind::NoOutputs,
            at: Some(f.locate(u)),
            message: format!(
                "unit `{}` has no output object: nothing follows its motion line",
                f.motion_name(u)
            ),
        })
        .collect()
}

/// Units listing one object more than once on one side, one finding per
/// object and side, located at the unit's motion line.
pub fn repeated_objects(f: &Foon) -> Vec<Finding> {
    let mut out = Vec::new();
    for u in f.unit_ids() {
        for (side, list) in [("inputs", f.inputs(u)), ("outputs", f.outputs(u))] {
            // Counted in one pass: a unit may list a million objects.
            let mut counts: FxHashMap<ObjId, usize> = FxHashMap::default();
            for &o in list {
                *counts.entry(o).or_default() += 1;
            }
            for &o in list {
                // Reported once, where the object first appears.
                let Some(n) = counts.remove(&o) else { continue };
                if n < 2 {
                    continue;
                }
                out.push(Finding {
                    kind: Kind::RepeatedObject,
                    at: Some(f.locate(u)),
                    message: format!(
                        "unit `{}` lists {} {n} times among its {side}",
                        f.motion_name(u),
                        f.describe(o)
                    ),
                });
            }
        }
    }
    out
}

fn locate_origin(f: &Foon, o: Origin) -> String {
    match f.sources().get(o.source as usize) {
        Some(s) => format!("{s}:{}", o.line),
        None => format!("line {}", o.line),
    }
}

/// Units that make an object they also require. An output counts as made
/// when the unit is one of its candidate units (so a tool handed back is not).
pub fn self_requiring(p: &Problem) -> Vec<Finding> {
    let f = &p.foon;
    let mut out = Vec::new();
    for u in f.unit_ids() {
        let own: Vec<ObjId> = p
            .required(u)
            .iter()
            .copied()
            .filter(|&o| f.outputs(u).contains(&o) && f.producers(o).contains(&u))
            .collect();
        if own.is_empty() {
            continue;
        }
        let names: Vec<String> = own.iter().map(|&o| f.describe(o)).collect();
        out.push(Finding {
            kind: Kind::SelfRequiring,
            at: Some(f.locate(u)),
            message: format!(
                "unit `{}` requires its own output {}",
                f.motion_name(u),
                words::bounded(&names, words::LIST_MAX, ", ")
            ),
        });
    }
    out
}

/// The units dropped as duplicates when the FOON was read, each located where
/// it was written again and naming the unit it repeats.
pub fn duplicates(f: &Foon) -> Vec<Finding> {
    f.duplicates()
        .iter()
        .map(|&(origin, first)| Finding {
            kind: Kind::DuplicateUnit,
            at: Some(locate_origin(f, origin)),
            message: format!(
                "unit `{}` repeats the unit at {}",
                f.motion_name(first),
                f.locate(first)
            ),
        })
        .collect()
}

/// Objects some unit requires that no unit makes and the kitchen does not have,
/// each located at the first unit requiring it.
pub fn unobtainable(p: &Problem) -> Vec<Finding> {
    let f = &p.foon;
    let mut out = Vec::new();
    for i in 0..f.objects().len() {
        let o = ObjId(i as u32);
        let users = p.consumers(o);
        if users.is_empty() || !f.producers(o).is_empty() || p.in_kitchen(o) {
            continue;
        }
        let first: UnitId = users[0];
        out.push(Finding {
            kind: Kind::Unobtainable,
            at: Some(f.locate(first)),
            message: format!(
                "{} is required by {}, first `{}`, but no unit makes it and the kitchen does not have it",
                f.describe(o),
                words::count(users.len(), "unit"),
                f.motion_name(first)
            ),
        });
    }
    out
}

/// A name with spaces and hyphens removed: `ice cream`, `ice-cream` and
/// `icecream` are one.
fn squash(s: &str) -> String {
    s.chars()
        .filter(|c| !c.is_whitespace() && *c != '-')
        .collect()
}

/// Groups of object names (labels, ingredients, containers) that differ only by
/// spaces, hyphens or a trailing `s` or `es`, one finding per group, with the
/// number of object nodes using each name.
pub fn similar_labels(f: &Foon) -> Vec<Finding> {
    // Every object name in order of first appearance, with its use count.
    let mut names: Vec<Sym> = Vec::new();
    let mut uses: FxHashMap<Sym, usize> = FxHashMap::default();
    for o in f.objects() {
        let all = std::iter::once(o.label())
            .chain(o.ingredients().iter().copied())
            .chain(o.container());
        for s in all {
            let n = uses.entry(s).or_insert(0);
            if *n == 0 {
                names.push(s);
            }
            *n += 1;
        }
    }
    // Union-find over names: same squashed form, or plural of one another.
    let squashed: Vec<String> = names.iter().map(|&s| squash(f.names.resolve(s))).collect();
    let mut by_form: FxHashMap<&str, usize> = FxHashMap::default();
    let mut parent: Vec<usize> = (0..names.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let join = |parent: &mut Vec<usize>, a: usize, b: usize| {
        let (ra, rb) = (root(parent, a), root(parent, b));
        if ra != rb {
            parent[ra.max(rb)] = ra.min(rb);
        }
    };
    for (i, form) in squashed.iter().enumerate() {
        if let Some(&j) = by_form.get(form.as_str()) {
            join(&mut parent, i, j);
        } else {
            by_form.insert(form, i);
        }
    }
    for (i, form) in squashed.iter().enumerate() {
        for suffix in ["es", "s"] {
            if let Some(stem) = form.strip_suffix(suffix)
                && let Some(&j) = by_form.get(stem)
            {
                join(&mut parent, i, j);
            }
        }
    }
    let mut groups: FxHashMap<usize, Vec<usize>> = FxHashMap::default();
    let mut order = Vec::new();
    for i in 0..names.len() {
        let r = root(&mut parent, i);
        let g = groups.entry(r).or_default();
        if g.is_empty() {
            order.push(r);
        }
        g.push(i);
    }
    order
        .into_iter()
        .filter(|r| groups[r].len() > 1)
        .map(|r| {
            let list: Vec<String> = groups[&r]
                .iter()
                .map(|&i| format!("`{}` ({})", f.names.resolve(names[i]), uses[&names[i]]))
                .collect();
            Finding {
                kind: Kind::SimilarLabels,
                at: None,
                message: format!(
                    "names that differ only by spacing, hyphens or a plural ending (object nodes using each): {}",
                    words::bounded(&list, words::LIST_MAX, ", ")
                ),
            }
        })
        .collect()
}

/// Motions the units use that `motions` does not list, one finding per motion,
/// located at its first unit and counting its units.
pub fn unknown_motions(f: &Foon, motions: &SuccessRates) -> Vec<Finding> {
    let mut first: Vec<(Sym, UnitId, usize)> = Vec::new();
    let mut index: FxHashMap<Sym, usize> = FxHashMap::default();
    for u in f.unit_ids() {
        let m = f.unit(u).motion;
        if motions.rates.contains_key(f.names.resolve(m)) {
            continue;
        }
        match index.get(&m) {
            Some(&k) => first[k].2 += 1,
            None => {
                index.insert(m, first.len());
                first.push((m, u, 1));
            }
        }
    }
    first
        .into_iter()
        .map(|(m, u, n)| Finding {
            kind: Kind::UnknownMotion,
            at: Some(f.locate(u)),
            message: format!(
                "motion `{}` ({}) is not in the motion list",
                f.names.resolve(m),
                words::count(n, "unit")
            ),
        })
        .collect()
}

/// The findings, the files read, and notes on checks that were skipped.
pub struct Report {
    /// What the checks found, grouped by kind in `Kind::ALL` order.
    pub findings: Vec<Finding>,
    /// The FOON files read: form, units and size of each.
    pub reads: Vec<FileRead>,
    /// One sentence per check skipped for want of its input (kitchen or motion
    /// list).
    pub notes: Vec<String>,
}

/// Reads the inputs and runs every check that they allow: the FOON (the
/// data directory's `FOON.txt` when none is given), and the kitchen, motion
/// list and utensils where given or in the data directory. A check whose
/// input is missing is skipped, with a note.
pub fn run(inputs: &Inputs) -> Result<Report> {
    let foon = match (&inputs.foon[..], &inputs.dir) {
        ([], Some(_)) => inputs
            .resolve(File::Foon, Fallback::Example)?
            .into_iter()
            .collect(),
        ([], None) => {
            return Err(Error::Usage(
                "nothing to lint: give FOON files or directories, or a data directory".into(),
            ));
        }
        (given, _) => given.to_vec(),
    };
    crate::load::files::check_sizes(&foon, inputs.read)?;
    let limit = inputs
        .read
        .memory_limit
        .or_else(crate::util::limits::MemoryLimit::of_machine);
    let kitchen_input = inputs.resolve(File::Kitchen, Fallback::Optional)?;
    let kitchen = match &kitchen_input {
        Some(i) => {
            format::read_objects_str(&i.read_small(File::Kitchen.small(), limit)?, &i.name())?
        }
        None => Vec::new(),
    };
    let motions = match inputs.resolve(File::Motions, Fallback::Optional)? {
        Some(i) => Some(format::read_motions_str(
            &i.read_small(File::Motions.small(), limit)?,
            &i.name(),
        )?),
        None => None,
    };
    let utensils = match inputs.resolve(File::Utensils, Fallback::Optional)? {
        Some(i) => {
            format::read_utensils_str(&i.read_small(File::Utensils.small(), limit)?, &i.name())?
        }
        None => Default::default(),
    };
    let (f, reads) = crate::load::files::read_all(&foon, inputs.read, |_| {})?;
    let mut notes = Vec::new();
    if kitchen_input.is_none() {
        notes.push("no kitchen given: the unobtainable-object check is skipped".to_string());
    }
    if motions.is_none() {
        notes.push("no motion list given: the unknown-motion check is skipped".to_string());
    }
    let default_motions = SuccessRates::default();
    if let Some(l) = limit {
        l.check_room(
            &format!(
                "{}: indexing the units",
                crate::load::files::describe(&foon)
            ),
            Problem::bytes_for(&f),
        )?;
    }
    let problem = Problem::new(
        f,
        &kitchen,
        &utensils,
        motions.as_ref().unwrap_or(&default_motions),
    );
    let findings = lint(&Checks {
        problem: &problem,
        has_kitchen: kitchen_input.is_some(),
        motions: motions.as_ref(),
    });
    Ok(Report {
        findings,
        reads,
        notes,
    })
}

/// Findings per kind, in [`Kind::ALL`] order.
pub fn counts(findings: &[Finding]) -> Vec<(Kind, usize)> {
    Kind::ALL
        .iter()
        .map(|&k| (k, findings.iter().filter(|f| f.kind == k).count()))
        .collect()
}
