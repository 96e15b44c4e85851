//! The faults the judges of `8c6b9c1` found in repaired trees that repairC
//! of session 17 takes on (issue 28; /work/jout17/r1.md case 14,
//! /work/jout17/r2.md case 22). Each test reads the repaired tree's JSON on
//! its own terms, not through the repair's code.

mod common;

use serde_json::Value;

fn key(s: &str) -> String {
    s.trim().to_lowercase()
}

fn label(o: &Value) -> String {
    key(o["label"].as_str().unwrap_or_default())
}

fn set(o: &Value, k: &str) -> Vec<String> {
    let mut v: Vec<String> = o[k].as_array().map_or_else(Vec::new, |a| {
        a.iter().filter_map(|s| s.as_str().map(key)).collect()
    });
    v.sort();
    v.dedup();
    v
}

fn place(o: &Value) -> Option<String> {
    o["container"].as_str().map(key)
}

fn nodes<'a>(u: &'a Value, k: &str) -> Vec<&'a Value> {
    u[k].as_array().into_iter().flatten().collect()
}

/// The same object: label, states and contents as sets, and place.
fn same(a: &Value, b: &Value) -> bool {
    label(a) == label(b)
        && set(a, "states") == set(b, "states")
        && set(a, "ingredients") == set(b, "ingredients")
        && place(a) == place(b)
}

/// Case 14: the pour of milk gave `milk (liquid; in [blender])`, which no
/// unit took, and the blend took `liquid (milk; in [blender])` from the
/// shopping list: the milk bought twice. Every object in the blender that
/// a unit takes, naming milk in its label or its states, is one an earlier
/// unit gives, and the milk is bought once.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_protein_smoothies_milk_is_bought_once() {
    let tree = common::generated_trees().join("2").join("117a4f45f2.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    let names_milk = |o: &Value| label(o) == "milk" || set(o, "states").contains(&"milk".into());
    for (k, u) in units.iter().enumerate() {
        for i in nodes(u, "input_nodes") {
            if names_milk(i) && place(i).as_deref() == Some("blender") {
                let given = units[..k]
                    .iter()
                    .any(|v| nodes(v, "output_nodes").iter().any(|o| same(o, i)));
                assert!(
                    given,
                    "unit {} takes {i}, which no earlier unit gives",
                    k + 1
                );
            }
        }
    }
    let bought: Vec<&Value> = report["repaired"]["at_hand"]
        .as_array()
        .expect("at_hand")
        .iter()
        .filter(|o| names_milk(o))
        .collect();
    assert_eq!(bought.len(), 1, "milk bought as {bought:?}");
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 22: the last pour took the dressed bowl and the beet in it, and
/// gave both back, the beet only now "containing" the vinegar the bowl had
/// held since its own pour: a pour that moves nothing. No unit only writes
/// into a food's contents what the vessel it is in already held; the dish
/// still holds the vinegar, and the vinegar is poured in once.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_beet_salad_has_no_pour_that_moves_nothing() {
    let tree = common::generated_trees().join("4").join("00cd17969f.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    for (k, u) in units.iter().enumerate() {
        let ins = nodes(u, "input_nodes");
        let restated = |o: &Value| {
            ins.iter().any(|i| same(i, o))
                || ins.iter().any(|i| {
                    label(i) == label(o)
                        && set(i, "states") == set(o, "states")
                        && place(i) == place(o)
                        && set(i, "ingredients")
                            .iter()
                            .all(|g| set(o, "ingredients").contains(g))
                        && set(o, "ingredients").iter().all(|g| {
                            set(i, "ingredients").contains(g)
                                || ins.iter().any(|v| {
                                    Some(label(v)) == place(o) && set(v, "ingredients").contains(g)
                                })
                        })
                })
        };
        let outs = nodes(u, "output_nodes");
        let only_restates = outs.iter().all(|o| restated(o))
            && ins
                .iter()
                .all(|i| outs.iter().any(|o| label(o) == label(i)));
        assert!(!only_restates, "unit {} moves nothing: {u}", k + 1);
    }
    let dish = &nodes(units.last().expect("a unit"), "output_nodes")[0];
    assert!(
        set(dish, "ingredients").contains(&"vinegar".into()),
        "{dish}"
    );
    let pours = units
        .iter()
        .filter(|u| {
            nodes(u, "input_nodes")
                .iter()
                .any(|i| label(i) == "vinegar")
        })
        .count();
    assert_eq!(pours, 1, "vinegar poured in {pours} times");
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}
