//! The faults the judges of `d5319c8` found in the repaired shared
//! candidates that repair9 of session 15 takes on (issue 28;
//! /work/judge15/repair-wrong-d5319c8.md): the beet cut `thin` (the
//! checker's rule, cases 02 and 22), the rinse that peels and the toss that
//! dices (case 02), the beet stirred into the dressing and tossed in it
//! again (case 16). Each test reads the repaired tree's JSON on its own
//! terms, not through the repair's code.

mod common;

use common::tree_json::{label, strs};

use serde_json::Value;

fn units(t: &Value) -> &Vec<Value> {
    t.as_array().expect("a unit list")
}

fn nodes<'a>(u: &'a Value, side: &str) -> &'a Vec<Value> {
    u[side].as_array().expect("a node list")
}

fn objects(t: &Value) -> impl Iterator<Item = &Value> {
    units(t).iter().flat_map(|u| {
        nodes(u, "input_nodes")
            .iter()
            .chain(nodes(u, "output_nodes"))
    })
}

/// Case 02: the beet cut `thin`, a word neither the FOON nor the lab's
/// state list writes, is cut in slices, the FOON's word for a thin cut;
/// the repaired tree then passes the checker's rules. (Case 22's beet,
/// `thin` and `sliced` at once, keeps its `thin`: tests/trees_lab.rs.)
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_thin_cut_beet_is_sliced() {
    for tree in ["1/00cd17969f.json"] {
        let (report, t) = common::repaired_with_lab_lists(&common::generated_trees().join(tree));
        let cut = units(&t)
            .iter()
            .find(|u| u["motion_node"] == "cut")
            .unwrap_or_else(|| panic!("{tree}: the cut stays"));
        let beet = nodes(cut, "output_nodes")
            .iter()
            .find(|o| label(o) == "beet")
            .unwrap_or_else(|| panic!("{tree}: the cut gives no beet: {cut}"));
        assert!(
            strs(beet, "states").iter().any(|s| s == "sliced"),
            "{tree}: the cut beet is not sliced: {beet}"
        );
        for o in objects(&t) {
            assert!(
                !strs(o, "states").iter().any(|s| s == "thin"),
                "{tree}: {o} is still `thin`"
            );
        }
        assert_eq!(
            report["repaired"]["sound"], true,
            "{tree}: the repaired tree leaves faults: {}",
            report["repaired"]
        );
    }
}

/// Case 02: the rinse washes and no longer peels; a peel of the washed
/// beet, with a knife or a peeler, comes before the cut; the toss no
/// longer dices the cut beet.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_rinse_only_washes_and_the_toss_does_not_dice() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/00cd17969f.json"));
    let us = units(&t);
    let at = |m: &str| {
        us.iter()
            .position(|u| u["motion_node"] == m)
            .unwrap_or_else(|| panic!("no `{m}` in {t}"))
    };
    let beet_out = |k: usize| -> Vec<String> {
        nodes(&us[k], "output_nodes")
            .iter()
            .find(|o| label(o) == "beet")
            .map(|o| strs(o, "states"))
            .unwrap_or_else(|| panic!("unit {} gives no beet: {}", k + 1, us[k]))
    };
    let (rinse, peel, cut, toss) = (at("rinse"), at("peel"), at("cut"), at("toss"));
    assert!(
        !beet_out(rinse).iter().any(|s| s == "peeled"),
        "the rinse peels: {}",
        us[rinse]
    );
    assert!(
        rinse < peel && peel < cut,
        "the peel is not between the rinse and the cut: {t}"
    );
    assert!(beet_out(peel).iter().any(|s| s == "peeled"), "{}", us[peel]);
    assert!(
        nodes(&us[peel], "input_nodes")
            .iter()
            .any(|o| label(o) == "knife" || label(o) == "peeler"),
        "a raw beet peeled by hand: {}",
        us[peel]
    );
    assert!(
        !beet_out(toss).iter().any(|s| s == "diced"),
        "the toss dices: {}",
        us[toss]
    );
}

/// Case 16: the beet is stirred into the dressing and then tossed in it
/// again. Repaired, no dressing is made of the beet, and the toss takes
/// the beet once: in the bowl, not beside it.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_beet_joins_the_dressing_once() {
    let (report, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("3/00cd17969f.json"));
    for o in objects(&t).filter(|o| label(o) == "dressing") {
        assert!(
            !strs(o, "ingredients").iter().any(|g| g == "beet"),
            "a dressing made of the beet: {o}"
        );
    }
    let toss = units(&t)
        .iter()
        .find(|u| u["motion_node"] == "toss")
        .expect("the toss stays");
    let ins = nodes(toss, "input_nodes");
    assert!(
        !ins.iter().any(|o| label(o) == "beet"),
        "the toss takes the beet beside the bowl: {toss}"
    );
    assert!(
        ins.iter()
            .any(|o| label(o) == "bowl" && strs(o, "ingredients").iter().any(|g| g == "beet")),
        "the tossed bowl holds no beet: {toss}"
    );
    assert_eq!(report["repaired"]["sound"], true, "{}", report["repaired"]);
}

/// Case 08: the berries poured into the blender, blended, then poured in
/// again from the same bowls after the blend. Repaired, each berry goes
/// into the blender once, before the blend, and the dish is the blender
/// holding the blend's product.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_berries_go_into_the_blender_once() {
    let (report, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/1c134d8bda.json"));
    let us = units(&t);
    let blend = us
        .iter()
        .position(|u| u["motion_node"] == "blend")
        .expect("the blend stays");
    for berry in ["blueberry", "blackberry"] {
        let takers: Vec<usize> = us
            .iter()
            .enumerate()
            .filter(|(_, u)| {
                u["motion_node"] != "rinse"
                    && nodes(u, "input_nodes").iter().any(|o| label(o) == berry)
            })
            .map(|(k, _)| k)
            .collect();
        assert_eq!(
            takers.len(),
            1,
            "the {berry} goes in at units {takers:?}: {t}"
        );
        assert!(
            takers[0] < blend,
            "the {berry} goes in after the blend: {t}"
        );
    }
    assert_eq!(
        report["goal_changed"], false,
        "{}",
        report["repaired"]["goal"]
    );
    assert_eq!(report["repaired"]["sound"], true, "{}", report["repaired"]);
}
