//! `foon check --tree`: trees written elsewhere, checked through the real
//! binary; on the shared generated trees with FOON_DATA.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn generated() -> PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

const SOUND: &str = r#"[
 {"input_nodes": [{"label": "lemon", "states": ["whole"]}, {"label": "knife"}],
  "motion_node": "cut in half",
  "output_nodes": [{"label": "lemon", "states": ["halved"]}]}
]"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn a_sound_tree_exits_0_and_faults_exit_1() {
    let t = tempfile::tempdir().unwrap();
    let ok = write(t.path(), "ok.json", SOUND);
    let o = foon(&["check", "--tree", &ok]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("sound: yes"), "{}", stdout(&o));
    let bad = write(
        t.path(),
        "bad.json",
        &SOUND.replace(
            r#"["halved"]}]"#,
            r#"["halved"], "ingredients": ["salt"]}]"#,
        ),
    );
    let o = foon(&["check", "--tree", &bad, "--format", "json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["sound"], false);
    let faults = v["faults"].as_array().unwrap();
    assert!(
        faults
            .iter()
            .any(|f| f["kind"] == "conservation" && f["unit"] == 0),
        "{faults:?}"
    );
    assert_eq!(v["at_hand"].as_array().unwrap().len(), 2);
}

/// A goal asked for that no object of the tree is: a fault (the tree does
/// not make it), not "goal: none … executable: yes" with status 0. A tree
/// of no unit is not a tree (status 2), and standard input cannot be both
/// the FOON and the tree.
#[test]
fn a_goal_the_tree_lacks_is_a_fault_and_an_empty_tree_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let ok = write(t.path(), "ok.json", SOUND);
    let o = foon(&["check", "--tree", &ok, "--goal", "greek salad"]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
    assert!(stdout(&o).contains("goal: greek salad"), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("no unit makes the goal greek salad"),
        "{}",
        stdout(&o)
    );
    let o = foon(&["check", "--tree", &ok, "--goal", "lemon"]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    for (name, text) in [("empty.txt", ""), ("empty.json", "[]")] {
        let empty = write(t.path(), name, text);
        let o = foon(&["check", "--tree", &empty]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.starts_with(&format!(
                "error: {empty}:1: expected a task tree of at least one unit"
            )),
            "{err}"
        );
    }
    let o = foon(&["check", "--foon", "-", "--tree", "-"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&o.stderr),
        "error: standard input (-) can be read once, but stands here for the FOON and the tree\n"
    );
}

/// A list given on standard input is the same list as from its file: the
/// checker read the kitchen, motions and utensils a second time after the
/// dataset had, and from standard input the second read was empty (the
/// kitchen failed to parse; the utensils and motions were silently none).
#[test]
fn lists_on_standard_input_check_as_their_files_do() {
    use std::io::Write;
    let t = tempfile::tempdir().unwrap();
    let tree = write(t.path(), "t.json", SOUND);
    let example = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen");
    for (flag, file) in [
        ("--kitchen", "kitchen.json"),
        ("--motions", "motion.txt"),
        ("--utensils", "utensils.txt"),
    ] {
        let path = format!("{example}/{file}");
        let from_file = foon(&["check", "--tree", &tree, flag, &path]);
        let mut child = Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(["check", "--tree", &tree, flag, "-"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let text = std::fs::read(&path).unwrap();
        child.stdin.take().unwrap().write_all(&text).unwrap();
        let from_stdin = child.wait_with_output().unwrap();
        assert_eq!(
            from_stdin.status.code(),
            from_file.status.code(),
            "{flag}: {}",
            String::from_utf8_lossy(&from_stdin.stderr)
        );
        assert_eq!(stdout(&from_stdin), stdout(&from_file), "{flag}");
    }
}

#[test]
fn an_unreadable_tree_exits_2_naming_file_and_line() {
    let t = tempfile::tempdir().unwrap();
    let bad = write(t.path(), "bad.json", "[\n{\"input_nodes\": [}\n]");
    let o = foon(&["check", "--tree", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.starts_with(&format!("error: {bad}:2:")), "{err}");
    let o = foon(&["check", "--tree", &bad, "--plan", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let o = foon(&["check"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn foon_text_trees_are_read_too() {
    let t = tempfile::tempdir().unwrap();
    let txt = write(
        t.path(),
        "t.txt",
        "//\nO\tlemon\nS\twhole\nO\tknife\nM\tcut in half\nO\tlemon\nS\thalved\n//\n",
    );
    let o = foon(&["check", "--tree", &txt, "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["form"], "plain");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_vinegar_is_a_conservation_fault_at_the_last_unit() {
    let data = common::shared_data().display().to_string();
    let tree = generated().join("1/00cd17969f.json").display().to_string();
    let o = foon(&["check", "--data", &data, "--tree", &tree]);
    assert_eq!(o.status.code(), Some(1));
    let text = stdout(&o);
    let line = text
        .lines()
        .find(|l| l.contains("vinegar appears") && l.contains("unit 9/9"))
        .unwrap_or_else(|| panic!("no vinegar fault at unit 9/9:\n{text}"));
    assert!(line.contains("conservation"), "{line}");
    let o = foon(&[
        "check", "--data", &data, "--tree", &tree, "--format", "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let faults = v["faults"].as_array().unwrap();
    assert!(
        faults
            .iter()
            .all(|f| f["unit"].is_u64() && f["kind"].is_string())
    );
    assert!(faults.iter().any(|f| f["unit"] == 8
        && f["kind"] == "conservation"
        && f["message"].as_str().unwrap().contains("vinegar")));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_generated_candidate_is_checked() {
    let data = common::shared_data().display().to_string();
    let mut n = 0;
    for set in 1..=5 {
        for e in std::fs::read_dir(generated().join(set.to_string())).unwrap() {
            let p = e.unwrap().path().display().to_string();
            let o = foon(&["check", "--data", &data, "--tree", &p, "--format", "json"]);
            assert!(matches!(o.status.code(), Some(0 | 1)), "{p}: {:?}", o);
            let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            assert_eq!(v["tree"], p.as_str());
            n += 1;
        }
    }
    assert_eq!(n, 30);
}

/// Runs `args` in a fresh directory holding `files`; checks status 2 and
/// that stderr is exactly `stderr` (docs/errors.md).
fn refused(files: &[(&str, &str)], dirs: &[&str], args: &[&str], stderr: &str) {
    let t = tempfile::tempdir().unwrap();
    for (name, text) in files {
        std::fs::write(t.path().join(name), text).unwrap();
    }
    for d in dirs {
        std::fs::create_dir_all(t.path().join(d)).unwrap();
    }
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .current_dir(t.path())
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&o.stderr), stderr, "{args:?}");
    assert_eq!(o.status.code(), Some(2), "{args:?}");
}

#[test]
fn tree_errors() {
    refused(
        &[("t.json", "[\n{\"input_nodes\": [}\n]")],
        &[],
        &["check", "--tree", "t.json"],
        "error: t.json:2:18: expected value\n",
    );
    refused(
        &[("u.json", "[1]")],
        &[],
        &["check", "--tree", "u.json"],
        "error: u.json:1:2: invalid type: integer `1`, expected a map; expected a list of units {\"input_nodes\": [objects], \"motion_node\": \"motion\", \"output_nodes\": [objects]}\n",
    );
    refused(
        &[("j.json", "{\"a\": 1}")],
        &[],
        &["check", "--tree", "j.json"],
        "error: j.json:1:4: unknown field `a`, expected one of `format`, `version`, `units`; expected a JSON FOON (docs/json-schema.md)\n",
    );
    refused(
        &[("p.txt", "x")],
        &[],
        &["check", "--plan", "p.txt"],
        "error: check --plan needs --goal or --goal-json\n",
    );
    refused(
        &[("t.json", SOUND), ("c.json", "{\"chop\": -1}")],
        &[],
        &["consolidate", "t.json", "--costs", "c.json"],
        "error: c.json:1: the cost of `chop` is -1, not a number from 0 to 1e9\n",
    );
    refused(
        &[],
        &["d/1"],
        &["consolidate", "d"],
        "error: d: no candidate trees: expected folders (1/, 2/, ...) of .json or .txt trees named by recipe\n",
    );
}

#[test]
fn a_badly_shaped_tree_is_read_and_its_defects_are_faults_of_form() {
    let t = tempfile::tempdir().unwrap();
    let bad = write(
        t.path(),
        "b.json",
        &SOUND.replace(
            r#"{"label": "knife"}"#,
            r#"{"label": "knife", "sharp": true}"#,
        ),
    );
    let o = foon(&["check", "--tree", &bad, "--format", "json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let f = &v["faults"][0];
    assert_eq!(f["kind"], "form");
    assert!(f["message"].as_str().unwrap().contains("\"sharp\""), "{f}");
    // Repaired: written without the key, and sound.
    let fixed = t.path().join("fixed.json");
    let o = foon(&[
        "check",
        "--tree",
        &bad,
        "--repair",
        "-o",
        fixed.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("written without it"), "{}", stdout(&o));
    let back = std::fs::read_to_string(&fixed).unwrap();
    assert!(
        !back.contains("sharp") && back.contains("cut in half"),
        "{back}"
    );
}

#[test]
fn consolidate_reports_per_recipe_as_text_json_lines_and_html() {
    let t = tempfile::tempdir().unwrap();
    let unit = |m: &str, from: &str, to: &str| {
        format!(
            r#"{{"input_nodes": [{{"label": "lemon", "states": ["{from}"]}}, {{"label": "knife"}}],
              "motion_node": "{m}", "output_nodes": [{{"label": "lemon", "states": ["{to}"]}}]}}"#
        )
    };
    let tree = |a: String, b: String| format!("[{a},\n{b}]");
    // Each candidate has one cheap step; together they are cheapest.
    let a = write(
        t.path(),
        "a.json",
        &tree(
            unit("cut", "whole", "halved"),
            unit("squeeze", "halved", "juiced"),
        ),
    );
    let b = write(
        t.path(),
        "b.json",
        &tree(
            unit("slice", "whole", "halved"),
            unit("press", "halved", "juiced"),
        ),
    );
    let costs = write(
        t.path(),
        "c.json",
        r#"{"cut": 0.5, "squeeze": 0.125, "slice": 0.25, "press": 0.5}"#,
    );
    let report = t.path().join("report");
    let o = foon(&[
        "consolidate",
        &a,
        &b,
        "--costs",
        &costs,
        "--format",
        "json",
        "--report",
        report.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    let r = &lines[0];
    assert_eq!(r["recipe"], "a");
    assert_eq!(r["candidates"][0]["executable"], true);
    assert_eq!(r["candidates"][0]["cost"], 0.625);
    assert_eq!(r["candidates"][1]["cost"], 0.75);
    assert_eq!(r["consolidated"]["executable"], true);
    assert_eq!(r["consolidated"]["cost"], 0.375);
    assert_eq!(r["consolidated"]["from"], serde_json::json!([1, 0]));
    assert_eq!(lines[1]["totals"]["improved"], 1);
    let page = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(page.contains("data-recipe=\"a\""), "{page}");
    let pics: Vec<_> = std::fs::read_dir(report.join("trees")).unwrap().collect();
    assert_eq!(pics.len(), 1);
    let text = foon(&["consolidate", &a, &b, "--costs", &costs]);
    assert!(
        stdout(&text).contains("improved 1 of them"),
        "{}",
        stdout(&text)
    );
}

/// The example's kitchen, given explicitly.
fn example_kitchen() -> String {
    format!(
        "{}/examples/kitchen/kitchen.json",
        env!("CARGO_MANIFEST_DIR")
    )
}

const POUR_TEXT: &str = "//\nO\tbowl\nS\tempty\nO\ttomato\nS\tchopped\nS\tin\t[cutting board]\nM\tpour\nO\tbowl\nS\tcontains\t{tomato}\nO\ttomato\nS\tchopped\nS\tin\t[bowl]\n//\n";

#[test]
fn with_a_kitchen_a_missing_input_gets_the_foons_sub_tree() {
    let t = tempfile::tempdir().unwrap();
    let tree = write(t.path(), "t.txt", POUR_TEXT);
    let kitchen = example_kitchen();
    let o = foon(&["check", "--tree", &tree, "--kitchen", &kitchen]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stdout(&o).contains("neither the kitchen has nor an earlier unit makes"));
    let fixed = t.path().join("fixed.txt");
    let f = fixed.to_str().unwrap();
    let o = foon(&[
        "check",
        "--tree",
        &tree,
        "--kitchen",
        &kitchen,
        "--repair",
        "-o",
        f,
        "--format",
        "json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        v["fixes"][0]["fix"]
            .as_str()
            .unwrap()
            .contains("optimal sub-tree"),
        "{v}"
    );
    assert_eq!(v["repaired"]["units"], 2);
    assert_eq!(v["repaired"]["executable"], true);
    // Written back as FOON text in its dialect, and sound when read again.
    let back = std::fs::read_to_string(&fixed).unwrap();
    assert!(back.starts_with("//\nO\ttomato\nS\twhole\n"), "{back}");
    let o = foon(&["check", "--tree", f, "--kitchen", &kitchen]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
}

/// `check --tree T --repair -o F --format json` on the example data: the
/// answer, and the repaired tree as written.
fn repaired(dir: &Path, text: &str) -> serde_json::Value {
    repaired_with(dir, text, &[])
}

/// [`repaired`], with more arguments.
fn repaired_with(dir: &Path, text: &str, more: &[&str]) -> serde_json::Value {
    let tree = write(dir, "t.json", text);
    let fixed = dir.join("fixed.json");
    let f = fixed.to_str().unwrap();
    let mut args = vec![
        "check", "--tree", &tree, "--repair", "-o", f, "--format", "json",
    ];
    args.extend(more);
    let o = foon(&args);
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_str(&stdout(&o)).unwrap()
}

fn fixes(v: &serde_json::Value) -> Vec<String> {
    v["fixes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["fix"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn an_order_cycle_is_broken_at_the_unit_that_closes_it() {
    // Unit 1 takes the board holding the avocado, which only unit 2 makes,
    // from the avocado unit 1 slits: no order runs both.
    let t = tempfile::tempdir().unwrap();
    // The motions known, as the lab's cost list makes them (the example
    // FOON has none of them, and a motion it cannot place stays flagged).
    let costs = write(t.path(), "c.txt", "cut\t1\npick-and-place\t1\nblend\t1\n");
    let v = repaired_with(
        t.path(),
        r#"[
 {"input_nodes": [{"label": "cuttingboard", "ingredients": ["avocado"]}, {"label": "avocado", "states": ["ripe"], "container": "cuttingboard"}, {"label": "knife"}],
  "motion_node": "cut", "output_nodes": [{"label": "avocado", "states": ["slit"], "container": "cuttingboard"}]},
 {"input_nodes": [{"label": "avocado", "states": ["slit"], "container": "cuttingboard"}, {"label": "cuttingboard"}],
  "motion_node": "pick-and-place", "output_nodes": [{"label": "cuttingboard", "ingredients": ["avocado"]}, {"label": "avocado", "states": ["slit"], "container": "cuttingboard"}]},
 {"input_nodes": [{"label": "blender", "states": ["empty"]}, {"label": "avocado", "states": ["slit"], "container": "cuttingboard"}],
  "motion_node": "pick-and-place", "output_nodes": [{"label": "blender", "ingredients": ["avocado"]}, {"label": "avocado", "states": ["slit"], "container": "blender"}]}
]"#,
        &["--costs", &costs],
    );
    assert_eq!(v["executable"], false, "{v}");
    assert!(fixes(&v).iter().any(|f| f.contains("order cycle")), "{v}");
    assert_eq!(v["repaired"]["executable"], true, "{v}");
}

#[test]
fn a_container_whose_contents_no_output_holds_is_kept_with_them() {
    let t = tempfile::tempdir().unwrap();
    // The motions known, as the lab's cost list makes them (the example
    // FOON has none of them, and a motion it cannot place stays flagged).
    let costs = write(t.path(), "c.txt", "cut\t1\npick-and-place\t1\nblend\t1\n");
    let v = repaired_with(
        t.path(),
        r#"[
 {"input_nodes": [{"label": "blender", "ingredients": ["spinach"]}, {"label": "apple", "states": ["whole"], "container": "bowl"}, {"label": "knife"}],
  "motion_node": "cut", "output_nodes": [{"label": "apple", "states": ["sliced"], "container": "blender"}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["spinach", "apple"]}, {"label": "apple", "states": ["sliced"], "container": "blender"}],
  "motion_node": "blend", "output_nodes": [{"label": "mixture", "ingredients": ["spinach", "apple"], "container": "blender"}]}
]"#,
        &["--costs", &costs],
    );
    assert_eq!(v["executable"], false, "{v}");
    assert!(
        fixes(&v)
            .iter()
            .any(|f| f.starts_with("added the output blender (contains {spinach, apple})")),
        "{v}"
    );
    assert_eq!(v["repaired"]["executable"], true, "{v}");
}

#[test]
fn an_unknown_motion_is_written_as_a_motion_the_foon_uses() {
    let t = tempfile::tempdir().unwrap();
    let v = repaired(
        t.path(),
        r#"[
 {"input_nodes": [{"label": "bowl", "ingredients": ["beet"]}, {"label": "dressing", "states": ["liquid"]}],
  "motion_node": "drop", "output_nodes": [{"label": "bowl", "ingredients": ["beet", "dressing"]}]}
]"#,
    );
    assert_eq!(v["executable"], false, "{v}");
    let f = fixes(&v);
    assert!(
        f.iter()
            .any(|f| f.starts_with("wrote the motion `drop` as `")),
        "{v}"
    );
    assert_eq!(v["repaired"]["executable"], true, "{v}");
}
