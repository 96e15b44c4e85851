//! A fruit is blended without its skin (issue 28, session 13): an avocado
//! slit and put into the blender is prepared first through the FOON's own
//! units (pulled apart, peeled, sliced), each named with its FOON line; an
//! avocado the FOON does not know how to go on from (`half`), or a mango
//! whose FOON preparation the tree's next step cannot follow, gets no FOON
//! preparation (since session 15 its flesh is scooped out instead:
//! `tests/repair_judged15.rs`).

mod common;

use serde_json::Value;

/// The report (JSON) and the repaired tree of one shared candidate.
fn repaired(name: &str) -> (Value, Vec<Value>) {
    let (v, t) = common::repaired_with_lab_lists(&common::generated_trees().join(name));
    (v, t.as_array().unwrap().clone())
}

fn states(o: &Value) -> Vec<String> {
    o["states"]
        .as_array()
        .map(|a| a.iter().map(|s| s.as_str().unwrap().to_string()).collect())
        .unwrap_or_default()
}

/// The fruit `label` as each unit puts it into the blender: (unit index,
/// its states as the unit takes it).
fn put_into_blender(units: &[Value], label: &str) -> Vec<(usize, Vec<String>)> {
    units
        .iter()
        .enumerate()
        .filter(|(_, u)| {
            u["output_nodes"].as_array().unwrap().iter().any(|o| {
                o["label"] == "blender"
                    && o["ingredients"]
                        .as_array()
                        .is_some_and(|a| a.iter().any(|s| s == label))
            })
        })
        .filter_map(|(k, u)| {
            u["input_nodes"]
                .as_array()
                .unwrap()
                .iter()
                .find(|o| o["label"] == label && o["container"] != "blender")
                .map(|o| (k, states(o)))
        })
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_slit_avocado_is_pulled_apart_peeled_and_sliced_before_the_blender() {
    let (v, units) = repaired("5/08f04b3cb4.json");
    let into = put_into_blender(&units, "avocado");
    assert_eq!(into.len(), 1, "{units:?}");
    let (k, st) = &into[0];
    for skin_on in ["slit", "halved", "whole", "unpeeled"] {
        assert!(!st.iter().any(|s| s == skin_on), "in its skin: {st:?}");
    }
    let before: Vec<&str> = units[..*k]
        .iter()
        .map(|u| u["motion_node"].as_str().unwrap())
        .collect();
    assert!(before.contains(&"peel"), "{before:?}");
    // The fix names each FOON unit by its line: the line is that motion's.
    let foon = std::fs::read_to_string(common::shared_data().join("FOON.txt")).unwrap();
    let foon: Vec<&str> = foon.lines().collect();
    let fix = v["fixes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["fix"].as_str().unwrap())
        .find(|f| f.contains("own preparation"))
        .expect("the preparation is a fix");
    let mut named = 0;
    for motion in ["pull apart", "peel", "slice"] {
        let at = fix
            .find(&format!("{motion} ("))
            .unwrap_or_else(|| panic!("{motion} named: {fix}"));
        let rest = &fix[at..];
        let line: usize = rest[rest.find("FOON.txt:").unwrap() + 9..]
            .chars()
            .take_while(char::is_ascii_digit)
            .collect::<String>()
            .parse()
            .unwrap();
        assert_eq!(foon[line - 1], format!("M\t{motion}"), "{fix}");
        named += 1;
    }
    assert_eq!(named, 3);
    assert!(
        v["left"]
            .as_array()
            .unwrap()
            .iter()
            .all(|l| l["kind"] != "state"),
        "{}",
        v["left"]
    );
}

/// Since session 15 the half's flesh is scooped out with a spoon
/// (`tests/repair_judged15.rs`); no FOON preparation is invented for it.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_avocado_half_the_foon_does_not_know_gets_no_foon_preparation() {
    let (_, units) = repaired("4/08f04b3cb4.json");
    // No FOON step invented: the half goes to the scoop as the tree wrote it.
    assert!(units.iter().all(|u| u["motion_node"] != "peel"));
    assert!(units.iter().any(|u| {
        u["motion_node"] == "scoop"
            && u["input_nodes"]
                .as_array()
                .unwrap()
                .iter()
                .any(|o| o["label"] == "avocado" && states(o) == ["half"])
    }));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_mango_half_whose_foon_way_the_tree_cannot_take_is_not_forced_in() {
    let (v, units) = repaired("4/00a9331933.json");
    // The FOON's way is not forced in; since session 15 the mango's
    // flesh is scooped out instead (`tests/repair_judged15.rs`).
    assert!(units.iter().all(|u| u["motion_node"] != "cut off skin"));
    // The checker's rules are not loosened: the repaired tree still passes.
    assert_eq!(v["repaired"]["faults"].as_array().unwrap().len(), 0);
}

/// Judged harmful at seed 2836 (case 05, `2/08f04b3cb4`): the tree takes the
/// stone out of the slit avocado (`remove`) and then moves it into the
/// blender; the FOON's pull apart, peel and slice were inserted before the
/// move, so after the stone's removal, from an avocado still closed. The
/// tree's own work on the fruit comes first: no FOON step is inserted after
/// it (since session 15 the FOON's pull apart goes before that work).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_step_that_opens_the_fruit_comes_after_the_trees_own_work_on_it() {
    let (_, units) = repaired("2/08f04b3cb4.json");
    let motions: Vec<&str> = units
        .iter()
        .map(|u| u["motion_node"].as_str().unwrap())
        .collect();
    let remove = motions.iter().position(|&m| m == "remove");
    let opened = motions.iter().position(|&m| m == "pull apart");
    if let (Some(r), Some(p)) = (remove, opened) {
        assert!(
            p < r,
            "the stone is taken out before the fruit is opened: {motions:?}"
        );
    }
}
