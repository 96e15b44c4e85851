//! The error catalogue (docs/errors.md), case by case: each input, the exact
//! message on stderr and the exit status, through the real binary.

use std::path::Path;
use std::process::{Command, Output};

fn foon(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// Runs `args` in a fresh directory holding `files`; checks the exit status
/// and that stderr is exactly `stderr`.
fn case(files: &[(&str, &[u8])], args: &[&str], status: i32, stderr: &str) {
    let t = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        std::fs::write(t.path().join(name), bytes).unwrap();
    }
    let out = foon(t.path(), args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err, stderr, "args {args:?}");
    assert_eq!(out.status.code(), Some(status), "args {args:?}: {err}");
}

/// A FOON file read with the embedded example's other files.
fn bad_foon(text: &[u8], stderr: &str) {
    case(
        &[("f.txt", text)],
        &["search", "--foon", "f.txt", "--goal", "x"],
        2,
        stderr,
    );
}

#[test]
fn foon_text_errors() {
    bad_foon(
        b"O\tok\nO\t\xff\xfe\n",
        "error: f.txt:2: line is not valid UTF-8 text\n",
    );
    bad_foon(
        b"//\nO\tx\nX\ty\n",
        "error: f.txt:3: expected a line starting with O, S, M, // or #, found `X`\n",
    );
    bad_foon(
        b"O\tx\nM\tm\nO7\ty\n",
        "error: f.txt:3: line in the ID'd (O12, S3, M4) dialect, but this file is in the plain (O, S, M) dialect (from line 1)\n",
    );
    bad_foon(
        b"O\t \n",
        "error: f.txt:1: object line without a label: expected O<TAB>label\n",
    );
    bad_foon(
        b"//\nS\twhole\n",
        "error: f.txt:2: state line before any object line\n",
    );
    bad_foon(
        b"O\tx\nM\tm\nS\ts\n",
        "error: f.txt:3: state line after the motion line but before any output object line\n",
    );
    bad_foon(
        b"O\tx\nS\t\n",
        "error: f.txt:2: state line without a state: expected S<TAB>state\n",
    );
    bad_foon(
        b"O\tx\nS\tcontains\t{a,b\n",
        "error: f.txt:2: expected `}` closing the ingredient list `{a,b`\n",
    );
    bad_foon(
        b"O\tx\nS\tin\t[bowl\n",
        "error: f.txt:2: expected `]` closing the container `[bowl`\n",
    );
    bad_foon(
        b"O\tx\nS\tof\tbowl\n",
        "error: f.txt:2: expected {ingredients} or [container] after `of`, found `bowl`\n",
    );
    bad_foon(
        b"O\tx\nM\ta\nM\tb\n",
        "error: f.txt:3: second motion line in one unit (the first is at line 2): expected // before a new unit\n",
    );
    bad_foon(
        b"O\tx\nM\t\n",
        "error: f.txt:2: motion line without a motion: expected M<TAB>motion\n",
    );
    bad_foon(
        b"O\tx\n//\n",
        "error: f.txt:2: the unit that starts at line 1 has no motion line (M)\n",
    );
}

const OBJECTS: &str =
    r#"expected a list of objects {"label", "states", "ingredients", "container"}"#;

#[test]
fn json_object_list_errors() {
    let kitchen = |text: &[u8], stderr: &str| {
        case(
            &[("k.json", text)],
            &["search", "--kitchen", "k.json", "--goal", "lemonade"],
            2,
            stderr,
        )
    };
    kitchen(
        b"[\n{\"label\": \"a\",}\n]",
        "error: k.json:2:15: trailing comma\n",
    );
    kitchen(
        b"[\n  {\"label\": 3}\n]",
        &format!("error: k.json:2:13: invalid type: integer `3`, expected a string; {OBJECTS}\n"),
    );
    kitchen(
        b"[{\"label\": \"a\", \"colour\": \"red\"}]",
        &format!(
            "error: k.json:1:24: unknown field `colour`, expected one of `label`, `states`, `ingredients`, `container`; {OBJECTS}\n"
        ),
    );
    case(
        &[("g.json", b"[{\"label\": \"a\"},\n {\"label\": \" \"}]")],
        &["search", "--goals", "g.json", "--goal", "lemonade"],
        2,
        "error: g.json:2: object 2 has an empty label\n",
    );
}

#[test]
fn motion_list_errors() {
    let motions = |text: &[u8], stderr: &str| {
        case(
            &[("m.txt", text)],
            &["search", "--motions", "m.txt", "--goal", "lemonade"],
            2,
            stderr,
        )
    };
    motions(
        b"chop 0.1\n",
        "error: m.txt:1: expected motion<TAB>success rate\n",
    );
    motions(
        b"\t0.5\n",
        "error: m.txt:1: expected a motion name before the tab\n",
    );
    motions(
        b"mix\tfast\n",
        "error: m.txt:1: success rate `fast` is not a number in [0, 1]\n",
    );
    motions(
        b"mix\t1.5\n",
        "error: m.txt:1: success rate 1.5 is not in [0, 1]\n",
    );
}

#[test]
fn file_errors() {
    case(
        &[],
        &["search", "--foon", "missing.txt", "--goal", "x"],
        2,
        "error: missing.txt: No such file or directory (os error 2)\n",
    );
    case(
        &[],
        &["search", "--data", ".", "--goal", "x"],
        2,
        "error: ./FOON.txt: no such file in the data directory\n",
    );
    case(
        &[("FOON.txt", b"O\tx\nM\tm\nO\ty\nS\ts\n")],
        &["search", "--data", ".", "--goal", "x"],
        2,
        "error: ./kitchen.json: no such file in the data directory\n",
    );
    case(
        &[("afile", b"")],
        &["experiment", "--out", "afile"],
        2,
        "error: afile: File exists (os error 17)\n",
    );
    case(
        &[("afile", b"")],
        &["generate", "--units", "10", "--out", "afile"],
        2,
        "error: afile: File exists (os error 17)\n",
    );
}

#[test]
fn goal_errors() {
    let search = |args: &[&str], stderr: &str| {
        let mut a = vec!["search"];
        a.extend_from_slice(args);
        case(&[], &a, 2, stderr)
    };
    search(
        &["--goal", "lemonadd"],
        "error: the goal `lemonadd` is not in the FOON\nclosest labels: lemonade, lemon\n(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)\n",
    );
    search(
        &["--goal-json", r#"{"label": "lemonade"}"#],
        "error: the goal `lemonade` is not in the FOON in that state; objects with that label:\n  lemonade (mixed; contains {lemon juice, water, sugar}; in [glass])\nclosest labels: lemon\n(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)\n",
    );
    search(
        &["--goal", "bowl"],
        "error: `bowl` names 5 objects that units make, and it is not in the goal list; give the goal in full (--goal-json). Some of them:\n  bowl (contains {tomato})\n  bowl (contains {tomato, cucumber})\n  bowl (contains {tomato, cucumber, olive oil})\n  bowl (contains {flour})\n  bowl (contains {flour, milk})\n",
    );
    search(
        &["--goal", "knife"],
        "error: `knife` is in the FOON but no unit makes it\n(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)\n",
    );
    search(
        &["--goal-json", r#"{"label": 3}"#],
        "error: --goal-json: invalid type: integer `3`, expected a string at line 1 column 11; expected {\"label\", \"states\", \"ingredients\", \"container\"}\n",
    );
}

#[test]
fn usage_errors() {
    case(
        &[],
        &["generate", "--units", "0", "--out", "g"],
        2,
        "error: --units: expected at least 1 unit\n",
    );
    case(
        &[],
        &["search", "--goal", "lemonade", "-a", "dfs"],
        2,
        "error: invalid value 'dfs' for '--algorithm <ALGORITHM>': unknown algorithm `dfs`: expected one of ids, gbfs-success, gbfs-inputs, optimal, max-success, min-cost\n\nFor more information, try '--help'.\n",
    );
    case(
        &[],
        &["search"],
        2,
        "error: the following required arguments were not provided:\n  --goal <GOAL>\n\nUsage: foon search --goal <GOAL>\n\nFor more information, try '--help'.\n",
    );
    case(
        &[],
        &["frobnicate"],
        2,
        "error: unrecognized subcommand 'frobnicate'\n\nUsage: foon <COMMAND>\n\nFor more information, try '--help'.\n",
    );
    case(
        &[],
        &["generate", "--units", "many", "--out", "g"],
        2,
        "error: invalid value 'many' for '--units <N>': invalid digit found in string\n\nFor more information, try '--help'.\n",
    );
    case(
        &[],
        &["search", "--goal", "a", "--goal-json", "{}"],
        2,
        "error: the argument '--goal <GOAL>' cannot be used with '--goal-json <JSON>'\n\nUsage: foon search --goal <GOAL>\n\nFor more information, try '--help'.\n",
    );
}

#[test]
fn memory_limit_errors() {
    case(
        &[],
        &[
            "generate",
            "--units",
            "1000",
            "--out",
            "g",
            "--memory-limit",
            "0",
        ],
        2,
        "error: --units 1000: generating needs about 1 MiB of memory, more than the limit of 0 MiB set by --memory-limit\n",
    );
    // Nothing was written.
    let t = tempfile::tempdir().unwrap();
    let out = foon(t.path(), &["generate", "--units", "30000", "--out", "g"]);
    assert!(out.status.success());
    let big = std::fs::metadata(t.path().join("g/FOON.txt"))
        .unwrap()
        .len();
    let mb = big as f64 / (1 << 20) as f64;
    // The file-size estimate: refused before reading.
    let out = foon(t.path(), &["shape", "--data", "g", "--memory-limit", "1"]);
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        format!(
            "error: g/FOON.txt: {mb:.0} MiB of FOON text needs about {:.0} MiB of memory to load, more than the limit of 1 MiB set by --memory-limit\n",
            mb * foon::limits::BYTES_PER_TEXT_BYTE
        )
    );
    assert_eq!(out.status.code(), Some(2));
    // The resident size while reading: a limit the text size passes but the
    // process (which holds more than that once running) cannot.
    let out = foon(
        t.path(),
        &[
            "shape",
            "--data",
            "g",
            "--memory-limit",
            &format!(
                "{}",
                (mb * foon::limits::BYTES_PER_TEXT_BYTE).ceil() as u64 + 1
            ),
        ],
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("error: g/FOON.txt:"), "{err}");
    assert!(err.contains(": reading stopped: "), "{err}");
    assert!(err.ends_with("set by --memory-limit\n"), "{err}");
    assert_eq!(out.status.code(), Some(2));
}

/// Ctrl-C during an experiment: exit status 130, "interrupted" on stderr,
/// and no temporary or partial file left in the output directory.
#[cfg(unix)]
#[test]
fn an_interrupted_experiment_exits_130_and_leaves_no_partial_file() {
    let t = tempfile::tempdir().unwrap();
    assert!(
        foon(t.path(), &["generate", "--units", "20000", "--out", "g"])
            .status
            .success()
    );
    // Many goals, so that the run lasts: every dish, 40 times over.
    let goals = std::fs::read_to_string(t.path().join("g/goal_nodes.json")).unwrap();
    let list: Vec<serde_json::Value> = serde_json::from_str(&goals).unwrap();
    let many: Vec<_> = list.iter().cycle().take(list.len() * 400).collect();
    std::fs::write(
        t.path().join("many.json"),
        serde_json::to_string(&many).unwrap(),
    )
    .unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args([
            "experiment",
            "--data",
            "g",
            "--goals",
            "many.json",
            "--out",
            "trees",
        ])
        .current_dir(t.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    if let Ok(entries) = std::fs::read_dir(t.path().join("trees")) {
        for e in entries {
            let name = e.unwrap().file_name().to_string_lossy().into_owned();
            assert!(!name.starts_with('.'), "temporary file left: {name}");
        }
    }
}
