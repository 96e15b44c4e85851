//! The reader against its speed limit (issue 10).
//!
//! * In process: the real FOON read and indexed as `Dataset::load` reads a
//!   file (`load::files::read_all`: open, the memory check, tables sized
//!   from the file, read, index, finish), and a generated FOON of 200k
//!   units the same way (as `foon stats` reads it).
//! * As processes, measured the same way in the same run: `grep -c O` on
//!   the 200k file (the baseline: one pass over the same bytes), and
//!   `foon stats` on it; then the whole `foon experiment --paper` process
//!   on the real data, in wall time and in CPU time (user + sys of the
//!   child, from `getrusage`), beside an empty process (`true`) and
//!   `foon --version` for the cost of starting a process and this one.
//! * Floors, in process: every line of the same formats found, hashed and
//!   looked up in a table of distinct lines, and nothing more, which any
//!   reader that knows lines by their text does at least; and the
//!   identity floor (`identity_floor`): each object block, each new
//!   block's lines, each motion and each unit hashed and probed once, the
//!   least that telling which objects and units are the same takes, with
//!   nothing parsed or built; in process, and as a whole process of its own
//!   (this bench binary run again) beside that process doing nothing.
//!
//! ```text
//! FOON_DATA=/work/shared/foon cargo bench --bench reader
//! FOON_READER_200K=/tmp/gen200k cargo bench --bench reader -- process
//! ```
//! The 200k FOON is `FOON_READER_200K/FOON.txt` when that is set, else
//! generated once (`foon generate --units 200000 --seed 1`) into
//! `target/reader-bench/`. With `FOON_BASELINE_BIN=PATH` (another build of
//! `foon`, say the one before a change), the process benchmarks run that
//! binary too, in the same run, for a before and after measured alike.
//! Results: docs/benchmarks.md, "Reader".

use criterion::{Criterion, criterion_group};

use foon::Input;
use foon::{ReadOptions, formats};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

fn real_dir() -> Option<PathBuf> {
    let dir =
        PathBuf::from(std::env::var_os("FOON_DATA").unwrap_or_else(|| "../shared/foon".into()));
    dir.join("FOON.txt").is_file().then_some(dir)
}

/// The directory of the 200k-unit FOON, generated on first use.
fn generated_200k() -> PathBuf {
    if let Some(d) = std::env::var_os("FOON_READER_200K") {
        return PathBuf::from(d);
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/reader-bench/200000-seed1");
    if !dir.join("utensils.txt").is_file() {
        eprintln!("generating 200000 units into {}", dir.display());
        foon::generate(
            foon::GenerateOptions {
                units: 200_000,
                seed: 1,
            },
            &|| false,
        )
        .expect("not stopped")
        .write_dir(&dir)
        .expect("the generated dataset is written");
    }
    dir
}

fn read(file: &Path) -> foon::Foon {
    let (f, _) = formats::read_all(
        &[Input::Path(file.to_path_buf())],
        ReadOptions::default(),
        |_| {},
    )
    .expect("the FOON reads");
    f
}

/// Runs `cmd` to the end and reads its output; panics unless it succeeds.
/// Standard output is a pipe, not `/dev/null`: GNU grep stops at the first
/// match when its output is `/dev/null`.
fn run(cmd: &mut Command) {
    let out = cmd
        .stdin(Stdio::null())
        .output()
        .expect("the process starts");
    assert!(out.status.success(), "{cmd:?}: {}", out.status);
    black_box(out.stdout);
}

/// User + system CPU time of the waited-for children so far.
fn children_cpu() -> Duration {
    let mut u = std::mem::MaybeUninit::<libc::rusage>::zeroed();
    // SAFETY: `getrusage` fills the struct it is given.
    let u = unsafe {
        assert_eq!(libc::getrusage(libc::RUSAGE_CHILDREN, u.as_mut_ptr()), 0);
        u.assume_init()
    };
    let t = |v: libc::timeval| Duration::new(v.tv_sec as u64, v.tv_usec as u32 * 1000);
    t(u.ru_utime) + t(u.ru_stime)
}

/// A floor under any reader that knows a line by its text: each line of the
/// file found, hashed and looked up in a table of the distinct lines (added
/// when new), read in 128 KiB pieces as the reader reads, and nothing more:
/// no checks, no parsing, no objects, no units. Returns the distinct lines.
fn lines_probed(file: &Path) -> usize {
    let mut table: hashbrown::HashMap<Box<[u8]>, u32, rustc_hash::FxBuildHasher> =
        Default::default();
    let after_last_line = |b: &[u8]| memchr::memrchr(b'\n', b).map(|i| i + 1);
    in_pieces(file, after_last_line, |bytes| {
        for line in bytes.split(|&c| c == b'\n') {
            if table.get(line).is_none() {
                let next = table.len() as u32;
                table.insert(line.into(), next);
            }
        }
    });
    table.len()
}

/// Reads `file` in 128 KiB pieces, as the reader does, and hands `each` the
/// whole part of each: up to the end `whole` finds (past the last whole
/// line, say), the rest kept for the next piece; all of it at the end.
fn in_pieces(file: &Path, whole: impl Fn(&[u8]) -> Option<usize>, mut each: impl FnMut(&[u8])) {
    use std::io::Read;
    let mut f = std::fs::File::open(file).expect("the file opens");
    let mut buf = vec![0u8; 1 << 17];
    let mut keep = 0;
    loop {
        let n = f.read(&mut buf[keep..]).expect("the file reads");
        let end = keep + n;
        let cut = if n == 0 {
            end
        } else {
            whole(&buf[..end]).unwrap_or(0)
        };
        assert!(cut > 0 || end < buf.len(), "a line longer than the buffer");
        each(&buf[..cut]);
        if n == 0 {
            return;
        }
        buf.copy_within(cut..end, 0);
        keep = end - cut;
    }
}

/// Texts known by their identity: each kept once in `text`, found by one
/// hash and one probe. The same shape as the reader's tables, without their
/// refinements (a cache of recent blocks, a short-key comparison).
#[derive(Default)]
struct Known {
    table: hashbrown::HashTable<(u32, u32, u32)>,
    text: Vec<u8>,
}

fn fx(bytes: &[u8]) -> u64 {
    use std::hash::BuildHasher;
    rustc_hash::FxBuildHasher.hash_one(bytes)
}

impl Known {
    /// The id of `key`, and whether it was new.
    fn probe(&mut self, key: &[u8]) -> (u32, bool) {
        let h = fx(key);
        let text = &self.text;
        let at = |&(s, l, _): &(u32, u32, u32)| &text[s as usize..(s + l) as usize];
        if let Some(&(_, _, id)) = self.table.find(h, |e| at(e) == key) {
            return (id, false);
        }
        let id = self.table.len() as u32;
        let entry = (self.text.len() as u32, key.len() as u32, id);
        self.text.extend_from_slice(key);
        let text = &self.text;
        self.table.insert_unique(h, entry, |&(s, l, _)| {
            fx(&text[s as usize..(s + l) as usize])
        });
        (id, true)
    }
}

/// The identity floor: the least a reader does that knows, as the rules
/// require, which objects and units of a FOON are the same. Each object
/// block (its `O` line and the `S` lines under it) is hashed and probed;
/// a new block's lines are each hashed and probed too (they must be read
/// once: a word at least is looked up per line); each motion line is
/// probed; each unit, as the ids of its blocks and motion, is hashed and
/// probed. Nothing is parsed, checked or built. Read in 128 KiB pieces,
/// cut after a unit's `//`. Returns the distinct blocks, lines and units.
fn identity_floor(file: &Path) -> (usize, usize, usize) {
    let (mut blocks, mut lines) = (Known::default(), Known::default());
    let mut units: hashbrown::HashTable<(u64, u32, u32)> = Default::default();
    let mut ids: Vec<u32> = Vec::new();
    let mut unit_start = 0;
    let after_last_unit = |b: &[u8]| memchr::memmem::rfind(b, b"\n//\n").map(|i| i + 4);
    in_pieces(file, after_last_unit, |bytes| {
        let mut newlines = memchr::memchr_iter(b'\n', bytes);
        let mut pos = 0;
        while pos < bytes.len() {
            let mut line_end = newlines.next().unwrap_or(bytes.len());
            match bytes[pos] {
                b'O' => {
                    while bytes.get(line_end + 1) == Some(&b'S') {
                        line_end = newlines.next().unwrap_or(bytes.len());
                    }
                    let block = &bytes[pos..line_end];
                    let (id, new) = blocks.probe(block);
                    if new {
                        for line in block.split(|&c| c == b'\n') {
                            lines.probe(line);
                        }
                    }
                    ids.push(id);
                }
                b'M' => ids.push(!lines.probe(&bytes[pos..line_end]).0),
                b'/' => {
                    let unit = &ids[unit_start..];
                    let h = {
                        use std::hash::BuildHasher;
                        rustc_hash::FxBuildHasher.hash_one(unit)
                    };
                    let all = &ids;
                    let seen = units
                        .find(h, |&(h2, s, l)| {
                            h2 == h && &all[s as usize..(s + l) as usize] == unit
                        })
                        .is_some();
                    if seen {
                        ids.truncate(unit_start);
                    } else {
                        let entry = (h, unit_start as u32, unit.len() as u32);
                        units.insert_unique(h, entry, |e| e.0);
                        unit_start = ids.len();
                    }
                }
                _ => {}
            }
            pos = line_end + 1;
        }
    });
    (blocks.table.len(), lines.table.len(), units.len())
}

/// Set to a file, the bench binary runs [`identity_floor`] on it once and
/// ends; set empty, it ends at once: the floor as a whole process, and
/// this process's own start.
const FLOOR_ONCE: &str = "FOON_READER_FLOOR_ONCE";

fn in_process(c: &mut Criterion) {
    let mut g = c.benchmark_group("reader");
    g.warm_up_time(Duration::from_secs(1));
    if let Some(dir) = real_dir() {
        let file = dir.join("FOON.txt");
        g.measurement_time(Duration::from_secs(5));
        g.bench_function("FOON.txt read+index", |b| {
            b.iter_with_large_drop(|| black_box(read(&file)))
        });
        g.bench_function("FOON.txt lines hashed and probed (floor)", |b| {
            b.iter(|| black_box(lines_probed(&file)))
        });
        g.bench_function("FOON.txt identity floor", |b| {
            b.iter(|| black_box(identity_floor(&file)))
        });
    } else {
        eprintln!("note: no shared data (FOON_DATA); skipping FOON.txt");
    }
    let big = generated_200k().join("FOON.txt");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    g.bench_function("200k read+index", |b| {
        b.iter_with_large_drop(|| black_box(read(&big)))
    });
    g.bench_function("200k lines hashed and probed (floor)", |b| {
        b.iter(|| black_box(lines_probed(&big)))
    });
    g.bench_function("200k identity floor", |b| {
        b.iter(|| black_box(identity_floor(&big)))
    });
    g.finish();
}

fn processes(c: &mut Criterion) {
    let mut bins = vec![("foon", PathBuf::from(env!("CARGO_BIN_EXE_foon")))];
    if let Some(b) = std::env::var_os("FOON_BASELINE_BIN") {
        bins.push(("baseline", PathBuf::from(b)));
    }
    let big = generated_200k().join("FOON.txt");
    let mut g = c.benchmark_group("process");
    g.warm_up_time(Duration::from_secs(1));
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    // The baseline and the reader, as processes timed the same way.
    g.bench_function("grep -c O 200k", |b| {
        b.iter(|| run(Command::new("grep").arg("-c").arg("O").arg(&big)))
    });
    for (name, bin) in &bins {
        g.bench_function(format!("{name} stats 200k"), |b| {
            b.iter(|| run(Command::new(bin).arg("stats").arg(&big)))
        });
    }
    let Some(dir) = real_dir() else {
        eprintln!("note: no shared data (FOON_DATA); skipping the experiment");
        return;
    };
    let experiment = |bin: &Path| {
        let mut cmd = Command::new(bin);
        cmd.arg("experiment")
            .arg("--data")
            .arg(&dir)
            .args(["--paper", "--algorithms", "ids,gbfs-success,gbfs-inputs"])
            .arg("--json");
        cmd
    };
    g.sample_size(30);
    g.measurement_time(Duration::from_secs(5));
    for (name, bin) in &bins {
        g.bench_function(format!("{name} experiment --paper (wall)"), |b| {
            b.iter(|| run(&mut experiment(bin)))
        });
        // CPU time: what the children used, not how long they took to end.
        g.bench_function(format!("{name} experiment --paper (cpu)"), |b| {
            b.iter_custom(|iters| {
                let before = children_cpu();
                for _ in 0..iters {
                    run(&mut experiment(bin));
                }
                children_cpu() - before
            })
        });
    }
    let foon_bin = bins[0].1.clone();
    g.bench_function("foon --version (cpu)", |b| {
        b.iter_custom(|iters| {
            let before = children_cpu();
            for _ in 0..iters {
                run(Command::new(&foon_bin).arg("--version"));
            }
            children_cpu() - before
        })
    });
    // The identity floor of FOON.txt as a process of its own (this bench
    // binary run again), beside the same process doing nothing.
    let me = std::env::current_exe().expect("the bench binary is known");
    let floor_file = dir.join("FOON.txt");
    for (name, arg) in [
        (
            "identity floor FOON.txt process (cpu)",
            floor_file.as_os_str(),
        ),
        ("bench binary start (cpu)", std::ffi::OsStr::new("")),
    ] {
        g.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let before = children_cpu();
                for _ in 0..iters {
                    run(Command::new(&me).env(FLOOR_ONCE, arg));
                }
                children_cpu() - before
            })
        });
    }
    g.bench_function("true (cpu)", |b| {
        b.iter_custom(|iters| {
            let before = children_cpu();
            for _ in 0..iters {
                run(&mut Command::new("true"));
            }
            children_cpu() - before
        })
    });
    g.finish();
}

criterion_group!(benches, in_process, processes);

fn main() {
    if let Some(file) = std::env::var_os(FLOOR_ONCE) {
        if !file.is_empty() {
            black_box(identity_floor(Path::new(&file)));
        }
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
