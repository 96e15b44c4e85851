//! How the repair writes a cook's steps where the FOON shows no such unit
//! (issue 28, session 12): successive units that only fill one container
//! are one fill; a pour of a vessel into itself, which only says what it
//! holds, is folded into the unit before; the work a move wrote (a beet put
//! into the bowl `chopped`) is its own unit before the move; a last unit
//! that does none of the dish's work goes (a `drink` that leaves the glass
//! as it was, a second pour into a full glass), while a salad's last toss
//! of a bowl of several things, the combining, stays (formerly
//! tests/repair_last_step.rs).

mod common;

use std::path::Path;

/// `check --tree T --repair --format json` with the lab's lists: the
/// answer and the repaired tree.
fn repaired(dir: &Path, tree: &str) -> (serde_json::Value, serde_json::Value) {
    let path = dir.join("t.json");
    std::fs::write(&path, tree).unwrap();
    common::repaired_with_lab_lists(&path)
}

/// Each unit's motion, in order.
fn motions(t: &serde_json::Value) -> Vec<String> {
    t.as_array()
        .unwrap()
        .iter()
        .map(|u| u["motion_node"].as_str().unwrap().to_string())
        .collect()
}

/// The labels of every input of every unit.
fn input_labels(t: &serde_json::Value) -> Vec<String> {
    let mut v: Vec<String> = t
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|u| u["input_nodes"].as_array().unwrap().iter())
        .map(|o| o["label"].as_str().unwrap().to_string())
        .collect();
    v.sort();
    v.dedup();
    v
}

const POUR_ADD_BLEND: &str = r#"[
 {"input_nodes": [{"label": "blender", "states": ["empty"]}, {"label": "milk", "states": ["liquid"], "container": "cup"}],
  "motion_node": "pour", "output_nodes": [{"label": "blender", "ingredients": ["milk"]}, {"label": "milk", "states": ["liquid"], "container": "blender"}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["milk"]}, {"label": "sugar", "states": ["granulated"], "container": "bowl"}],
  "motion_node": "add", "output_nodes": [{"label": "blender", "ingredients": ["milk", "sugar"]}, {"label": "sugar", "states": ["granulated"], "container": "blender"}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["milk", "sugar"]}],
  "motion_node": "blend", "output_nodes": [{"label": "blender", "ingredients": ["milkshake"]}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["milkshake"]}, {"label": "glass", "states": ["empty"]}],
  "motion_node": "pour", "output_nodes": [{"label": "glass", "ingredients": ["milkshake"]}, {"label": "blender"}]}
]"#;

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pour_then_an_add_into_the_blender_are_one_pour() {
    let d = tempfile::tempdir().unwrap();
    let (v, t) = repaired(d.path(), POUR_ADD_BLEND);
    // As written, the blend takes what an add made: no FOON unit does.
    let before: Vec<&str> = v["faults"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["message"].as_str().unwrap())
        .collect();
    assert!(
        before
            .iter()
            .any(|m| m.contains("no `blend` in the FOON takes what a `add` made")),
        "{v}"
    );
    assert_eq!(motions(&t), ["pour", "blend", "pour"], "{t}");
    assert!(
        v["repaired"]["faults"].as_array().unwrap().is_empty(),
        "{v}"
    );
    assert_eq!(v["repaired"]["executable"], true, "{v}");
    // Nothing that went into the blender is lost.
    let first = &t[0];
    let blender = first["output_nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["label"] == "blender")
        .unwrap();
    assert_eq!(
        blender["ingredients"],
        serde_json::json!(["milk", "sugar"]),
        "{t}"
    );
    assert_eq!(
        input_labels(&t),
        ["blender", "glass", "milk", "sugar"],
        "{t}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn fills_the_foon_knows_in_that_order_stay_apart() {
    let d = tempfile::tempdir().unwrap();
    let tree = POUR_ADD_BLEND.replace("\"add\"", "\"pour\"");
    let (v, t) = repaired(d.path(), &tree);
    assert!(v["faults"].as_array().unwrap().is_empty(), "{v}");
    assert_eq!(motions(&t), ["pour", "pour", "blend", "pour"], "{t}");
}

/// The fault messages of the tree as read.
fn faults(v: &serde_json::Value) -> Vec<String> {
    v["faults"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["message"].as_str().unwrap().to_string())
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pour_of_the_blender_into_itself_is_folded_into_the_blend() {
    let d = tempfile::tempdir().unwrap();
    let tree = r#"[
 {"input_nodes": [{"label": "blender", "ingredients": ["milk", "banana"]}],
  "motion_node": "blend", "output_nodes": [{"label": "smoothie", "states": ["liquid"], "ingredients": ["milk", "banana"], "container": "blender"}, {"label": "blender"}]},
 {"input_nodes": [{"label": "blender"}, {"label": "smoothie", "states": ["liquid"], "ingredients": ["milk", "banana"], "container": "blender"}],
  "motion_node": "pour", "output_nodes": [{"label": "blender", "ingredients": ["smoothie"]}]}
]"#;
    let (v, t) = repaired(d.path(), tree);
    assert_eq!(motions(&t), ["blend"], "{t}");
    let outs = t[0]["output_nodes"].as_array().unwrap();
    assert_eq!(outs[0]["label"], "blender", "{t}");
    assert_eq!(
        outs[0]["ingredients"],
        serde_json::json!(["smoothie"]),
        "{t}"
    );
    assert!(outs.iter().any(|o| o["label"] == "smoothie"), "{t}");
    assert!(
        v["repaired"]["faults"].as_array().unwrap().is_empty(),
        "{v}"
    );
    assert_ne!(v["goal_changed"], true, "{v}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pick_and_place_that_chops_is_a_chop_then_the_move() {
    let d = tempfile::tempdir().unwrap();
    let tree = r#"[
 {"input_nodes": [{"label": "beet", "states": ["whole"]}, {"label": "knife"}],
  "motion_node": "peel", "output_nodes": [{"label": "beet", "states": ["peeled"]}]},
 {"input_nodes": [{"label": "beet", "states": ["peeled"]}, {"label": "bowl", "states": ["empty"]}],
  "motion_node": "pick-and-place", "output_nodes": [{"label": "bowl", "ingredients": ["beet"]}, {"label": "beet", "states": ["peeled", "chopped"], "container": "bowl"}]}
]"#;
    let (v, t) = repaired(d.path(), tree);
    assert!(
        faults(&v)
            .iter()
            .any(|m| m.contains("becomes `chopped`, which `pick-and-place` never makes")),
        "{v}"
    );
    assert_eq!(motions(&t), ["peel", "chop", "pick-and-place"], "{t}");
    let chop = &t[1];
    assert_eq!(
        chop["input_nodes"][0]["states"],
        serde_json::json!(["peeled"]),
        "{t}"
    );
    assert_eq!(chop["input_nodes"][1]["label"], "knife", "{t}");
    assert_eq!(
        chop["output_nodes"][0]["states"],
        serde_json::json!(["peeled", "chopped"]),
        "{t}"
    );
    assert!(
        v["repaired"]["faults"].as_array().unwrap().is_empty(),
        "{v}"
    );
}

/// Milk poured as `liquidmilk` into a blender that then holds `milk`: the
/// label is the milk fused with its state, so it is written `milk (liquid)`,
/// not a second, bare milk added beside it (judged harmful at `3d01146`:
/// the milk went in twice). `buttermilk` is another food, not milk in a
/// state: it is not rewritten.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_label_fused_with_a_state_is_that_ingredient_in_that_state() {
    let tree = |label: &str| {
        format!(
            r#"[
 {{"input_nodes": [{{"label": "blender", "states": ["empty"]}}, {{"label": "{label}", "container": "cup"}}],
  "motion_node": "pour", "output_nodes": [{{"label": "blender", "ingredients": ["milk"]}}]}},
 {{"input_nodes": [{{"label": "blender", "ingredients": ["milk"]}}, {{"label": "glass", "states": ["empty"]}}],
  "motion_node": "pour", "output_nodes": [{{"label": "glass", "ingredients": ["milk"]}}, {{"label": "blender"}}]}}
]"#
        )
    };
    let d = tempfile::tempdir().unwrap();
    let (v, t) = repaired(d.path(), &tree("liquidmilk"));
    assert!(
        faults(&v)
            .iter()
            .any(|m| m.contains("milk appears in the output")),
        "{v}"
    );
    let pour = &t[0]["input_nodes"];
    let milks: Vec<_> = pour
        .as_array()
        .unwrap()
        .iter()
        .filter(|o| o["label"].as_str().unwrap().contains("milk"))
        .collect();
    assert_eq!(milks.len(), 1, "one milk poured: {t}");
    assert_eq!(milks[0]["label"], "milk", "{t}");
    assert_eq!(milks[0]["states"], serde_json::json!(["liquid"]), "{t}");
    assert_eq!(milks[0]["container"], "cup", "{t}");
    assert!(
        v["repaired"]["faults"].as_array().unwrap().is_empty(),
        "{v}"
    );
    let (_, t) = repaired(d.path(), &tree("buttermilk"));
    assert!(
        input_labels(&t).contains(&"buttermilk".to_string()),
        "buttermilk is not milk in a state: {t}"
    );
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

/// Judged harmful at seed 2836 (case 09, `4/00a9331933`): a blend that wrote
/// the blender back as it took it was dropped because a later pick-and-place
/// added the mango to that blender. A move that only adds to the vessel is
/// not the blending; the blend stays, the one step that makes the drink.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_blend_stays_when_only_a_move_adds_to_its_blender_after_it() {
    let d = tempfile::tempdir().unwrap();
    let tree = r#"[
 {"input_nodes": [{"label": "blender", "states": ["empty"]}, {"label": "bowl", "ingredients": ["banana", "milk"]}],
  "motion_node": "pour", "output_nodes": [{"label": "blender", "ingredients": ["banana", "milk"]}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["banana", "milk"]}],
  "motion_node": "blend", "output_nodes": [{"label": "blender", "ingredients": ["banana", "milk"]}]},
 {"input_nodes": [{"label": "blender", "ingredients": ["banana", "milk"]}, {"label": "mango", "states": ["sliced"], "container": "bowl"}],
  "motion_node": "pick-and-place", "output_nodes": [{"label": "blender", "ingredients": ["banana", "milk", "mango"]}]}
]"#;
    let (_, t) = repaired(d.path(), tree);
    assert!(motions(&t).contains(&"blend".to_string()), "{t}");
}

/// Judged harmful at seed 2836 (case 03, `1/1c134d8bda`): two bowls poured
/// into the blender, whose output lists only one bowl's berries. The food
/// that vanished goes into the blender it was poured into, not into a new
/// bowl written after the pour holding both bowls' berries.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_food_that_vanishes_in_a_pour_goes_into_the_vessel_poured_into() {
    let d = tempfile::tempdir().unwrap();
    let tree = r#"[
 {"input_nodes": [{"label": "blender", "ingredients": ["yogurt"]}, {"label": "bowl", "ingredients": ["blueberry"]}, {"label": "bowl", "ingredients": ["blackberry"]}],
  "motion_node": "pour", "output_nodes": [{"label": "blender", "ingredients": ["yogurt", "blueberry"]}]}
]"#;
    let (_, t) = repaired(d.path(), tree);
    let outs = t[0]["output_nodes"].as_array().unwrap();
    let holds = |o: &serde_json::Value, x: &str| {
        o["ingredients"]
            .as_array()
            .is_some_and(|v| v.iter().any(|i| i == x))
    };
    assert!(
        !outs
            .iter()
            .any(|o| o["label"] == "bowl" && holds(o, "blackberry")),
        "{t}"
    );
    assert!(
        outs.iter()
            .any(|o| o["label"] == "blender" && holds(o, "blackberry")),
        "{t}"
    );
}
