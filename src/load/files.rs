//! The FOON a command reads: inputs given by the user, directories
//! expanded to the `.txt` and `.json` files directly inside them (in name
//! order, so a merge is reproducible), standard input, or text in memory;
//! each read as FOON text in either dialect or as the JSON form, told apart
//! by their first character, into one graph.

use super::input::Input;
use crate::error::{Error, Result};
use crate::format::{self, Dialect, OnBadUnit};
use crate::model::graph::{Foon, FoonBuilder};
use crate::model::level::Level;
use crate::util::limits::MemoryLimit;
use std::io::{BufRead, Read};
use std::path::PathBuf;

/// The written form of a FOON.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Form {
    /// FOON text, in the dialect found (none for a file without units).
    Text(Option<Dialect>),
    /// The JSON form.
    Json,
}

/// How FOON files are read.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct ReadOptions {
    /// The level of detail every object is read at.
    pub level: Level,
    /// Stop at a defective unit, or leave it out with a warning.
    pub on_bad_unit: OnBadUnit,
    /// The memory the read may use; `None`: what the machine has available.
    pub memory_limit: Option<MemoryLimit>,
}

/// What one file contributed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileRead {
    /// The file (`<stdin>` for standard input).
    pub path: PathBuf,
    /// The form it was written in.
    pub form: Form,
    /// Units as written, duplicates included, defective ones not.
    pub units: usize,
    /// Defective units left out (only under [`OnBadUnit::Skip`]).
    pub skipped: Vec<crate::error::ParseError>,
    /// Its size in bytes.
    pub bytes: u64,
}

/// Progress of a long read: files done of all, bytes done of all.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Files read so far.
    pub files_done: usize,
    /// Files to read.
    pub files: usize,
    /// Bytes read so far.
    pub bytes_done: u64,
    /// Bytes to read.
    pub bytes: u64,
}

/// From this size of FOON text on, the reader uses two threads.
const PIPED_FROM: u64 = 8 << 20;

/// The inputs named by `inputs`: files, standard input and text as given,
/// directories expanded to the `.txt` and `.json` files in them, sorted by
/// name. A directory with none is an error, since a merge of nothing is
/// surely a mistake.
pub fn expand(inputs: &[Input]) -> Result<Vec<Input>> {
    let mut out = Vec::new();
    for input in inputs {
        let Input::Path(p) = input else {
            out.push(input.clone());
            continue;
        };
        let name = p.display().to_string();
        let meta = std::fs::metadata(p).map_err(|e| Error::io(&name, e))?;
        if !meta.is_dir() {
            out.push(input.clone());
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
        out.extend(found.into_iter().map(Input::Path));
    }
    Ok(out)
}

/// Reads one input, in whichever form it is, into `builder`.
pub fn read_file(input: &Input, builder: &mut FoonBuilder, opts: ReadOptions) -> Result<FileRead> {
    let name = input.name();
    let path = PathBuf::from(&name);
    let on_bad = opts.on_bad_unit;
    let limit = opts.memory_limit.or_else(MemoryLimit::of_machine);
    builder.memory_limit = limit;
    let (reader, bytes): (Box<dyn Read>, u64) = match input {
        Input::Path(p) => {
            let file = std::fs::File::open(p).map_err(|e| Error::io(&name, e))?;
            let bytes = file.metadata().map(|m| m.len()).unwrap_or(0);
            if let Some(l) = limit {
                l.check_text_size(&name, bytes)?;
            }
            builder.reserve_for_text(bytes);
            (Box::new(file), bytes)
        }
        Input::Stdin => (Box::new(std::io::stdin()), 0),
        Input::Text { text, .. } => {
            let summary = if format::looks_like_json(text) {
                format::foon_api_json::read_any_json(text, &name, builder, on_bad)?
            } else {
                format::read_foon_with(text.as_bytes(), &name, builder, on_bad)?
            };
            return Ok(FileRead {
                path,
                form: if format::looks_like_json(text) {
                    Form::Json
                } else {
                    Form::Text(summary.dialect)
                },
                units: summary.units,
                skipped: summary.skipped,
                bytes: text.len() as u64,
            });
        }
    };
    let mut reader = std::io::BufReader::with_capacity(1 << 16, reader);
    let head = reader.fill_buf().map_err(|e| Error::io(&name, e))?;
    let is_json = format::looks_like_json(&String::from_utf8_lossy(head));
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
        let s = format::foon_api_json::read_any_json(&text, &name, builder, on_bad)?;
        (Form::Json, s)
    } else if bytes >= PIPED_FROM {
        // Two threads pay off only past a few megabytes.
        let s = format::read_foon_piped(reader, &name, builder, on_bad)?;
        (Form::Text(s.dialect), s)
    } else {
        let s = format::read_foon_with(reader, &name, builder, on_bad)?;
        (Form::Text(s.dialect), s)
    };
    Ok(FileRead {
        path,
        form,
        units: summary.units,
        skipped: summary.skipped,
        bytes,
    })
}

/// Reads every file named by `paths` (see [`expand`]) into one graph, in
/// order, reporting progress after each file.
pub fn read_all(
    inputs: &[Input],
    opts: ReadOptions,
    mut progress: impl FnMut(Progress),
) -> Result<(Foon, Vec<FileRead>)> {
    let files = expand(inputs)?;
    let total: u64 = files
        .iter()
        .map(|i| match i {
            Input::Path(p) => std::fs::metadata(p).map(|m| m.len()).unwrap_or(0),
            Input::Text { text, .. } => text.len() as u64,
            Input::Stdin => 0,
        })
        .sum();
    let mut b = FoonBuilder::at_level(opts.level);
    let mut reads = Vec::with_capacity(files.len());
    let mut done = 0;
    for (i, p) in files.iter().enumerate() {
        let r = read_file(p, &mut b, opts)?;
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
