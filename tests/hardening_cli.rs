//! The command's half of issue 27, item by item: inputs that made output
//! quadratic, repairs that called an empty tree a success, defaults that
//! changed an answer, messages that quoted whole inputs. Each test is a
//! scaled-down reproduction that failed on the code before the fix.

mod hostile_util;

use hostile_util::{Bounds, run};
use serde_json::json;
use std::path::Path;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

fn obj(label: &str, states: &[&str], ingredients: Vec<String>) -> serde_json::Value {
    json!({"label": label, "states": states, "ingredients": ingredients, "container": null})
}

fn quick() -> Bounds {
    Bounds {
        time: std::time::Duration::from_secs(30),
        ..Bounds::default()
    }
}

/// Item 1: one unit whose every ingredient vanishes. Each fault quoted the
/// whole object, so the report was quadratic in the ingredients (n = 1,000:
/// 12 MB of text, 26 MB of JSON; 12,500 took 22 GB; here 600, about 4 MB);
/// now a fault quotes at most 80
/// characters of it and the JSON carries the object once.
#[test]
fn a_unit_of_thousands_of_vanishing_ingredients_gives_a_linear_report() {
    let n = 600;
    let t = tempfile::tempdir().unwrap();
    let tree = json!([{
        "input_nodes": [obj("bowl", &[], (0..n).map(|j| format!("i{j}")).collect())],
        "motion_node": "mix",
        "output_nodes": [obj("bowl", &["mixed"], (0..n).map(|j| format!("k{j}")).collect())],
    }]);
    let path = write(t.path(), "t.json", &tree.to_string());
    let out = t.path().join("r.json").display().to_string();
    let runs: [&[&str]; 7] = [
        &[],
        &["--format", "json"],
        &["--repair", "-o", &out],
        &["--repair", "-o", &out, "--format", "json"],
        &["--memory-limit", "1000"],
        &["--memory-limit", "1000", "--format", "json"],
        &["--memory-limit", "1000", "--repair", "-o", &out],
    ];
    for extra in runs {
        let mut args = vec!["check", "--tree", &path];
        args.extend_from_slice(extra);
        let r = run(&args, None, &quick());
        // Faults found: 1. Repaired: 1 too, against the embedded example,
        // whose `mix` never makes anything `mixed` (the faults left are
        // listed).
        assert_eq!(r.code, Some(1), "{extra:?}: {}", r.stderr);
        // Every fault once (1,200 of them) at about 150 bytes, and the
        // object whole a few times: well under 1 MB.
        assert!(
            r.stdout.len() < 1 << 20,
            "{extra:?}: {} bytes",
            r.stdout.len()
        );
        assert!(r.hwm < 200 << 20, "{extra:?}: peak {} bytes", r.hwm);
    }
    let r = run(
        &["check", "--tree", &path, "--format", "json"],
        None,
        &quick(),
    );
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    let faults = v["faults"].as_array().unwrap();
    let conservation = faults.iter().filter(|f| f["kind"] == "conservation");
    assert_eq!(conservation.count(), 2 * n);
    let carried = faults
        .iter()
        .filter(|f| f["kind"] == "conservation" && f.get("object").is_some())
        .count();
    assert_eq!(carried, 2, "the input and the output, once each");
    let first_vanish = faults
        .iter()
        .position(|f| f["message"].as_str().unwrap().contains("vanishes"))
        .unwrap();
    assert_eq!(faults[first_vanish + 1]["object_of"], json!(first_vanish));
    assert!(
        faults
            .iter()
            .all(|f| f["message"].as_str().unwrap().len() < 300)
    );
}

fn two_units(a: (&str, &[&str]), b: (&str, &[&str])) -> String {
    json!([
        {"input_nodes": [obj(a.0, a.1, vec![])], "motion_node": "mix", "output_nodes": [obj(b.0, b.1, vec![])]},
        {"input_nodes": [obj(b.0, b.1, vec![])], "motion_node": "mix", "output_nodes": [obj(a.0, a.1, vec![])]},
    ])
    .to_string()
}

/// Item 7: a two-unit cycle was repaired by dropping both units: exit 0,
/// "sound: yes", `[]` written (which `check` then refused). With states
/// the goal silently became the other object.
#[test]
fn a_repair_never_calls_an_empty_tree_or_another_goal_a_success() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("r.json").display().to_string();
    let cycle = write(t.path(), "cycle.json", &two_units(("a", &[]), ("b", &[])));
    let r = run(
        &["check", "--tree", &cycle, "--repair", "-o", &out],
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(1), "{}", String::from_utf8_lossy(&r.stdout));
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(!written.as_array().unwrap().is_empty(), "{written}");
    let back = run(&["check", "--tree", &out], None, &quick());
    assert_ne!(back.code, Some(2), "{}", back.stderr);

    let states = write(
        t.path(),
        "states.json",
        &two_units(("a", &["raw"]), ("a", &["mixed"])),
    );
    let r = run(
        &["check", "--tree", &states, "--repair", "-o", &out],
        None,
        &quick(),
    );
    let text = String::from_utf8_lossy(&r.stdout);
    assert_eq!(r.code, Some(1), "{text}");
    assert!(
        text.contains("goal changed: the tree as read makes a (raw) last"),
        "{text}"
    );
    let r = run(
        &[
            "check", "--tree", &states, "--repair", "-o", &out, "--format", "json",
        ],
        None,
        &quick(),
    );
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(v["goal_changed"], true);
}

/// Item 11 (repair): a chain written backwards. Each fix moved one unit
/// and checked the whole tree again (2,000 units: 7.75 s in a release
/// build); the units are now put in order in one fix.
#[test]
fn a_chain_written_backwards_is_reordered_in_one_fix() {
    let n = 2000;
    let t = tempfile::tempdir().unwrap();
    let units: Vec<_> = (0..n)
        .rev()
        .map(|i| {
            json!({
                "input_nodes": [obj("x", &[&format!("s{i}")], vec![])],
                "motion_node": "mix",
                "output_nodes": [obj("x", &[&format!("s{}", i + 1)], vec![])],
            })
        })
        .collect();
    let path = write(t.path(), "rev.json", &json!(units).to_string());
    let out = t.path().join("r.json").display().to_string();
    let r = run(
        &[
            "check", "--tree", &path, "--repair", "-o", &out, "--format", "json",
        ],
        None,
        &quick(),
    );
    assert!(!r.timed_out);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap_or_else(|_| {
        panic!("{}", r.stderr);
    });
    let fixes = v["fixes"].as_array().unwrap();
    assert_eq!(fixes.len(), 1, "{:?}", &fixes[..fixes.len().min(3)]);
    assert!(
        fixes[0]["fix"]
            .as_str()
            .unwrap()
            .starts_with(&format!("moved {n} units")),
        "{}",
        fixes[0]["fix"]
    );
    // The work is counted by the fixes above (one, not one per unit); a
    // wall-clock bound failed only on a loaded machine (22.9 s for 4 s of work).
    assert_eq!(v["repaired"]["units"], n);
}

fn data() -> String {
    std::env::var("FOON_DATA").unwrap_or_else(|_| "../shared/foon".into())
}

fn buy_line(r: &hostile_util::Run) -> String {
    String::from_utf8_lossy(&r.stdout)
        .lines()
        .find(|l| l.starts_with("# buy"))
        .unwrap_or_else(|| panic!("{}", r.stderr))
        .to_string()
}

/// Item 8: `*<TAB>0` (every object free) was searched at that price, so
/// every list was equally cheap and the one found had 4 objects where the
/// fewest is 2; one price for every object is now the fewest objects.
#[test]
fn a_uniform_default_price_keeps_the_fewest_objects() {
    let t = tempfile::tempdir().unwrap();
    let kitchen = write(t.path(), "empty.json", "[]");
    let free = write(t.path(), "free.txt", "*\t0\n");
    let d = data();
    let base = ["shop", "--data", &d, "--kitchen", &kitchen, "--goal", "ice"];
    let plain = run(&base, None, &quick());
    let mut args = base.to_vec();
    args.extend(["--prices", &free]);
    let priced = run(&args, None, &quick());
    assert!(
        buy_line(&plain).starts_with("# buy 2 objects"),
        "{}",
        buy_line(&plain)
    );
    assert_eq!(buy_line(&priced), buy_line(&plain));
    args.extend(["--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&run(&args, None, &quick()).stdout).unwrap();
    assert_eq!(v["price"], json!(0.0), "{v}");
}

/// Item 9: a price or a rate of 400 nines was quoted whole (the price) or
/// as `inf` (the rate); each is now quoted as written, cut to 80
/// characters, at its file and line.
#[test]
fn long_numbers_are_quoted_short_and_a_huge_rate_is_not_inf() {
    let t = tempfile::tempdir().unwrap();
    let nines = "9".repeat(400);
    let prices = write(t.path(), "p.txt", &format!("ice\t{nines}\n"));
    let motions = write(t.path(), "m.txt", &format!("mix\t{nines}\n"));
    let d = data();
    let r = run(
        &["shop", "--data", &d, "--goal", "ice", "--prices", &prices],
        None,
        &quick(),
    );
    r.expect(2, &format!("error: {prices}:1: price `9999"));
    assert!(r.stderr.len() < 300, "{}", r.stderr);
    let r = run(
        &[
            "search",
            "--data",
            &d,
            "--goal",
            "ice",
            "--motions",
            &motions,
        ],
        None,
        &quick(),
    );
    r.expect(2, &format!("error: {motions}:1: success rate 9999"));
    assert!(!r.stderr.contains("inf"), "{}", r.stderr);
    assert!(r.stderr.len() < 300, "{}", r.stderr);
}

/// Item 10: a recipe starting with a UTF-8 byte-order mark was refused
/// (`1:1: expected value`), and in `--recipes` it ended the whole run.
#[test]
fn a_recipe_with_a_byte_order_mark_is_read() {
    let t = tempfile::tempdir().unwrap();
    let recipe = r#"{"id": "r1", "type": "salad", "ingredients": [{"object": "tomato", "state": "chopped"}, {"object": "cucumber", "state": "sliced"}]}"#;
    let dir = t.path().join("recipes");
    std::fs::create_dir(&dir).unwrap();
    write(&dir, "a.json", recipe);
    let bom = write(&dir, "b.json", &format!("\u{feff}{recipe}"));
    let d = data();
    let one = run(&["approx", "--data", &d, "--recipe", &bom], None, &quick());
    assert_eq!(one.code, Some(0), "{}", one.stderr);
    let all = run(
        &[
            "approx",
            "--data",
            &d,
            "--recipes",
            &dir.display().to_string(),
            "--format",
            "json",
        ],
        None,
        &quick(),
    );
    assert_eq!(all.code, Some(0), "{}", all.stderr);
    let lines = String::from_utf8_lossy(&all.stdout).lines().count();
    assert_eq!(lines, 3, "two recipes and the summary");
}

/// Item 12: `approx --recipe … --html F` exited 0 and wrote nothing.
#[test]
fn html_without_a_recipe_directory_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let html = t.path().join("r.html").display().to_string();
    let d = data();
    let r = run(
        &[
            "approx",
            "--data",
            &d,
            "--ingredients",
            "salad: tomato, cucumber",
            "--html",
            &html,
        ],
        None,
        &quick(),
    );
    r.expect(2, "error: --html writes the report of --recipes DIR");
    assert!(!Path::new(&html).exists());
}

/// Item 11 (approx): each ingredient missing from the dish is spliced in
/// and the whole tree checked again, so a recipe of N FOON labels took
/// time growing as N squared (2,000: 52 s); past 64 ingredients a recipe
/// is now refused at once, naming the file.
#[test]
fn a_recipe_of_too_many_ingredients_is_refused_at_once() {
    let t = tempfile::tempdir().unwrap();
    let foon = std::fs::read_to_string(Path::new(&data()).join("FOON.txt")).unwrap();
    let mut labels: Vec<&str> = Vec::new();
    for l in foon.lines().filter_map(|l| l.strip_prefix("O\t")) {
        let label = l.split('\t').next().unwrap().trim();
        if !labels.contains(&label) {
            labels.push(label);
        }
    }
    assert!(labels.len() > 65);
    let recipe = json!({"id": "r", "type": "salad",
        "ingredients": labels[..65].iter().map(|l| json!({"object": l, "state": ""})).collect::<Vec<_>>()});
    let path = write(t.path(), "many.json", &recipe.to_string());
    let d = data();
    let r = run(&["approx", "--data", &d, "--recipe", &path], None, &quick());
    r.expect(
        2,
        &format!("error: {path}:1: the recipe lists 65 ingredients; at most 64"),
    );
    assert!(r.cpu.as_secs_f64() < 5.0, "{:?}", r.cpu);
}

/// Item 2: the answer's JSON was built whole (as a `serde_json::Value`,
/// then a string: about 8 bytes of memory a byte of JSON) and the picture
/// laid out with no look at the limit, so `--memory-limit` did not hold
/// (a 1M-unit chain: 4.97 GB for JSON, 3.3 GB for SVG, under a limit of
/// 1000 MiB). The JSON is now streamed a unit at a time, and a picture that
/// would not fit is refused before it is laid out.
#[test]
fn the_answer_of_a_long_chain_stays_within_the_memory_limit() {
    let n = 6_000;
    let t = tempfile::tempdir().unwrap();
    let mut chain = String::new();
    for i in 0..n {
        chain += &format!("O\tc{i}\nS\traw\nM\tmix\nO\tc{}\nS\traw\n//\n", i + 1);
    }
    let foon = write(t.path(), "chain.txt", &chain);
    let kitchen = write(
        t.path(),
        "k.json",
        r#"[{"label": "c0", "states": ["raw"]}]"#,
    );
    let goal = format!("c{n}");
    let args = |format: &'static str| -> Vec<String> {
        [
            "search",
            "--foon",
            &foon,
            "--kitchen",
            &kitchen,
            "--goal",
            &goal,
            "-a",
            "gbfs-inputs",
            "--memory-limit",
            "25",
            "--format",
            format,
        ]
        .map(String::from)
        .to_vec()
    };
    let json_args = args("json");
    let r = run(
        &json_args.iter().map(String::as_str).collect::<Vec<_>>(),
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(v["tree"].as_array().unwrap().len(), n);
    assert_eq!(v["steps"].as_array().unwrap().len(), n);
    assert!(r.hwm < 25 << 20, "peak {} MiB", r.hwm >> 20);
    let svg_args = args("svg");
    let r = run(
        &svg_args.iter().map(String::as_str).collect::<Vec<_>>(),
        None,
        &quick(),
    );
    assert!(r.hwm < 25 << 20, "peak {} MiB", r.hwm >> 20);
    refused_for_memory(&r, "drawing the tree");
    assert!(r.stdout.is_empty());
    let r = run(
        &[
            "draw",
            "--foon",
            &foon,
            "--max-units",
            "100000",
            "--memory-limit",
            "25",
        ],
        None,
        &quick(),
    );
    assert!(r.hwm < 25 << 20, "peak {} MiB", r.hwm >> 20);
    refused_for_memory(&r, "drawing the units");
}

/// Item 12: word vectors with line ends of CR alone were read as one line
/// (`found '0.2\rpepper'`); they get the message every other input gives.
#[test]
fn vectors_with_cr_line_ends_are_named_as_such() {
    let t = tempfile::tempdir().unwrap();
    let v = write(t.path(), "v.txt", "salt 0.1 0.2\rpepper 0.3 0.4\r");
    let d = data();
    let r = run(
        &[
            "approx",
            "--data",
            &d,
            "--ingredients",
            "salad: tomato",
            "--vectors",
            &v,
        ],
        None,
        &quick(),
    );
    r.expect(2, &format!("error: {v}:1: the line ends are CR alone"));
}

/// Item 12: `-o .` gave a message errors.md called unreachable; it is a
/// usage error that says what was expected.
#[test]
fn a_repair_written_to_a_directory_is_refused_with_what_was_expected() {
    let t = tempfile::tempdir().unwrap();
    let tree = write(
        t.path(),
        "cycle.json",
        &two_units(("a", &["raw"]), ("a", &["mixed"])),
    );
    let r = run(
        &["check", "--tree", &tree, "--repair", "-o", "."],
        None,
        &quick(),
    );
    r.expect(
        2,
        "error: .: not a file path: expected the name of a file to write",
    );
}

/// Item 12: `merge` and `consolidate` skipped a dangling link, a link
/// loop, a FIFO and a device link in a directory without a word.
#[test]
fn merge_and_consolidate_warn_about_entries_that_are_no_files() {
    let t = tempfile::tempdir().unwrap();
    let dir = t.path().join("m");
    std::fs::create_dir(&dir).unwrap();
    std::fs::write(
        dir.join("a.txt"),
        "O\tx\nS\traw\nM\tmix\nO\tx\nS\tmixed\n//\n",
    )
    .unwrap();
    std::os::unix::fs::symlink("nowhere", dir.join("b.txt")).unwrap();
    std::os::unix::fs::symlink("c.txt", dir.join("c.txt")).unwrap();
    std::os::unix::fs::symlink("/dev/null", dir.join("e.txt")).unwrap();
    let fifo = std::ffi::CString::new(dir.join("d.txt").display().to_string()).unwrap();
    // SAFETY: a plain call with a valid C string.
    assert_eq!(unsafe { libc::mkfifo(fifo.as_ptr(), 0o600) }, 0);
    let out = t.path().join("m.txt").display().to_string();
    let r = run(
        &["merge", &dir.display().to_string(), "-o", &out],
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    for (file, why) in [
        ("b.txt", "a dangling link"),
        ("c.txt", "a link loop"),
        ("d.txt", "a FIFO"),
        ("e.txt", "a device"),
    ] {
        let line = format!(
            "warning: {}: skipped: {why}, not a file",
            dir.join(file).display()
        );
        assert!(r.stderr.contains(&line), "{line}\n{}", r.stderr);
    }

    let sets = t.path().join("sets");
    std::fs::create_dir_all(sets.join("1")).unwrap();
    std::fs::write(
        sets.join("1").join("r.json"),
        two_units(("a", &["raw"]), ("a", &["mixed"])),
    )
    .unwrap();
    std::os::unix::fs::symlink("nowhere", sets.join("1").join("s.json")).unwrap();
    std::os::unix::fs::symlink("nowhere", sets.join("2")).unwrap();
    let d = data();
    let r = run(
        &["consolidate", &sets.display().to_string(), "--data", &d],
        None,
        &quick(),
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    for p in [sets.join("1").join("s.json"), sets.join("2")] {
        let line = format!(
            "warning: {}: skipped: a dangling link, not a file",
            p.display()
        );
        assert!(r.stderr.contains(&line), "{line}\n{}", r.stderr);
    }
}

/// Item 12: a price line for a label priced already, and a key twice in a
/// tree's JSON, passed silently (the later one won).
#[test]
fn a_thing_priced_twice_and_a_key_twice_are_errors_at_their_lines() {
    let t = tempfile::tempdir().unwrap();
    let prices = write(t.path(), "p.txt", "ice\t1\n*\t2\nice\t3\n");
    let d = data();
    let r = run(
        &["shop", "--data", &d, "--goal", "ice", "--prices", &prices],
        None,
        &quick(),
    );
    r.expect(
        2,
        &format!("error: {prices}:3: `ice` has a price already, on line 1"),
    );
    let tree = write(
        t.path(),
        "d.json",
        r#"[{"input_nodes": [{"label": "a", "states": ["raw"], "label": "b"}], "motion_node": "mix", "output_nodes": [{"label": "a", "states": ["mixed"]}]}]"#,
    );
    let r = run(&["check", "--tree", &tree], None, &quick());
    r.expect(2, &format!("error: {tree}:1:"));
    assert!(r.stderr.contains("duplicate field `label`"), "{}", r.stderr);
    // Behind a first defect the typed read stops at (an unknown key, a
    // number for a word), a key twice was read leniently, the last kept:
    // the unit's key, an object's key the form does not have, a key twice
    // in the second unit.
    let behind = [
        r#"[{"input_nodes": [{"label": "a", "colour": 1}], "motion_node": "mix",
"motion_node": "stir", "output_nodes": [{"label": "a", "states": ["mixed"]}]}]"#,
        r#"[{"input_nodes": [{"label": "a", "states": [3]}], "motion_node": "mix", "output_nodes": []},
{"input_nodes": [{"label": "a", "colour": 1,
"colour": 2}], "motion_node": "mix", "output_nodes": []}]"#,
        r#"[{"input_nodes": [{"label": "a", "states": [3]}], "motion_node": "mix", "output_nodes": []},
{"input_nodes": [{"label": "a"}], "motion_node": "mix", "output_nodes": [{"label": "b",
"label": "c"}]}]"#,
    ];
    for (i, (text, line)) in behind.into_iter().zip([2, 3, 3]).enumerate() {
        let tree = write(t.path(), &format!("behind{i}.json"), text);
        let r = run(&["check", "--tree", &tree], None, &quick());
        r.expect(2, &format!("error: {tree}:{line}:"));
        assert!(r.stderr.contains("given twice"), "{i}: {}", r.stderr);
    }
}

/// Item 9: `check --plan` quoted a 10 KB action name whole, and a prices
/// line of an object with a 5,000-character key echoed the key.
#[test]
fn plan_and_price_messages_quote_a_long_input_short() {
    let t = tempfile::tempdir().unwrap();
    let plan = write(
        t.path(),
        "p.plan",
        &format!("(fu-{})\n", "x".repeat(10_000)),
    );
    let prices = write(
        t.path(),
        "p.txt",
        &format!("{{\"label\": \"a\", \"{}\": 1}}\t1\n", "y".repeat(5000)),
    );
    let d = data();
    let r = run(
        &["check", "--data", &d, "--goal", "ice", "--plan", &plan],
        None,
        &quick(),
    );
    r.expect(2, &format!("error: {plan}:1: `fu-xxx"));
    assert!(r.stderr.len() < 300, "{} bytes", r.stderr.len());
    let r = run(
        &["shop", "--data", &d, "--goal", "ice", "--prices", &prices],
        None,
        &quick(),
    );
    r.expect(2, &format!("error: {prices}:1: unknown field `yyy"));
    assert!(r.stderr.len() < 300, "{} bytes", r.stderr.len());
}

/// Found in a hostile pass over the repair: each input neither the kitchen
/// has nor the FOON makes had a problem built (the FOON cloned) before the
/// FOON was asked whether it has the object; a unit of 300 such inputs took
/// 38 s to repair (debug build), of 200 16 s. The object is now
/// looked for first.
#[test]
fn inputs_the_foon_lacks_are_repaired_without_a_problem_each() {
    let t = tempfile::tempdir().unwrap();
    let inputs: Vec<_> = (0..200)
        .map(|j| obj(&format!("z{j}"), &["raw"], vec![]))
        .collect();
    let tree = json!([{"input_nodes": inputs, "motion_node": "mix", "output_nodes": [obj("bowl", &["mixed"], vec![])]}]);
    let path = write(t.path(), "wide.json", &tree.to_string());
    let out = t.path().join("r.json").display().to_string();
    let d = data();
    let kitchen = Path::new(&d).join("kitchen.json").display().to_string();
    let r = run(
        &[
            "check",
            "--tree",
            &path,
            "--data",
            &d,
            "--kitchen",
            &kitchen,
            "--repair",
            "-o",
            &out,
        ],
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(1), "{}", r.stderr);
    assert!(r.cpu.as_secs() < 10, "{:?}", r.cpu);
}

/// Item 1, the time: the advice for each fault looked the ingredient up in
/// every unit of the FOON, about 3.5 ms a fault on the shared data (10,000
/// ingredients: 36 s, release), and the check of a unit of thousands of
/// inputs scanned every output per input. 1,500 ingredients that vanish
/// and 1,500 that appear, checked, advised and repaired against the shared
/// data.
#[test]
fn a_check_of_thousands_of_ingredients_against_the_foon_is_quick() {
    let n = 1500;
    let t = tempfile::tempdir().unwrap();
    let tree = json!([{
        "input_nodes": [obj("bowl", &[], (0..n).map(|j| format!("i{j}")).collect())],
        "motion_node": "mix",
        "output_nodes": [obj("bowl", &["mixed"], (0..n).map(|j| format!("k{j}")).collect())],
    }]);
    let path = write(t.path(), "t.json", &tree.to_string());
    let out = t.path().join("r.json").display().to_string();
    let d = data();
    // The JSON and the text are made from the same check and advice.
    let runs: [&[&str]; 2] = [
        &["--format", "feedback"],
        &["--repair", "-o", &out, "--format", "feedback"],
    ];
    for extra in runs {
        let mut args = vec!["check", "--tree", &path, "--data", &d];
        args.extend_from_slice(extra);
        let r = run(&args, None, &quick());
        // Faults found: 1; repaired into a sound tree: 0.
        let want = if extra.contains(&"--repair") { 0 } else { 1 };
        assert_eq!(r.code, Some(want), "{extra:?}: {}", r.stderr);
        assert!(
            r.cpu < std::time::Duration::from_secs(6),
            "{extra:?}: {:?}",
            r.cpu
        );
    }
    // The repaired tree, a unit of 1,501 inputs, checked again.
    let r = run(&["check", "--tree", &out, "--data", &d], None, &quick());
    assert_eq!(r.code, Some(0), "sound once repaired: {}", r.stderr);
    assert!(r.cpu < std::time::Duration::from_secs(4), "{:?}", r.cpu);
}

/// The longest run of `x` in a line: every huge input below is made of
/// them, and nothing else the commands print holds more than a few.
fn longest_x_run(text: &str) -> usize {
    text.lines()
        .flat_map(|l| l.split(|c| c != 'x').map(str::len))
        .max()
        .unwrap_or(0)
}

/// Item 9, the rest: a motion name, a label, an ingredient of 500,000
/// characters (here 100,000) were quoted whole in fault and feedback lines, `approx`
/// echoed a long dish type, and usage errors quoted an argument whole
/// (`-a`, a file name too long to exist). Every line quotes at most about
/// 100 characters of an input.
#[test]
fn no_message_quotes_more_than_a_line_of_a_huge_name() {
    // 100,000 characters (the hostile pass used 500,000) keep the test
    // quick in a debug build; one argument may not pass 128 KiB anyway
    // (MAX_ARG_STRLEN).
    let huge = "x".repeat(100_000);
    let arg = huge.clone();
    let t = tempfile::tempdir().unwrap();
    let tree = json!([{
        "input_nodes": [obj(&huge, &[&huge], vec![huge.clone()]), obj("bowl", &[], vec![])],
        "motion_node": huge,
        "output_nodes": [obj("bowl", &["mixed"], vec![format!("{huge}y")])],
    }]);
    let path = write(t.path(), "t.json", &tree.to_string());
    let d = data();
    let check = |extra: &[&str]| {
        let mut args = vec!["check", "--tree", &path, "--data", &d];
        args.extend_from_slice(extra);
        run(&args, None, &quick())
    };
    for format in ["text", "feedback"] {
        let r = check(&["--format", format]);
        assert_eq!(r.code, Some(1), "{format}: {}", r.stderr);
        let text = String::from_utf8_lossy(&r.stdout);
        assert!(text.contains("xxxxxxxx"), "{format}: the name is quoted");
        assert!(
            longest_x_run(&text) <= 100,
            "{format}: {}",
            longest_x_run(&text)
        );
    }
    // The JSON carries the tree's objects as data; its messages and
    // instructions are lines like the others.
    let r = check(&["--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    let words: Vec<&str> = v["faults"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["message"].as_str().unwrap())
        .chain(
            v["feedback"]
                .as_array()
                .unwrap()
                .iter()
                .map(|f| f["instruction"].as_str().unwrap()),
        )
        .collect();
    assert!(words.len() >= 3, "{words:?}");
    for w in words {
        assert!(longest_x_run(w) <= 100, "{}", longest_x_run(w));
    }
    let out = t.path().join("r.json").display().to_string();
    let r = check(&["--repair", "-o", &out]);
    let all = format!("{}{}", String::from_utf8_lossy(&r.stdout), r.stderr);
    assert!(
        longest_x_run(&all) <= 100,
        "repair: {}",
        longest_x_run(&all)
    );
    // A dish type, a goal, an algorithm, a file name no file can have.
    let long_dir = t.path().join("x".repeat(300)).join("k.json");
    let long_dir = long_dir.display().to_string();
    let recipe = format!("{arg}: tomato (chopped), cucumber");
    let runs: Vec<Vec<&str>> = vec![
        vec!["approx", "--data", &d, "--ingredients", &recipe],
        vec!["search", "--data", &d, "--goal", &arg],
        vec!["search", "--data", &d, "--goal", "ice", "-a", &arg],
        vec![
            "search",
            "--data",
            &d,
            "--goal",
            "ice",
            "--kitchen",
            &long_dir,
        ],
        vec!["check", "--tree", &long_dir],
    ];
    for args in runs {
        let r = run(&args, None, &quick());
        assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
        let all = format!("{}{}", String::from_utf8_lossy(&r.stdout), r.stderr);
        assert!(all.contains("xxxxxxxx"), "{:?}: {all:.300}", &args[..1]);
        assert!(
            longest_x_run(&all) <= 100,
            "{:?}: {} ({:.300})",
            &args[..1],
            longest_x_run(&all),
            all
        );
    }
}

/// Item 2, the text and the behavior tree: `search --format text` and
/// `export bt` made their whole answer before
/// writing it, outside the memory limit (a chain of 1,500 units of
/// 2,000-character labels: 12 MB of text, 17 MB above what the search
/// held). The limit is set 8 MiB above the peak of the streamed JSON
/// answer of the same tree: the text is refused before it is made.
#[test]
fn the_text_answer_of_a_wide_chain_stays_within_the_memory_limit() {
    let n = 1500;
    let label = "c".repeat(2000);
    let t = tempfile::tempdir().unwrap();
    let mut chain = String::new();
    for i in 0..n {
        chain += &format!(
            "O\t{label}{i}\nS\traw\nM\tmix\nO\t{label}{}\nS\traw\n//\n",
            i + 1
        );
    }
    let foon = write(t.path(), "chain.txt", &chain);
    let kitchen = write(
        t.path(),
        "k.json",
        &format!(r#"[{{"label": "{label}0", "states": ["raw"]}}]"#),
    );
    let goal = format!(r#"{{"label": "{label}{n}", "states": ["raw"]}}"#);
    let search = |format: &str, limit: Option<&str>| {
        let mut args = vec![
            "search",
            "--foon",
            &foon,
            "--kitchen",
            &kitchen,
            "--goal-json",
            &goal,
            "-a",
            "gbfs-inputs",
            "--format",
            format,
        ];
        if let Some(l) = limit {
            args.extend(["--memory-limit", l]);
        }
        run(&args, None, &quick())
    };
    let streamed = search("json", None);
    assert_eq!(streamed.code, Some(0), "{}", streamed.stderr);
    let limit = (streamed.hwm >> 20) + 8;
    for format in ["text", "foon"] {
        let r = search(format, Some(&limit.to_string()));
        assert!(
            r.hwm < limit << 20,
            "{format}: peak {} MiB, limit {limit}",
            r.hwm >> 20
        );
        done_or_refused_for_memory(&r, "writing the tree as text");
    }
    // The behavior tree's XML is made whole too.
    let mib = limit.to_string();
    let r = run(
        &[
            "export",
            "bt",
            "--foon",
            &foon,
            "--kitchen",
            &kitchen,
            "--goal-json",
            &goal,
            "-a",
            "gbfs-inputs",
            "--memory-limit",
            &mib,
        ],
        None,
        &quick(),
    );
    assert!(r.hwm < limit << 20, "export bt: peak {} MiB", r.hwm >> 20);
    done_or_refused_for_memory(&r, "writing the behavior tree");
}

/// Item 4, the command's half: `experiment --goals` with a goal label of
/// 2,000,000 characters spent 18.8 s in the closest-label suggestion and
/// ignored Ctrl-C meanwhile. Interrupted half a second in, it ends within
/// seconds (130, or 0 when it was already done).
#[test]
fn an_experiment_on_a_huge_goal_label_stops_at_ctrl_c() {
    let t = tempfile::tempdir().unwrap();
    let goals = write(
        t.path(),
        "g.json",
        &format!(r#"[{{"label": "{}"}}]"#, "salad".repeat(400_000)),
    );
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["experiment", "--data", &data(), "--goals", &goals])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(500));
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let signalled = std::time::Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if signalled.elapsed() > std::time::Duration::from_secs(10) {
            let _ = child.kill();
            panic!("still running 10 s after Ctrl-C");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    // Under 1 s on an idle machine; 3.7 s was seen beside other builds on
    // the 2 cores, so the bound is loose (the defect was 18.8 s).
    assert!(
        signalled.elapsed() < std::time::Duration::from_secs(8),
        "{:?}",
        signalled.elapsed()
    );
    assert!(matches!(status.code(), Some(0 | 1 | 130)), "{status:?}");
}

/// A generated FOON with a chain of `n` units appended whose objects hold
/// ten 1,000-character ingredients each: the chain's FOON text is about
/// 20 KB a unit and its tree's text as long, while the FOON held in memory
/// keeps those ingredients once. Its goal and first object join the
/// generated goals and kitchen.
fn generated_with_a_wide_chain(dir: &Path, n: usize) -> String {
    let data = dir.join("g");
    let d = data.display().to_string();
    run(&["generate", "--units", "300", "--out", &d], None, &quick()).expect(0, "");
    let ingredients: Vec<String> = (0..10)
        .map(|j| format!("{}{j}", "x".repeat(1000)))
        .collect();
    let list = ingredients.join(",");
    let mut chain = String::new();
    for i in 0..n {
        chain += &format!(
            "O\tw{i}\nS\tcontains\t{{{list}}}\nM\tmix\nO\tw{}\nS\tcontains\t{{{list}}}\n//\n",
            i + 1
        );
    }
    let motions = data.join("motion.txt");
    let mut text = std::fs::read_to_string(&motions).unwrap();
    text += "mix\t0.9\n";
    std::fs::write(&motions, text).unwrap();
    let foon = data.join("FOON.txt");
    let mut text = std::fs::read_to_string(&foon).unwrap();
    text += &chain;
    std::fs::write(&foon, text).unwrap();
    for (file, label) in [
        ("kitchen.json", "w0".to_string()),
        ("goal_nodes.json", format!("w{n}")),
    ] {
        let path = data.join(file);
        let mut list: Vec<serde_json::Value> =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        list.push(
            json!({"label": label, "states": [], "ingredients": ingredients, "container": null}),
        );
        std::fs::write(&path, serde_json::to_string(&list).unwrap()).unwrap();
    }
    d
}

/// The lowest limit in MiB at which `experiment` on `data` loads (twice the
/// FOON's text, and its peak while reading under the reading's share of the
/// limit), with 2 MiB to spare: what the answer writes comes on top.
fn limit_to_load(data: &str) -> u64 {
    let text = std::fs::metadata(Path::new(data).join("FOON.txt"))
        .unwrap()
        .len()
        >> 20;
    let r = run(
        &[
            "experiment",
            "--data",
            data,
            "-a",
            "gbfs-inputs",
            "--format",
            "json",
        ],
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    (2 * text + 2).max((r.hwm >> 20) * 5 / 4 + 2)
}

/// The last item of "output within the limit": `experiment --out` made
/// each tree's text whole outside the memory limit (600 units of the wide
/// chain: 12 MB of text, 31 MiB peak against 16 MiB without `--out`). Under
/// a limit at which the experiment loads and runs, the files are refused
/// before they are made.
#[test]
fn experiment_out_stays_within_the_memory_limit() {
    let t = tempfile::tempdir().unwrap();
    let data = generated_with_a_wide_chain(t.path(), 600);
    let limit = limit_to_load(&data);
    let mib = limit.to_string();
    let base = [
        "experiment",
        "--data",
        &data,
        "-a",
        "gbfs-inputs",
        "--format",
        "json",
        "--memory-limit",
        &mib,
    ];
    let r = run(&base, None, &quick());
    assert_eq!(r.code, Some(0), "limit {limit}: {}", r.stderr);
    let out = t.path().join("out").display().to_string();
    let r = run(&[&base[..], &["--out", &out]].concat(), None, &quick());
    assert!(
        r.hwm < limit << 20,
        "--out: peak {} MiB, limit {limit}",
        r.hwm >> 20
    );
    done_or_refused_for_memory(&r, "writing the trees as text (--out)");
}

/// The same for the pictures of `experiment --report` and `--svg`: each was
/// laid out with no look at the limit (the wide chain's picture: 12 MB of
/// SVG, about 60 MiB above what the search held), and the page made whole.
#[test]
fn experiment_report_stays_within_the_memory_limit() {
    let t = tempfile::tempdir().unwrap();
    let data = generated_with_a_wide_chain(t.path(), 600);
    let limit = limit_to_load(&data);
    let mib = limit.to_string();
    for flag in ["--report", "--svg"] {
        let dir = t.path().join(&flag[2..]).display().to_string();
        let r = run(
            &[
                "experiment",
                "--data",
                &data,
                "-a",
                "gbfs-inputs",
                "--memory-limit",
                &mib,
                flag,
                &dir,
            ],
            None,
            &quick(),
        );
        assert!(
            r.hwm < limit << 20,
            "{flag}: peak {} MiB, limit {limit}",
            r.hwm >> 20
        );
        done_or_refused_for_memory(&r, "drawing the trees");
    }
}

/// A chain of `n` units `c{i} (done) -> mix -> c{i+1} (done)`, `c0` in the
/// kitchen and `c{n}` the goal.
fn chain(dir: &Path, n: usize) -> String {
    let data = dir.join(format!("chain{n}"));
    std::fs::create_dir_all(&data).unwrap();
    let mut foon = String::new();
    for i in 0..n {
        foon += &format!("//\nO\tc{i}\nS\tdone\nM\tmix\nO\tc{}\nS\tdone\n", i + 1);
    }
    write(&data, "FOON.txt", &foon);
    write(&data, "motion.txt", "mix\t0.9\n");
    write(&data, "utensils.txt", "");
    let one = |l: String| serde_json::to_string(&json!([obj(&l, &["done"], vec![])])).unwrap();
    write(&data, "kitchen.json", &one("c0".into()));
    write(&data, "goal_nodes.json", &one(format!("c{n}")));
    data.display().to_string()
}

/// Issue 27, hostile pass: a 65,536-character agent name panicked in the
/// table's padding ("Formatting argument out of range"); a name is at most
/// 64 characters, and the message quotes at most 80 of it.
#[test]
fn an_agent_name_past_64_characters_is_a_usage_error() {
    let d = std::env::var("FOON_DATA").unwrap_or_else(|_| "/work/shared/foon".into());
    let long = "g".repeat(65_536);
    let r = run(
        &["schedule", "--data", &d, "--goal", "ice", "--agents", &long],
        None,
        &quick(),
    );
    r.expect(2, "error: --agents");
    assert!(r.stderr.contains("at most 64"), "{}", r.stderr);
    assert!(r.stderr.len() < 300, "{}", r.stderr.len());
    let ok = "g".repeat(64);
    run(
        &["schedule", "--data", &d, "--goal", "ice", "--agents", &ok],
        None,
        &quick(),
    )
    .expect(0, "");
}

/// Issue 27, hostile pass: a chain of 10,000 units overflowed the stack
/// (the walk over trees and the schedule's search go a call deeper per
/// unit) after 30-50 s; a tree past 1,000 units is refused at once, with
/// the bound named, whether the tree is searched for or given.
#[test]
fn a_schedule_of_more_than_1000_units_is_refused_quickly() {
    let t = tempfile::tempdir().unwrap();
    let d = chain(t.path(), 1001);
    for extra in [&[][..], &["--algorithm", "gbfs-inputs"][..]] {
        let mut args = vec![
            "schedule", "--data", &d, "--goal", "c1001", "--agents", "a,b",
        ];
        args.extend_from_slice(extra);
        let r = run(&args, None, &quick());
        r.expect(2, "error: the tree to schedule has more than 1000 units");
        assert!(r.cpu < std::time::Duration::from_secs(5), "{:?}", r.cpu);
    }
}

/// Issue 27, hostile pass: schedule ignored `--memory-limit`; its estimate
/// is now checked before the search.
#[test]
fn a_schedule_is_refused_under_a_memory_limit_too_low() {
    let t = tempfile::tempdir().unwrap();
    let d = chain(t.path(), 1000);
    let r = run(
        &[
            "schedule",
            "--data",
            &d,
            "--goal",
            "c1000",
            "--agents",
            "a,b",
            "--memory-limit",
            "15",
        ],
        None,
        &quick(),
    );
    r.expect(2, "error: ");
    assert!(r.stderr.contains("a schedule needs about"), "{}", r.stderr);
}

/// An object of 50,000 state lines in a FOON-text tree, checked against the
/// shared data: a scan of the states read so far per state (the draft that
/// matches the tree to the FOON) was quadratic and took tens of seconds.
#[test]
fn a_check_of_an_object_of_thousands_of_states_is_quick() {
    let n = 50_000;
    let t = tempfile::tempdir().unwrap();
    let mut text = String::from("//\nO\tbowl\n");
    for i in 0..n {
        text.push_str(&format!("S\ts{i}\n"));
    }
    text.push_str("M\tmix\nO\tbowl\nS\tmixed\n//\n");
    let path = write(t.path(), "states.txt", &text);
    let d = data();
    let r = run(&["check", "--tree", &path, "--data", &d], None, &quick());
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(r.cpu < std::time::Duration::from_secs(6), "{:?}", r.cpu);
}

/// 400 units, each of ten ingredients that vanish and ten that appear (8,799
/// faults): each fix of a repair is followed by a check of the whole tree,
/// so `--repair` took the faults times the fixes (over 42 s in release). Past `MAX_REPAIR_FAULTS` it is refused at once, naming the
/// bound; the check alone still reports every fault.
#[test]
fn a_repair_of_thousands_of_faults_is_refused_at_once() {
    let (k_units, w) = (400, 10);
    let units: Vec<serde_json::Value> = (0..k_units)
        .map(|k| {
            json!({
                "input_nodes": [obj("bowl", &[&format!("s_{k}")], (0..w).map(|j| format!("i_{k}_{j}")).collect())],
                "motion_node": "mix",
                "output_nodes": [obj("bowl", &[&format!("s_{}", k + 1)], (0..w).map(|j| format!("o_{k}_{j}")).collect())],
            })
        })
        .collect();
    let t = tempfile::tempdir().unwrap();
    let path = write(
        t.path(),
        "t.json",
        &serde_json::Value::from(units).to_string(),
    );
    let out = t.path().join("r.json");
    let outs = out.display().to_string();
    let d = data();
    let r = run(
        &[
            "check", "--tree", &path, "--data", &d, "--repair", "-o", &outs,
        ],
        None,
        &quick(),
    );
    assert_eq!(r.code, Some(2), "{}", r.stderr);
    assert!(r.stderr.contains("more than the 8000"), "{}", r.stderr);
    assert!(
        !out.exists(),
        "nothing is written when the repair is refused"
    );
    assert!(r.cpu < std::time::Duration::from_secs(6), "{:?}", r.cpu);
    let r = run(&["check", "--tree", &path, "--data", &d], None, &quick());
    assert_eq!(r.code, Some(1), "{}", r.stderr);
}

/// Refused with status 2 before `step` was made, for the memory limit.
fn refused_for_memory(r: &hostile_util::Run, step: &str) {
    r.expect(2, "error: ");
    assert!(
        r.stderr.contains(&format!("{step} needs about")),
        "{}",
        r.stderr
    );
}

/// Done, or refused as [`refused_for_memory`] says.
fn done_or_refused_for_memory(r: &hostile_util::Run, step: &str) {
    if r.code != Some(0) {
        refused_for_memory(r, step);
    }
}
