//! One input: a file, standard input, or text already in memory (the
//! embedded example, a string a caller hands over).

use crate::error::{Error, Result};
use crate::util::limits::MemoryLimit;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Where one input comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Input {
    /// A file, or for a FOON a directory standing for its `.txt` and `.json`
    /// files.
    Path(PathBuf),
    /// Standard input, read once.
    Stdin,
    /// Text in memory, with the name used in messages.
    Text {
        /// The name messages give it, e.g. `<example>/foon.txt`.
        name: String,
        /// The text itself.
        text: String,
    },
}

impl Input {
    /// A command-line argument: `-` is standard input, anything else a path.
    pub fn from_arg(arg: impl Into<PathBuf>) -> Input {
        let p = arg.into();
        if p.as_os_str() == "-" {
            Input::Stdin
        } else {
            Input::Path(p)
        }
    }

    /// Text in memory, named `name` in messages.
    pub fn text(name: impl Into<String>, text: impl Into<String>) -> Input {
        Input::Text {
            name: name.into(),
            text: text.into(),
        }
    }

    /// The name messages give this input.
    pub fn name(&self) -> String {
        match self {
            Input::Path(p) => p.display().to_string(),
            Input::Stdin => "<stdin>".to_string(),
            Input::Text { name, .. } => name.clone(),
        }
    }

    /// The path, for an input that is a file or directory.
    pub fn as_path(&self) -> Option<&Path> {
        match self {
            Input::Path(p) => Some(p),
            _ => None,
        }
    }

    /// A small input beside a FOON (a kitchen, goal, motion, utensil, cost
    /// or plan file) as text, read with a bound: see [`read_small`].
    pub(crate) fn read_small(&self, kind: Small, limit: Option<MemoryLimit>) -> Result<String> {
        let (max, limit) = small_bound(limit);
        let name = self.name();
        let bound = Bound {
            max,
            what: kind.noun(),
            expected: kind.holds(),
            limit,
        };
        match self {
            Input::Text { text, .. } => read_bounded(text.as_bytes(), &name, &bound),
            Input::Path(p) => {
                let file = std::fs::File::open(p).map_err(|e| Error::io(&name, e))?;
                read_bounded(file, &name, &bound)
            }
            Input::Stdin => read_bounded(std::io::stdin().lock(), &name, &bound),
        }
    }
}

/// The most a kitchen, goal, motion, utensil, cost or plan file may hold,
/// in bytes: far beyond any real one (the kitchen of a generated 3M-unit
/// FOON is 3.4 MB, the shared data's files are under 100 kB), and small
/// enough that a wrong file, a device or a pipe that never ends is refused
/// at once instead of filling the memory.
pub const MAX_SMALL_BYTES: u64 = 64 << 20;

/// Memory that parsing a small file may take per byte of it, at most: a
/// kitchen of `{"label":"a"}` entries (14 bytes each) holds a 96-byte
/// object and a string per entry (measured 9.5 bytes a byte; the text itself
/// is held too). Under a memory limit, a small file may hold at most the
/// limit divided by this.
pub const SMALL_BYTES_PER_BYTE: u64 = 12;

/// The bound on a small file: [`MAX_SMALL_BYTES`], or less under a memory
/// limit too small for it (then the limit, for the message).
fn small_bound(limit: Option<MemoryLimit>) -> (u64, Option<MemoryLimit>) {
    match limit {
        Some(l) if l.bytes / SMALL_BYTES_PER_BYTE < MAX_SMALL_BYTES => {
            (l.bytes / SMALL_BYTES_PER_BYTE, Some(l))
        }
        _ => (MAX_SMALL_BYTES, None),
    }
}

/// The small files beside a FOON, for bounds and messages.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub(crate) enum Small {
    Kitchen,
    Goals,
    Motions,
    Utensils,
    Costs,
    Plan,
}

impl Small {
    /// What the file is, in a message.
    fn noun(self) -> &'static str {
        match self {
            Small::Kitchen => "a kitchen file",
            Small::Goals => "a goal file",
            Small::Motions => "a motion list",
            Small::Utensils => "a utensil list",
            Small::Costs => "a cost list",
            Small::Plan => "a plan",
        }
    }

    /// What it holds.
    fn holds(self) -> &'static str {
        match self {
            Small::Kitchen | Small::Goals => "a JSON list of objects",
            Small::Motions => "motion<TAB>success rate lines",
            Small::Utensils => "one utensil label per line",
            Small::Costs => "motion<TAB>cost lines",
            Small::Plan => "one (fu-<unit>-...) action per line",
        }
    }
}

/// How far [`read_bounded`] reads, and what the messages say.
pub(crate) struct Bound<'a> {
    /// Bytes past which reading stops with an error.
    pub max: u64,
    /// What the input is (`a kitchen file`).
    pub what: &'a str,
    /// What it should hold (`a JSON list of objects`).
    pub expected: &'a str,
    /// The memory limit that set `max`, if it did.
    pub limit: Option<MemoryLimit>,
}

/// Bytes read at a time.
const CHUNK: usize = 1 << 16;

/// Reads `r` to its end as text, a chunk at a time, so that an input that
/// never ends (`/dev/zero`, a pipe) stops at `bound.max` bytes, and binary
/// data stops at its first NUL byte or invalid UTF-8 sequence, as a parse
/// error at its line. A UTF-8 byte-order mark at the start is dropped.
pub(crate) fn read_bounded(r: impl Read, name: &str, bound: &Bound) -> Result<String> {
    read_watched(r, name, bound, |_, _| Ok(()))
}

/// [`read_bounded`], calling `watch(bytes, lines)` after each chunk with the
/// bytes and complete lines read so far (for memory checks).
pub(crate) fn read_watched(
    mut r: impl Read,
    name: &str,
    bound: &Bound,
    mut watch: impl FnMut(u64, usize) -> Result<()>,
) -> Result<String> {
    let mut buf: Vec<u8> = Vec::new();
    // Bytes known to be valid UTF-8, and line ends before them.
    let (mut valid, mut lines) = (0usize, 0usize);
    let bad = |buf: &[u8], at: usize, what: &str| {
        let line = 1 + memchr::memchr_iter(b'\n', &buf[..at]).count();
        Error::parse(name, line, format!("{what}: expected {}", bound.expected))
    };
    loop {
        let start = buf.len();
        // One byte past the bound tells an input of exactly `max` bytes from
        // a longer one.
        let room = bound.max.saturating_add(1).saturating_sub(start as u64);
        let want = CHUNK.min(room.try_into().unwrap_or(CHUNK));
        buf.resize(start + want, 0);
        let n = loop {
            match r.read(&mut buf[start..]) {
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(Error::io(name, e)),
                Ok(n) => break n,
            }
        };
        buf.truncate(start + n);
        // The first defect, NUL byte or invalid UTF-8, whichever comes first.
        let nul = memchr::memchr(0, &buf[start..]).map(|i| start + i);
        let invalid = match std::str::from_utf8(&buf[valid..]) {
            Ok(_) => {
                valid = buf.len();
                None
            }
            Err(e) if e.error_len().is_some() || n == 0 => Some(valid + e.valid_up_to()),
            // A character cut by the chunk's end: the next chunk completes it.
            Err(e) => {
                valid += e.valid_up_to();
                None
            }
        };
        match (nul, invalid) {
            (Some(z), i) if i.is_none_or(|i| z <= i) => {
                return Err(bad(&buf, z, "NUL byte, binary data"));
            }
            (_, Some(i)) => return Err(bad(&buf, i, "not valid UTF-8 text")),
            _ => {}
        }
        if n == 0 {
            break;
        }
        if buf.len() as u64 > bound.max {
            return Err(too_large(name, bound));
        }
        lines += memchr::memchr_iter(b'\n', &buf[start..]).count();
        watch(buf.len() as u64, lines)?;
    }
    let mut text = String::from_utf8(buf).expect("checked chunk by chunk");
    if text.starts_with('\u{feff}') {
        text.replace_range(..'\u{feff}'.len_utf8(), "");
    }
    Ok(text)
}

fn too_large(name: &str, bound: &Bound) -> Error {
    let within = match bound.limit {
        Some(l) => format!(" within {}", l.describe()),
        None => String::new(),
    };
    Error::Limit(format!(
        "{name}: stopped reading at {}, the most {} may hold{within} (expected {})",
        crate::util::limits::megabytes(bound.max),
        bound.what,
        bound.expected
    ))
}

impl From<&Path> for Input {
    fn from(p: &Path) -> Input {
        Input::Path(p.to_path_buf())
    }
}

impl From<PathBuf> for Input {
    fn from(p: PathBuf) -> Input {
        Input::Path(p)
    }
}
