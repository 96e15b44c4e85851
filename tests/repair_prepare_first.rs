//! A food is prepared before it joins the blend (issue 28, session 13):
//! `3/0de6cbc2be.json` puts the whole apple from the cutting board into the
//! blender and slices it there. Repaired, the slice works on the apple on
//! the board and the move puts the sliced apple in; one apple is bought.

mod common;

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_apple_is_sliced_on_the_board_before_it_goes_into_the_blender() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("3/0de6cbc2be.json"));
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
