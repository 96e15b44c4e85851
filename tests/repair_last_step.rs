//! How the repair reads a tree's last unit when it does no work of the
//! dish (issue 28, session 12): a `drink` of the glass that leaves the
//! glass as it was, and a second pour into a glass that already holds what
//! the blender holds, are not steps a cook needs; the salad's last toss of
//! a bowl of several things is the combining, and stays.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn generated() -> PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

/// `check --tree T --repair --format json` with the lab's lists: the
/// answer and the repaired tree.
fn repaired(dir: &Path, tree: &str) -> (serde_json::Value, serde_json::Value) {
    let path = dir.join("t.json");
    std::fs::write(&path, tree).unwrap();
    let fixed = dir.join("fixed.json");
    let g = generated();
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["check", "--tree"])
        .arg(&path)
        .arg("--data")
        .arg(common::shared_data())
        .arg("--costs")
        .arg(g.join("motion_cost.json"))
        .arg("--transitions")
        .arg(&g)
        .args(["--repair", "--format", "json", "-o"])
        .arg(&fixed)
        .output()
        .expect("the binary runs");
    assert_ne!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = serde_json::from_slice(&o.stdout).unwrap();
    let t = serde_json::from_str(&std::fs::read_to_string(&fixed).unwrap()).unwrap();
    (v, t)
}

/// Each unit's motion, in order.
fn motions(t: &serde_json::Value) -> Vec<String> {
    t.as_array()
        .unwrap()
        .iter()
        .map(|u| u["motion_node"].as_str().unwrap().to_string())
        .collect()
}

const BLEND_AND_SERVE: &str = r#"[
 {"input_nodes": [{"label": "blender", "ingredients": ["banana", "milk"]}],
  "motion_node": "blend", "output_nodes": [{"label": "blender", "ingredients": ["smoothie"]}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["smoothie"]}, {"label": "glass", "states": ["empty"]}],
  "motion_node": "pour", "output_nodes": [{"label": "glass", "ingredients": ["smoothie"]}, {"label": "blender", "ingredients": ["smoothie"]}]}
"#;

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_last_drink_that_leaves_the_glass_as_it_was_goes() {
    let d = tempfile::tempdir().unwrap();
    let tree = format!(
        r#"{BLEND_AND_SERVE},
 {{"input_nodes": [{{"label": "glass", "ingredients": ["smoothie"]}}],
  "motion_node": "drink", "output_nodes": [{{"label": "glass", "ingredients": ["smoothie"]}}]}}
]"#
    );
    let (v, t) = repaired(d.path(), &tree);
    assert_eq!(motions(&t), ["blend", "pour"], "{t}");
    assert_ne!(v["goal_changed"], true, "{v}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_second_pour_into_a_glass_that_holds_the_drink_goes() {
    let d = tempfile::tempdir().unwrap();
    let tree = format!(
        r#"{BLEND_AND_SERVE},
 {{"input_nodes": [{{"label": "blender", "ingredients": ["smoothie"]}}, {{"label": "glass", "ingredients": ["smoothie"]}}],
  "motion_node": "pour", "output_nodes": [{{"label": "glass", "ingredients": ["smoothie"]}}, {{"label": "blender"}}]}}
]"#
    );
    let (v, t) = repaired(d.path(), &tree);
    assert_eq!(motions(&t), ["blend", "pour"], "{t}");
    assert_ne!(v["goal_changed"], true, "{v}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_last_toss_of_a_bowl_of_several_things_stays() {
    let d = tempfile::tempdir().unwrap();
    let tree = r#"[
 {"input_nodes": [{"label": "bowl", "states": ["empty"]}, {"label": "beet", "states": ["chopped"], "container": "cuttingboard"}],
  "motion_node": "pick-and-place", "output_nodes": [{"label": "bowl", "ingredients": ["beet"]}]},
 {"input_nodes": [{"label": "bowl", "ingredients": ["beet"]}, {"label": "vinegar", "states": ["liquid"], "container": "bottle"}],
  "motion_node": "pour", "output_nodes": [{"label": "bowl", "ingredients": ["beet", "vinegar"]}]},
 {"input_nodes": [{"label": "bowl", "ingredients": ["beet", "vinegar"]}],
  "motion_node": "toss", "output_nodes": [{"label": "bowl", "ingredients": ["beet", "vinegar"]}]}
]"#;
    let (_, t) = repaired(d.path(), tree);
    assert_eq!(motions(&t), ["pick-and-place", "pour", "toss"], "{t}");
}
