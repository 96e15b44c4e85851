//! The faults the judges of `a895b4f` found in repaired trees that repair14
//! of session 16 takes on (issue 28; /work/judge16/repair-wrong-a895b4f.md,
//! cases 08 and 20, the berry smoothies). Each test reads the repaired
//! tree's JSON on its own terms, not through the repair's code.

mod common;

use common::tree_json::{label, nodes, strs};

/// In the repaired tree of `set/1c134d8bda`, every unit that runs water
/// (takes a faucet or water) and gives a berry takes that berry, as an
/// object or as a vessel's content: no berries washed out of nothing.
fn no_berries_washed_from_nothing(set: &str) {
    let tree = common::generated_trees().join(set).join("1c134d8bda.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    let mut washes = 0;
    for (k, u) in units.iter().enumerate() {
        let ins = nodes(u, "input_nodes");
        if !ins
            .iter()
            .any(|i| ["faucet", "water"].contains(&label(i).as_str()))
        {
            continue;
        }
        washes += 1;
        for o in nodes(u, "output_nodes") {
            let l = label(o);
            if !l.contains("berr") {
                continue;
            }
            let taken = ins
                .iter()
                .any(|i| label(i) == l || strs(i, "ingredients").contains(&l));
            assert!(taken, "unit {} gives {o} and takes no {l}: {u}", k + 1);
        }
    }
    assert!(washes > 0, "the berries are washed somewhere: {t}");
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 08: the rinse took a faucet, an empty bowl and water and gave
/// washed blueberries and blackberries.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn case_08_rinses_the_berries_it_has() {
    no_berries_washed_from_nothing("1");
}

/// Case 20: a pour of faucet water gave whole blueberries in a bowl.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn case_20_rinses_the_berries_it_has() {
    no_berries_washed_from_nothing("3");
}

/// Case 20: the blend's mixture left out the honey poured in before it, and
/// the honey never reached the glass. The mixture of the blend and the
/// glass it is poured into both hold the honey.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn case_20_blends_the_honey_in() {
    let tree = common::generated_trees().join("3").join("1c134d8bda.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    let units = t.as_array().expect("units");
    let blend = units
        .iter()
        .find(|u| u["motion_node"].as_str() == Some("blend"))
        .expect("a blend");
    let mixture = nodes(blend, "output_nodes")
        .into_iter()
        .find(|o| label(o) == "mixture")
        .expect("the blend makes a mixture");
    assert!(
        strs(mixture, "ingredients").contains(&"honey".to_string()),
        "the mixture leaves the honey out: {mixture}"
    );
    let glass = nodes(units.last().expect("a unit"), "output_nodes")
        .into_iter()
        .find(|o| label(o) == "glass")
        .expect("the last unit gives the glass");
    assert!(
        strs(glass, "ingredients").contains(&"honey".to_string()),
        "the drink has no honey: {glass}"
    );
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}

/// Case 20: the blend took the yogurt as two objects. No unit takes two
/// objects of one label.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn case_20_takes_the_yogurt_once() {
    let tree = common::generated_trees().join("3").join("1c134d8bda.json");
    let (report, t) = common::repaired_with_lab_lists(&tree);
    for (k, u) in t.as_array().expect("units").iter().enumerate() {
        let labels: Vec<String> = nodes(u, "input_nodes").into_iter().map(label).collect();
        for (a, l) in labels.iter().enumerate() {
            assert!(
                !labels[a + 1..].contains(l),
                "unit {} takes {l} twice: {u}",
                k + 1
            );
        }
    }
    assert_eq!(report["repaired"]["executable"], true, "{report}");
}
