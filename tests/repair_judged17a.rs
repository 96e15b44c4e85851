//! The faults the judges of `4e7ae6e` found in repaired trees that repairA
//! of session 17 takes on (issue 28; /work/judge17/repair-wrong.md, cases
//! 20 and 15). Each test reads the repaired tree's JSON on its own terms,
//! not through the repair's code.

mod common;

use common::tree_json::{label, nodes};

use serde_json::Value;
use std::path::Path;

fn place(o: &Value) -> String {
    o["container"].as_str().unwrap_or_default().to_lowercase()
}

fn holds(o: &Value, food: &str) -> bool {
    o["ingredients"]
        .as_array()
        .into_iter()
        .flatten()
        .any(|g| g.as_str().is_some_and(|g| g.eq_ignore_ascii_case(food)))
}

fn units(t: &Value) -> &Vec<Value> {
    t.as_array().expect("a list of units")
}

/// The repaired tree with the lab's lists and the recipe: the report and
/// the tree (as `common::repaired_with_lab_lists`, with `--recipe`).
fn repaired_with_recipe(tree: &Path, recipe: &Path) -> (Value, Value) {
    common::repaired_with_lab_lists_for(tree, Some(recipe))
}

/// Case 20: no vessel comes out inside the vessel it was emptied into,
/// holding the same food: in no unit is a vessel (a label some object of
/// the tree is in) in [B] holding a food that an object of label B of the
/// same unit holds too. A product in its blender is no vessel.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_vessel_sits_in_the_vessel_it_was_emptied_into() {
    let tree = common::generated_trees().join("3/1c134d8bda.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let vessels: Vec<String> = units(&t)
        .iter()
        .flat_map(|u| {
            nodes(u, "input_nodes")
                .into_iter()
                .chain(nodes(u, "output_nodes"))
        })
        .map(place)
        .filter(|p| !p.is_empty())
        .collect();
    for (k, u) in units(&t).iter().enumerate() {
        let all: Vec<&Value> = nodes(u, "input_nodes")
            .into_iter()
            .chain(nodes(u, "output_nodes"))
            .collect();
        for a in &all {
            let b = place(a);
            if b.is_empty() || !vessels.contains(&label(a)) {
                continue;
            }
            for food in a["ingredients"].as_array().into_iter().flatten() {
                let food = food.as_str().unwrap_or_default();
                assert!(
                    !all.iter().any(|o| label(o) == b && holds(o, food)),
                    "unit {}: {a} is in the {b}, and both hold {food}",
                    k + 1
                );
            }
        }
    }
    assert_eq!(report["repaired"]["executable"], true);
}

/// Case 20: the berries put on top of the glass are their own share: the
/// topping is still there, and the berry object it takes is neither one an
/// earlier unit put into the blender, nor in a vessel an earlier unit
/// (after the one that made it) emptied into another.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_topping_takes_berries_of_its_own() {
    let tree = common::generated_trees().join("3/1c134d8bda.json");
    let (_, t) = common::repaired_with_lab_lists(&tree);
    let us = units(&t);
    let mut toppings = 0;
    for (k, u) in us.iter().enumerate() {
        for berry in ["blueberries", "blackberries"] {
            let tops = nodes(u, "output_nodes")
                .iter()
                .any(|o| label(o) == berry && place(o) == "glass");
            if !tops {
                continue;
            }
            toppings += 1;
            let x = nodes(u, "input_nodes")
                .into_iter()
                .find(|i| label(i) == berry)
                .expect("the topping takes its berries");
            let made = us[..k]
                .iter()
                .rposition(|v| nodes(v, "output_nodes").contains(&x));
            for (j, v) in us.iter().enumerate().take(k) {
                let into_blender = nodes(v, "input_nodes").contains(&x)
                    && nodes(v, "output_nodes")
                        .iter()
                        .any(|o| label(o) == "blender" && holds(o, berry));
                assert!(
                    !into_blender,
                    "unit {} put {x} into the blender, and unit {} tops with it",
                    j + 1,
                    k + 1
                );
                let v_place = place(x);
                let emptied = !v_place.is_empty()
                    && made.is_none_or(|m| j > m)
                    && nodes(v, "input_nodes")
                        .iter()
                        .any(|i| label(i) == v_place && holds(i, berry))
                    && !nodes(v, "output_nodes")
                        .iter()
                        .any(|o| label(o) == v_place && holds(o, berry));
                assert!(
                    !emptied,
                    "unit {} tops with {x}, from the {v_place} unit {} emptied",
                    k + 1,
                    j + 1
                );
            }
        }
    }
    assert_eq!(toppings, 2, "both berries still go on top: {t}");
}

/// Case 15: every blend or pulse takes the blender (or gives what it makes
/// in it); the banana still reaches the drink.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_blend_is_in_the_blender() {
    let tree = common::generated_trees().join("3/00a9331933.json");
    let recipe = common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("recipes/drinks/00a9331933.json");
    let (report, t) = repaired_with_recipe(&tree, &recipe);
    let mut blends = 0;
    for (k, u) in units(&t).iter().enumerate() {
        let m = u["motion_node"].as_str().unwrap_or_default();
        if m != "blend" && m != "pulse" {
            continue;
        }
        blends += 1;
        let in_blender = nodes(u, "input_nodes")
            .iter()
            .any(|i| label(i) == "blender" || place(i) == "blender");
        assert!(
            in_blender,
            "unit {} ({m}) blends outside the blender: {u}",
            k + 1
        );
    }
    assert!(blends >= 1, "the drink is still blended: {t}");
    let last = units(&t).last().expect("units");
    let drink_has_banana = nodes(last, "output_nodes")
        .iter()
        .any(|o| label(o) != "blender" && holds(o, "banana"));
    assert!(drink_has_banana, "the drink is made of the banana: {last}");
    assert_eq!(report["repaired"]["executable"], true);
}

/// Case 11: the vanilla is poured from a bottle, not a spray bottle, and
/// still reaches the blender.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_vanilla_comes_from_its_bottle() {
    let tree = common::generated_trees().join("2/08f04b3cb4.json");
    let recipe = common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("recipes/drinks/08f04b3cb4.json");
    let (report, t) = repaired_with_recipe(&tree, &recipe);
    let mut poured = 0;
    for (k, u) in units(&t).iter().enumerate() {
        for x in nodes(u, "input_nodes") {
            if label(x) != "vanilla" {
                continue;
            }
            let v = place(x).replace(' ', "");
            assert!(
                !v.contains("spray"),
                "unit {} takes vanilla from a spray bottle: {x}",
                k + 1
            );
            assert_eq!(v, "bottle", "unit {}: {x}", k + 1);
            poured += 1;
        }
    }
    assert!(poured >= 1, "the vanilla is still poured: {t}");
    let reaches = units(&t).iter().any(|u| {
        nodes(u, "output_nodes")
            .iter()
            .any(|o| label(o) == "blender" && holds(o, "vanilla"))
    });
    assert!(reaches, "the vanilla reaches the blender: {t}");
    assert_eq!(report["repaired"]["executable"], true);
}
