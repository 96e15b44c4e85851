//! Hostile inputs for the loader (issue 11): devices and pipes that never
//! end or hold binary data given as any input file, memory limits that must
//! hold whatever the FOON, and the messages of malformed inputs.
//!
//! Every case runs the real binary under a time bound (killed past it) and
//! an address-space bound, and asserts the exit status, the first line of
//! the message and, where the case is about memory, the peak resident size.
//! The measurements on generated 1M- and 3M-unit FOONs are `#[ignore]`d:
//! see docs/limits.md for how to run them.

mod hostile_util;

use hostile_util::{Bounds, EXAMPLE, Run, mib, run, run_in};
use std::time::Duration;

/// The bound for an input that must be refused at once: 1 s, and an
/// address space that a runaway read would exhaust long before the machine.
fn quick() -> Bounds {
    Bounds {
        time: Duration::from_secs(1),
        address_space: 2 << 30,
    }
}

/// Asserts a quick refusal: status 2, the message's start, under 100 MB.
fn refused(r: &Run, prefix: &str) {
    r.expect(2, prefix);
    assert!(r.hwm < 100 << 20, "{:.0} MB resident: {r:?}", mib(r.hwm));
}

const SHARED_FILES: [&str; 4] = ["--kitchen", "--goals", "--motions", "--utensils"];

#[test]
fn devices_as_a_small_input_file_are_refused_at_once() {
    for flag in SHARED_FILES {
        for dev in ["/dev/zero", "/dev/urandom"] {
            let r = run(
                &["experiment", "--data", EXAMPLE, flag, dev],
                None,
                &quick(),
            );
            // /dev/urandom may break UTF-8 before its first NUL byte.
            refused(&r, &format!("error: {dev}:"));
            if dev == "/dev/zero" {
                assert!(r.first_line().contains(":1: NUL byte"), "{flag}: {r:?}");
            }
        }
    }
    let costs = [
        "experiment",
        "--data",
        EXAMPLE,
        "--algorithms",
        "min-cost",
        "--costs",
        "/dev/zero",
    ];
    refused(&run(&costs, None, &quick()), "error: /dev/zero:1: NUL byte");
    let plan = [
        "check",
        "--data",
        EXAMPLE,
        "--goal",
        "lemonade",
        "--plan",
        "/dev/urandom",
    ];
    refused(&run(&plan, None, &quick()), "error: /dev/urandom:");
    let lint = ["lint", "--data", EXAMPLE, "--kitchen", "/dev/zero"];
    refused(&run(&lint, None, &quick()), "error: /dev/zero:1: NUL byte");
}

#[test]
fn a_memory_limit_bounds_a_small_file() {
    // Under --memory-limit 100, a small file may hold 100 MB / 12.
    let mut endless = b"[".to_vec();
    endless.resize(9 << 20, b' ');
    let r = run(
        &[
            "search",
            "--goal",
            "lemonade",
            "--kitchen",
            "-",
            "--memory-limit",
            "100",
        ],
        Some(&endless),
        &quick(),
    );
    refused(
        &r,
        "error: <stdin>: stopped reading at 8.3 MB, the most a kitchen file may hold within the limit of 100 MB set by --memory-limit (expected a JSON list of objects)",
    );
    // Without a limit, at 64 MB.
    let mut big = b"chop\t0.5\n".to_vec();
    big.resize(65 << 20, b'\n');
    let r = run(
        &["search", "--goal", "lemonade", "--motions", "-"],
        Some(&big),
        &Bounds {
            time: Duration::from_secs(5),
            ..quick()
        },
    );
    r.expect(
        2,
        "error: <stdin>: stopped reading at 64 MB, the most a motion list may hold (expected motion<TAB>success rate lines)",
    );
    assert!(r.hwm < 200 << 20, "{:.0} MB", mib(r.hwm));
}

#[test]
fn devices_as_the_foon_are_refused_at_once() {
    let x = tempfile::tempdir().unwrap();
    let cases: [&[&str]; 8] = [
        &["search", "--foon", "/dev/zero", "--goal", "x"],
        &["search", "--foon", "/dev/urandom", "--goal", "x"],
        &["stats", "/dev/zero"],
        &["stats", "/dev/urandom"],
        &["convert", "/dev/urandom"],
        &["convert", "/dev/zero"],
        &["lint", "/dev/zero"],
        &["merge", "/dev/zero", "-o", "x"],
    ];
    for args in cases {
        let r = run_in(Some(x.path()), args, None, &quick());
        let dev = args.iter().find(|a| a.starts_with("/dev/")).unwrap();
        refused(&r, &format!("error: {dev}:"));
    }
    assert!(!x.path().join("x").exists());
}

#[test]
fn endless_json_on_standard_input_is_refused_at_once() {
    // Told apart as JSON by the first byte; the rest is binary.
    let mut zeros = b"{".to_vec();
    zeros.resize(4 << 20, 0);
    let r = run(&["stats", "-"], Some(&zeros), &quick());
    refused(
        &r,
        "error: <stdin>:1: NUL byte, binary data: expected a JSON FOON",
    );
    let mut bytes = b"[\n".to_vec();
    bytes.extend((0..4 << 20).map(|i: u32| (i.wrapping_mul(2654435761) >> 24) as u8 | 0x80));
    let r = run(&["stats", "-"], Some(&bytes), &quick());
    refused(
        &r,
        "error: <stdin>:2: not valid UTF-8 text: expected a JSON FOON",
    );
    // A JSON FOON larger than the limit allows, without a size up front:
    // refused as a file of that size would be, before it is all read.
    let mut spaces = b"[".to_vec();
    spaces.resize(24 << 20, b' ');
    let r = run(
        &["stats", "-", "--memory-limit", "40"],
        Some(&spaces),
        &Bounds {
            time: Duration::from_secs(5),
            ..quick()
        },
    );
    r.expect(2, "error: <stdin>: ");
    assert!(
        r.first_line().contains(" MB of FOON text needs about "),
        "{r:?}"
    );
}

/// Writes `name` in a fresh directory and returns the directory.
fn file(name: &str, bytes: &[u8]) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join(name), bytes).unwrap();
    d
}

/// The bound for a run under a memory limit: 20 s, 2 GB of address space.
fn limited() -> Bounds {
    Bounds {
        time: Duration::from_secs(20),
        address_space: 2 << 30,
    }
}

/// [`Run::expect`] without printing standard output (a FOON, a tree) when
/// it fails.
fn check(r: &Run, code: i32, prefix: &str) {
    assert!(!r.timed_out, "timed out: {}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    assert_eq!(r.code, Some(code), "{}", r.stderr);
    assert!(
        r.first_line().starts_with(prefix),
        "first line {:?}, expected {prefix:?}",
        r.first_line()
    );
}

/// Asserts that a run stayed under `mb` MB resident.
fn under(r: &Run, mb: u64) {
    assert!(
        r.hwm > 0 && r.hwm < mb << 20,
        "peak {:.1} MB, limit {mb} MB: {}",
        mib(r.hwm),
        r.stderr
    );
}

/// Units of `inputs` input objects each, the same `inputs` objects in every
/// unit, and one output of its own; `padding` bytes of comment first, so
/// that the file is large enough for the two-thread reader.
fn wide_units(units: usize, inputs: usize, padding: usize) -> Vec<u8> {
    let mut t = String::new();
    for _ in 0..padding / 1000 {
        t.push_str(&format!("# {}\n", "x".repeat(997)));
    }
    for u in 0..units {
        for i in 0..inputs {
            t.push_str(&format!("O\ta{i}\n"));
        }
        t.push_str(&format!("M\tm\nO\tx{u}\nS\tdone\n//\n"));
    }
    t.into_bytes()
}

#[test]
fn the_limit_holds_for_units_of_many_objects() {
    // 9 MB, 1M input slots: the two-thread reader sent units in batches of
    // 4 096, here the whole file at once, 33 MB; now 21 MB.
    let d = file("wide.txt", &wide_units(1000, 1000, 2_000_000));
    let r = run_in(
        Some(d.path()),
        &["stats", "wide.txt", "--memory-limit", "30"],
        None,
        &limited(),
    );
    check(&r, 0, "");
    under(&r, 30);
}

#[test]
fn a_unit_that_never_ends_is_refused() {
    // One unit of ever more objects: no unit ends, so no check between units
    // sees it; it used to grow until the limit was passed (150 MB at 60).
    let mut endless = b"M\tm\n".to_vec();
    for _ in 0..2_500_000 {
        endless.extend_from_slice(b"O\tx\n");
    }
    for args in [
        &["stats", "-", "--memory-limit", "60"][..],
        &["search", "--foon", "-", "--goal", "x"][..],
    ] {
        let r = run(args, Some(&endless), &limited());
        check(
            &r,
            2,
            "error: <stdin>:65538: the unit that starts at line 1 has more than 65536 objects: is this a FOON text file?",
        );
        under(&r, 60);
    }
}

/// A generated FOON of `units` units in a fresh directory (`g/`).
fn generated(units: usize) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    let r = run_in(
        Some(d.path()),
        &["generate", "--units", &units.to_string(), "--out", "g"],
        None,
        &limited(),
    );
    check(&r, 0, "");
    d
}

#[test]
fn piped_input_is_bounded_by_the_limit() {
    // 40 000 units, 6.5 MB of text, about 17 MB to load: on standard input
    // the size is not known up front, so the checks while reading must stop
    // it under a limit of 12 MB.
    let d = generated(40_000);
    let text = std::fs::read(d.path().join("g/FOON.txt")).unwrap();
    for args in [
        &["stats", "-", "--memory-limit", "12"][..],
        &[
            "search",
            "--foon",
            "-",
            "--goal",
            "x",
            "--memory-limit",
            "12",
        ][..],
    ] {
        let r = run(args, Some(&text), &limited());
        check(&r, 2, "error: <stdin>: ");
        under(&r, 12);
    }
}

/// A shared object that K units make and K others use: K^2 pairs in the
/// unit graph, K in the graph of units and objects.
fn shared_product(k: usize) -> Vec<u8> {
    let mut t = String::new();
    for u in 0..k {
        t.push_str(&format!("O\tin{u}\nM\tmake\nO\tsauce\nS\tmade\n//\n"));
    }
    for u in 0..k {
        t.push_str(&format!(
            "O\tsauce\nS\tmade\nM\tuse\nO\tdish{u}\nS\tdone\n//\n"
        ));
    }
    t.into_bytes()
}

#[test]
fn shape_takes_memory_in_proportion_to_the_foon() {
    // 4 000 makers and users: 16M pairs (190 MB) the old way.
    let d = file("shared.txt", &shared_product(4000));
    let r = run_in(
        Some(d.path()),
        &["shape", "--foon", "shared.txt"],
        None,
        &limited(),
    );
    check(&r, 0, "");
    under(&r, 60);
}

#[test]
fn converting_to_json_is_bounded_and_within_the_limit() {
    let d = generated(20_000);
    let out = run_in(
        Some(d.path()),
        &["convert", "g/FOON.txt", "--to", "json", "-o", "g.json"],
        None,
        &limited(),
    );
    check(&out, 0, "");
    let json = std::fs::metadata(d.path().join("g.json")).unwrap().len();
    let text = std::fs::metadata(d.path().join("g/FOON.txt"))
        .unwrap()
        .len();
    // The graph (under 3 bytes a byte of text) and the JSON text beside the
    // process's own 8 MB, not a tree of every unit's strings as well (70 MB
    // at 20 000 units, 3.4 GB at 1M, before).
    let bound = 3 * text + json + (8 << 20);
    assert!(
        out.hwm < bound,
        "peak {:.1} MB, bound {:.1} MB",
        mib(out.hwm),
        mib(bound)
    );
    // The limit covers the writing: refused before the text is made. The
    // process holds about 12 MB once the FOON is read.
    let mb = ((12 << 20) + json / 2) >> 20;
    let r = run_in(
        Some(d.path()),
        &[
            "convert",
            "g/FOON.txt",
            "--to",
            "json",
            "--memory-limit",
            &mb.to_string(),
        ],
        None,
        &limited(),
    );
    check(
        &r,
        2,
        "error: g/FOON.txt: writing it as json text needs about ",
    );
    assert!(r.first_line().ends_with(&format!(
        "more than the limit of {mb} MB set by --memory-limit"
    )));
    under(&r, mb);
    assert!(r.stdout.is_empty());
}
