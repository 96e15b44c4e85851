//! A blend blends all its vessel holds (issue 28, session 13): a pulse that
//! turns only the mango into `blendedmango` and leaves the banana, yogurt,
//! milk and blueberries raw beside it is written blending them all, and the
//! glass gets the blended drink, not the fruit unblended; a food a first
//! blend left in the blender that nothing takes (`milk (creamy)`) goes into
//! the later blend whose mixture lists it.

mod common;

/// The shared candidate `name` repaired with the lab's lists: the answer
/// and the repaired tree.
fn repaired(name: &str) -> (serde_json::Value, serde_json::Value) {
    common::repaired_with_lab_lists(&common::generated_trees().join(name))
}

fn strings(v: &serde_json::Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .filter_map(|s| s.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// The units of `t` whose motion is `m`.
fn units_of<'a>(t: &'a serde_json::Value, m: &str) -> Vec<&'a serde_json::Value> {
    t.as_array()
        .unwrap()
        .iter()
        .filter(|u| u["motion_node"] == m)
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pulse_that_blends_only_the_mango_blends_the_whole_jar() {
    let (v, t) = repaired("1/00a9331933.json");
    let pulse = units_of(&t, "pulse");
    assert_eq!(pulse.len(), 1, "{t}");
    let outs = pulse[0]["output_nodes"].as_array().unwrap();
    let blender = outs
        .iter()
        .find(|o| o["label"] == "blender")
        .expect("the blender comes out");
    assert_eq!(strings(&blender["ingredients"]), ["blendedmango"], "{t}");
    let product = outs
        .iter()
        .find(|o| o["label"] == "blendedmango")
        .expect("the pulse writes its product");
    let mut made_of = strings(&product["ingredients"]);
    made_of.sort();
    assert_eq!(
        made_of,
        ["banana", "blueberry", "mango", "milk", "yogurt"],
        "{t}"
    );
    // The glass is served the blended drink, not sliced banana and whole
    // blueberries beside it.
    let last = t.as_array().unwrap().last().unwrap();
    let glass = last["output_nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["label"] == "glass")
        .expect("the last unit fills the glass");
    assert_eq!(strings(&glass["ingredients"]), ["blendedmango"], "{t}");
    assert_eq!(v["goal_changed"], false, "{v}");
    assert_eq!(v["repaired"]["executable"], true, "{v}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_milk_a_first_blend_left_goes_into_the_blend_that_lists_it() {
    let (v, t) = repaired("2/0f72863789.json");
    let blends = units_of(&t, "blend");
    let last = blends.last().expect("a blend");
    // The milk goes in itself, or in the first blend's product (session
    // 14: the first blend makes the mixture of the banana and the milk).
    assert!(
        last["input_nodes"].as_array().unwrap().iter().any(|o| {
            o["container"] == "blender"
                && (o["label"] == "milk"
                    || strings(&o["ingredients"]).contains(&"milk".to_string()))
        }),
        "{t}"
    );
    // Nothing left the milk for no unit to take.
    let unused = v["repaired"]["unused"].as_array().unwrap();
    assert!(
        !unused.iter().any(|u| u["object"]["label"] == "milk"),
        "{v}"
    );
    assert_eq!(v["repaired"]["executable"], true, "{v}");
}
