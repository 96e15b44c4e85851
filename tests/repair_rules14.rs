//! The checker's rules met by the repair (issue 28, session 14): faults the
//! repair used to leave on the shared candidates, removed only by writing
//! what the FOON or the lab's lists know.

mod common;

use serde_json::Value;

fn states(o: &Value) -> Vec<String> {
    o["states"]
        .as_array()
        .map(|a| a.iter().map(|s| s.as_str().unwrap().to_string()).collect())
        .unwrap_or_default()
}

/// `1/00a9331933.json` cuts a halved mango to `mango (cut)`: the FOON's cuts
/// of a mango make it halved (and its seed), and `cut` says only that the
/// cut was done. Repaired, the cut makes the mango `chopped`: a cut makes
/// that in the FOON, and the lab's state list takes `halved` to it. The
/// tree then passes the checker's rules, and the later units take the
/// chopped mango.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_halved_mango_a_cut_makes_only_cut_is_chopped() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/00a9331933.json"));
    let units = t.as_array().unwrap();
    let cut = units
        .iter()
        .find(|u| {
            u["motion_node"] == "cut"
                && u["input_nodes"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .any(|o| o["label"] == "mango")
        })
        .expect("the mango's cut stays");
    let mango = cut["output_nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["label"] == "mango")
        .expect("the cut gives the mango");
    assert_eq!(states(mango), ["chopped"], "{t}");
    // No mango is left written `cut` anywhere.
    for u in units {
        for o in u["input_nodes"]
            .as_array()
            .unwrap()
            .iter()
            .chain(u["output_nodes"].as_array().unwrap())
        {
            if o["label"] == "mango" {
                assert!(!states(o).contains(&"cut".to_string()), "{t}");
            }
        }
    }
    let rep = &v["repaired"];
    assert_eq!(rep["faults"].as_array().unwrap().len(), 0, "{v}");
    assert_eq!(rep["executable"], true, "{v}");
}

/// `2/0f72863789.json` blends the banana with the milk, giving back the
/// banana `mixedwithmilk` and the milk `creamy` (states no blend gives in
/// the FOON), and then blends them with the blueberries into a `mixture`.
/// Repaired, the first blend makes the mixture of the banana and the milk,
/// and the second takes it with the blueberries: both blends stay, the
/// tree passes the checker's rules, and the glass gets the whole mixture.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_first_blend_makes_the_mixture_the_second_blends_on() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("2/0f72863789.json"));
    let units = t.as_array().unwrap();
    let blends: Vec<&Value> = units
        .iter()
        .filter(|u| u["motion_node"] == "blend")
        .collect();
    assert_eq!(blends.len(), 2, "{t}");
    let [first] = blends[0]["output_nodes"].as_array().unwrap().as_slice() else {
        panic!("the first blend gives one product: {t}")
    };
    assert_eq!(first["label"], "mixture", "{t}");
    let mut held: Vec<&str> = first["ingredients"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    held.sort_unstable();
    assert_eq!(held, ["banana", "milk"], "{t}");
    assert!(
        blends[1]["input_nodes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|o| o == first),
        "the second blend takes the first's mixture: {t}"
    );
    let rep = &v["repaired"];
    assert_eq!(rep["faults"].as_array().unwrap().len(), 0, "{v}");
    assert_eq!(rep["executable"], true, "{v}");
}
