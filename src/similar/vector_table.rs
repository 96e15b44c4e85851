//! The word-vector table: a word model compiled so that a process looks
//! words up in it without reading the whole file. Opening it reads the
//! header and the sorted words (for GloVe 6B 50d, 4.6 MB of its 84 MB);
//! each vector asked for is then read alone, with one `read_at`. The
//! vectors are the unit vectors the reader of the model's text computed,
//! bit for bit, so a table answers as the text it was compiled from.
//! `foon compile-vectors` writes it ([`table_bytes`]).
//!
//! Form, little-endian: [`TABLE_MAGIC`], u32 dimensions d, u32 words n,
//! u64 word bytes w; (n + 1) × u32, where each word starts in the word
//! bytes (the last is w); the w word bytes, UTF-8, the words sorted by
//! their bytes, each once; n × d × f32, each word's unit vector in the
//! words' order.
//!
//! A file that is cut or corrupt is refused when it opens where that is
//! cheap to see (its size against its header, the words' order and UTF-8);
//! a vector that is not a unit vector of finite numbers, or that cannot be
//! read, is known only when it is asked for: it is then left unknown and
//! kept as the table's [`VectorTable::fault`], which the caller reports.

use crate::error::{Error, ParseError, Result, excerpt};
use crate::util::limits::MemoryLimit;
use std::fs::File;
use std::os::unix::fs::FileExt;
use std::sync::Mutex;

/// The first bytes of a table (as long as the compact form's, so that one
/// look at a file's start tells the forms apart).
pub const TABLE_MAGIC: &[u8] = b"FOONVTAB\n";

/// The magic, the dimensions, the word count and the word bytes' length.
const HEADER_BYTES: u64 = TABLE_MAGIC.len() as u64 + 4 + 4 + 8;

/// How far a stored vector's squared length may be from 1 (f32 rounding
/// of 1,024 components stays far below it).
const UNIT_SLACK: f32 = 1e-3;

/// A compiled word model, open.
#[derive(Debug)]
pub struct VectorTable {
    file: File,
    name: String,
    dims: usize,
    /// Where each word starts in `words`; one more than the words.
    starts: Vec<u32>,
    words: String,
    /// Where the vectors start in the file.
    vectors_at: u64,
    fault: Mutex<Option<ParseError>>,
}

fn bad(name: &str, at: u64, message: String) -> Error {
    Error::Parse(ParseError {
        path: name.to_string(),
        line: 1,
        column: None,
        message: format!("word-vector table, byte {at}: {message}"),
        in_unit: false,
    })
}

fn read_exact(file: &File, name: &str, at: u64, len: u64) -> Result<Vec<u8>> {
    let mut bytes = vec![0u8; len as usize];
    file.read_exact_at(&mut bytes, at)
        .map_err(|e| Error::io(name, e))?;
    Ok(bytes)
}

fn u32_at(bytes: &[u8], at: usize) -> u32 {
    u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes"))
}

impl VectorTable {
    /// Opens the table `file` (named `name` in messages); its magic has
    /// been seen. Reads the header and the words only, refusing them where
    /// they do not fit `limit`.
    pub fn open(file: File, name: &str, limit: Option<MemoryLimit>) -> Result<VectorTable> {
        let size = file.metadata().map_err(|e| Error::io(name, e))?.len();
        if size < HEADER_BYTES {
            return Err(bad(
                name,
                size,
                format!("expected a header of {HEADER_BYTES} bytes, found a file of {size}"),
            ));
        }
        let header = read_exact(&file, name, 0, HEADER_BYTES)?;
        if !header.starts_with(TABLE_MAGIC) {
            return Err(bad(name, 0, "expected the table's magic bytes".into()));
        }
        let m = TABLE_MAGIC.len();
        let dims = u32_at(&header, m) as u64;
        let count = u32_at(&header, m + 4) as u64;
        let word_bytes = u64::from_le_bytes(header[m + 8..m + 16].try_into().expect("8 bytes"));
        if dims == 0 || dims > super::vectors::MAX_DIMS as u64 {
            return Err(bad(
                name,
                m as u64,
                format!(
                    "expected 1 to {} dimensions, found {dims}",
                    super::vectors::MAX_DIMS
                ),
            ));
        }
        if count == 0 {
            return Err(bad(name, m as u64 + 4, "expected words, found none".into()));
        }
        // In u128: a corrupt header's figures must not overflow.
        let index_bytes = 4 * (count as u128 + 1) + word_bytes as u128;
        let want = HEADER_BYTES as u128 + index_bytes + count as u128 * dims as u128 * 4;
        if want != size as u128 {
            return Err(bad(
                name,
                size.min(want.min(u64::MAX as u128) as u64),
                format!(
                    "expected {want} bytes for {count} words of {dims} dimensions and {word_bytes} bytes of words, found {size}: the file is cut short, has bytes after its end or is corrupt"
                ),
            ));
        }
        // The file's size holds the index, so it is below MAX_VECTOR_BYTES
        // only if the file is: the caller refuses larger files.
        if let Some(l) = limit {
            l.check_room(&format!("{name}: reading the words"), index_bytes as u64)?;
        }
        let starts_at = HEADER_BYTES;
        let raw = read_exact(&file, name, starts_at, 4 * (count + 1))?;
        let starts: Vec<u32> = raw
            .chunks_exact(4)
            .map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")))
            .collect();
        drop(raw);
        for (i, pair) in starts.windows(2).enumerate() {
            if pair[1] < pair[0] || pair[1] as u64 > word_bytes {
                return Err(bad(
                    name,
                    starts_at + 4 * (i as u64 + 1),
                    format!(
                        "expected where word {} starts, at most {word_bytes} and not before word {i}, found {}",
                        i + 1,
                        pair[1]
                    ),
                ));
            }
        }
        if starts[0] != 0 || starts[count as usize] as u64 != word_bytes {
            return Err(bad(
                name,
                starts_at,
                format!(
                    "expected the words to start at 0 and end at {word_bytes}, found {} and {}",
                    starts[0], starts[count as usize]
                ),
            ));
        }
        let words_at = starts_at + 4 * (count + 1);
        let words = read_exact(&file, name, words_at, word_bytes)?;
        let words = String::from_utf8(words).map_err(|e| {
            let at = e.utf8_error().valid_up_to() as u64;
            bad(name, words_at + at, "expected the words in UTF-8".into())
        })?;
        let table = VectorTable {
            file,
            name: name.to_string(),
            dims: dims as usize,
            starts,
            words,
            vectors_at: words_at + word_bytes,
            fault: Mutex::new(None),
        };
        // Looking up halves the sorted words: unsorted ones would hide words.
        for i in 1..count as usize {
            if table.word(i - 1) >= table.word(i) {
                return Err(bad(
                    name,
                    words_at + table.starts[i] as u64,
                    format!(
                        "expected the words sorted and each once, found '{}' after '{}'",
                        excerpt(table.word(i)),
                        excerpt(table.word(i - 1))
                    ),
                ));
            }
        }
        Ok(table)
    }

    /// The dimensions of a vector.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// How many words the table holds.
    pub fn word_count(&self) -> usize {
        self.starts.len() - 1
    }

    fn word(&self, i: usize) -> &str {
        &self.words[self.starts[i] as usize..self.starts[i + 1] as usize]
    }

    /// The place of `word` among the sorted words.
    fn find(&self, word: &str) -> Option<usize> {
        let (mut lo, mut hi) = (0, self.word_count());
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            match self.word(mid).as_bytes().cmp(word.as_bytes()) {
                std::cmp::Ordering::Less => lo = mid + 1,
                std::cmp::Ordering::Greater => hi = mid,
                std::cmp::Ordering::Equal => return Some(mid),
            }
        }
        None
    }

    /// Whether the table holds `word`.
    pub fn knows(&self, word: &str) -> bool {
        self.find(word).is_some()
    }

    /// The unit vector of `word`, read from the file; none when the table
    /// does not hold it, or when it cannot be read or is not a unit vector
    /// (then kept as the [`VectorTable::fault`]).
    pub fn get(&self, word: &str) -> Option<Vec<f32>> {
        let i = self.find(word)?;
        let len = self.dims as u64 * 4;
        let at = self.vectors_at + i as u64 * len;
        let mut bytes = vec![0u8; len as usize];
        if let Err(e) = self.file.read_exact_at(&mut bytes, at) {
            self.keep_fault(
                at,
                format!("the vector of '{}' cannot be read: {e}", excerpt(word)),
            );
            return None;
        }
        let v: Vec<f32> = bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes(b.try_into().expect("4 bytes")))
            .collect();
        let square: f32 = v.iter().map(|x| x * x).sum();
        // The reader keeps a vector of zeros as it is (it has no direction).
        let unit = (square - 1.0).abs() <= UNIT_SLACK || v.iter().all(|&x| x == 0.0);
        if !unit || !square.is_finite() {
            self.keep_fault(
                at,
                format!(
                    "expected the unit vector of '{}', found one of squared length {square}: the file is corrupt",
                    excerpt(word)
                ),
            );
            return None;
        }
        Some(v)
    }

    fn keep_fault(&self, at: u64, message: String) {
        let mut fault = self.fault.lock().unwrap_or_else(|p| p.into_inner());
        if fault.is_none()
            && let Error::Parse(p) = bad(&self.name, at, message)
        {
            *fault = Some(p);
        }
    }

    /// The first vector that could not be read or was not a unit vector,
    /// if any was asked for: answers given since then lacked that word.
    pub fn fault(&self) -> Option<Error> {
        let fault = self.fault.lock().unwrap_or_else(|p| p.into_inner());
        fault.clone().map(Error::Parse)
    }
}

/// The table of `dims`-dimensional `rows` (a word and its unit vector,
/// each word once, in any order), refused when its words pass what the
/// form's u32 offsets hold.
pub fn table_bytes(dims: usize, mut rows: Vec<(&str, &[f32])>) -> Result<Vec<u8>> {
    rows.sort_unstable_by(|a, b| a.0.as_bytes().cmp(b.0.as_bytes()));
    let word_bytes: usize = rows.iter().map(|r| r.0.len()).sum();
    if word_bytes > u32::MAX as usize || rows.len() >= u32::MAX as usize {
        return Err(Error::Limit(format!(
            "a word-vector table holds at most {} words and {} bytes of words; this model has {} words, {word_bytes} bytes",
            u32::MAX - 1,
            u32::MAX,
            rows.len()
        )));
    }
    let mut out = Vec::with_capacity(
        HEADER_BYTES as usize + 4 * (rows.len() + 1) + word_bytes + rows.len() * dims * 4,
    );
    out.extend_from_slice(TABLE_MAGIC);
    out.extend_from_slice(&(dims as u32).to_le_bytes());
    out.extend_from_slice(&(rows.len() as u32).to_le_bytes());
    out.extend_from_slice(&(word_bytes as u64).to_le_bytes());
    let mut start = 0u32;
    out.extend_from_slice(&start.to_le_bytes());
    for (word, _) in &rows {
        start += word.len() as u32;
        out.extend_from_slice(&start.to_le_bytes());
    }
    for (word, _) in &rows {
        out.extend_from_slice(word.as_bytes());
    }
    for (_, v) in &rows {
        debug_assert_eq!(v.len(), dims);
        for x in v.iter() {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::similar::WordVectors;

    /// A model of 200 made-up words in 7 dimensions, one word twice (the
    /// reader keeps its first line), as GloVe's text.
    fn text_model() -> String {
        let mut text = String::new();
        for i in 0..200u32 {
            let x: Vec<String> = (0..7u32)
                .map(|d| format!("{:.6}", ((i * 7 + d) as f32 * 0.37).sin() * (d + 1) as f32))
                .collect();
            text.push_str(&format!("w{}é{} {}\n", i % 13, i, x.join(" ")));
        }
        text.push_str("w0é0 1 1 1 1 1 1 1\n");
        text
    }

    fn written(dir: &tempfile::TempDir, name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    #[test]
    fn a_table_gives_the_texts_unit_vectors_bit_for_bit() {
        let dir = tempfile::tempdir().unwrap();
        let text = WordVectors::load_within(&written(&dir, "m.txt", text_model().as_bytes()), None)
            .unwrap();
        let bytes = text.to_table().unwrap();
        let table = WordVectors::load_within(&written(&dir, "m.fvt", &bytes), None).unwrap();
        assert!(text.fault().is_none() && table.source.ends_with("m.fvt"));
        assert_eq!((table.len(), table.dims()), (200, 7));
        for i in 0..200 {
            let w = format!("w{}é{i}", i % 13);
            let (a, b) = (text.get(&w).unwrap(), table.get(&w).unwrap());
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "{w}");
        }
        for unknown in ["w0", "", "w12é199x", "zzz"] {
            assert!(
                !table.knows(unknown) && table.get(unknown).is_none(),
                "{unknown}"
            );
        }
        assert!(table.fault().is_none());
        let again = table.to_table().unwrap_err().to_string();
        assert!(
            again.contains("m.fvt is a word-vector table already"),
            "{again}"
        );
    }

    /// Bytes of the table changed at `at` (from its end when negative).
    fn changed(table: &[u8], at: isize, with: &[u8]) -> Vec<u8> {
        let mut t = table.to_vec();
        let at = if at < 0 {
            t.len() - (-at) as usize
        } else {
            at as usize
        };
        t[at..at + with.len()].copy_from_slice(with);
        t
    }

    #[test]
    fn a_cut_or_corrupt_table_is_refused_naming_the_file_and_what_was_expected() {
        let dir = tempfile::tempdir().unwrap();
        let rows = vec![("pepper", &[0.6f32, 0.8][..]), ("salt", &[1.0, 0.0][..])];
        let t = table_bytes(2, rows).unwrap();
        // 25 header bytes, 3 starts, 10 bytes of words, 2 vectors.
        assert_eq!(t.len(), 25 + 12 + 10 + 16);
        let open = |bytes: &[u8]| {
            WordVectors::load_within(&written(&dir, "t.fvt", bytes), None)
                .unwrap_err()
                .to_string()
        };
        let m = TABLE_MAGIC.len() as isize;
        for (bytes, want) in [
            (
                t[..t.len() - 3].to_vec(),
                "t.fvt:1: word-vector table, byte 60: expected 63 bytes for 2 words of 2 dimensions and 10 bytes of words, found 60: the file is cut short",
            ),
            (
                [&t[..], b"x"].concat(),
                "t.fvt:1: word-vector table, byte 63: expected 63 bytes",
            ),
            (
                t[..20].to_vec(),
                "t.fvt:1: word-vector table, byte 20: expected a header of 25 bytes, found a file of 20",
            ),
            (
                changed(&t, m, &[0, 0, 0, 0]),
                "byte 9: expected 1 to 1024 dimensions, found 0",
            ),
            (
                changed(&t, m + 4, &[0, 0, 0, 0]),
                "byte 13: expected words, found none",
            ),
            (
                changed(&t, 29, &[11, 0, 0, 0]),
                "byte 29: expected where word 1 starts, at most 10 and not before word 0, found 11",
            ),
            (
                changed(&t, 25, &[1, 0, 0, 0]),
                "byte 25: expected the words to start at 0 and end at 10, found 1 and 10",
            ),
            (
                changed(&t, 37, b"salt"),
                "byte 43: expected the words sorted and each once, found 'salt' after 'salter'",
            ),
            (
                changed(&t, 37, &[0xff]),
                "t.fvt:1: word-vector table, byte 37: expected the words in UTF-8",
            ),
        ] {
            let e = open(&bytes);
            assert!(e.contains(want), "{e}\nwanted: {want}");
        }
        // A vector is looked at when it is read: a NaN or a vector not of
        // unit length leaves the word unknown and is the table's fault.
        for with in [f32::NAN.to_le_bytes(), 2f32.to_le_bytes()] {
            let p = written(&dir, "v.fvt", &changed(&t, -8, &with));
            let m = WordVectors::load_within(&p, None).unwrap();
            assert!(m.get("pepper").is_some() && m.fault().is_none());
            assert!(m.get("salt").is_none());
            let e = m.fault().unwrap().to_string();
            assert!(
                e.contains("v.fvt:1: word-vector table, byte 55: expected the unit vector of 'salt', found one of squared length")
                    && e.ends_with("the file is corrupt"),
                "{e}"
            );
        }
    }
}
