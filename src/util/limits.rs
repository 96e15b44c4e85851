//! How much memory a run may use, so that an input too large for the
//! machine is refused with a message instead of the process being killed by
//! the kernel's out-of-memory killer half-way.
//!
//! Three checks, all against one [`MemoryLimit`] (by default the memory the
//! kernel reports available, `MemAvailable` in `/proc/meminfo`, plus what the
//! process already holds; or the `--memory-limit` given by the user):
//! * before reading, the FOON file's size times [`BYTES_PER_TEXT_BYTE`], an
//!   upper bound of the ratio measured on generated FOONs (docs/limits.md);
//! * while reading, every [`CHECK_BYTES`] read and every [`CHECK_EVERY`] units, the
//!   process's resident size (`VmRSS`), against [`READING_SHARE`] of the
//!   limit, and for an input of unknown size the text so far as above. This
//!   catches files that need more per byte than usual;
//! * before each step after reading ([`MemoryLimit::check_room`]), what the
//!   step will take beside what the process holds.
//!
//! Where `/proc` is missing (not Linux) and no limit is given, nothing is
//! checked.

use crate::error::{Error, Result};

/// Peak resident memory per byte of FOON text, loading and an experiment
/// included, as an upper bound: measured 1.71 to 1.77 on generated 1M- and
/// 3M-unit FOONs (895 MiB for the 524 MiB of the 3M-unit one; 983 MiB, 1.87,
/// reported on another run; every message gives sizes in MiB, 2^20 bytes),
/// with a margin (docs/limits.md).
pub const BYTES_PER_TEXT_BYTE: f64 = 2.0;

/// Units between two looks at the resident size while reading.
pub const CHECK_EVERY: usize = 1 << 14;

/// Bytes of text between two looks at the resident size while reading,
/// whatever the units: a single unit of millions of inputs holds about 23
/// bytes of memory per byte of its text until it is indexed (measured: 3M
/// inputs, 50 MB of text), so the limit is overshot by at most some 25 MB.
/// A look costs tens of microseconds: 0.2 s of text per look, or less.
pub const CHECK_BYTES: usize = 1 << 20;

/// Share of the limit that reading may fill: indexing after it (producers,
/// required inputs, consumers) adds about a fifth on the generated FOONs.
pub const READING_SHARE: f64 = 0.8;

const MIB: f64 = 1024.0 * 1024.0;

/// `bytes` for a message: in whole MiB from 10 MiB, to a tenth of a MiB from
/// 0.1 MiB, else in bytes.
pub fn megabytes(bytes: u64) -> String {
    let mb = bytes as f64 / MIB;
    if mb >= 10.0 {
        format!("{mb:.0} MiB")
    } else if mb >= 0.1 {
        format!("{mb:.1} MiB")
    } else {
        format!("{bytes} bytes")
    }
}

/// The most memory a run may use.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct MemoryLimit {
    /// The limit, in bytes.
    pub bytes: u64,
    /// Whether the user set it (`--memory-limit`) or it is what the machine
    /// has available; the messages say which.
    pub from_user: bool,
}

impl MemoryLimit {
    /// A limit the user gave, in mebibytes (2^20 bytes).
    pub fn megabytes(mb: u64) -> MemoryLimit {
        MemoryLimit {
            bytes: mb.saturating_mul(1 << 20),
            from_user: true,
        }
    }

    /// What this machine can give the process now: `MemAvailable` plus the
    /// resident size already held. `None` where `/proc` is missing.
    pub fn of_machine() -> Option<MemoryLimit> {
        Some(MemoryLimit {
            bytes: available_memory()? + resident_memory().unwrap_or(0),
            from_user: false,
        })
    }

    /// The limit in a message: its size and where it comes from.
    pub fn describe(&self) -> String {
        let mb = self.bytes as f64 / MIB;
        if self.from_user {
            format!("the limit of {mb:.0} MiB set by --memory-limit")
        } else {
            format!(
                "the {mb:.0} MiB this machine has available (MemAvailable in /proc/meminfo); pass --memory-limit MiB to set the limit yourself"
            )
        }
    }

    /// Refuses a FOON file that would not fit, before reading it.
    pub fn check_text_size(&self, path: &str, text_bytes: u64) -> Result<()> {
        let need = text_bytes as f64 * BYTES_PER_TEXT_BYTE;
        if need > self.bytes as f64 {
            return Err(Error::Limit(format!(
                "{path}: {:.0} MiB of FOON text needs about {:.0} MiB of memory to load, more than {}",
                text_bytes as f64 / MIB,
                need / MIB,
                self.describe()
            )));
        }
        Ok(())
    }

    /// Stops reading when the process holds more than its share of the
    /// limit; `line` is where reading stopped.
    pub fn check_resident(&self, path: &str, line: usize) -> Result<()> {
        match self.past_reading_share() {
            Some(rss) => Err(Error::Limit(format!(
                "{path}:{line}: reading stopped: {:.0} MiB in use after this line, so the whole FOON will not fit in {}",
                rss as f64 / MIB,
                self.describe()
            ))),
            None => Ok(()),
        }
    }

    /// Stops reading when the process holds more than the reading's share
    /// of the limit, `bytes` into the input.
    pub fn check_resident_after(&self, path: &str, bytes: u64) -> Result<()> {
        match self.past_reading_share() {
            Some(rss) => Err(Error::Limit(format!(
                "{path}: reading stopped after {:.0} MiB of text: {:.0} MiB in use, so the whole FOON will not fit in {}",
                bytes as f64 / MIB,
                rss as f64 / MIB,
                self.describe()
            ))),
            None => Ok(()),
        }
    }

    /// The resident size, when it is past the reading's share of the limit.
    fn past_reading_share(&self) -> Option<u64> {
        resident_memory().filter(|&rss| rss as f64 > self.bytes as f64 * READING_SHARE)
    }

    /// Refuses a step that needs about `need` bytes more than the process
    /// holds now when that would pass the limit; `what` says which step
    /// (`g/FOON.txt: indexing the FOON`).
    pub fn check_room(&self, what: &str, need: u64) -> Result<()> {
        let Some(rss) = resident_memory() else {
            return Ok(());
        };
        if rss.saturating_add(need) > self.bytes {
            return Err(Error::Limit(format!(
                "{what} needs about {} more, with {} in use: more than {}",
                megabytes(need),
                megabytes(rss),
                self.describe()
            )));
        }
        Ok(())
    }

    /// Refuses to generate a FOON that would not fit: generation holds the
    /// graph and its text.
    pub fn check_generate(&self, units: usize) -> Result<()> {
        let need = units as f64 * GENERATE_BYTES_PER_UNIT;
        if need > self.bytes as f64 {
            return Err(Error::Limit(format!(
                "--units {units}: generating needs about {:.0} MiB of memory, more than {}",
                need / MIB,
                self.describe()
            )));
        }
        Ok(())
    }
}

/// The most a kitchen, goal, motion, utensil, cost or plan file may hold,
/// in bytes: far beyond any real one (the kitchen of a generated 3M-unit
/// FOON is 3.4 MiB, the shared data's files are under 100 kB), and small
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
pub fn small_bound(limit: Option<MemoryLimit>) -> (u64, Option<MemoryLimit>) {
    match limit {
        Some(l) if l.bytes / SMALL_BYTES_PER_BYTE < MAX_SMALL_BYTES => {
            (l.bytes / SMALL_BYTES_PER_BYTE, Some(l))
        }
        _ => (MAX_SMALL_BYTES, None),
    }
}

/// Peak resident memory of `foon generate` per unit: measured 402 MiB at 1M
/// units (421 bytes a unit), with a margin.
pub const GENERATE_BYTES_PER_UNIT: f64 = 560.0;

/// `MemAvailable` from `/proc/meminfo`, in bytes.
pub fn available_memory() -> Option<u64> {
    proc_kb("/proc/meminfo", "MemAvailable:")
}

/// The process's resident size (`VmRSS`), in bytes: the second figure of
/// `/proc/self/statm`, in pages, which the kernel sums as it sums `VmRSS`
/// in `/proc/self/status` (anonymous, file and shared pages) but writes in
/// half the time: this is asked before every step.
pub fn resident_memory() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_ascii_whitespace().nth(1)?.parse().ok()?;
    Some(pages * page_size())
}

#[cfg(unix)]
fn page_size() -> u64 {
    rustix::param::page_size() as u64
}

#[cfg(not(unix))]
fn page_size() -> u64 {
    4096
}

/// The number after `key` (a `kB` figure) in a `/proc` file, in bytes.
fn proc_kb(file: &str, key: &str) -> Option<u64> {
    Some(kb_after(&std::fs::read_to_string(file).ok()?, key)? * 1024)
}

/// The figure on the line of `text` that starts with `key`: `key` then
/// spaces or tabs, digits, and ` kB`.
fn kb_after(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find_map(|l| l.strip_prefix(key))?;
    line.trim().trim_end_matches("kB").trim().parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_is_found_on_its_own_line() {
        let text = "Name:\tfoon\nVmPeak:\t  9 kB\nVmRSS:\t   1234 kB\nRssAnon:\t 5 kB\n";
        assert_eq!(kb_after(text, "VmRSS:"), Some(1234));
        assert_eq!(kb_after(text, "Name:"), None);
        assert_eq!(kb_after("MemAvailable:   77 kB", "MemAvailable:"), Some(77));
        assert_eq!(kb_after("XVmRSS: 3 kB\n", "VmRSS:"), None);
        assert_eq!(kb_after(text, "VmSwap:"), None);
    }

    #[test]
    fn the_resident_size_is_read_on_linux() {
        if std::path::Path::new("/proc/self/status").exists() {
            assert!(resident_memory().unwrap() > 0);
            // The same figure as VmRSS, give or take what moved between the
            // two reads.
            let statm = resident_memory().unwrap() as f64;
            let status = proc_kb("/proc/self/status", "VmRSS:").unwrap() as f64;
            assert!(
                (statm - status).abs() < 0.05 * status + 1e6,
                "{statm} {status}"
            );
            assert!(available_memory().unwrap() > 0);
            // A limit of 1 MiB is below what any process holds.
            let e = MemoryLimit::megabytes(1)
                .check_resident("f.txt", 7)
                .unwrap_err();
            assert!(
                e.to_string().starts_with("f.txt:7: reading stopped: "),
                "{e}"
            );
        }
    }
}
