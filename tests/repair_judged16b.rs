//! The faults the judges of `a895b4f` found in repaired trees that repair13
//! of session 16 takes on (issue 28; /work/judge16/repair-wrong-a895b4f.md,
//! cases 11 and 17). Each test reads the repaired tree's JSON on its own
//! terms, not through the repair's code.

mod common;

use common::tree_json::{label, strs};

use serde_json::Value;

fn objects(u: &Value) -> impl Iterator<Item = &Value> {
    ["input_nodes", "output_nodes"]
        .into_iter()
        .flat_map(move |k| u[k].as_array().into_iter().flatten())
}

/// Case 17: the siphon put a drinking straw (`straw (whipped)`) into the
/// avocado shake. No unit takes a straw, no vessel or drink holds one, and
/// the drink still holds everything else the blender had.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_straw_goes_into_the_avocado_shake() {
    let tree = common::generated_trees().join("3").join("08f04b3cb4.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    for (k, u) in units.iter().enumerate() {
        for o in objects(u) {
            assert_ne!(label(o), "straw", "unit {}: {o}", k + 1);
            assert!(
                !strs(o, "ingredients").iter().any(|i| i == "straw"),
                "unit {} holds a straw: {o}",
                k + 1
            );
        }
    }
    let drink = units
        .iter()
        .flat_map(|u| u["output_nodes"].as_array().into_iter().flatten())
        .find(|o| label(o) == "avocadomilk")
        .expect("the blend makes avocadomilk");
    let made_of = strs(drink, "ingredients");
    for food in ["avocado", "milk", "ice", "vanill", "sugarmill"] {
        assert!(
            made_of.iter().any(|f| f == food),
            "the drink lost {food}: {drink}"
        );
    }
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 11: the `remove` took a `seed` from the shopping list beside the
/// halved avocado and gave both back as it took them. The seed comes out of
/// the avocado: the remove takes an avocado holding it and gives the
/// avocado without it and the seed; no seed is bought, and no unit gives
/// back exactly what it took.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_seed_comes_out_of_the_avocado() {
    let tree = common::generated_trees().join("2").join("08f04b3cb4.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    let remove = units
        .iter()
        .find(|u| u["motion_node"] == "remove")
        .expect("the tree keeps its remove");
    let ins = remove["input_nodes"].as_array().expect("inputs");
    let outs = remove["output_nodes"].as_array().expect("outputs");
    assert!(
        !ins.iter().any(|o| label(o) == "seed"),
        "the seed is bought: {remove}"
    );
    assert!(
        ins.iter()
            .any(|o| label(o) == "avocado" && strs(o, "ingredients").contains(&"seed".into())),
        "no avocado with its seed goes in: {remove}"
    );
    assert!(
        outs.iter()
            .any(|o| label(o) == "avocado" && strs(o, "ingredients").is_empty()),
        "no avocado without its seed comes out: {remove}"
    );
    assert!(outs.iter().any(|o| label(o) == "seed"), "no seed: {remove}");
    for (k, u) in units.iter().enumerate() {
        let mut i: Vec<String> = u["input_nodes"]
            .as_array()
            .into_iter()
            .flatten()
            .map(Value::to_string)
            .collect();
        let mut o: Vec<String> = u["output_nodes"]
            .as_array()
            .into_iter()
            .flatten()
            .map(Value::to_string)
            .collect();
        i.sort();
        o.sort();
        assert_ne!(i, o, "unit {} changes nothing: {u}", k + 1);
    }
    let bought: Vec<String> = report["repaired"]["at_hand"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|o| o.to_string())
        .collect();
    assert!(
        !bought
            .iter()
            .any(|o| o.contains("\"seed\"") && !o.contains("avocado")),
        "a seed is bought: {bought:?}"
    );
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}
