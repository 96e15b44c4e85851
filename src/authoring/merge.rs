//! `foon merge`: many subgraphs into one universal FOON. Units are read in
//! the order the files are given (directories in name order) and duplicates
//! dropped, first occurrence winning, exactly as reading them all in one
//! pass; the result is written in the plain dialect with a `# source:
//! FILE:LINE` comment before each unit, so each unit's provenance (and its
//! motion times, which stay on its `M` line) survive.

use super::convert::Format;
use crate::error::Result;
use crate::load::files::{FileRead, ReadOptions};
use crate::model::graph::Foon;
use crate::util::atomic_write::write_atomic;
use serde::Serialize;
use std::path::Path;

pub use crate::load::files::Progress;

/// What a merge read and kept.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Summary {
    /// Input files read (a directory counts as the files in it).
    pub files: usize,
    /// Units as written over all files, duplicates included.
    pub units_read: usize,
    /// Units of the merged FOON, duplicates dropped.
    pub unique_units: usize,
    /// Distinct object nodes of the merged FOON.
    pub objects: usize,
    /// Distinct motion names among its units.
    pub motions: usize,
    /// Defective units left out (only when asked to skip them).
    pub skipped_units: usize,
}

impl Summary {
    /// The summary of the FOON `f` merged from `files`.
    pub fn of(f: &Foon, files: &[FileRead]) -> Summary {
        Summary {
            files: files.len(),
            skipped_units: files.iter().map(|r| r.skipped.len()).sum(),
            units_read: f.units_read(),
            unique_units: f.units().len(),
            objects: f.objects().len(),
            motions: distinct_motions(f),
        }
    }
}

/// Distinct motion names among the units.
pub fn distinct_motions(f: &Foon) -> usize {
    let mut seen = rustc_hash::FxHashSet::default();
    f.units()
        .iter()
        .filter(|u| seen.insert((u.motion, u.starred)))
        .count()
}

/// Reads and merges `inputs`; nothing is written. The files' reports come
/// back too (their defective units, when skipped).
pub fn merge(
    inputs: &[crate::load::Input],
    opts: ReadOptions,
    progress: impl FnMut(Progress),
) -> Result<(Foon, Summary, Vec<FileRead>)> {
    let (f, reads) = crate::load::files::read_all(inputs, opts, progress)?;
    let summary = Summary::of(&f, &reads);
    Ok((f, summary, reads))
}

/// Merges `inputs` and writes the result to `out`. Everything is read before
/// anything is written, and the write replaces `out` in one rename, so a bad
/// input (or a failed write) leaves an existing `out` as it was; `out` may
/// be one of the inputs.
pub fn merge_into(
    inputs: &[crate::load::Input],
    out: &Path,
    opts: ReadOptions,
    progress: impl FnMut(Progress),
) -> Result<(Summary, Vec<FileRead>)> {
    let (f, summary, reads) = merge(inputs, opts, progress)?;
    let limit = opts
        .memory_limit
        .or_else(crate::util::limits::MemoryLimit::of_machine);
    let what = crate::load::files::describe(inputs);
    let text = super::convert::render_within(&f, Format::Plain, true, limit, &what)?;
    write_atomic(out, text.as_bytes())?;
    Ok((summary, reads))
}
