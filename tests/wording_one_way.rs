//! The wording of issue 25, each with the exact output: objects in a
//! one-line list told apart (` | `), singular and plural, a rate that says
//! it is a rate and a default that says so, a state no motion makes,
//! consolidate's candidates counted from 1, and `menu --all` listing dishes
//! within 100 columns.

mod common;

use std::path::Path;
use std::process::Command;

fn foon_in(dir: &Path, args: &[&str]) -> (String, i32) {
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    (
        String::from_utf8(o.stdout).unwrap(),
        o.status.code().unwrap(),
    )
}

fn foon(args: &[&str]) -> String {
    foon_in(Path::new("."), args).0
}

const KITCHEN: &str = r#"[{"label": "bread", "states": ["whole"]}, {"label": "butter", "states": []}, {"label": "knife", "states": []}]"#;

/// A directory with a kitchen, motions, utensils and the given trees.
fn trees(files: &[(&str, &str)]) -> tempfile::TempDir {
    let t = tempfile::tempdir().unwrap();
    std::fs::write(t.path().join("k.json"), KITCHEN).unwrap();
    std::fs::write(t.path().join("m.txt"), "slice\t0.9\nspread\t0.8\n").unwrap();
    std::fs::write(t.path().join("u.txt"), "knife\n").unwrap();
    for (name, text) in files {
        std::fs::write(t.path().join(name), text).unwrap();
    }
    t
}

const SLICE: &str = r#"{"input_nodes": [{"label": "bread", "states": ["whole"]}, {"label": "knife", "states": []}], "motion_node": "slice", "output_nodes": [{"label": "bread", "states": ["sliced"]}, {"label": "knife", "states": []}]}"#;
const SPREAD: &str = r#"{"input_nodes": [{"label": "bread", "states": ["sliced"]}, {"label": "butter", "states": []}], "motion_node": "spread", "output_nodes": [{"label": "toast", "states": ["buttered"]}]}"#;
const SOFTEN: &str = r#"{"input_nodes": [{"label": "butter", "states": []}], "motion_node": "spread", "output_nodes": [{"label": "butter", "states": ["soft"]}]}"#;
const LISTS: [&str; 6] = [
    "--kitchen",
    "k.json",
    "--motions",
    "m.txt",
    "--utensils",
    "u.txt",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn objects_in_a_one_line_why_not_are_told_apart() {
    let d = common::shared_data();
    let out = foon(&["experiment", "--data", d.to_str().unwrap(), "-a", "optimal"]);
    let line = out
        .lines()
        .find(|l| l.starts_with("  fried rice:"))
        .expect("why not");
    assert_eq!(
        line,
        "  fried rice: cannot be made: every route fails on packet (contains {carrot, corn, green pea}) | bottle (opened; contains {water}); adding bottle (opened; contains {water}) | packet (contains {carrot, corn, green pea}) would make it possible"
    );
}

#[test]
fn one_fault_remains() {
    let t = trees(&[("t.json", &format!("[{SLICE}, {SOFTEN}, {SPREAD}]"))]);
    let (out, code) = foon_in(
        t.path(),
        &[&["check", "--tree", "t.json"][..], &LISTS].concat(),
    );
    assert_eq!(code, 1);
    assert_eq!(
        out,
        "tree: t.json (3 units, unit-list)\ngoal: toast (buttered)\nsound: no, 1 fault (1 flow)\nexecutable: no: the simulation runs, but 1 fault of form, flow or conservation remains\n  unit 2/3 (line 1) flow: nothing needs what unit 2 (spread) makes (butter (soft)), and it is not the goal\nat hand (neither in the kitchen nor made by a unit): 0\n"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_state_no_motion_makes_is_said_so() {
    let chop = r#"[{"input_nodes": [{"label": "onion", "states": ["whole"]}], "motion_node": "chop", "output_nodes": [{"label": "onion", "states": ["thin"]}]}]"#;
    let t = trees(&[("t.json", chop)]);
    // Absolute: the command runs in the temporary directory, where a
    // relative FOON_DATA (CI's `../shared/foon`) names nothing.
    let d = std::fs::canonicalize(common::shared_data()).unwrap();
    let (out, _) = foon_in(
        t.path(),
        &["check", "--tree", "t.json", "--data", d.to_str().unwrap()],
    );
    let fault = out
        .lines()
        .find(|l| l.contains("transition:"))
        .expect("a transition fault");
    assert_eq!(
        fault,
        "  unit 1/1 (line 1) transition: unit 1 (chop): onion (thin) becomes `thin`, which `chop` never makes an onion in the FOON; `chop` makes an onion chopped, minced, ring shaped; no motion in the FOON makes anything `thin`"
    );
}

#[test]
fn a_human_rate_says_it_is_a_rate_and_when_it_is_the_default() {
    let out = foon(&["search", "--goal", "tomato salad", "--human-steps", "1"]);
    assert!(
        out.contains("\n#    1. [robot, rate 0.15] slice: cucumber (whole), knife -> cucumber (sliced; in [cutting board]), knife\n#    2. [human, rate 1 (default)] chop: tomato (whole), knife -> tomato (chopped; in [cutting board]), knife\n"),
        "{out}"
    );
}

#[test]
fn approx_counts_units_with_their_noun() {
    let out = foon(&["approx", "--ingredients", "salad: tomato"]);
    assert!(
        out.contains("\n# tomato salad (from 5 units): 3 units, executable; coverage 100%, states 100%; score 3.50\n"),
        "{out}"
    );
}

#[test]
fn consolidate_counts_candidates_from_1_and_says_how_many_units_each_gave() {
    let soft_first = format!("[{SOFTEN}, {SLICE}, {SPREAD}]");
    let t = trees(&[]);
    std::fs::write(t.path().join("a.json"), format!("[{SLICE}, {SPREAD}]")).unwrap();
    std::fs::write(t.path().join("b.json"), soft_first).unwrap();
    let (out, _) = foon_in(
        t.path(),
        &[&["consolidate", "a.json", "b.json", "--repair"][..], &LISTS].concat(),
    );
    assert_eq!(
        out.lines().take(4).collect::<Vec<_>>().join("\n"),
        "recipe       candidates executable  best single consolidated  units  units from candidates\n\
a                     2          2            2            2      2  2 from #1\n    \
#1 a.json: cost 2, executable\n    \
#2 b.json: cost 3, executable"
    );
    // The JSON counts from 0.
    let (json, _) = foon_in(
        t.path(),
        &[
            &["consolidate", "a.json", "b.json", "--repair", "--json"][..],
            &LISTS,
        ]
        .concat(),
    );
    let first: serde_json::Value = serde_json::from_str(json.lines().next().unwrap()).unwrap();
    assert_eq!(first["consolidated"]["from"], serde_json::json!([0, 0]));
    assert_eq!(first["best_candidate"], 0);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn menu_all_lists_dishes_within_100_columns() {
    let d = common::shared_data();
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["menu", "--all", "--data", d.to_str().unwrap()])
        .output()
        .unwrap();
    // Its progress bar is for a terminal: piped, standard error stays empty.
    assert_eq!(String::from_utf8_lossy(&o.stderr), "");
    let out = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[2], "units  probability  dish");
    for l in &lines {
        assert!(
            l.chars().count() <= 100,
            "{} columns: {l}",
            l.chars().count()
        );
    }
    for tool in [
        "aluminium foil",
        "baking tray",
        "blender",
        "cutting board",
        "mortar",
    ] {
        assert!(
            !lines
                .iter()
                .any(|l| l.contains(&format!("  {tool} (")) || l.ends_with(&format!("  {tool}"))),
            "{tool} is no dish"
        );
    }
    assert_eq!(
        lines.last().unwrap(),
        &"(… cut to 100 columns: --format report or json has every dish in full)"
    );
}

#[test]
fn cannot_be_made_is_drawn_with_the_blocking_objects_ringed() {
    let svg = foon(&["search", "--goal", "pancake", "--format", "svg"]);
    let blocking: Vec<&str> = svg
        .split("<g class=\"object blocking\"")
        .skip(1)
        .map(|g| {
            g.split("<title>")
                .nth(1)
                .unwrap()
                .split("</title>")
                .next()
                .unwrap()
        })
        .collect();
    assert_eq!(blocking, ["milk (in [carton])"]);
    assert!(
        svg.contains("<g class=\"motion"),
        "the units of the derivation are drawn"
    );
    assert!(
        svg.contains("every route fails here (blocking)"),
        "the legend says what the ring is"
    );
    assert!(
        svg.contains(">every route fails on: milk (in [carton])</text>"),
        "{svg}"
    );
}
