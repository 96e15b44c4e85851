//! The faults the judges of `a895b4f` found in the repaired `00a9331933`
//! and `0f72863789` smoothies that repair12 of session 16 takes on (issue
//! 28; /work/judge16/repair-wrong-a895b4f.md, cases 06, 09, 15 and 21).
//! Each test reads the repaired tree's JSON on its own terms, not through
//! the repair's code.

mod common;

use common::tree_json::label;

use serde_json::Value;
use std::path::Path;

fn place(o: &Value) -> String {
    o["container"].as_str().unwrap_or_default().to_lowercase()
}

fn units(t: &Value) -> &Vec<Value> {
    t.as_array().expect("a list of units")
}

fn objects<'a>(u: &'a Value, side: &str) -> &'a Vec<Value> {
    u[side].as_array().expect("a list of objects")
}

/// The repaired tree with the lab's lists and, when given, the recipe: the
/// report and the tree (as `common::repaired_with_lab_lists`, with
/// `--recipe`).
fn repaired(tree: &Path, recipe: Option<&Path>) -> (Value, Value) {
    common::repaired_with_lab_lists_for(tree, recipe)
}

fn recipe() -> std::path::PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("recipes/drinks/00a9331933.json")
}

/// Whether unit `k`'s input `x` is an output of an earlier unit.
fn made_before(t: &Value, k: usize, x: &Value) -> bool {
    units(t)[..k]
        .iter()
        .any(|u| objects(u, "output_nodes").iter().any(|o| o == x))
}

/// Case 06: the banana and blueberries the blends take in the blender are
/// the ones the pour put there, not bought a second time.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_blends_take_the_fruit_the_pour_put_in() {
    let tree = common::generated_trees().join("1/0f72863789.json");
    let (report, t) = repaired(&tree, None);
    for (k, u) in units(&t).iter().enumerate() {
        for x in objects(u, "input_nodes") {
            if place(x) == "blender" && ["banana", "blueberries"].contains(&label(x).as_str()) {
                assert!(
                    made_before(&t, k, x),
                    "unit {} takes {x} from the shopping list",
                    k + 1
                );
            }
        }
    }
    assert_eq!(
        report["repaired"]["executable"], true,
        "{}",
        report["repaired"]
    );
}

/// Cases 09 and 21: no blend or pulse gives back each object as it took
/// it; one blend makes the drink.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_blend_gives_the_blender_back_unchanged() {
    for set in ["2", "4"] {
        let tree = common::generated_trees().join(set).join("00a9331933.json");
        let (report, t) = repaired(&tree, Some(&recipe()));
        for (k, u) in units(&t).iter().enumerate() {
            let m = u["motion_node"].as_str().unwrap_or_default();
            if m != "blend" && m != "pulse" {
                continue;
            }
            let ins = objects(u, "input_nodes");
            let idle = objects(u, "output_nodes").iter().all(|o| ins.contains(o));
            assert!(
                !idle,
                "set {set}: unit {} ({m}) changes nothing: {u}",
                k + 1
            );
        }
        assert_eq!(report["goal_changed"], false, "set {set}");
        assert_eq!(report["repaired"]["executable"], true, "set {set}");
    }
}

/// Cases 09 and 15: with the recipe given, the mango (and in 15 the
/// blueberry) it asks for goes into the blender before the last blend,
/// and that blend's drink holds it.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_requested_fruit_joins_the_blend() {
    for (set, foods) in [("2", &["mango"][..]), ("3", &["mango", "blueberry"][..])] {
        let tree = common::generated_trees().join(set).join("00a9331933.json");
        let (report, t) = repaired(&tree, Some(&recipe()));
        assert_eq!(
            report["recipe_unused"].as_array().map(Vec::len),
            Some(0),
            "set {set}: {}",
            report["recipe_unused"]
        );
        let last = units(&t).last().expect("a unit");
        for food in foods {
            let into_blender = objects(last, "input_nodes")
                .iter()
                .any(|x| label(x) == *food && place(x) == "blender");
            assert!(
                into_blender,
                "set {set}: the last unit takes no {food} in the blender: {last}"
            );
            let held = objects(last, "output_nodes").iter().any(|o| {
                o["ingredients"]
                    .as_array()
                    .is_some_and(|a| a.iter().any(|g| g.as_str() == Some(food)))
            });
            assert!(
                held,
                "set {set}: nothing the last unit gives holds {food}: {last}"
            );
        }
        assert_eq!(report["goal_changed"], false, "set {set}");
        assert_eq!(report["repaired"]["executable"], true, "set {set}");
    }
}

/// Case 09: the yogurt goes from its bowl into the blender, not onto the
/// cutting board, and the yogurt the pulse takes in the blender is the
/// one a unit put there.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_yogurt_goes_straight_into_the_blender() {
    let tree = common::generated_trees().join("2/00a9331933.json");
    let (_, t) = repaired(&tree, Some(&recipe()));
    for (k, u) in units(&t).iter().enumerate() {
        for o in objects(u, "output_nodes") {
            let on_board = place(o) == "cuttingboard"
                || (label(o) == "cuttingboard"
                    && o["ingredients"]
                        .as_array()
                        .is_some_and(|a| a.iter().any(|g| g == "yogurt")));
            assert!(
                !(on_board && (label(o) == "yogurt" || label(o) == "cuttingboard")),
                "unit {} puts the yogurt on the cutting board: {o}",
                k + 1
            );
        }
        for x in objects(u, "input_nodes") {
            if label(x) == "yogurt" && place(x) == "blender" {
                assert!(made_before(&t, k, x), "unit {} takes {x} bought", k + 1);
            }
        }
    }
}

/// Case 15: every blend that gives the blender makes something new (none
/// only carries the milk in), and the last blend does not take the banana
/// again: any banana it takes is the one an earlier unit put into the
/// blender (since session 17 the pour puts the sliced banana itself there,
/// the bowl's "blend" folded into this one).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn each_blend_of_the_blender_blends_and_the_banana_goes_in_once() {
    let tree = common::generated_trees().join("3/00a9331933.json");
    let (report, t) = repaired(&tree, Some(&recipe()));
    for (k, u) in units(&t).iter().enumerate() {
        let m = u["motion_node"].as_str().unwrap_or_default();
        let outs = objects(u, "output_nodes");
        if !(m == "blend" || m == "pulse") || !outs.iter().any(|o| label(o) == "blender") {
            continue;
        }
        let ins: Vec<String> = objects(u, "input_nodes").iter().map(label).collect();
        assert!(
            outs.iter().any(|o| !ins.contains(&label(o))),
            "unit {} ({m}) makes nothing new: {u}",
            k + 1
        );
    }
    let n = units(&t).len();
    let last = units(&t).last().expect("a unit");
    assert!(
        !objects(last, "input_nodes")
            .iter()
            .any(|x| label(x) == "banana" && !(place(x) == "blender" && made_before(&t, n - 1, x))),
        "the last unit takes the banana again: {last}"
    );
    assert_eq!(report["goal_changed"], false);
    assert_eq!(report["repaired"]["executable"], true);
}

/// Case 21: no unit gives a bowl holding foods no bowl it took held (the
/// bowl of blueberries that came to hold banana and yogurt, nothing moved).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_bowl_gains_foods_nothing_put_in() {
    let tree = common::generated_trees().join("4/00a9331933.json");
    let (report, t) = repaired(&tree, Some(&recipe()));
    let held = |o: &Value| -> Vec<String> {
        o["ingredients"].as_array().map_or_else(Vec::new, |a| {
            a.iter()
                .filter_map(|g| g.as_str().map(str::to_lowercase))
                .collect()
        })
    };
    for (k, u) in units(&t).iter().enumerate() {
        let had: Vec<String> = objects(u, "input_nodes")
            .iter()
            .filter(|i| label(i) == "bowl")
            .flat_map(held)
            .collect();
        for o in objects(u, "output_nodes")
            .iter()
            .filter(|o| label(o) == "bowl")
        {
            // A food moved in is an input of the unit.
            let brought = |g: &String| {
                had.contains(g) || objects(u, "input_nodes").iter().any(|i| &label(i) == g)
            };
            assert!(
                had.is_empty() || held(o).iter().all(brought),
                "unit {} gives {o}, holding foods no bowl it took held: {u}",
                k + 1
            );
        }
    }
    assert_eq!(report["repaired"]["executable"], true);
}
