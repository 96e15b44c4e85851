//! The text of a FOON, a run of whole lines at a time. Read in large
//! blocks into one buffer, so no line is copied; the reader may leave the
//! end of a run for the next one (an object block cut off by the end of
//! the buffer), which then comes again with the text after it.

use super::read::MAX_LINE;
use crate::error::{Error, Result};
use std::io::Read;

/// The least a read asks for: the buffer the loader reads through (64 KiB).
const READ: usize = 1 << 16;

pub(super) struct Chunks<'n, R> {
    reader: R,
    name: &'n str,
    buf: Vec<u8>,
    /// Bytes in `buf`.
    end: usize,
    at_end: bool,
    /// Lines handed out and taken, for the number of a line too long.
    lines_taken: usize,
}

/// A run of whole lines.
pub(super) struct Chunk<'a> {
    pub bytes: &'a [u8],
    /// Whether nothing after these bytes can continue a block in them: the
    /// rest of the input (whose last line may then have no newline), or the
    /// lines before one too long to read. Such a run must be taken whole.
    pub last: bool,
}

impl<'n, R: Read> Chunks<'n, R> {
    pub fn new(reader: R, name: &'n str) -> Self {
        Chunks {
            reader,
            name,
            buf: vec![0; 2 * READ],
            end: 0,
            at_end: false,
            lines_taken: 0,
        }
    }

    /// The next run of whole lines, reading at least once more first; `None`
    /// once everything has been taken.
    pub fn next(&mut self) -> Result<Option<Chunk<'_>>> {
        loop {
            if self.at_end {
                return Ok((self.end > 0).then(|| Chunk {
                    bytes: &self.buf[..self.end],
                    last: true,
                }));
            }
            // A read asks for at least `READ` bytes: a buffered reader
            // hands such a read straight to the file rather than copy it
            // through its own buffer.
            if self.buf.len() - self.end < READ {
                self.buf.resize(self.end + 2 * READ, 0);
            }
            let n = loop {
                match self.reader.read(&mut self.buf[self.end..]) {
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                    other => break other.map_err(|e| Error::io(self.name, e))?,
                }
            };
            if n == 0 {
                self.at_end = true;
                continue;
            }
            let before = self.end;
            self.end += n;
            if let Some(i) = memchr::memrchr(b'\n', &self.buf[before..self.end]) {
                return Ok(Some(Chunk {
                    bytes: &self.buf[..before + i + 1],
                    last: false,
                }));
            }
            // No new whole line: the line being read is only longer.
            let tail = memchr::memrchr(b'\n', &self.buf[..before]).map_or(0, |i| i + 1);
            if self.end - tail > MAX_LINE {
                if tail > 0 {
                    // Whole lines held back (a block that might have gone
                    // on) are read first: an error in them comes before
                    // this line's, and is the one to report.
                    return Ok(Some(Chunk {
                        bytes: &self.buf[..tail],
                        last: true,
                    }));
                }
                // Every line before it has been taken.
                return Err(Error::parse(
                    self.name,
                    self.lines_taken + 1,
                    format!("line longer than {MAX_LINE} bytes: is this a FOON text file?"),
                ));
            }
        }
    }

    /// Takes the first `bytes` bytes (`lines` lines) of the run last handed
    /// out; the rest comes again at the start of the next.
    pub fn take(&mut self, bytes: usize, lines: usize) {
        self.buf.copy_within(bytes..self.end, 0);
        self.end -= bytes;
        self.lines_taken += lines;
    }
}
