//! `foon lint`: each kind of finding on a FOON made for it, the exit
//! statuses, and the self-requiring units of the shared FOON.

mod authoring_util;
mod common;

use authoring_util::{foon, p, stderr, stdout, write};
use std::path::{Path, PathBuf};

/// One defect of each kind, each at a known line:
/// * line 5: `milk` makes the fresh milk it needs (self-requiring);
/// * line 22: the sift of line 14 again (duplicate);
/// * line 14: brown sugar is needed, made by no unit, not in the kitchen;
/// * `tomato`/`tomatoes`, `ice cream`/`ice-cream`/`icecream`,
///   `glasses`/`glass` (similar labels);
/// * line 29: `zap` is not in the motion list.
const DEFECTS: &str = "//\nO\tcow\nO\tmilk\nS\tfresh\nM\tmilk\nO\tmilk\nS\tfresh\nO\tcow\n//\n\
O\tflour\nS\twhole\nO\tsugar\nS\tbrown\nM\tsift\nO\tflour\nS\tsifted\n//\n\
O\tflour\nS\twhole\nO\tsugar\nS\tbrown\nM\tsift\nO\tflour\nS\tsifted\n//\n\
O\ttomato\nS\twhole\nO\tice cream\nM\tzap\nO\tbowl\nS\tcontains\t{tomatoes,ice-cream}\n//\n\
O\tbowl\nS\tcontains\t{tomatoes,ice-cream}\nO\tglasses\nM\tpour\nO\tglass\nS\tin\t[icecream]\n//\n";
const KITCHEN: &str = r#"[{"label": "cow"}, {"label": "flour", "states": ["whole"]},
  {"label": "tomato", "states": ["whole"]}, {"label": "ice cream"}, {"label": "glasses"}]"#;
const MOTIONS: &str = "milk\t0.5\nsift\t0.9\npour\t0.8\n";

struct Files {
    _dir: tempfile::TempDir,
    foon: PathBuf,
    data: PathBuf,
}

/// A data directory with FOON.txt, kitchen.json and motion.txt.
fn files(foon_text: &str) -> Files {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_path_buf();
    let foon = write(&data, "FOON.txt", foon_text);
    write(&data, "kitchen.json", KITCHEN);
    write(&data, "motion.txt", MOTIONS);
    Files {
        _dir: dir,
        foon,
        data,
    }
}

fn lint_json(args: &[&str]) -> serde_json::Value {
    let o = foon(&[&["lint", "--json"], args].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

fn at(f: &Path, line: u32) -> String {
    format!("{}:{line}", p(f))
}

#[test]
fn each_kind_of_finding_is_reported_where_it_is() {
    let f = files(DEFECTS);
    let v = lint_json(&["--data", p(&f.data)]);
    assert_eq!(
        v["counts"],
        serde_json::json!({"self-requiring": 1, "duplicate-unit": 1, "unobtainable": 1,
                           "similar-labels": 3, "unknown-motion": 1,
                           "no-outputs": 0, "repeated-object": 0})
    );
    let found: Vec<(String, Option<String>, String)> = v["findings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            (
                x["kind"].as_str().unwrap().to_string(),
                x["at"].as_str().map(str::to_string),
                x["message"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let s = |x: &str| x.to_string();
    let similar = |list: &str| {
        (
            s("similar-labels"),
            None,
            format!(
                "names that differ only by spacing, hyphens or a plural ending (object nodes using each): {list}"
            ),
        )
    };
    assert_eq!(
        found,
        [
            (
                s("self-requiring"),
                Some(at(&f.foon, 5)),
                s("unit `milk` requires its own output milk (fresh)")
            ),
            (
                s("duplicate-unit"),
                Some(at(&f.foon, 22)),
                format!("unit `sift` repeats the unit at {}", at(&f.foon, 14))
            ),
            (
                s("unobtainable"),
                Some(at(&f.foon, 14)),
                s(
                    "sugar (brown) is required by 1 unit, first `sift`, but no unit makes it and the kitchen does not have it"
                )
            ),
            similar("`tomato` (1), `tomatoes` (1)"),
            similar("`ice cream` (1), `ice-cream` (1), `icecream` (1)"),
            similar("`glasses` (1), `glass` (1)"),
            (
                s("unknown-motion"),
                Some(at(&f.foon, 29)),
                s("motion `zap` (1 unit) is not in the motion list")
            ),
        ]
    );
}

#[test]
fn text_output_and_exit_statuses() {
    let f = files(DEFECTS);
    let o = foon(&["lint", "--data", p(&f.data)]);
    assert_eq!(o.status.code(), Some(0), "findings alone are not an error");
    let text = stdout(&o);
    assert!(text.starts_with(&format!("{}: self-requiring: unit `milk`", at(&f.foon, 5))));
    assert!(text.ends_with("7 findings: 1 self-requiring, 1 duplicate-unit, 1 unobtainable, 3 similar-labels, 1 unknown-motion\n"));
    let o = foon(&["lint", "--deny", "--data", p(&f.data)]);
    assert_eq!(o.status.code(), Some(1), "--deny makes findings an error");
    assert_eq!(stdout(&o), text);
    let clean = files("O\tcow\nM\tmilk\nO\tmilk\nS\tfresh\n");
    let o = foon(&["lint", "--deny", "--data", p(&clean.data)]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert_eq!(stdout(&o), "0 findings\n");
    let broken = files("O\tcow\nM\tmilk\nO\tmilk\nS\tin\t[pail\n");
    let o = foon(&["lint", "--deny", "--data", p(&broken.data)]);
    assert_eq!(o.status.code(), Some(2), "input errors stay exit 2");
    assert_eq!(
        stderr(&o),
        format!(
            "error: {}: expected `]` closing the container `[pail` (--skip-bad-units leaves such units out, with a warning each)\n",
            at(&broken.foon, 4)
        )
    );
    let o = foon(&["lint", "--deny"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("nothing to lint"));
}

#[test]
fn checks_that_need_a_kitchen_or_motion_list_are_skipped_without_one() {
    let f = files(DEFECTS);
    let o = foon(&["lint", "--json", p(&f.foon)]);
    assert!(o.status.success());
    assert_eq!(
        stderr(&o),
        "note: no kitchen given: the unobtainable-object check is skipped\n\
         note: no motion list given: the unknown-motion check is skipped\n"
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["counts"]["unobtainable"], 0);
    assert_eq!(v["counts"]["unknown-motion"], 0);
    assert_eq!(v["counts"]["duplicate-unit"], 1);
    // Given one by one, the lists are used.
    let v = lint_json(&[p(&f.foon), "--motions", p(&f.data.join("motion.txt"))]);
    assert_eq!(v["counts"]["unknown-motion"], 1);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_shared_foon_has_over_a_hundred_self_requiring_units() {
    let data = common::shared_data();
    let v = lint_json(&["--data", p(&data)]);
    let listed: Vec<String> = v["findings"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|x| x["kind"] == "self-requiring")
        .map(|x| x["at"].as_str().unwrap().to_string())
        .collect();
    // The same units, found straight from the rule: a required input that is
    // also an output the unit makes (not a bare tool handed back).
    let d = common::shared_dataset();
    let p = &d.problem;
    let expected: Vec<String> = p
        .foon
        .unit_ids()
        .filter(|&u| {
            p.required(u)
                .iter()
                .any(|o| p.foon.outputs(u).contains(o) && !p.foon.object(*o).is_bare())
        })
        .map(|u| p.foon.locate(u))
        .collect();
    assert_eq!(listed, expected);
    assert!(listed.len() > 100, "{} self-requiring units", listed.len());
    eprintln!(
        "self-requiring units in the shared FOON.txt: {}",
        listed.len()
    );
    assert_eq!(v["counts"]["self-requiring"], listed.len());
    assert_eq!(v["counts"]["duplicate-unit"], 0);
}
