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
use crate::model::object::Identity;
use crate::util::bounded::{Bound, CR_LINE_ENDS, cr_line_ends, read_bounded};
use crate::util::limits::MemoryLimit;
use std::io::{BufRead, Read};

use std::path::{Path, PathBuf};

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
    /// Which objects are one object: the course's rule (the default) or
    /// the lab's finer one.
    pub identity: Identity,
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

/// Why `path` cannot be read as a file although a listing found it: a
/// dangling link, a link loop, a FIFO, a device or a socket; `None` for a
/// file or a directory (or a link to one).
pub fn not_a_file(path: &Path) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let link = std::fs::symlink_metadata(path).ok()?;
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        // ELOOP: a link that leads back to itself.
        Err(e) if e.raw_os_error() == Some(40) => return Some("a link loop"),
        Err(_) if link.file_type().is_symlink() => return Some("a dangling link"),
        Err(_) => return None,
    };
    let t = meta.file_type();
    if t.is_fifo() {
        Some("a FIFO")
    } else if t.is_char_device() || t.is_block_device() {
        Some("a device")
    } else if t.is_socket() {
        Some("a socket")
    } else {
        None
    }
}

/// The entries of the directory `dir` that a listing of FOON or tree files
/// passes over for `not_a_file`'s reasons, with the reason: with
/// `depth` 1 those named `.txt` or `.json` (as `expand` lists), with 2
/// also those of its sub-directories (the candidate sets of
/// `consolidate`), any name at the top. Said as warnings rather than
/// skipped in silence.
pub fn passed_over(dir: &Path, depth: usize) -> Vec<(PathBuf, &'static str)> {
    let mut out = Vec::new();
    // A stack of (directory, levels left), not a call per level: nothing in
    // the crate recurses.
    let mut to_list = vec![(dir.to_path_buf(), depth)];
    while let Some((d, depth)) = to_list.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for path in paths.into_iter().rev() {
            let foonish = matches!(
                path.extension().and_then(|e| e.to_str()),
                Some("txt" | "json")
            );
            if depth > 1 && path.is_dir() {
                to_list.push((path, depth - 1));
            } else if (foonish || depth > 1)
                && let Some(why) = not_a_file(&path)
            {
                out.push((path, why));
            }
        }
    }
    out.sort();
    out
}

/// Refuses, before anything is read, a FOON file whose size alone says it
/// will not fit in the memory limit (as [`read_file`] does again when it
/// comes to it), so that a load fails before reading the files beside it.
pub(crate) fn check_sizes(inputs: &[Input], opts: ReadOptions) -> Result<()> {
    let Some(limit) = opts.memory_limit.or_else(MemoryLimit::of_machine) else {
        return Ok(());
    };
    for input in expand(inputs)? {
        if let Input::Path(p) = &input
            && let Ok(meta) = std::fs::metadata(p)
            && meta.is_file()
        {
            limit.check_text_size(&input.name(), meta.len())?;
        }
    }
    Ok(())
}

/// Reads one input, in whichever form it is, into `builder`.
pub fn read_file(input: &Input, builder: &mut FoonBuilder, opts: ReadOptions) -> Result<FileRead> {
    let name = input.name();
    let path = PathBuf::from(&name);
    let on_bad = opts.on_bad_unit;
    let limit = opts.memory_limit.or_else(MemoryLimit::of_machine);
    builder.memory_limit = limit;
    let (reader, bytes, known): (Box<dyn Read>, u64, bool) = match input {
        Input::Path(p) => {
            let file = std::fs::File::open(p).map_err(|e| Error::io(&name, e))?;
            let meta = file.metadata().ok();
            // A device or a pipe given by name has no size up front.
            let known = meta.as_ref().is_some_and(|m| m.is_file());
            let bytes = meta.map(|m| m.len()).unwrap_or(0);
            if known && let Some(l) = limit {
                l.check_text_size(&name, bytes)?;
            }
            builder.reserve_for_text(bytes);
            (Box::new(file), bytes, known)
        }
        Input::Stdin => {
            // Its size is not known: the reader's tables start small.
            builder.reserve_for_text(0);
            (Box::new(std::io::stdin()), 0, false)
        }
        Input::Text { text, .. } => {
            builder.reserve_for_text(text.len() as u64);
            let head = &text.as_bytes()[..text.len().min(1 << 16)];
            if !format::looks_like_json(text) && cr_line_ends(head) {
                return Err(Error::parse(&name, 1, CR_LINE_ENDS));
            }
            let summary = if format::looks_like_json(text) {
                format::read_foon_json(text, &name, builder, on_bad)?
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
    let watched = Watched {
        inner: reader,
        name: &name,
        limit,
        known,
        bytes: 0,
        next_check: CHECK_EVERY_BYTES,
    };
    let mut reader = std::io::BufReader::with_capacity(1 << 16, watched);
    let head = reader
        .fill_buf()
        .map_err(|e| stopped(Error::io(&name, e)))?;
    // The first byte that is not white space tells; only a text that
    // opens with something else than ASCII (a byte-order mark, Unicode
    // space) needs the full look. White space is Unicode's, as `trim`
    // has it: ASCII's and the vertical tab, which `is_ascii_whitespace`
    // leaves out.
    let is_json = match head
        .iter()
        .find(|&&c| !(c.is_ascii_whitespace() || c == 0x0b))
    {
        Some(b'{' | b'[') => true,
        Some(&c) if c >= 0x80 => format::looks_like_json(&String::from_utf8_lossy(head)),
        _ => false,
    };
    if !is_json && cr_line_ends(head) {
        return Err(Error::parse(&name, 1, CR_LINE_ENDS));
    }
    let (form, summary) = if is_json {
        // Held whole: the JSON reader needs the text. The watch above
        // bounds it by the memory limit.
        let bound = Bound {
            max: u64::MAX,
            what: "a JSON FOON",
            expected: "a JSON FOON (docs/json-schema.md)",
            limit: None,
        };
        let text = read_bounded(&mut reader, &name, &bound).map_err(stopped)?;
        let s = format::read_foon_json(&text, &name, builder, on_bad)?;
        (Form::Json, s)
    } else {
        let s = format::read_foon_with(reader, &name, builder, on_bad).map_err(stopped)?;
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

/// Bytes between two looks at the memory while a FOON is read.
const CHECK_EVERY_BYTES: u64 = 1 << 20;

/// A FOON's bytes on their way to the reader, with a look at the memory
/// every [`CHECK_EVERY_BYTES`]: the resident size against the reading's
/// share of the limit, and, for an input whose size was not known up front
/// (standard input, a device), the text so far against the limit as a file
/// of that size is checked before reading. A check that fails ends the read
/// with an I/O error carrying the [`Error`], which [`stopped`] takes out.
struct Watched<'a, R> {
    inner: R,
    name: &'a str,
    limit: Option<MemoryLimit>,
    known: bool,
    bytes: u64,
    next_check: u64,
}

impl<R: Read> Read for Watched<'_, R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.bytes += n as u64;
        if self.bytes >= self.next_check {
            self.next_check = self.bytes + CHECK_EVERY_BYTES;
            if let Some(l) = self.limit {
                let check = if self.known {
                    Ok(())
                } else {
                    l.check_text_size(self.name, self.bytes)
                };
                check
                    .and_then(|()| l.check_resident_after(self.name, self.bytes))
                    .map_err(std::io::Error::other)?;
            }
        }
        Ok(n)
    }
}

/// The error a [`Watched`] check raised, if that is what ended the read.
fn stopped(e: Error) -> Error {
    match e {
        Error::Io { path, source } => match source.get_ref().is_some_and(|r| r.is::<Error>()) {
            true => *source
                .into_inner()
                .expect("checked above")
                .downcast::<Error>()
                .expect("checked above"),
            false => Error::Io { path, source },
        },
        e => e,
    }
}

/// The files read, for messages: the first, and how many more.
pub(crate) fn describe(files: &[Input]) -> String {
    match files {
        [] => "the FOON".to_string(),
        [one] => one.name(),
        [first, rest @ ..] => format!("{} and {} more files", first.name(), rest.len()),
    }
}

/// Reads every file named by `paths` (see `expand`) into one graph, in
/// order, reporting progress after each file.
pub fn read_all(
    inputs: &[Input],
    opts: ReadOptions,
    mut progress: impl FnMut(Progress),
) -> Result<(Foon, Vec<FileRead>)> {
    // What the machine has available is asked once, and every file's
    // checks measure against that reading (`foon stats` of the FOON-111
    // directory read `/proc/meminfo` 83 times).
    let opts = ReadOptions {
        memory_limit: opts.memory_limit.or_else(MemoryLimit::of_machine),
        ..opts
    };
    let files = expand(inputs)?;
    let total: u64 = files
        .iter()
        .map(|i| match i {
            Input::Path(p) => std::fs::metadata(p).map(|m| m.len()).unwrap_or(0),
            Input::Text { text, .. } => text.len() as u64,
            Input::Stdin => 0,
        })
        .sum();
    let mut b = FoonBuilder::new(opts.level, opts.identity);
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
    if let Some(l) = opts.memory_limit {
        l.check_room(&format!("{}: indexing", describe(&files)), b.index_bytes())?;
    }
    Ok((b.finish(), reads))
}
