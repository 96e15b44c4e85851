//! An ingredient is not added to a vessel that already holds it (issue 28,
//! session 13): `1/117a4f45f2.json` pours the strawberries into a blender
//! that comes holding a banana no unit put there, and later drops the
//! peeled banana in. Repaired, the blender holds no banana until the drop:
//! the banana goes in once, peeled, and nothing the tree did is dropped.

mod common;

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_banana_the_blender_came_with_is_the_one_the_drop_puts_in() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/117a4f45f2.json"));
    let units = t.as_array().unwrap();
    let holds_banana = |o: &serde_json::Value| {
        o["label"] == "blender"
            && o["ingredients"]
                .as_array()
                .is_some_and(|a| a.iter().any(|s| s == "banana"))
    };
    let drop = units
        .iter()
        .position(|u| u["motion_node"] == "drop")
        .expect("the drop stays");
    assert!(
        units[drop]["input_nodes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|o| o["label"] == "banana" && o["states"][0] == "peeled"),
        "{t}"
    );
    for u in &units[..drop] {
        for o in u["input_nodes"]
            .as_array()
            .unwrap()
            .iter()
            .chain(u["output_nodes"].as_array().unwrap())
        {
            assert!(
                !holds_banana(o),
                "a banana in the blender before the drop: {u}"
            );
        }
    }
    assert!(holds_banana(&units[drop]["output_nodes"][0]), "{t}");
    let at_hand = v["repaired"]["at_hand"].as_array().unwrap();
    assert!(!at_hand.iter().any(holds_banana), "{v}");
    // Every unit kept but the pour of the strawberries already in the
    // blender, folded into the pick-and-place that put them there (session
    // 14, `tests/repair_motion14.rs`).
    assert_eq!(units.len(), 9, "every unit that does something kept: {t}");
    assert_eq!(v["repaired"]["executable"], true, "{v}");
    assert_eq!(v["goal_changed"], false, "{v}");
}
