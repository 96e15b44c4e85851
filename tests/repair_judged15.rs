//! The faults the judges of `d5319c8` found in the repaired shared
//! candidates (issue 28, session 15; /work/judge15/repair-wrong-d5319c8.md):
//! an avocado or a mango put into the blender opened but in its skin
//! (cases 11, 21, 23), the cut banana rinsed in its bowl (06), the milk
//! taken from its cup twice (21). Each test reads the repaired tree's JSON on its own
//! terms, not through the repair's code.

mod common;

use common::tree_json::strs;

use serde_json::Value;

fn units(t: &Value) -> &Vec<Value> {
    t.as_array().expect("a unit list")
}

fn nodes<'a>(u: &'a Value, side: &str) -> &'a Vec<Value> {
    u[side].as_array().expect("a node list")
}

fn motion(u: &Value) -> &str {
    u["motion_node"].as_str().unwrap_or_default()
}

/// The states that say a fruit still has its skin on.
fn skin_on(s: &str) -> bool {
    s == "whole" || s == "slit" || s == "unpeeled" || s.starts_with("half")
}

/// Each unit that puts `label` into the blender from elsewhere: (unit
/// index, the object as the unit takes it).
fn put_into_blender<'a>(t: &'a Value, label: &str) -> Vec<(usize, &'a Value)> {
    units(t)
        .iter()
        .enumerate()
        .filter(|(_, u)| {
            nodes(u, "output_nodes").iter().any(|o| {
                o["label"] == "blender" && strs(o, "ingredients").iter().any(|g| g == label)
            })
        })
        .filter_map(|(k, u)| {
            nodes(u, "input_nodes")
                .iter()
                .find(|o| o["label"] == label && o["container"] != "blender")
                .map(|o| (k, o))
        })
        .collect()
}

/// What the repair says it left of kind `state` (a fruit in its skin).
fn left_in_skin(v: &Value) -> Vec<&Value> {
    v["left"]
        .as_array()
        .expect("left")
        .iter()
        .filter(|l| l["kind"] == "state")
        .collect()
}

/// The unit before `k` that makes `o` (same label, states and container).
fn maker<'a>(t: &'a Value, k: usize, o: &Value) -> Option<&'a Value> {
    units(t)[..k].iter().rev().find(|u| {
        nodes(u, "output_nodes").iter().any(|p| {
            p["label"] == o["label"]
                && strs(p, "states") == strs(o, "states")
                && p["container"] == o["container"]
        })
    })
}

/// Case 11: the slit avocado's stone is taken out (`remove`) and the
/// avocado goes into the blender slit, skin on. A cook pulls it apart
/// before the stone comes out, and peels and cuts it before it goes in.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_avocado_is_opened_before_its_stone_comes_out_and_peeled_before_the_blender() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("2/08f04b3cb4.json"));
    let into = put_into_blender(&t, "avocado");
    assert_eq!(into.len(), 1, "{t}");
    let (k, fruit) = into[0];
    let st = strs(fruit, "states");
    assert!(!st.iter().any(|s| skin_on(s)), "in its skin: {st:?}");
    let motions: Vec<&str> = units(&t).iter().map(motion).collect();
    let remove = motions
        .iter()
        .position(|&m| m == "remove")
        .expect("the stone still comes out");
    let opened = motions
        .iter()
        .position(|&m| m == "pull apart")
        .expect("opened");
    let peeled = motions.iter().position(|&m| m == "peel").expect("peeled");
    assert!(
        opened < remove && remove < peeled && peeled < k,
        "{motions:?}"
    );
    // The remove works on the opened avocado, and gives the seed.
    let r = &units(&t)[remove];
    assert!(
        nodes(r, "input_nodes")
            .iter()
            .any(|o| o["label"] == "avocado" && strs(o, "states").contains(&"halved".to_string())),
        "{r}"
    );
    assert!(left_in_skin(&v).is_empty(), "{}", v["left"]);
    assert_eq!(v["repaired"]["executable"], true);
}

/// Case 23: the avocado `half` (a state no FOON object has) goes into the
/// blender in its skin. Its flesh is scooped out with a spoon first.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_avocado_half_is_scooped_out_of_its_skin_before_the_blender() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("4/08f04b3cb4.json"));
    let into = put_into_blender(&t, "avocado");
    assert_eq!(into.len(), 1, "{t}");
    let (k, fruit) = into[0];
    assert!(!strs(fruit, "states").iter().any(|s| skin_on(s)), "{fruit}");
    let scoop = maker(&t, k, fruit).expect("something gives the flesh to the move");
    assert_eq!(motion(scoop), "scoop", "{scoop}");
    assert!(
        nodes(scoop, "input_nodes")
            .iter()
            .any(|o| o["label"] == "spoon")
    );
    assert!(
        nodes(scoop, "input_nodes")
            .iter()
            .any(|o| o["label"] == "avocado" && strs(o, "states") == ["half"]),
        "the scoop takes the half as the tree made it: {scoop}"
    );
    assert!(left_in_skin(&v).is_empty(), "{}", v["left"]);
    assert_eq!(v["repaired"]["executable"], true);
}

/// Case 21: the mango comes halved and goes into the blender so. Its flesh
/// is scooped out; the tree still passes the checker's rules.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_mango_half_is_scooped_out_of_its_skin_and_the_tree_still_passes() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("4/00a9331933.json"));
    let into = put_into_blender(&t, "mango");
    assert_eq!(into.len(), 1, "{t}");
    let (k, fruit) = into[0];
    assert!(!strs(fruit, "states").iter().any(|s| skin_on(s)), "{fruit}");
    let scoop = maker(&t, k, fruit).expect("something gives the flesh to the move");
    assert_eq!(motion(scoop), "scoop", "{scoop}");
    assert!(left_in_skin(&v).is_empty(), "{}", v["left"]);
    assert_eq!(v["repaired"]["faults"].as_array().unwrap().len(), 0);
}

/// Case 06: the peeled banana, cut in pieces, is rinsed in its bowl with no
/// water. A cook washes the banana as it came, with water, before peeling
/// it; the pieces go on as the cut left them.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_rinse_of_the_cut_banana_goes_on_the_whole_banana_before_it_is_peeled() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/0f72863789.json"));
    let us = units(&t);
    let rinses: Vec<usize> = (0..us.len())
        .filter(|&k| motion(&us[k]) == "rinse")
        .collect();
    assert_eq!(rinses.len(), 1, "one rinse: {t}");
    let r = &us[rinses[0]];
    assert!(
        nodes(r, "input_nodes")
            .iter()
            .any(|o| o["label"] == "water"),
        "{r}"
    );
    let banana = nodes(r, "input_nodes")
        .iter()
        .find(|o| o["label"] == "banana")
        .expect("the rinse washes the banana");
    assert_eq!(strs(banana, "states"), ["whole"], "{r}");
    let peel = (0..us.len())
        .find(|&k| motion(&us[k]) == "peel")
        .expect("peeled");
    assert!(rinses[0] < peel, "{t}");
    // No later unit takes a washed banana that was cut before the wash.
    for u in &us[peel..] {
        for o in nodes(u, "input_nodes") {
            let st = strs(o, "states");
            assert!(
                !(o["label"] == "banana" && st.contains(&"washed".to_string()) && st.len() == 1),
                "{u}"
            );
        }
    }
    assert_eq!(v["repaired"]["executable"], true);
    assert_eq!(v["repaired"]["faults"].as_array().unwrap().len(), 0);
}

/// Case 21: the milk is poured from its cup into the bowl, and the blend
/// later takes `milk (liquid; in [cup])` again. The milk goes in once.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_milk_poured_from_its_cup_is_not_taken_from_the_cup_again() {
    let (v, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("4/00a9331933.json"));
    let takers: Vec<&str> = units(&t)
        .iter()
        .filter(|u| {
            nodes(u, "input_nodes")
                .iter()
                .any(|o| o["label"] == "milk" && o["container"] == "cup")
        })
        .map(motion)
        .collect();
    assert_eq!(takers, ["pour"], "{t}");
    assert_eq!(v["repaired"]["faults"].as_array().unwrap().len(), 0);
}
