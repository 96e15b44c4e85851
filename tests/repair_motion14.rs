//! Units that move nothing or make a food from nothing, left in repaired
//! trees at session 14 (issue 28): the judges of `ce5b206` counted them as
//! motion faults in cases 06, 07 and 22.

mod common;

use serde_json::Value;

fn objects<'a>(u: &'a Value, side: &str) -> &'a [Value] {
    u[side].as_array().map(|a| a.as_slice()).unwrap_or(&[])
}

fn states(o: &Value) -> Vec<&str> {
    o["states"]
        .as_array()
        .map(|a| a.iter().filter_map(|s| s.as_str()).collect())
        .unwrap_or_default()
}

/// `1/0f72863789.json` ended with a pour taking the glass of the mixture and
/// the mixture in the glass and giving back the mixture in the glass: the
/// serving pour before it had already made that. Repaired, no unit gives
/// only what it took, the last unit is the serving pour (it takes the
/// mixture in the blender), and the tree's goal is still the mixture in
/// the glass.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_smoothie_is_poured_into_the_glass_once() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/0f72863789.json"));
    let units = t.as_array().unwrap();
    for (n, u) in units.iter().enumerate() {
        if u["motion_node"] != "pour" {
            continue;
        }
        let ins = objects(u, "input_nodes");
        let restated = objects(u, "output_nodes").iter().all(|o| ins.contains(o));
        assert!(!restated, "unit {} gives only what it took: {t}", n + 1);
    }
    let last = units.last().unwrap();
    assert_eq!(last["motion_node"], "pour", "{t}");
    assert!(
        objects(last, "input_nodes")
            .iter()
            .any(|o| o["label"] == "mixture" && o["container"] == "blender"),
        "the last unit serves the blender's mixture: {t}"
    );
    let goal = &v["repaired"]["goal"];
    assert_eq!(goal["label"], "mixture", "{v}");
    assert_eq!(goal["container"], "glass", "{v}");
}

/// `1/117a4f45f2.json` put the halved strawberries in the blender and then
/// poured the strawberries already in the blender into the empty blender.
/// Repaired, one unit takes the strawberries, and it gives the blender
/// holding them.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_strawberries_go_into_the_blender_once() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/117a4f45f2.json"));
    let takers: Vec<&Value> = t
        .as_array()
        .unwrap()
        .iter()
        .filter(|u| {
            objects(u, "input_nodes")
                .iter()
                .any(|o| o["label"] == "strawberry")
        })
        .collect();
    assert_eq!(takers.len(), 1, "{t}");
    assert!(
        objects(takers[0], "output_nodes").iter().any(|o| {
            o["label"] == "blender"
                && o["ingredients"]
                    .as_array()
                    .is_some_and(|a| a.iter().any(|i| i == "strawberry"))
        }),
        "{t}"
    );
}

/// `4/00cd17969f.json`'s oregano sprinkle gave a seasoned beet and took no
/// beet. Repaired, every unit that gives a seasoned beet (holding
/// something) takes one, and the oregano
/// sprinkle takes the beet the cut made (cut in pieces).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_oregano_seasons_the_cut_beet() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("4/00cd17969f.json"));
    let units = t.as_array().unwrap();
    for (n, u) in units.iter().enumerate() {
        // A beet given seasoned (holding something) is worked by the unit,
        // so the unit takes one.
        let takes = objects(u, "input_nodes")
            .iter()
            .any(|o| o["label"] == "beet");
        let worked = objects(u, "output_nodes").iter().any(|o| {
            o["label"] == "beet" && o["ingredients"].as_array().is_some_and(|a| !a.is_empty())
        });
        assert!(
            !worked || takes,
            "unit {} works a beet it does not take: {t}",
            n + 1
        );
    }
    let sprinkle = units
        .iter()
        .find(|u| {
            u["motion_node"] == "sprinkle"
                && objects(u, "input_nodes")
                    .iter()
                    .any(|o| o["label"] == "oregano")
        })
        .expect("the oregano is sprinkled");
    let beet = objects(sprinkle, "input_nodes")
        .iter()
        .find(|o| o["label"] == "beet")
        .expect("the sprinkle takes the beet");
    assert!(states(beet).contains(&"cut in pieces"), "{t}");
}
