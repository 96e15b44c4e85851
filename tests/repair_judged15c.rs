//! The faults a blind judge found in main's repaired shared candidates
//! after repair8's first round and repair9 (issue 28; /work/jout/out-r1.md)
//! that repair10 of session 15 takes on. Each test reads the repaired
//! tree's JSON on its own terms, not through the repair's code.

mod common;

use serde_json::Value;

fn units(t: &Value) -> &Vec<Value> {
    t.as_array().expect("a unit list")
}

fn nodes<'a>(u: &'a Value, side: &str) -> &'a Vec<Value> {
    u[side].as_array().expect("a node list")
}

/// An object as the judge compares it: label, states, contents, container,
/// the lists in any order.
fn seen(o: &Value) -> String {
    let sorted = |key: &str| {
        let mut v: Vec<String> = o[key].as_array().map_or_else(Vec::new, |a| {
            a.iter()
                .filter_map(|s| s.as_str().map(str::to_lowercase))
                .collect()
        });
        v.sort();
        v.join(",")
    };
    format!(
        "{}|{}|{}|{}",
        o["label"].as_str().unwrap_or_default().to_lowercase(),
        sorted("states"),
        sorted("ingredients"),
        o["container"].as_str().unwrap_or_default().to_lowercase()
    )
}

/// Case 02: no unit gives back only what it took (the last pour took the
/// bowl and the tossed beet and gave the same bowl); the dish is still the
/// bowl holding all six ingredients, and the tree stays executable.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_unit_gives_back_only_what_it_took() {
    let tree = "1/00cd17969f.json";
    let (report, t) = common::repaired_with_lab_lists(&common::generated_trees().join(tree));
    for (k, u) in units(&t).iter().enumerate() {
        let ins: Vec<String> = nodes(u, "input_nodes").iter().map(seen).collect();
        assert!(
            !nodes(u, "output_nodes")
                .iter()
                .all(|o| ins.contains(&seen(o))),
            "{tree}: unit {} ({}) gives back only what it took: {u}",
            k + 1,
            u["motion_node"]
        );
    }
    let last = units(&t).last().expect("units");
    let dish = &nodes(last, "output_nodes")[0];
    assert_eq!(
        dish["label"], "bowl",
        "{tree}: the dish is not the bowl: {dish}"
    );
    assert_eq!(
        dish["ingredients"].as_array().map(Vec::len),
        Some(6),
        "{tree}: the bowl does not hold the six ingredients: {dish}"
    );
    assert_eq!(
        report["repaired"]["executable"], true,
        "{tree}: the repaired tree cannot run: {}",
        report["repaired"]
    );
}
