//! The one way the command prints. Standard output goes through [`Out`], a
//! locked, buffered writer whose failures become errors instead of panics
//! (as `print!` does): a closed pipe (`foon … | head -1`) ends the command
//! quietly with status 0, as ripgrep and cargo do, and any other failure (a
//! full disk, `> /dev/full`) is an error naming standard output, status 2.
//! Standard error goes through [`warn`], which never fails (a message that
//! cannot be shown is dropped) and escapes control characters.

use foon::Error;
use std::io::{BufWriter, StdoutLock, Write};

/// How errors name standard output.
pub const STDOUT: &str = "standard output";

/// Standard output, locked and buffered for the whole command.
pub struct Out {
    w: BufWriter<StdoutLock<'static>>,
}

impl Out {
    /// Standard output, locked for the life of the command.
    pub fn stdout() -> Out {
        Out {
            w: BufWriter::with_capacity(1 << 16, std::io::stdout().lock()),
        }
    }

    /// Writes `text`.
    pub fn print(&mut self, text: &str) -> Result<(), Error> {
        self.w.write_all(text.as_bytes()).map_err(stdout_error)
    }

    /// Writes `text` and a newline.
    pub fn line(&mut self, text: &str) -> Result<(), Error> {
        self.print(text)?;
        self.print("\n")
    }

    /// Writes `v` as pretty JSON and a newline, streamed through the
    /// buffer: the text is never held whole.
    pub fn json_pretty(&mut self, v: &impl serde::Serialize) -> Result<(), Error> {
        serde_json::to_writer_pretty(&mut self.w, v)
            .map_err(|e| stdout_error(std::io::Error::from(e)))?;
        self.print("\n")
    }

    /// Writes `v` as JSON on one line, streamed through the buffer.
    pub fn json_line(&mut self, v: &impl serde::Serialize) -> Result<(), Error> {
        serde_json::to_writer(&mut self.w, v).map_err(|e| stdout_error(std::io::Error::from(e)))?;
        self.print("\n")
    }

    /// Writes out what is buffered.
    pub fn flush(&mut self) -> Result<(), Error> {
        self.w.flush().map_err(stdout_error)
    }
}

fn stdout_error(e: std::io::Error) -> Error {
    Error::io(STDOUT, e)
}

/// Whether `e` is standard output closed by its reader (a broken pipe):
/// not an error, the reader has what it wanted.
pub fn is_closed_stdout(e: &Error) -> bool {
    matches!(e, Error::Io { path, source }
        if path == STDOUT && source.kind() == std::io::ErrorKind::BrokenPipe)
}

/// Writes `text` to standard error, its control characters escaped but its
/// line ends (a label read from a file cannot ring the bell or move the
/// cursor); dropped if standard error fails.
pub fn warn(text: &str) {
    warn_raw(&foon::print::readable::printable_lines(text));
}

/// Writes `text` to standard error as it is, for the command's own
/// control characters (a progress line redrawn with `\r`).
pub fn warn_raw(text: &str) {
    let mut e = std::io::stderr().lock();
    let _ = e.write_all(text.as_bytes());
    let _ = e.flush();
}

/// [`warn`] with a newline.
pub fn warn_line(text: &str) {
    warn(&format!("{text}\n"));
}

/// Warns about each entry of the directories among `paths` that a listing
/// of FOON or tree files passes over (a dangling link, a link loop, a FIFO,
/// a device: `foon::formats::passed_over`), which used to be skipped
/// without a word.
pub fn warn_passed_over(paths: &[std::path::PathBuf], depth: usize) {
    for dir in paths.iter().filter(|p| p.is_dir()) {
        for (path, why) in foon::formats::passed_over(dir, depth) {
            warn_line(&format!(
                "warning: {}: skipped: {why}, not a file",
                path.display()
            ));
        }
    }
}
