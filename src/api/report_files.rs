//! The report directories and pictures on disk: the printers of `emit/`
//! give each file's name and content; here the directories are created and
//! each file is written whole (`util/atomic_write.rs`).

use crate::answer::Row;
use crate::check::consolidate::Consolidation;
use crate::emit::picture::{Picture, svg};
use crate::error::{Error, Result};
use crate::model::problem::Problem;
use crate::util::atomic_write::write_atomic;
use std::path::Path;

/// Writes one SVG per row that has a tree into `dir` (created if missing);
/// returns, per row, the name of its picture.
/// `room(what, bytes)` is asked before each file is made
/// ([`Dataset::check_memory`](crate::Dataset::check_memory) refuses what
/// would pass the memory limit).
pub fn write_experiment_pictures(
    p: &Problem,
    rows: &[Row],
    dir: &Path,
    room: &dyn Fn(&str, u64) -> Result<()>,
) -> Result<Vec<Option<String>>> {
    write_pictures(crate::emit::report::pictures(p, rows, room), dir)
}

/// Writes the experiment's report: `dir/index.html` and `dir/trees/*.svg`;
/// returns how many files it wrote. `room` as for
/// [`write_experiment_pictures`].
pub fn write_experiment_report(
    p: &Problem,
    rows: &[Row],
    paper: bool,
    heading: &str,
    dir: &Path,
    room: &dyn Fn(&str, u64) -> Result<()>,
) -> Result<usize> {
    let names = write_experiment_pictures(p, rows, &dir.join("trees"), room)?;
    let files = 1 + names.iter().flatten().count();
    let mut page = Vec::new();
    crate::emit::report::write_index(p, rows, paper, heading, names, room, &mut page)?;
    write_atomic(&dir.join("index.html"), &page)?;
    Ok(files)
}

/// Writes the consolidation's report: `dir/index.html` and a picture per
/// consolidated tree in `dir/trees/`; returns how many files it wrote.
/// `room` as for [`write_experiment_pictures`].
pub fn write_consolidation_report(
    rows: &[(String, Consolidation)],
    heading: &str,
    dir: &Path,
    room: &dyn Fn(&str, u64) -> Result<()>,
) -> Result<usize> {
    let names = write_pictures(
        crate::emit::consolidation::pictures(rows, room),
        &dir.join("trees"),
    )?;
    let links: Vec<Option<String>> = names
        .into_iter()
        .map(|n| n.map(|n| format!("trees/{n}")))
        .collect();
    room(
        "writing the report page",
        crate::emit::consolidation::page_bytes(rows, heading),
    )?;
    let page = crate::emit::consolidation::html(rows, &links, heading);
    write_atomic(&dir.join("index.html"), page.as_bytes())?;
    Ok(1 + links.iter().flatten().count())
}

/// Creates `dir` and writes each picture into it as SVG, whole.
fn write_pictures(
    pictures: impl Iterator<Item = Result<Option<(String, Picture)>>>,
    dir: &Path,
) -> Result<Vec<Option<String>>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(&dir.display().to_string(), e))?;
    let mut names = Vec::new();
    for pic in pictures {
        let Some((name, pic)) = pic? else {
            names.push(None);
            continue;
        };
        write_atomic(&dir.join(&name), svg::picture(&pic).as_bytes())?;
        names.push(Some(name));
    }
    Ok(names)
}
