//! The faults the judges of `ce5b206` found in the repaired shared
//! candidates (issue 28, session 14; /work/judge14/out-r1.md, out-r2.md):
//! two repairs that harmed (cases 02 and 14) and ingredients added twice
//! (cases 19 and 25). Each test reads the repaired tree's JSON on its own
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

/// Case 14: the pour of the protein took `protein (powder)` and the repair
/// added `proteinpowder` beside it, so the powder went in twice.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_protein_powder_goes_in_once() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("2/117a4f45f2.json"));
    let is_powder = |o: &Value| {
        let l = label(o).replace(' ', "");
        l == "proteinpowder" || (l == "protein" && strs(o, "states").iter().any(|s| s == "powder"))
    };
    let mut pours = 0;
    for u in units(&t) {
        let n = nodes(u, "input_nodes")
            .iter()
            .filter(|o| is_powder(o))
            .count();
        assert!(n <= 1, "a unit takes the protein powder {n} times: {u}");
        pours += n;
    }
    assert_eq!(pours, 1, "{t}");
}

/// Case 02: the toss is of the dressed bowl, and the seasonings go in once,
/// in the units that put them into the bowl.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_toss_works_on_the_dressed_bowl() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("1/00cd17969f.json"));
    let toss = units(&t)
        .iter()
        .find(|u| u["motion_node"] == "toss")
        .expect("the toss stays");
    let seasonings = ["vinegar", "garlic", "oregano", "pepper", "oil"];
    let bowl = nodes(toss, "input_nodes")
        .iter()
        .find(|o| label(o) == "bowl")
        .unwrap_or_else(|| panic!("the toss takes no bowl: {toss}"));
    let held = strs(bowl, "ingredients");
    for s in seasonings.iter().chain(&["beet"]) {
        assert!(
            held.iter().any(|h| h == s),
            "the tossed bowl holds no {s}: {toss}"
        );
    }
    for o in nodes(toss, "input_nodes") {
        assert!(
            !seasonings.contains(&label(o).as_str()),
            "the toss takes {o} beside the bowl that holds it"
        );
    }
    // Each seasoning is taken loose by one unit only.
    for s in seasonings {
        let n = units(&t)
            .iter()
            .filter(|u| nodes(u, "input_nodes").iter().any(|o| label(o) == s))
            .count();
        assert_eq!(n, 1, "{s} is taken by {n} units: {t}");
    }
}

/// No unit takes a blender that already holds the strawberries together
/// with loose strawberries, and gives the blender back holding them: the
/// strawberries put in a second time (cases 19 and 25).
fn strawberries_go_in_once(t: &Value) {
    let blender_with = |o: &Value| {
        label(o) == "blender"
            && strs(o, "ingredients")
                .iter()
                .any(|s| s.starts_with("strawberr"))
    };
    for u in units(t) {
        let ins = nodes(u, "input_nodes");
        let again = ins.iter().any(blender_with)
            && ins.iter().any(|o| label(o).starts_with("strawberr"))
            && nodes(u, "output_nodes").iter().any(blender_with);
        assert!(!again, "the strawberries go in again: {u}");
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_strawberries_go_into_the_blender_once() {
    for tree in ["3/117a4f45f2.json", "4/117a4f45f2.json"] {
        let (_, t) = common::repaired_with_lab_lists(&common::generated_trees().join(tree));
        strawberries_go_in_once(&t);
    }
}

/// Case 25: the pour took `sweetener (ground; in [blender])`, from no unit,
/// beside the blender the sweetener had been added to: two sweeteners on
/// the shopping list.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_sweetener_is_bought_once() {
    let (_, t) =
        common::repaired_with_lab_lists(&common::generated_trees().join("4/117a4f45f2.json"));
    let made: Vec<&Value> = units(&t)
        .iter()
        .flat_map(|u| nodes(u, "output_nodes"))
        .collect();
    let mut bought: Vec<&Value> = units(&t)
        .iter()
        .flat_map(|u| nodes(u, "input_nodes"))
        .filter(|o| label(o) == "sweetener" && !made.contains(o))
        .collect();
    bought.dedup();
    assert_eq!(bought.len(), 1, "{bought:?}");
}

/// Cases 26 and 28: the beet rinsed with cooking spray, the apple washed
/// with a knife; every wash of the FOON takes water.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_wash_is_with_water() {
    for (tree, food, odd) in [
        ("5/00cd17969f.json", "beet", "cooking_spray"),
        ("5/0de6cbc2be.json", "apple", "knife"),
    ] {
        let (_, t) = common::repaired_with_lab_lists(&common::generated_trees().join(tree));
        let wash = units(&t)
            .iter()
            .find(|u| {
                (u["motion_node"] == "rinse" || u["motion_node"] == "wash")
                    && nodes(u, "input_nodes").iter().any(|o| label(o) == food)
            })
            .unwrap_or_else(|| panic!("the {food} is washed: {t}"));
        let ins = nodes(wash, "input_nodes");
        assert!(ins.iter().any(|o| label(o) == "water"), "{wash}");
        assert!(!ins.iter().any(|o| label(o) == odd), "{wash}");
    }
}

/// Cases 19 and 30 (judged at `fbe2084`): a pick-and-place gives the
/// strawberries `in [blender]` without the blender, and a later unit puts
/// them into the blender again. A unit puts them in when it gives them in
/// the blender, or gives the blender holding them from no blender that did.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_strawberries_enter_the_blender_in_one_unit() {
    let holds = |o: &Value| {
        label(o) == "blender"
            && strs(o, "ingredients")
                .iter()
                .any(|s| s.starts_with("strawberr"))
    };
    let in_blender = |o: &Value| {
        label(o).starts_with("strawberr")
            && o["container"].as_str().map(str::to_lowercase).as_deref() == Some("blender")
    };
    for tree in ["3/117a4f45f2.json", "5/117a4f45f2.json"] {
        let (_, t) = common::repaired_with_lab_lists(&common::generated_trees().join(tree));
        let placing: Vec<usize> = units(&t)
            .iter()
            .enumerate()
            .filter(|(_, u)| {
                let ins = nodes(u, "input_nodes");
                let outs = nodes(u, "output_nodes");
                let given_in = outs.iter().any(in_blender) && !ins.iter().any(in_blender);
                let filled = outs.iter().any(holds) && !ins.iter().any(holds);
                given_in || filled
            })
            .map(|(k, _)| k + 1)
            .collect();
        assert_eq!(
            placing.len(),
            1,
            "{tree}: units {placing:?} put the strawberries in: {t}"
        );
    }
}
