//! The `foon` command end to end: the embedded example, JSON contracts, and
//! bad input (file:line message, exit status 2, no panic).

mod common;

use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn experiment_runs_on_the_embedded_example() {
    let o = foon(&["experiment"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for goal in ["tomato salad", "lemonade", "pancake"] {
        assert!(out.contains(goal), "{out}");
    }
    assert!(
        out.contains("cannot be made"),
        "the pancake cannot be made: {out}"
    );
    let paper = stdout(&foon(&["experiment", "--paper"]));
    let pancake = paper.lines().find(|l| l.starts_with("pancake")).unwrap();
    assert!(
        pancake.contains(" no "),
        "the paper's trees for it are broken (no: NOT EXECUTABLE): {paper}"
    );
}

#[test]
fn experiment_json_lines_have_the_contract_keys() {
    let o = foon(&["experiment", "--json"]);
    assert!(o.status.success());
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3 * 5);
    for l in &lines {
        for key in ["goal", "algorithm", "units", "executable", "reachable"] {
            assert!(l.get(key).is_some(), "{key} missing in {l}");
        }
    }
    let pancake: Vec<_> = lines.iter().filter(|l| l["goal"] == "pancake").collect();
    assert!(
        pancake
            .iter()
            .all(|l| l["executable"] == false && l["reachable"] == false)
    );
    assert!(
        pancake
            .iter()
            .all(|l| l["why"].as_str().unwrap().contains("milk"))
    );
}

#[test]
fn search_json_adds_the_tree_in_execution_order() {
    let o = foon(&["search", "--goal", "lemonade", "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["units"], 4);
    assert_eq!(v["executable"], true);
    let tree = v["tree"].as_array().unwrap();
    assert_eq!(tree.len(), 4);
    assert_eq!(tree[0]["motion"], "cut in half");
    assert_eq!(tree[3]["outputs"][0]["label"], "lemonade");
    assert_eq!(tree[0]["inputs"][0]["states"][0], "whole");
}

#[test]
fn search_text_is_foon_text_that_reads_back() {
    let o = foon(&[
        "search",
        "--goal",
        "tomato salad",
        "--algorithm",
        "gbfs-inputs",
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    let back = foon::formats::read_foon_str(&text, "out.txt").unwrap();
    assert_eq!(back.units().len(), 5);
    assert!(text.contains("# executable: yes"));
}

#[test]
fn experiment_writes_tree_files_named_like_the_course() {
    let d = tempfile::tempdir().unwrap();
    let o = foon(&["experiment", "--out", d.path().to_str().unwrap()]);
    assert!(o.status.success());
    let f = d.path().join("output_gbfs-success_tomato_salad.txt");
    let back = foon::formats::read_foon_str(&std::fs::read_to_string(f).unwrap(), "x").unwrap();
    assert_eq!(back.units().len(), 6);
    // Two goals that can be made, five algorithms; the pancake has no tree.
    assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 10);
}

#[test]
fn an_unknown_goal_is_a_clear_error_with_close_labels() {
    let o = foon(&["search", "--goal", "lemonad"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("`lemonad` is not in the FOON") && e.contains("lemonade"),
        "{e}"
    );
    assert!(!e.contains("panicked"));
}

#[test]
fn a_label_of_several_objects_lists_them() {
    let o = foon(&["search", "--goal", "tomato"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("`tomato` names 2 objects"), "{e}");
    assert!(
        e.contains("tomato (chopped; in [bowl])") && e.contains("--goal-json"),
        "{e}"
    );
    let spec =
        r#"{"label": "tomato", "states": ["chopped"], "ingredients": [], "container": "bowl"}"#;
    let o = foon(&["search", "--goal-json", spec, "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["units"], 2);
}

#[test]
fn search_says_why_a_goal_cannot_be_made_and_exits_1() {
    let o = foon(&["search", "--goal", "pancake"]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(out.contains("cannot be made from this kitchen"), "{out}");
    assert!(
        out.contains("Adding one object to the kitchen would make it possible: milk"),
        "{out}"
    );
    let o = foon(&["search", "--goal", "pancake", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["units"].is_null());
    assert_eq!(v["cannot_make"]["blocking"][0]["label"], "milk");
    let o = foon(&["search", "--goal", "pancake", "--paper"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "the paper's tree is still an answer"
    );
}

#[test]
fn min_cost_follows_the_users_costs() {
    let d = tempfile::tempdir().unwrap();
    let costs = d.path().join("costs.txt");
    // Make tossing cheap and mixing dear: the tossed salad wins.
    std::fs::write(&costs, "toss\t1\nmix\t50\n").unwrap();
    let args = [
        "search",
        "--goal",
        "tomato salad",
        "-a",
        "min-cost",
        "--format",
        "json",
        "--costs",
    ];
    let o = foon(&[&args[..], &[costs.to_str().unwrap()]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let motions: Vec<&str> = v["tree"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| u["motion"].as_str().unwrap())
        .collect();
    assert!(
        motions.contains(&"toss") && !motions.contains(&"mix"),
        "{motions:?}"
    );
    assert_eq!(
        v["cost"],
        1.0 + 4.0,
        "toss plus chop, slice and two pours at 1"
    );
    std::fs::write(&costs, "toss\t100\n").unwrap();
    let o = foon(&[&args[..], &[costs.to_str().unwrap()]].concat());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["units"], 6, "now mixing, one unit more, is cheaper");
    let o = foon(&["search", "--goal", "lemonade", "-a", "min-cost"]);
    assert_eq!(o.status.code(), Some(2), "min-cost needs --costs");
}

fn with_bad_file(name: &str, content: &str, flag: &str) -> (Output, String) {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join(name);
    std::fs::write(&p, content).unwrap();
    let o = foon(&["experiment", flag, p.to_str().unwrap()]);
    (o, p.display().to_string())
}

#[test]
fn bad_input_files_name_file_and_line_and_exit_2() {
    let cases = [
        (
            "FOON.txt",
            "//\nO\tonion\nS\tchopped\nM\tchop\nQ\tbad\n",
            "--foon",
            ":5: expected a line starting with O, S, M, // or #",
        ),
        (
            "FOON.txt",
            "//\nS\tchopped\n",
            "--foon",
            ":2: state line before any object line",
        ),
        (
            "motion.txt",
            "chop\t0.5\npour\t2\n",
            "--motions",
            ":2: success rate 2 is not in [0, 1]",
        ),
        ("kitchen.json", "[\n {\"label\": 1}\n]", "--kitchen", ":2:"),
        (
            "goal_nodes.json",
            "{}",
            "--goals",
            "expected a list of objects",
        ),
    ];
    for (name, content, flag, expected) in cases {
        let (o, path) = with_bad_file(name, content, flag);
        assert_eq!(o.status.code(), Some(2), "{name}");
        let e = stderr(&o);
        assert!(e.starts_with(&format!("error: {path}")), "{e}");
        assert!(e.contains(expected), "{name}: {e}");
        assert!(!e.contains("panicked"), "{e}");
    }
}

#[test]
fn a_missing_file_is_an_error_not_a_panic() {
    let o = foon(&["experiment", "--data", "/nonexistent/dir"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("/nonexistent/dir/FOON.txt"),
        "{}",
        stderr(&o)
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn paper_flag_prints_the_papers_figures_on_the_shared_data() {
    let dir = common::shared_data();
    let dir = dir.to_str().unwrap();
    let goals = format!("{dir}/paper_goals.json");
    let o = foon(&[
        "experiment",
        "--data",
        dir,
        "--goals",
        &goals,
        "--paper",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 7 * 5);
    for l in lines.iter().filter(|l| l["mode"] == "paper") {
        if l["algorithm"] != "gbfs-success" {
            assert_eq!(l["units"], l["paper_units"], "{l}");
        } else {
            assert!(l["paper_units"].is_u64());
        }
    }
}
