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
        "error: <stdin>: stopped reading at 8.3 MiB, the most a kitchen file may hold within the limit of 100 MiB set by --memory-limit (expected a JSON list of objects)",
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
        "error: <stdin>: stopped reading at 64 MiB, the most a motion list may hold (expected motion<TAB>success rate lines)",
    );
    assert!(r.hwm < 200 << 20, "{:.0} MB", mib(r.hwm));
}

/// A word-vector model (`approx --vectors`) is read with a bound too: a
/// device used to be read whole (2 GB and 20 s for `/dev/zero`, whatever
/// `--memory-limit` said).
#[test]
fn devices_as_the_word_vectors_are_refused_at_once() {
    for dev in ["/dev/zero", "/dev/urandom"] {
        let r = run(
            &[
                "approx",
                "--data",
                EXAMPLE,
                "--ingredients",
                "salad:tomato",
                "--vectors",
                dev,
            ],
            None,
            &quick(),
        );
        refused(&r, &format!("error: {dev}:"));
        assert!(r.stderr.contains("must be UTF-8 text"), "{r:?}");
    }
}

/// An object of 200,000 state lines (or of as many containers, or one
/// `{…}` line of 140,000 ingredients): each line was checked against all
/// before it, 5.8 s and 3.1 s in a release build (much more in a debug
/// one), where a set now tells the repeats.
#[test]
fn an_object_of_very_many_lines_is_read_in_linear_time() {
    let object =
        |lines: String| format!("//\nO\tbowl\n{lines}M\tmix\nO\tdish\nS\tmixed\n//\n").into_bytes();
    let states: String = (0..200_000).map(|i| format!("S\ts{i}\n")).collect();
    let places: String = (0..200_000).map(|i| format!("S\tin\t[c{i}]\n")).collect();
    let items: Vec<String> = (0..140_000).map(|i| format!("i{i}")).collect();
    let list = format!("S\tcontains\t{{{}}}\n", items.join(","));
    // A repeat past the first 32 still counts once.
    let repeated = format!(
        "{}S\ts7\nS\ts40\n",
        (0..50).map(|i| format!("S\ts{i}\n")).collect::<String>()
    );
    // About 1 s of CPU each in a debug build; the quadratic reader took
    // minutes there. The bound is loose because a loaded machine (CI beside
    // other builds) stretched 1 s of CPU past 10 s of wall time.
    let bounds = Bounds {
        time: Duration::from_secs(40),
        ..Bounds::default()
    };
    for (what, text) in [
        ("states", object(states)),
        ("containers", object(places)),
        ("ingredients", object(list)),
        ("repeats", object(repeated)),
    ] {
        let d = file("FOON.txt", &text);
        let path = d.path().join("FOON.txt");
        let r = run(&["stats", path.to_str().unwrap()], None, &bounds);
        assert!(!r.timed_out, "{what}: {r:?}");
        assert_eq!(r.code, Some(0), "{what}: {r:?}");
    }
    let d = file(
        "FOON.txt",
        &object((0..50).map(|i| format!("S\ts{}\n", i % 40)).collect()),
    );
    let path = d.path().join("FOON.txt");
    let r = run(&["convert", path.to_str().unwrap()], None, &bounds);
    let out = String::from_utf8_lossy(&r.stdout);
    assert_eq!(out.matches("S\ts39\n").count(), 1, "{out}");
    assert_eq!(
        out.lines().filter(|l| l.starts_with("S\ts")).count(),
        40,
        "{out}"
    );
}

/// Under an address-space limit (`ulimit -v`), which the memory checks do
/// not see, a failed allocation ends the command with status 2 and a
/// message, not with Rust's abort (SIGABRT, status 134, and a backtrace).
#[test]
fn an_allocation_refused_under_ulimit_v_is_an_error_not_an_abort() {
    let d = generated(50_000);
    let tight = Bounds {
        address_space: 40 << 20,
        ..limited()
    };
    let r = run_in(Some(d.path()), &["stats", "g/FOON.txt"], None, &tight);
    assert_eq!(r.signal, None, "{r:?}");
    r.expect(2, "error: out of memory: an allocation of ");
    // With room, the same command succeeds.
    let r = run_in(Some(d.path()), &["stats", "g/FOON.txt"], None, &limited());
    check(&r, 0, "");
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
    // Refused by the size read so far, or by the memory it already holds
    // (which of the two checks comes first depends on the allocator).
    let line = r.first_line();
    assert!(
        line.contains(" MiB of FOON text needs about ")
            || line.contains("so the whole FOON will not fit in the limit"),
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

/// The command's peak resident size: its own VmHWM, or for a run too short
/// for the runner to see it (under a millisecond), wait4's figure, which
/// bounds it from above.
fn peak(r: &Run) -> u64 {
    if r.hwm > 0 { r.hwm } else { r.peak_rss }
}

/// Asserts that a run stayed under `mb` MB resident.
fn under(r: &Run, mb: u64) {
    assert!(
        peak(r) < mb << 20,
        "peak {:.1} MB, limit {mb} MB: {}",
        mib(peak(r)),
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
    // 4 096, here the whole file at once, 33 MB; now 24 to 26 MB, of which
    // 9 to 11 MB are the debug binary's own (it grew with the web server's
    // crates). The look while reading extrapolates from the part read, so
    // the limit leaves room above that: at 30 MB it was stopped at 7 or 8 of
    // the 9 MB, now and then.
    let limit = 40;
    let d = file("wide.txt", &wide_units(1000, 1000, 2_000_000));
    let r = run_in(
        Some(d.path()),
        &["stats", "wide.txt", "--memory-limit", &limit.to_string()],
        None,
        &limited(),
    );
    check(&r, 0, "");
    under(&r, limit);
}

#[test]
fn a_unit_that_never_ends_is_refused() {
    // One unit of ever more objects: no unit ends, so no check between units
    // sees it; it used to grow until the limit was passed (150 MB at 60).
    // The unit's objects are watched as they come, and a unit may not have
    // more than `MAX_UNIT_OBJECTS` (4 194 304) objects.
    let mut endless = b"M\tm\n".to_vec();
    for _ in 0..(1 << 22) + 10 {
        endless.extend_from_slice(b"O\tx\n");
    }
    // Under a limit: stopped by the look at the memory every 16 384 objects.
    // The objects differ, so each is new to the reader and costs it a draft
    // (an object written before costs it an id only, and 4 million of those
    // fit in the limit, to be stopped by the count below).
    let mut distinct = b"M\tm\n".to_vec();
    for i in 0..(1 << 22) + 10 {
        distinct.extend_from_slice(format!("O\tx{i}\n").as_bytes());
    }
    let r = run(
        &["stats", "-", "--memory-limit", "60"],
        Some(&distinct),
        &limited(),
    );
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(
        r.first_line().starts_with("error: <stdin>:")
            && r.first_line().contains(": reading stopped: "),
        "{}",
        r.first_line()
    );
    under(&r, 60);
    // Without one: stopped at the most objects a unit may have.
    let r = run(
        &["search", "--foon", "-", "--goal", "x"],
        Some(&endless),
        &limited(),
    );
    check(
        &r,
        2,
        "error: <stdin>:4194306: the unit that starts at line 1 has more than 4194304 objects: is this a FOON text file?",
    );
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
    // 80 000 units, 13 MB of text, about 34 MB to load (a debug binary holds
    // 9 to 11 MB of it before reading a line): on standard input the size is
    // not known up front, so the checks while reading must stop it under a
    // limit of 20 MB.
    let limit = 20;
    let limit_arg = limit.to_string();
    let d = generated(80_000);
    let text = std::fs::read(d.path().join("g/FOON.txt")).unwrap();
    for args in [
        &["stats", "-", "--memory-limit", &limit_arg][..],
        &[
            "search",
            "--foon",
            "-",
            "--goal",
            "x",
            "--memory-limit",
            &limit_arg,
        ][..],
    ] {
        let r = run(args, Some(&text), &limited());
        // Stopped by one of the looks while reading: by the text read
        // (`<stdin>: reading stopped after …`) or by the units or objects
        // read (`<stdin>:LINE: reading stopped: …`), whichever comes first.
        check(&r, 2, "error: <stdin>:");
        assert!(
            r.first_line().contains("reading stopped") || r.first_line().contains("needs about"),
            "{}",
            r.first_line()
        );
        under(&r, limit);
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
    // process's own 10 MB (`foon --version` holds 8.9 MB in a debug build,
    // which grows with the binary), not a tree of every unit's strings as
    // well (70 MB at 20 000 units, 3.4 GB at 1M, before).
    let bound = 3 * text + json + (10 << 20);
    assert!(
        out.hwm < bound,
        "peak {:.1} MB, bound {:.1} MB",
        mib(out.hwm),
        mib(bound)
    );
    // The limit covers the writing: refused before the text is made. A
    // limit the reading fits in (its peak, measured, over the share of the
    // limit reading may take, with 2 MB to spare), but that the JSON text
    // does not fit in beside it.
    let read = run_in(Some(d.path()), &["stats", "g/FOON.txt"], None, &limited());
    check(&read, 0, "");
    let mb = ((read.hwm as f64 / 0.8) as u64 + (2 << 20)) >> 20;
    assert!(
        read.hwm + json > mb << 20,
        "the JSON text ({:.1} MB) must not fit beside the FOON ({:.1} MB) in {mb} MiB",
        mib(json),
        mib(read.hwm)
    );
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
        "more than the limit of {mb} MiB set by --memory-limit"
    )));
    under(&r, mb);
    assert!(r.stdout.is_empty());
}

/// A generated FOON of `units` units: the directory named by `var` if set
/// (made once with `foon generate --units N --seed 1 --out DIR`), else
/// generated here.
fn big(var: &str, units: usize) -> (std::path::PathBuf, Option<tempfile::TempDir>) {
    if let Some(dir) = std::env::var_os(var) {
        return (dir.into(), None);
    }
    let d = tempfile::tempdir().unwrap();
    let r = run_in(
        Some(d.path()),
        &[
            "generate",
            "--units",
            &units.to_string(),
            "--seed",
            "1",
            "--out",
            "g",
        ],
        None,
        &Bounds {
            time: Duration::from_secs(600),
            address_space: 16 << 30,
        },
    );
    check(&r, 0, "");
    (d.path().join("g"), Some(d))
}

/// The peak of every command that reads a FOON, under `--memory-limit` on
/// generated 1M- and 3M-unit FOONs: each must end (done, a "no", or
/// refused) with its peak under the limit. Figures in docs/limits.md; run
/// with `cargo test --release --test hostile_inputs -- --ignored
/// --nocapture` (FOON_3M=DIR and FOON_1M=DIR reuse generated FOONs).
#[test]
#[ignore]
fn every_command_stays_under_the_limit_on_millions_of_units() {
    let (d3, _keep3) = big("FOON_3M", 3_000_000);
    let (d1, _keep1) = big("FOON_1M", 1_000_000);
    let out = tempfile::tempdir().unwrap();
    let o = |name: &str| out.path().join(name).display().to_string();
    let bounds = Bounds {
        time: Duration::from_secs(900),
        address_space: 16 << 30,
    };
    let goal = |d: &std::path::Path| -> String {
        let text = std::fs::read_to_string(d.join("goal_nodes.json")).unwrap();
        let goals: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
        goals[0]["label"].as_str().unwrap().to_string()
    };
    let plan = o("empty.plan");
    std::fs::write(&plan, "").unwrap();
    let mut figures = Vec::new();
    for (d, limits) in [(&d3, &[960u64, 1100][..]), (&d1, &[400][..])] {
        let data = d.display().to_string();
        let foon = d.join("FOON.txt").display().to_string();
        let g = goal(d);
        for &limit in limits {
            let l = limit.to_string();
            let commands: Vec<Vec<String>> = [
                vec!["search", "--data", &data, "--goal", &g],
                vec!["experiment", "--data", &data],
                vec!["stats", &foon],
                vec!["convert", &foon, "-o", &o("c.txt")],
                vec!["convert", &foon, "--to", "json", "-o", &o("c.json")],
                vec!["lint", "--data", &data],
                vec!["merge", &foon, "-o", &o("m.txt")],
                vec!["draw", "--data", &data, "--unit-range", "0-20"],
                vec!["shape", "--data", &data],
                vec![
                    "export",
                    "pddl",
                    "--data",
                    &data,
                    "--goal",
                    &g,
                    "--out",
                    &o("pddl"),
                ],
                vec!["check", "--data", &data, "--goal", &g, "--plan", &plan],
            ]
            .into_iter()
            .map(|c| c.into_iter().map(String::from).collect())
            .collect();
            let piped: [&[&str]; 2] = [&["stats", "-"], &["experiment", "--foon", "-"]];
            let runs = commands.iter().map(|c| (c.clone(), false)).chain(
                piped
                    .iter()
                    .map(|c| (c.iter().map(|s| s.to_string()).collect(), true)),
            );
            for (mut args, piped) in runs {
                args.extend(["--memory-limit".to_string(), l.clone()]);
                let a: Vec<&str> = args.iter().map(String::as_str).collect();
                // Read only for the run that pipes it, so that the runs by
                // name do not start as a copy of a process holding it.
                let text = piped.then(|| std::fs::read(d.join("FOON.txt")).unwrap());
                let r = run(&a, text.as_deref(), &bounds);
                drop(text);
                assert!(
                    !r.timed_out && !r.stderr.contains("panicked"),
                    "{a:?}: {}",
                    r.stderr
                );
                assert!(matches!(r.code, Some(0..=2)), "{a:?}: {}", r.stderr);
                let line = format!(
                    "{:>5} MB limit, peak {:7.1} MB, exit {}, {:6.1} s: {} | {}",
                    limit,
                    mib(peak(&r)),
                    r.code.unwrap(),
                    r.elapsed.as_secs_f64(),
                    a[..a.len() - 2].join(" "),
                    r.stderr
                        .lines()
                        .find(|l| l.starts_with("error"))
                        .unwrap_or("")
                );
                eprintln!("{line}");
                figures.push(line);
                under(&r, limit);
            }
        }
    }
    // The JSON form of 1M units without a limit: the graph and the text.
    let foon = d1.join("FOON.txt").display().to_string();
    let r = run(
        &["convert", &foon, "--to", "json", "-o", &o("1m.json")],
        None,
        &bounds,
    );
    check(&r, 0, "");
    let json = std::fs::metadata(o("1m.json")).unwrap().len();
    eprintln!(
        "convert --to json, 1M units: peak {:.1} MB for {:.1} MB of JSON",
        mib(peak(&r)),
        mib(json)
    );
    let text = std::fs::metadata(&foon).unwrap().len();
    assert!(peak(&r) < 3 * text + json);
}
