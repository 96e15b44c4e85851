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
    assert!(
        r.peak_rss < 100 << 20,
        "{:.0} MB resident: {r:?}",
        mib(r.peak_rss)
    );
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
    assert!(r.peak_rss < 200 << 20, "{:.0} MB", mib(r.peak_rss));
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
    spaces.resize(64 << 20, b' ');
    let r = run(
        &["stats", "-", "--memory-limit", "100"],
        Some(&spaces),
        &quick(),
    );
    r.expect(2, "error: <stdin>: ");
    assert!(
        r.first_line().contains(" MB of FOON text needs about "),
        "{r:?}"
    );
}
