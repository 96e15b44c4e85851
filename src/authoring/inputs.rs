//! The FOON files a command reads: paths given by the user, directories
//! expanded to the `.txt` and `.json` files directly inside them (in name
//! order, so a merge is reproducible), each read as FOON text in either
//! dialect or as the JSON form, told apart by their first character.

use crate::error::{Error, Result};
use crate::graph::{Foon, FoonBuilder};
use crate::level::Level;
use crate::parse::{self, Dialect, OnBadUnit};
use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};

/// The written form of a FOON.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Form {
    Text(Option<Dialect>),
    Json,
}

/// How the files are read.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct ReadOptions {
    pub level: Level,
    pub on_bad_unit: OnBadUnit,
}

/// What one file contributed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileRead {
    pub path: PathBuf,
    pub form: Form,
    /// Units as written, duplicates included, defective ones not.
    pub units: usize,
    /// Defective units left out (only under [`OnBadUnit::Skip`]).
    pub skipped: Vec<crate::error::ParseError>,
    pub bytes: u64,
}

/// Progress of a long read: files done of all, bytes done of all.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Progress {
    pub files_done: usize,
    pub files: usize,
    pub bytes_done: u64,
    pub bytes: u64,
}

/// The files named by `paths`: files as given, directories expanded to the
/// `.txt` and `.json` files in them, sorted by name. A directory with none is
/// an error, since a merge of nothing is surely a mistake.
pub fn expand(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for p in paths {
        let name = p.display().to_string();
        let meta = std::fs::metadata(p).map_err(|e| Error::io(&name, e))?;
        if !meta.is_dir() {
            out.push(p.clone());
            continue;
        }
        let mut found = Vec::new();
        for entry in std::fs::read_dir(p).map_err(|e| Error::io(&name, e))? {
            let path = entry.map_err(|e| Error::io(&name, e))?.path();
            let foonish = matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("txt" | "json")
            );
            if foonish && path.is_file() {
                found.push(path);
            }
        }
        if found.is_empty() {
            return Err(Error::Usage(format!(
                "{name}: directory holds no .txt or .json FOON file"
            )));
        }
        found.sort();
        out.extend(found);
    }
    Ok(out)
}

/// Reads one file, in whichever form it is, into `builder`.
pub fn read_file(path: &Path, builder: &mut FoonBuilder, on_bad: OnBadUnit) -> Result<FileRead> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| Error::io(&name, e))?;
    let bytes = file.metadata().map(|m| m.len()).unwrap_or(0);
    let mut reader = std::io::BufReader::with_capacity(1 << 16, file);
    let head = reader.fill_buf().map_err(|e| Error::io(&name, e))?;
    let is_json = parse::looks_like_json(&String::from_utf8_lossy(head));
    let (form, summary) = if is_json {
        let mut text = String::new();
        reader
            .read_to_string(&mut text)
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::InvalidData => {
                    Error::parse(&name, 1, "file is not valid UTF-8 text")
                }
                _ => Error::io(&name, e),
            })?;
        let s = parse::read_foon_json(&text, &name, builder, on_bad)?;
        (Form::Json, s)
    } else {
        let s = parse::read_foon_with(reader, &name, builder, on_bad)?;
        (Form::Text(s.dialect), s)
    };
    Ok(FileRead {
        path: path.to_path_buf(),
        form,
        units: summary.units,
        skipped: summary.skipped,
        bytes,
    })
}

/// Reads every file named by `paths` (see [`expand`]) into one graph, in
/// order, reporting progress after each file.
pub fn read_all(
    paths: &[PathBuf],
    opts: ReadOptions,
    mut progress: impl FnMut(Progress),
) -> Result<(Foon, Vec<FileRead>)> {
    let files = expand(paths)?;
    let total: u64 = files
        .iter()
        .map(|p| std::fs::metadata(p).map(|m| m.len()).unwrap_or(0))
        .sum();
    let mut b = FoonBuilder::at_level(opts.level);
    let mut reads = Vec::with_capacity(files.len());
    let mut done = 0;
    for (i, p) in files.iter().enumerate() {
        let r = read_file(p, &mut b, opts.on_bad_unit)?;
        done += r.bytes;
        reads.push(r);
        progress(Progress {
            files_done: i + 1,
            files: files.len(),
            bytes_done: done,
            bytes: total,
        });
    }
    Ok((b.finish(), reads))
}
