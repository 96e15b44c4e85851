//! The error catalogue (docs/errors.md), case by case: each input, the exact
//! message on stderr and the exit status, through the real binary; at the
//! end, the memory limit's messages from the library.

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

/// What `--skip-bad-units` would do, said after an error of one unit.
const SKIP: &str = " (--skip-bad-units leaves such units out, with a warning each)";

/// The message of a defect of one unit: `error: `, the defect, [`SKIP`].
fn unit(defect: &str) -> String {
    format!("error: {defect}{SKIP}\n")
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
        &unit("f.txt:2: line is not valid UTF-8 text"),
    );
    bad_foon(
        b"//\nO\tx\nX\ty\n",
        &unit("f.txt:3: expected a line starting with O, S, M, // or #, found `X`"),
    );
    bad_foon(
        b"O\tx\nM\tm\nO7\ty\n",
        "error: f.txt:3: line in the ID'd (O12, S3, M4) dialect, but this file is in the plain (O, S, M) dialect (from line 1)\n",
    );
    bad_foon(
        b"O\t \n",
        &unit("f.txt:1: object line without a label: expected O<TAB>label"),
    );
    bad_foon(
        b"//\nS\twhole\n",
        &unit("f.txt:2: state line before any object line"),
    );
    bad_foon(
        b"O\tx\nM\tm\nS\ts\n",
        &unit("f.txt:3: state line after the motion line but before any output object line"),
    );
    bad_foon(
        b"O\tx\nS\t\n",
        &unit("f.txt:2: state line without a state: expected S<TAB>state"),
    );
    bad_foon(
        b"O\tx\nS\tcontains\t{a,b\n",
        &unit("f.txt:2: expected `}` closing the ingredient list `{a,b`"),
    );
    bad_foon(
        b"O\tx\nS\tin\t[bowl\n",
        &unit("f.txt:2: expected `]` closing the container `[bowl`"),
    );
    bad_foon(
        b"O\tx\nS\tof\tbowl\n",
        &unit("f.txt:2: expected {ingredients} or [container] after `of`, found `bowl`"),
    );
    bad_foon(
        b"O\tx\nM\ta\nM\tb\n",
        &unit(
            "f.txt:3: second motion line in one unit (the first is at line 2): expected // before a new unit",
        ),
    );
    bad_foon(
        b"O\tx\nM\t\n",
        &unit("f.txt:2: motion line without a motion: expected M<TAB>motion"),
    );
    bad_foon(
        b"O\tx\n//\n",
        &unit("f.txt:2: the unit that starts at line 1 has no motion line (M)"),
    );
}

#[test]
fn foon_text_bounds_and_line_ends() {
    let mut long = b"O\ta\nM\tm\nO\t".to_vec();
    long.resize(3 << 20, b'x');
    bad_foon(
        &long,
        "error: f.txt:3: line longer than 1048576 bytes: is this a FOON text file?\n",
    );
    let mut wide = b"M\tm\n".to_vec();
    for _ in 0..(1 << 22) + 1 {
        wide.extend_from_slice(b"O\tx\n");
    }
    bad_foon(
        &wide,
        &unit(
            "f.txt:4194306: the unit that starts at line 1 has more than 4194304 objects: is this a FOON text file?",
        ),
    );
    let list = format!("O\tx\nS\tcontains\t{{{}\n", "ab,".repeat(1000));
    bad_foon(
        list.as_bytes(),
        &unit(&format!(
            "f.txt:2: expected `}}` closing the ingredient list `{{{}…`",
            &"ab,".repeat(30)[..79]
        )),
    );
    bad_foon(
        b"O\tx\rM\tm\rO\ty\r//\r",
        "error: f.txt:1: the line ends are CR alone (classic Mac OS): expected LF or CR LF line ends\n",
    );
    // A byte-order mark is dropped: the same FOON as without it.
    case(
        &[("f.txt", b"\xef\xbb\xbfO\tx\nM\tm\nO\ty\nS\ts\n")],
        &["stats", "f.txt"],
        0,
        "",
    );
    case(
        &[],
        &["stats", "."],
        2,
        "error: .: directory holds no .txt or .json FOON file\n",
    );
}

/// A JSON FOON `f.json` read with the embedded example's other files.
fn bad_json_foon(text: &[u8], stderr: &str) {
    case(&[("f.json", text)], &["stats", "f.json"], 2, stderr);
}

#[test]
fn json_foon_errors() {
    const SCHEMA: &str = "expected a JSON FOON (docs/json-schema.md)";
    let units = |u: &str| format!("{{\"format\": \"foon\", \"version\": 1, \"units\": [\n{u}]}}");
    bad_json_foon(
        b"[]",
        "error: f.json:1:1: a JSON FOON is an object {\"format\": \"foon\", \"version\": 1, \"units\": [...]}, not a list (a kitchen or goal file is a list of objects)\n",
    );
    // White space before it is Unicode's, the vertical tab too (which JSON
    // does not allow): still a JSON FOON, and a bad one.
    bad_json_foon(
        b"\x0b{}",
        &format!("error: f.json:1:1: expected value; {SCHEMA}\n"),
    );
    bad_json_foon(
        b"{\"format\": \"foon\", \"version\": 2, \"units\": []}",
        "error: f.json:1: expected \"format\": \"foon\", \"version\": 1, found \"foon\", 2\n",
    );
    bad_json_foon(
        b"{\"format\": \"foon\"}",
        &format!("error: f.json:1:18: missing field `version`; {SCHEMA}\n"),
    );
    bad_json_foon(
        units("3").as_bytes(),
        &unit(&format!(
            "f.json:2: invalid type: integer `3`, expected a unit {{\"motion\", \"inputs\", \"outputs\"}}; {SCHEMA}"
        )),
    );
    bad_json_foon(
        units(r#"{"motion": " ", "inputs": [], "outputs": []}"#).as_bytes(),
        &unit("f.json:2: empty motion"),
    );
    bad_json_foon(
        units(r#"{"motion": "a\tb", "inputs": [], "outputs": []}"#).as_bytes(),
        &unit("f.json:2: motion `a\\tb` holds a tab or line break, which FOON text cannot carry"),
    );
    bad_json_foon(
        units(
            r#"{"motion": "m", "inputs": [{"label": "x", "ingredients": ["a,b"]}], "outputs": []}"#,
        )
        .as_bytes(),
        &unit("f.json:2: ingredient `a,b` holds a comma, which FOON text cannot carry"),
    );
    bad_json_foon(
        units(r#"{"motion": "m", "note": "x\ny", "inputs": [], "outputs": []}"#).as_bytes(),
        &unit("f.json:2: note `x\\ny` holds a line break, which FOON text cannot carry"),
    );
    let many = vec![r#"{"label": "x"}"#; 65_537].join(",");
    bad_json_foon(
        units(&format!(
            r#"{{"motion": "m", "inputs": [{many}], "outputs": []}}"#
        ))
        .as_bytes(),
        &unit("f.json:2: the unit has more than 65536 objects: is this a JSON FOON?"),
    );
    bad_json_foon(
        b"{\"format\": \"foon\",\n\"version\": 1,\n\"units\": [\"\xff\"]}",
        &format!("error: f.json:3: not valid UTF-8 text: {SCHEMA}\n"),
    );
    bad_json_foon(
        b"{\"format\": \"foon\", \0",
        &format!("error: f.json:1: NUL byte, binary data: {SCHEMA}\n"),
    );
}

#[test]
fn small_file_errors() {
    let search = |flag: &str, file: &str, text: &[u8], stderr: &str| {
        case(
            &[(file, text)],
            &["search", "--goal", "lemonade", flag, file],
            2,
            stderr,
        )
    };
    search(
        "--kitchen",
        "k.json",
        b"[\n  {\"label\": \0}]",
        "error: k.json:2: NUL byte, binary data: expected a JSON list of objects\n",
    );
    search(
        "--goals",
        "g.json",
        b"[\n\n{\"label\": \"\xe9\"}]",
        "error: g.json:3: not valid UTF-8 text: expected a JSON list of objects\n",
    );
    search(
        "--kitchen",
        "k.json",
        b"[[\"lemon\", [\"whole\"]]]",
        &format!(
            "error: k.json:1:2: invalid type: sequence, expected an object {{\"label\", \"states\", \"ingredients\", \"container\"}}; {OBJECTS}\n"
        ),
    );
    search(
        "--motions",
        "m.txt",
        b"chop\t0.1\rmix\t0.5\r",
        "error: m.txt:1: the line ends are CR alone (classic Mac OS): expected LF or CR LF line ends\n",
    );
    search(
        "--motions",
        "m.txt",
        b"chop\t0.1\n\0",
        "error: m.txt:2: NUL byte, binary data: expected motion<TAB>success rate lines\n",
    );
    search(
        "--utensils",
        "u.txt",
        b"bowl\n\xff",
        "error: u.txt:2: not valid UTF-8 text: expected one utensil label per line\n",
    );
    // Under a memory limit a small file may hold a twelfth of it.
    let mut big = b"[{\"label\": \"a\"}]".to_vec();
    big.resize(100_000, b' ');
    case(
        &[("k.json", &big)],
        &[
            "search",
            "--goal",
            "lemonade",
            "--kitchen",
            "k.json",
            "--memory-limit",
            "1",
        ],
        2,
        "error: k.json: stopped reading at 87381 bytes, the most a kitchen file may hold within the limit of 1 MiB set by --memory-limit (expected a JSON list of objects)\n",
    );
    // A byte-order mark is dropped: `chop` is known.
    case(
        &[("m.txt", b"\xef\xbb\xbfchop\t0.5\n")],
        &["search", "--foon", "m.txt", "--goal", "x"],
        2,
        "error: m.txt:1: expected a line starting with O, S, M, // or #, found `chop` (--skip-bad-units leaves such units out, with a warning each)\n",
    );
}

#[test]
fn cost_list_errors() {
    let costs = |text: &[u8], stderr: &str| {
        case(
            &[("c.txt", text)],
            &["experiment", "--algorithms", "min-cost", "--costs", "c.txt"],
            2,
            stderr,
        )
    };
    costs(b"chop 1\n", "error: c.txt:1: expected motion<TAB>cost\n");
    costs(
        b"chop\t-1\n",
        "error: c.txt:1: cost `-1` is not a number from 0 to 1e9\n",
    );
    costs(
        b"chop\t\0\n",
        "error: c.txt:1: NUL byte, binary data: expected motion<TAB>cost lines\n",
    );
    case(
        &[],
        &["search", "--goal", "lemonade", "-a", "min-cost"],
        2,
        "error: min-cost needs --costs FILE (motion<TAB>cost per line)\n",
    );
}

#[test]
fn plan_errors() {
    let plan = |text: &[u8], stderr: &str| {
        case(
            &[("p.txt", text)],
            &["check", "--goal", "lemonade", "--plan", "p.txt"],
            2,
            stderr,
        )
    };
    plan(
        b"chop\n",
        "error: p.txt:1: expected an action in parentheses such as `(fu-12-chop-onion)`, found `chop`\n",
    );
    plan(
        b"; cost\n()\n",
        "error: p.txt:2: empty parentheses: expected an action name\n",
    );
    plan(
        b"(x)\n",
        "error: p.txt:1: `x` is not an action of an exported FOON task: expected `fu-<unit id>-...`\n",
    );
    plan(
        b"(fu-99-x)\n",
        "error: p.txt:1: `fu-99-x` names unit 99, but this FOON has 19 units (0 to 18): was the plan made from another FOON?\n",
    );
    plan(
        b"(fu-0-x)\n",
        "error: p.txt:1: `fu-0-x` names unit 0, but unit 0 of this FOON is `fu-0-chop-tomato` (chop, <example>/foon.txt:9): was the plan made from another FOON?\n",
    );
    plan(
        b"(fu-0-chop-tomato y)\n",
        "error: p.txt:1: `fu-0-chop-tomato y` has arguments; the actions of an exported FOON task have none\n",
    );
    plan(
        b"(fu-0-chop-tomato)\n\0",
        "error: p.txt:2: NUL byte, binary data: expected one (fu-<unit>-...) action per line\n",
    );
    let long = format!("{}\n", "x".repeat(500));
    plan(
        long.as_bytes(),
        &format!(
            "error: p.txt:1: expected an action in parentheses such as `(fu-12-chop-onion)`, found `{}…`\n",
            "x".repeat(80)
        ),
    );
}

#[test]
fn selection_errors() {
    let draw = |args: &[&str], stderr: &str| {
        let mut a = vec!["draw"];
        a.extend_from_slice(args);
        case(&[], &a, 2, stderr)
    };
    draw(
        &["--unit-range", "x"],
        "error: --unit-range `x`: expected START-END (unit ids, inclusive) or one unit id\n",
    );
    draw(
        &["--unit-range", "5-2"],
        "error: --unit-range 5-2: the start, 5, is after the end, 2: expected START-END with START <= END\n",
    );
    draw(
        &["--unit-range", "5-99"],
        "error: --unit-range 5-99: the FOON has units 0-18\n",
    );
    draw(
        &["--around", "zzz"],
        "error: --around: no object of the FOON is labelled `zzz`\n",
    );
    draw(
        &["--max-units", "2"],
        "error: 19 units to draw, more than --max-units 2: choose some with --unit-range or --around LABEL --radius N\n",
    );
    case(
        &[],
        &["lint"],
        2,
        "error: nothing to lint: give FOON files or directories, or a data directory\n",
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
        &[("FOON.txt", b"O\tx\nM\tm\nO\ty\nS\ts\n")],
        &["search", "--data", "FOON.txt", "--goal", "x"],
        2,
        "error: FOON.txt: a file, not a data directory (one that holds FOON.txt, kitchen.json, goal_nodes.json, motion.txt and utensils.txt)\n",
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
        "error: `bowl` names 5 objects that units make, and it is not in the goal list; pick one as `bowl#N` or give the goal in full (--goal-json). Some of them:\n  bowl#1: bowl (contains {tomato})\n  bowl#2: bowl (contains {tomato, cucumber})\n  bowl#3: bowl (contains {tomato, cucumber, olive oil})\n  bowl#4: bowl (contains {flour})\n  bowl#5: bowl (contains {flour, milk})\n",
    );
    // The numbers the message prints pick one (issue 25); one past them is refused.
    search(
        &["--goal", "bowl#6"],
        "error: `bowl#6`: `bowl` names 5 objects that units make; N counts them from 1 to 5\n(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)\n",
    );
    search(
        &["--goal", "knife"],
        "error: `knife` is in the FOON but no unit makes it\n(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)\n",
    );
    search(
        &["--goal-json", r#"{"label": 3}"#],
        "error: --goal-json: invalid type: integer `3`, expected a string at line 1 column 11; expected {\"label\", \"states\", \"ingredients\", \"container\"}\n",
    );
    search(
        &["--goal-json", r#"["lemonade"]"#],
        "error: --goal-json: invalid type: sequence, expected an object {\"label\", \"states\", \"ingredients\", \"container\"} at line 1 column 1; expected {\"label\", \"states\", \"ingredients\", \"container\"}\n",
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
        &["xyzzy"],
        2,
        "error: unrecognized subcommand 'xyzzy'\n\nUsage: foon <COMMAND>\n\nFor more information, try '--help'.\n",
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
    assert!(
        err.contains(": reading stopped after 1 MiB of text: "),
        "{err}"
    );
    assert!(err.ends_with("set by --memory-limit\n"), "{err}");
    assert_eq!(out.status.code(), Some(2));
    // Every 16 384 units too, for a file of small units (under 1 MB).
    let small: String = (0..17_000)
        .map(|i| format!("O\tx{i}\nM\tm\nO\ty{i}\n//\n"))
        .collect();
    std::fs::write(t.path().join("small.txt"), small).unwrap();
    let out = foon(t.path(), &["stats", "small.txt", "--memory-limit", "1"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: small.txt:65536: reading stopped: "),
        "{err}"
    );
    assert!(
        err.ends_with(" MiB in use after this line, so the whole FOON will not fit in the limit of 1 MiB set by --memory-limit\n"),
        "{err}"
    );
    assert_eq!(out.status.code(), Some(2));
    // A step after reading that would pass the limit beside what the
    // process holds (here: any, the process itself holds more than 1 MB).
    let out = foon(t.path(), &["shape", "--memory-limit", "1"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: <example>/foon.txt: indexing needs about 984 bytes more, with "),
        "{err}"
    );
    assert!(
        err.ends_with(" MiB in use: more than the limit of 1 MiB set by --memory-limit\n"),
        "{err}"
    );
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

// The memory limit's own messages, from the library (moved from the unit
// tests of `src/util/limits.rs`).

#[test]
fn a_file_too_large_for_the_limit_is_refused_before_reading() {
    let l = foon::limits::MemoryLimit::megabytes(100);
    assert!(l.check_text_size("f.txt", 50 << 20).is_ok());
    let e = l
        .check_text_size("f.txt", 80 << 20)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "f.txt: 80 MiB of FOON text needs about 160 MiB of memory to load, more than the limit of 100 MiB set by --memory-limit"
    );
}

#[test]
fn a_step_is_refused_when_it_would_pass_the_limit() {
    if foon::limits::resident_memory().is_none() {
        return;
    }
    let roomy = foon::limits::MemoryLimit::megabytes(1 << 30);
    assert!(roomy.check_room("f.txt: indexing", 1 << 20).is_ok());
    let e = foon::limits::MemoryLimit::megabytes(1)
        .check_room("f.txt: indexing", 300 << 20)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("f.txt: indexing needs about 300 MiB more, with "),
        "{e}"
    );
    assert!(e.ends_with(" in use: more than the limit of 1 MiB set by --memory-limit"));
    assert_eq!(foon::limits::megabytes(0), "0 bytes");
    assert_eq!(foon::limits::megabytes(5 << 20), "5.0 MiB");
    assert_eq!(foon::limits::megabytes(300 << 20), "300 MiB");
}
