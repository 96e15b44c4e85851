//! The faults the judges of `4e7ae6e` found in repaired trees that repairB
//! of session 17 takes on (issue 28; /work/judge17/repair-wrong.md, cases
//! 22, 21, 01 and 08). Each test reads the repaired tree's JSON on its own
//! terms, not through the repair's code.

mod common;

use common::tree_json::{label, nodes, strs};

use serde_json::Value;

/// The same object: label, states and contents as sets, and place.
fn same(a: &Value, b: &Value) -> bool {
    let set = |o: &Value, k: &str| {
        let mut v = strs(o, k);
        v.sort();
        v.dedup();
        v
    };
    label(a) == label(b)
        && set(a, "states") == set(b, "states")
        && set(a, "ingredients") == set(b, "ingredients")
        && a["container"].as_str().map(str::to_lowercase)
            == b["container"].as_str().map(str::to_lowercase)
}

/// Whether some unit after `k` takes `o`.
fn taken_after(units: &[Value], k: usize, o: &Value) -> bool {
    units[k + 1..]
        .iter()
        .any(|u| nodes(u, "input_nodes").iter().any(|i| same(i, o)))
}

/// Case 22: the pours of vinegar and garlic gave bowls nothing took, the
/// later units took the beet's bowl and the seasonings' bowls as bought
/// again, and the last pour took a ready-made dressing bowl from the
/// shopping list. The dressing is built in one bowl: each pour's bowl is
/// taken by a later unit, no bowl holding two foods is bought, and the
/// vinegar and the garlic each go in once.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_beet_salads_dressing_is_built_in_one_bowl() {
    let tree = common::generated_trees().join("4").join("00cd17969f.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    for food in ["vinegar", "garlic"] {
        let pours: Vec<usize> = (0..units.len())
            .filter(|&k| {
                nodes(&units[k], "input_nodes")
                    .iter()
                    .any(|i| label(i) == food)
            })
            .collect();
        assert_eq!(pours.len(), 1, "{food} goes in at units {pours:?}");
        let k = pours[0];
        let bowl = nodes(&units[k], "output_nodes")
            .into_iter()
            .find(|o| label(o) == "bowl" && strs(o, "ingredients").contains(&food.to_string()))
            .unwrap_or_else(|| panic!("unit {} gives no bowl holding {food}", k + 1));
        assert!(
            taken_after(units, k, bowl),
            "unit {}'s {bowl} is taken by no later unit",
            k + 1
        );
    }
    for o in report["repaired"]["at_hand"].as_array().expect("at_hand") {
        assert!(
            strs(o, "ingredients").len() < 2,
            "a bowl bought ready-made: {o}"
        );
    }
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 01: the pulse took milk and blueberries `in [blender]` from the
/// shopping list although the pours before it had put them in, so both
/// were bought twice. Every food the pulse takes from the blender is one
/// an earlier unit gives, and none is bought in the blender.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_smoothies_milk_and_blueberries_are_bought_once() {
    let tree = common::generated_trees().join("1").join("00a9331933.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    let k = units
        .iter()
        .position(|u| u["motion_node"] == "pulse")
        .expect("the tree keeps its pulse");
    let mut in_blender = 0;
    for i in nodes(&units[k], "input_nodes") {
        if i["container"].as_str() != Some("blender") {
            continue;
        }
        in_blender += 1;
        assert!(
            units[..k]
                .iter()
                .any(|u| nodes(u, "output_nodes").iter().any(|o| same(o, i))),
            "the pulse takes {i}, which no earlier unit gives"
        );
    }
    assert!(in_blender >= 2, "{}", units[k]);
    for o in report["repaired"]["at_hand"].as_array().expect("at_hand") {
        assert_ne!(
            o["container"].as_str(),
            Some("blender"),
            "bought in the blender: {o}"
        );
    }
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 21: a pick-and-place took the sliced banana on the board and a
/// `container` and gave the banana where it was, only writing the board
/// holding it; and the move of the blueberries gave the cutting board back
/// holding yogurt no unit put on it. Every pick-and-place gives something
/// changed of a label it takes, and the board never holds yogurt.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_smoothies_moves_move_and_the_board_gains_no_yogurt() {
    let tree = common::generated_trees().join("4").join("00a9331933.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    for (k, u) in units.iter().enumerate() {
        for o in nodes(u, "input_nodes")
            .into_iter()
            .chain(nodes(u, "output_nodes"))
        {
            if label(o) == "cuttingboard" {
                assert!(
                    !strs(o, "ingredients").contains(&"yogurt".to_string()),
                    "unit {}: {o}",
                    k + 1
                );
            }
        }
        if u["motion_node"] != "pick-and-place" {
            continue;
        }
        let ins = nodes(u, "input_nodes");
        let moved = nodes(u, "output_nodes")
            .into_iter()
            .any(|o| !ins.iter().any(|i| same(i, o)) && ins.iter().any(|i| label(i) == label(o)));
        assert!(moved, "unit {} moves nothing: {u}", k + 1);
    }
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}
