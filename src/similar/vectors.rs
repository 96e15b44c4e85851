//! Word vectors: read from GloVe's text form (one word and its numbers a
//! line, as `scripts/install-vectors.sh` installs the full model) or from the
//! compact quantised form of `scripts/make_vector_subset.py`, which the
//! crate embeds, or looked up in a compiled table ([`super::vector_table`],
//! `foon compile-vectors`) without reading it whole. Vectors are kept unit
//! length: only their directions matter to a cosine.

use super::vector_table::{TABLE_MAGIC, VectorTable};
use crate::error::{Error, ParseError, Result};
use crate::util::limits::MemoryLimit;
use rustc_hash::FxHashMap;
use std::borrow::Cow;
use std::fs::File;
use std::io::Read;
use std::os::unix::fs::FileExt;
use std::path::Path;
use std::sync::Arc;

/// The compact subset shipped in the repository (`models/glove-subset.fvec`).
pub const EMBEDDED: &[u8] = include_bytes!("../../models/glove-subset.fvec");

/// The name the embedded subset goes by in messages and reports.
pub const EMBEDDED_NAME: &str = "the embedded GloVe 6B 50d subset";

const MAGIC: &[u8] = b"FOONVEC1\n";

/// Most dimensions a model may have: GloVe's largest is 300.
pub const MAX_DIMS: usize = 1024;

/// The most a word-vector file may hold, in bytes: GloVe's largest text
/// model (840B tokens, 300 dimensions) is 5.6 GB.
pub const MAX_VECTOR_BYTES: u64 = 8 << 30;

/// How often the memory in use is looked at while a model is read.
const CHECK_MODEL_BYTES: usize = 64 << 20;

/// The line (from 1) of byte `at`.
fn line_at(bytes: &[u8], at: usize) -> usize {
    1 + memchr::memchr_iter(b'\n', &bytes[..at]).count()
}

fn not_text(name: &str, line: usize) -> Error {
    Error::parse(
        name,
        line,
        "word vectors must be UTF-8 text (GloVe's form: a word and its numbers a line) or the compact form",
    )
}

/// The bytes of a model file, read in 1 MiB pieces with the bounds of
/// [`WordVectors::load_within`]. The text form is checked as it comes (the
/// compact form, binary, is told by its first bytes and checked whole).
fn read_model(mut file: File, name: &str, limit: Option<MemoryLimit>) -> Result<Vec<u8>> {
    let mut bytes: Vec<u8> = Vec::new();
    let mut piece = vec![0u8; 1 << 20];
    // Bytes of the text form checked so far, once the form is known.
    let mut text_checked: Option<usize> = None;
    let mut next_check = CHECK_MODEL_BYTES;
    loop {
        let n = match file.read(&mut piece) {
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Error::io(name, e)),
        };
        bytes.extend_from_slice(&piece[..n]);
        if text_checked.is_none() && (n == 0 || bytes.len() >= MAGIC.len()) {
            text_checked = (!bytes.starts_with(MAGIC)).then_some(0);
        }
        if let Some(from) = text_checked.as_mut() {
            if let Some(at) = memchr::memchr(0, &bytes[*from..]) {
                return Err(not_text(name, line_at(&bytes, *from + at)));
            }
            match std::str::from_utf8(&bytes[*from..]) {
                Ok(_) => *from = bytes.len(),
                // A character cut at the end of the piece: the next one
                // completes it.
                Err(e) if e.error_len().is_none() && n > 0 => *from += e.valid_up_to(),
                Err(e) => return Err(not_text(name, line_at(&bytes, *from + e.valid_up_to()))),
            }
        }
        if n == 0 {
            return Ok(bytes);
        }
        if bytes.len() as u64 > MAX_VECTOR_BYTES {
            return Err(too_large(name));
        }
        if bytes.len() >= next_check {
            next_check += CHECK_MODEL_BYTES;
            if let Some(l) = limit {
                l.check_resident_after(name, bytes.len() as u64)?;
            }
        }
    }
}

/// Whether `file` starts with the table's magic bytes, looked at without
/// moving its position (so a file that is not a table is read from its
/// start; a pipe, which cannot be looked at so, is not a table).
fn is_table(file: &File) -> bool {
    let mut start = [0u8; TABLE_MAGIC.len()];
    let mut got = 0;
    while got < start.len() {
        match file.read_at(&mut start[got..], got as u64) {
            Ok(0) => return false,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => return false,
        }
    }
    start == TABLE_MAGIC
}

fn too_large(name: &str) -> Error {
    Error::Limit(format!(
        "{name}: more than {} GiB: no word-vector model is this large (is it the right file?)",
        MAX_VECTOR_BYTES >> 30
    ))
}

/// Pre-trained word vectors, unit length, one row per word.
#[derive(Clone, Debug)]
pub struct WordVectors {
    dims: usize,
    rows: Rows,
    /// Where the vectors came from, for reports.
    pub source: String,
}

/// Where the vectors are.
#[derive(Clone, Debug)]
enum Rows {
    /// Read whole: each word's row of `data`.
    Held {
        index: FxHashMap<Box<str>, u32>,
        data: Vec<f32>,
    },
    /// Looked up in a table file, a word at a time.
    Table(Arc<VectorTable>),
}

impl WordVectors {
    /// The subset the crate embeds.
    pub fn embedded() -> WordVectors {
        Self::from_compact(EMBEDDED, EMBEDDED_NAME).expect("the embedded subset is well formed")
    }

    /// Reads a model file: a table or the compact form (by their first
    /// bytes) or GloVe's text form, within what this machine has available.
    pub fn load(path: &Path) -> Result<WordVectors> {
        Self::load_within(path, MemoryLimit::of_machine())
    }

    /// [`WordVectors::load`] within `limit` (none: no memory check). The
    /// file is read with a bound ([`MAX_VECTOR_BYTES`], and the memory in
    /// use looked at every 64 MiB), and text that is not text (a NUL byte,
    /// bytes that are not UTF-8) is refused as it comes: so a device, a
    /// pipe that never ends or a wrong file is refused at once instead of
    /// filling the memory.
    ///
    /// A table is opened instead: only its header and words are read.
    pub fn load_within(path: &Path, limit: Option<MemoryLimit>) -> Result<WordVectors> {
        let name = path.display().to_string();
        let file = File::open(path).map_err(|e| Error::io(&name, e))?;
        if is_table(&file) {
            let size = file.metadata().map_err(|e| Error::io(&name, e))?.len();
            if size > MAX_VECTOR_BYTES {
                return Err(too_large(&name));
            }
            let table = VectorTable::open(file, &name, limit)?;
            return Ok(WordVectors {
                dims: table.dims(),
                rows: Rows::Table(Arc::new(table)),
                source: name,
            });
        }
        let bytes = read_model(file, &name, limit)?;
        if bytes.starts_with(MAGIC) {
            Self::from_compact(&bytes, &name)
        } else {
            Self::from_text(&bytes, &name)
        }
    }

    /// How many words the model knows.
    pub fn len(&self) -> usize {
        match &self.rows {
            Rows::Held { index, .. } => index.len(),
            Rows::Table(t) => t.word_count(),
        }
    }

    /// Whether the model knows no word.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The dimensions of a vector.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// The unit vector of a word (lower case), if the model knows it: read
    /// from the file for a table.
    pub fn get(&self, word: &str) -> Option<Cow<'_, [f32]>> {
        match &self.rows {
            Rows::Held { index, data } => {
                let i = *index.get(word)? as usize;
                Some(Cow::Borrowed(&data[i * self.dims..(i + 1) * self.dims]))
            }
            Rows::Table(t) => t.get(word).map(Cow::Owned),
        }
    }

    /// Whether the model knows a word.
    pub fn knows(&self, word: &str) -> bool {
        match &self.rows {
            Rows::Held { index, .. } => index.contains_key(word),
            Rows::Table(t) => t.knows(word),
        }
    }

    /// For a table, the first vector that could not be read or was corrupt
    /// (the answers since lacked its word): an error to report, never to
    /// pass over.
    pub fn fault(&self) -> Option<Error> {
        match &self.rows {
            Rows::Held { .. } => None,
            Rows::Table(t) => t.fault(),
        }
    }

    /// The model as a table ([`super::vector_table`]): the same unit
    /// vectors, bit for bit. A table is not compiled again.
    pub fn to_table(&self) -> Result<Vec<u8>> {
        match &self.rows {
            Rows::Held { index, data } => {
                let rows = index
                    .iter()
                    .map(|(w, &i)| {
                        let i = i as usize;
                        (&**w, &data[i * self.dims..(i + 1) * self.dims])
                    })
                    .collect();
                super::vector_table::table_bytes(self.dims, rows)
            }
            Rows::Table(_) => Err(Error::Usage(format!(
                "{} is a word-vector table already: compile the text it was made from",
                self.source
            ))),
        }
    }

    fn push(&mut self, word: &str, v: &[f32]) {
        let Rows::Held { index, data } = &mut self.rows else {
            return;
        };
        if index.contains_key(word) {
            return;
        }
        let norm = v.iter().map(|x| x * x).sum::<f32>().sqrt();
        let norm = if norm > 0.0 { norm } else { 1.0 };
        index.insert(word.into(), index.len() as u32);
        data.extend(v.iter().map(|x| x / norm));
    }

    fn empty(dims: usize, source: &str) -> WordVectors {
        WordVectors {
            dims,
            rows: Rows::Held {
                index: FxHashMap::default(),
                data: Vec::new(),
            },
            source: source.to_string(),
        }
    }

    /// GloVe's text form: `word x1 x2 … xd` a line, every line the same d.
    fn from_text(bytes: &[u8], name: &str) -> Result<WordVectors> {
        let bad = |line: usize, message: String| {
            Error::Parse(ParseError {
                path: name.to_string(),
                line,
                column: None,
                message,
                in_unit: false,
            })
        };
        // Lines of CR alone read as one line: named as such, as in every
        // other text input (it was `found '0.2\rpepper'`).
        if crate::util::bounded::cr_line_ends(&bytes[..bytes.len().min(1 << 16)]) {
            return Err(bad(1, crate::util::bounded::CR_LINE_ENDS.to_string()));
        }
        let text = std::str::from_utf8(bytes)
            .map_err(|e| not_text(name, line_at(bytes, e.valid_up_to())))?;
        let mut model: Option<WordVectors> = None;
        let mut v = Vec::new();
        for (n, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let mut parts = line.split(' ');
            let word = parts.next().unwrap_or_default();
            v.clear();
            for x in parts {
                v.push(x.parse::<f32>().map_err(|_| {
                    bad(
                        n + 1,
                        format!(
                            "expected numbers after the word '{}', found '{}'",
                            crate::error::excerpt(word),
                            crate::error::excerpt(x)
                        ),
                    )
                })?);
            }
            if v.is_empty() {
                return Err(bad(
                    n + 1,
                    format!(
                        "expected numbers after the word '{}', found none",
                        crate::error::excerpt(word)
                    ),
                ));
            }
            if v.len() > MAX_DIMS {
                return Err(bad(
                    n + 1,
                    format!(
                        "expected at most {MAX_DIMS} numbers after the word, found {}",
                        v.len()
                    ),
                ));
            }
            let m = model.get_or_insert_with(|| Self::empty(v.len(), name));
            if v.len() != m.dims {
                return Err(bad(
                    n + 1,
                    format!(
                        "expected {} numbers after the word, as on the first line, found {}",
                        m.dims,
                        v.len()
                    ),
                ));
            }
            m.push(word, &v);
        }
        model.ok_or_else(|| bad(1, "no word vectors in the file".into()))
    }

    /// The compact form: magic, u32 dimensions, u32 words, then per word a
    /// u8 length, its bytes, an f32 length and the direction as i8 × 127.
    fn from_compact(bytes: &[u8], name: &str) -> Result<WordVectors> {
        let bad = |at: usize, message: &str| {
            Error::Parse(ParseError {
                path: name.to_string(),
                line: 1,
                column: None,
                message: format!("compact word vectors, byte {at}: {message}"),
                in_unit: false,
            })
        };
        let mut at = MAGIC.len();
        let u32_at = |at: usize| -> Option<u32> {
            Some(u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
        };
        let dims = u32_at(at).ok_or_else(|| bad(at, "expected the dimensions"))? as usize;
        let count = u32_at(at + 4).ok_or_else(|| bad(at + 4, "expected the word count"))? as usize;
        at += 8;
        if dims == 0 || dims > MAX_DIMS {
            return Err(bad(MAGIC.len(), "dimensions must be 1 to 1024"));
        }
        let mut m = Self::empty(dims, name);
        // No table larger than the file can fill: each word takes at least
        // 5 + dims bytes.
        let fits = bytes.len() / (5 + dims);
        if let Rows::Held { data, .. } = &mut m.rows {
            data.reserve(count.min(fits) * dims);
        }
        let mut v = vec![0f32; dims];
        for _ in 0..count {
            let len = *bytes
                .get(at)
                .ok_or_else(|| bad(at, "the file ends before its last word"))?
                as usize;
            let word = bytes
                .get(at + 1..at + 1 + len)
                .ok_or_else(|| bad(at, "the file ends inside a word"))?;
            let word = std::str::from_utf8(word).map_err(|_| bad(at, "a word is not UTF-8"))?;
            at += 1 + len + 4;
            let q = bytes
                .get(at..at + dims)
                .ok_or_else(|| bad(at, "the file ends inside a vector"))?;
            for (x, &b) in v.iter_mut().zip(q) {
                *x = b as i8 as f32 / 127.0;
            }
            m.push(word, &v);
            at += dims;
        }
        if at != bytes.len() {
            return Err(bad(at, "bytes after the last word"));
        }
        Ok(m)
    }
}

/// The cosine of two unit vectors.
pub fn cosine(a: &[f32], b: &[f32]) -> f32 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_subset_knows_food_words_and_their_neighbours() {
        let m = WordVectors::embedded();
        assert_eq!(m.dims(), 50);
        assert!(m.len() > 10_000);
        let c = |a: &str, b: &str| cosine(&m.get(a).unwrap(), &m.get(b).unwrap());
        assert!(c("zucchini", "cucumber") > c("zucchini", "bread"));
        assert!((c("onion", "onion") - 1.0).abs() < 0.02);
    }

    #[test]
    fn text_form_is_read_and_a_short_line_is_named() {
        let m = WordVectors::from_text(b"salt 1 0\npepper 0.6 0.8\n", "v.txt").unwrap();
        assert_eq!(m.len(), 2);
        assert!((cosine(&m.get("salt").unwrap(), &m.get("pepper").unwrap()) - 0.6).abs() < 1e-6);
        let e = WordVectors::from_text(b"salt 1 0\npepper 0.6\n", "v.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "v.txt:2: expected 2 numbers after the word, as on the first line, found 1"
        );
        let e = WordVectors::from_text(b"salt 1 x\n", "v.txt").unwrap_err();
        assert!(
            e.to_string().starts_with("v.txt:1: expected numbers"),
            "{e}"
        );
    }

    #[test]
    fn a_word_alone_and_too_many_numbers_are_named() {
        let e = WordVectors::from_text(b"salt\n", "v.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "v.txt:1: expected numbers after the word 'salt', found none"
        );
        let long = format!("salt{}\n", " 0.5".repeat(2000));
        let e = WordVectors::from_text(long.as_bytes(), "v.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "v.txt:1: expected at most 1024 numbers after the word, found 2000"
        );
    }

    /// The reader checks the text form as it comes, across its 1 MiB
    /// pieces: a character cut between two pieces is whole, a NUL byte or a
    /// byte that is not UTF-8 is named at its line; the compact form,
    /// binary, is not checked so.
    #[test]
    fn a_model_is_read_in_pieces_and_checked_as_it_comes() {
        let dir = tempfile::tempdir().unwrap();
        let write = |name: &str, bytes: &[u8]| {
            let p = dir.path().join(name);
            std::fs::write(&p, bytes).unwrap();
            p
        };
        // "é" (two bytes) straddling byte 1 MiB, on line 2.
        let mut text = b"salt 1 0\n".to_vec();
        let pad = (1 << 20) - 1 - text.len() - 1;
        text.extend(std::iter::repeat_n(b'a', pad));
        text.extend_from_slice("é 0 1\n".as_bytes());
        let m = WordVectors::load_within(&write("cut.txt", &text), None).unwrap();
        assert!(m.knows("salt") && m.len() == 2);
        let bad_lines: [(&str, &[u8]); 2] = [
            ("nul.txt", b"pepper 1\x00 0\n"),
            ("ff.txt", b"pepper \xff 0\n"),
        ];
        for (name, line) in bad_lines {
            let bad = [&text[..], line].concat();
            let e = WordVectors::load_within(&write(name, &bad), None).unwrap_err();
            let want = format!("{name}:3: word vectors must be UTF-8");
            assert!(e.to_string().contains(&want), "{e}");
        }
        let m = WordVectors::load_within(&write("m.fvec", EMBEDDED), None).unwrap();
        assert_eq!(m.len(), WordVectors::embedded().len());
    }

    #[test]
    fn a_cut_compact_file_is_refused() {
        let cut = &EMBEDDED[..EMBEDDED.len() - 3];
        let e = WordVectors::from_compact(cut, "s.fvec").unwrap_err();
        assert!(
            e.to_string().contains("the file ends inside a vector"),
            "{e}"
        );
    }
}
