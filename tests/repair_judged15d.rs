//! The fault the judges of `d5319c8` found in the repaired `00a9331933`
//! smoothies that repair11 of session 15 takes on (issue 28;
//! /work/judge15/repair-wrong-d5319c8.md, cases 09 and 21): the last pulse
//! gives the blender back holding the fruit and milk side by side, so no
//! drink is ever made. The test reads the repaired tree's JSON on its own
//! terms, not through the repair's code.

mod common;

use common::tree_json::{label, strs};

/// The last unit gives the blender holding one product, in the blender,
/// made of the banana, yogurt and milk the blender held; the goal is the
/// one the tree meant, only rewritten.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_last_pulse_blends_one_drink() {
    for set in ["2", "4"] {
        let tree = common::generated_trees().join(set).join("00a9331933.json");
        let (report, t) = common::repaired_with_lab_lists(&tree);
        let last = t.as_array().and_then(|u| u.last()).expect("a unit");
        let outs = last["output_nodes"].as_array().expect("outputs");
        let blender = outs
            .iter()
            .find(|o| label(o) == "blender")
            .unwrap_or_else(|| panic!("set {set}: no blender out of the last unit: {last}"));
        let held = strs(blender, "ingredients");
        assert_eq!(
            held.len(),
            1,
            "set {set}: the blender holds {held:?}, not one drink"
        );
        let drink = outs
            .iter()
            .find(|o| label(o) == held[0])
            .unwrap_or_else(|| panic!("set {set}: the {} is not an output: {last}", held[0]));
        assert_eq!(drink["container"], "blender", "set {set}: {drink}");
        let made_of = strs(drink, "ingredients");
        for food in ["banana", "yogurt"] {
            assert!(
                made_of.iter().any(|f| f.contains(food)),
                "set {set}: the drink is not made of {food}: {drink}"
            );
        }
        assert!(
            made_of.iter().any(|f| f.contains("milk")),
            "set {set}: the drink has no milk: {drink}"
        );
        assert_eq!(
            report["goal_changed"], false,
            "set {set}: {}",
            report["repaired"]["goal"]
        );
        assert_eq!(
            report["repaired"]["executable"], true,
            "set {set}: {}",
            report["repaired"]
        );
    }
}
