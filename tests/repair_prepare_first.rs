//! A food is prepared before it joins the blend (issue 28, session 13):
//! `3/0de6cbc2be.json` puts the whole apple from the cutting board into the
//! blender and slices it there. Repaired, the slice works on the apple on
//! the board and the move puts the sliced apple in; one apple is bought.

mod common;

use std::process::Command;

#[test]
fn the_apple_is_sliced_on_the_board_before_it_goes_into_the_blender() {
    let g = common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees");
    let dir = tempfile::tempdir().unwrap();
    let fixed = dir.path().join("fixed.json");
    let o = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["check", "--tree"])
        .arg(g.join("3/0de6cbc2be.json"))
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
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fixed).unwrap()).unwrap();
    let units = t.as_array().unwrap();
    let slice = units
        .iter()
        .position(|u| u["motion_node"] == "slice")
        .expect("the slice stays");
    let apple_in = |u: &serde_json::Value, key: &str| -> Vec<serde_json::Value> {
        u[key]
            .as_array()
            .unwrap()
            .iter()
            .filter(|o| o["label"] == "apple")
            .cloned()
            .collect()
    };
    let sliced = apple_in(&units[slice], "input_nodes");
    assert_eq!(sliced.len(), 1, "{t}");
    assert_ne!(
        sliced[0]["container"], "blender",
        "sliced in the blender: {t}"
    );
    // The unit that first puts an apple into the blender comes after the
    // slice and takes the sliced apple.
    let into = units
        .iter()
        .position(|u| {
            u["output_nodes"].as_array().unwrap().iter().any(|o| {
                o["label"] == "blender"
                    && o["ingredients"]
                        .as_array()
                        .is_some_and(|a| a.iter().any(|s| s == "apple"))
            })
        })
        .expect("the apple goes into the blender");
    assert!(into > slice, "{t}");
    assert!(
        apple_in(&units[into], "input_nodes")
            .iter()
            .any(|a| a["states"]
                .as_array()
                .unwrap()
                .iter()
                .any(|s| s == "sliced")),
        "{t}"
    );
    let at_hand = v["repaired"]["at_hand"].as_array().unwrap();
    assert_eq!(
        at_hand.iter().filter(|o| o["label"] == "apple").count(),
        1,
        "{v}"
    );
    assert_eq!(v["repaired"]["executable"], true, "{v}");
    assert_eq!(v["goal_changed"], false, "{v}");
}
