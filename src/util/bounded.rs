//! Reading a whole input with a bound: in chunks, so that a device or a
//! pipe that never ends stops at the bound, and binary data stops at its
//! first NUL byte or invalid UTF-8 sequence, as an error at its line.

use crate::error::{Error, Result};
use crate::util::limits::MemoryLimit;
use std::io::Read;

/// True when `head`, the start of a text, has line ends of CR alone (as
/// classic Mac OS wrote them): a CR and no LF at all, so that a reader
/// splitting at LF would see one line.
pub fn cr_line_ends(head: &[u8]) -> bool {
    memchr::memchr(b'\n', head).is_none() && memchr::memchr(b'\r', head).is_some()
}

/// The message for [`cr_line_ends`].
pub const CR_LINE_ENDS: &str =
    "the line ends are CR alone (classic Mac OS): expected LF or CR LF line ends";

/// How far [`read_bounded`] reads, and what the messages say.
pub struct Bound<'a> {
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
pub fn read_bounded(r: impl Read, name: &str, bound: &Bound) -> Result<String> {
    read_bounded_sized(r, 0, name, bound)
}

/// [`read_bounded`] of an input of about `size` bytes (a file's length; 0
/// when unknown): read in one chunk of that size, so that a file costs one
/// buffer and no copies. The size is only a hint: the bound still holds.
pub fn read_bounded_sized(
    mut r: impl Read,
    size: u64,
    name: &str,
    bound: &Bound,
) -> Result<String> {
    let mut buf: Vec<u8> = Vec::new();
    // Bytes known to be valid UTF-8.
    let mut valid = 0usize;
    let bad = |buf: &[u8], at: usize, what: &str| {
        let line = 1 + memchr::memchr_iter(b'\n', &buf[..at]).count();
        Error::parse(name, line, format!("{what}: expected {}", bound.expected))
    };
    // One byte past a known size finds the end in the same chunk.
    let mut chunk = (CHUNK as u64).max(size.saturating_add(1));
    loop {
        let start = buf.len();
        // One byte past the bound tells an input of exactly `max` bytes from
        // a longer one.
        let room = bound.max.saturating_add(1).saturating_sub(start as u64);
        let want = chunk.min(room);
        chunk = CHUNK as u64;
        buf.reserve(want.try_into().unwrap_or(usize::MAX));
        // Read into the spare room, which is not zeroed first; a short
        // chunk is the end of the input.
        (&mut r)
            .take(want)
            .read_to_end(&mut buf)
            .map_err(|e| Error::io(name, e))?;
        let eof = ((buf.len() - start) as u64) < want;
        // The first defect, NUL byte or invalid UTF-8, whichever comes first.
        let nul = memchr::memchr(0, &buf[start..]).map(|i| start + i);
        let invalid = match std::str::from_utf8(&buf[valid..]) {
            Ok(_) => {
                valid = buf.len();
                None
            }
            Err(e) if e.error_len().is_some() || eof => Some(valid + e.valid_up_to()),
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
        if eof {
            break;
        }
        if buf.len() as u64 > bound.max {
            return Err(too_large(name, bound));
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn bound(max: u64) -> Bound<'static> {
        Bound {
            max,
            what: "a kitchen file",
            expected: "a JSON list of objects",
            limit: None,
        }
    }

    fn read(bytes: &[u8], max: u64) -> Result<String> {
        read_bounded(bytes, "k.json", &bound(max))
    }

    /// Hands out one byte at a time, so that characters cross chunks.
    struct Trickle<'a>(&'a [u8]);

    impl Read for Trickle<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let Some((&b, rest)) = self.0.split_first() else {
                return Ok(0);
            };
            buf[0] = b;
            self.0 = rest;
            Ok(1)
        }
    }

    #[test]
    fn text_up_to_the_bound_is_read_and_a_bom_dropped() {
        assert_eq!(read(b"\xef\xbb\xbf[]\n", 100).unwrap(), "[]\n");
        assert_eq!(read(b"abcd", 4).unwrap(), "abcd");
        let text = "caf\u{e9} \u{1f373}\n".repeat(3);
        let slow = read_bounded(Trickle(text.as_bytes()), "k.json", &bound(100)).unwrap();
        assert_eq!(slow, text);
    }

    #[test]
    fn a_wrong_size_hint_changes_nothing() {
        let text = "caf\u{e9} \u{1f373}\n".repeat(30_000);
        for hint in [0, 1, 5, text.len() as u64 - 1, text.len() as u64, 1 << 30] {
            let b = bound(10 << 20);
            let got = read_bounded_sized(Trickle(text.as_bytes()), hint, "k.json", &b).unwrap();
            assert_eq!(got, text, "hint {hint}");
            let got = read_bounded_sized(text.as_bytes(), hint, "k.json", &b).unwrap();
            assert_eq!(got, text, "hint {hint}");
            let short = bound(text.len() as u64 - 1);
            let e = read_bounded_sized(text.as_bytes(), hint, "k.json", &short).unwrap_err();
            assert!(
                e.to_string().contains("stopped reading at"),
                "hint {hint}: {e}"
            );
        }
    }

    #[test]
    fn past_the_bound_is_an_error_naming_file_bound_and_content() {
        assert_eq!(
            read(b"abcde", 4).unwrap_err().to_string(),
            "k.json: stopped reading at 4 bytes, the most a kitchen file may hold (expected a JSON list of objects)"
        );
        let endless = std::io::repeat(b' ');
        let e = read_bounded(endless, "<stdin>", &bound(3 << 20)).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("<stdin>: stopped reading at 3.0 MiB")
        );
    }

    #[test]
    fn binary_data_is_an_error_at_its_line() {
        assert_eq!(
            read(b"[\n\n  \0]", 100).unwrap_err().to_string(),
            "k.json:3: NUL byte, binary data: expected a JSON list of objects"
        );
        assert_eq!(
            read(b"[\n\xff\0", 100).unwrap_err().to_string(),
            "k.json:2: not valid UTF-8 text: expected a JSON list of objects"
        );
        // A sequence cut short by the end of the input.
        assert!(
            read(b"[\xe2\x82", 100)
                .unwrap_err()
                .to_string()
                .starts_with("k.json:1: not valid")
        );
        let e = read_bounded(std::io::repeat(0), "/dev/zero", &bound(1 << 30)).unwrap_err();
        assert!(e.to_string().starts_with("/dev/zero:1: NUL byte"), "{e}");
    }
}
