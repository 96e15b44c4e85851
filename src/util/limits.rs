//! How much memory a run may use, so that an input too large for the
//! machine is refused with a message instead of the process being killed by
//! the kernel's out-of-memory killer half-way.
//!
//! Two checks, both against one [`MemoryLimit`] (by default the memory the
//! kernel reports available, `MemAvailable` in `/proc/meminfo`, plus what the
//! process already holds; or the `--memory-limit` given by the user):
//! * before reading, the FOON file's size times [`BYTES_PER_TEXT_BYTE`], the
//!   ratio measured on generated FOONs (docs/benchmarks.md);
//! * while reading, every [`CHECK_EVERY`] units, the process's resident size
//!   (`VmRSS`), against [`READING_SHARE`] of the limit, which leaves room for
//!   the indexing that follows the reading. This catches files that need
//!   more per byte than usual.
//!
//! Where `/proc` is missing (not Linux) and no limit is given, nothing is
//! checked.

use crate::error::{Error, Result};

/// Peak resident memory per byte of FOON text, loading and an experiment
/// included: measured 284 MiB for the 170 MiB text of a generated 1M-unit
/// FOON (1.67; every message gives sizes in MiB, 2^20 bytes), with a margin.
pub const BYTES_PER_TEXT_BYTE: f64 = 1.8;

/// Units between two looks at the resident size while reading.
pub const CHECK_EVERY: usize = 1 << 14;

/// Share of the limit that reading may fill: indexing after it (producers,
/// required inputs, consumers) adds about a fifth on the generated FOONs.
pub const READING_SHARE: f64 = 0.8;

const MIB: f64 = 1024.0 * 1024.0;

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

    fn describe(&self) -> String {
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
        let Some(rss) = resident_memory() else {
            return Ok(());
        };
        let share = self.bytes as f64 * READING_SHARE;
        if rss as f64 > share {
            return Err(Error::Limit(format!(
                "{path}:{line}: reading stopped: {:.0} MiB in use after this line, so the whole FOON will not fit in {}",
                rss as f64 / MIB,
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

/// Peak resident memory of `foon generate` per unit: measured 402 MiB at 1M
/// units (421 bytes a unit), with a margin.
pub const GENERATE_BYTES_PER_UNIT: f64 = 560.0;

/// `MemAvailable` from `/proc/meminfo`, in bytes.
pub fn available_memory() -> Option<u64> {
    proc_kb("/proc/meminfo", "MemAvailable:")
}

/// The process's resident size (`VmRSS` in `/proc/self/status`), in bytes.
pub fn resident_memory() -> Option<u64> {
    proc_kb("/proc/self/status", "VmRSS:")
}

fn proc_kb(file: &str, key: &str) -> Option<u64> {
    let text = std::fs::read_to_string(file).ok()?;
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line[key.len()..]
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()?;
    Some(kb * 1024)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_too_large_for_the_limit_is_refused_before_reading() {
        let l = MemoryLimit::megabytes(100);
        assert!(l.check_text_size("f.txt", 50 << 20).is_ok());
        let e = l
            .check_text_size("f.txt", 80 << 20)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "f.txt: 80 MiB of FOON text needs about 144 MiB of memory to load, more than the limit of 100 MiB set by --memory-limit"
        );
    }

    #[test]
    fn the_resident_size_is_read_on_linux() {
        if std::path::Path::new("/proc/self/status").exists() {
            assert!(resident_memory().unwrap() > 0);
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
