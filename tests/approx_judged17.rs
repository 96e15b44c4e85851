//! Issue 23, session 17: faults the judges found in the state an arriving
//! ingredient is in, checked on the shared recipes concerned (case numbers
//! of `ls ../shared/recipes/*/*.json`) from the printed trees (as
//! `--format json` gives them), with the test's own walks and word lists.

mod common;

use serde_json::Value;

/// The best answers (with their trees) for the shared recipes of these ids.
fn recipes(ids: &[&str]) -> Vec<(String, Value)> {
    let dir = common::shared_data();
    let inputs = foon::Inputs::dir(&dir);
    let data = foon::Dataset::load(&inputs).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    let all = foon::read_recipes(&dir.parent().unwrap().join("recipes")).unwrap();
    let picked: Vec<_> = all
        .into_iter()
        .filter(|r| ids.contains(&r.id.as_str()))
        .map(|r| {
            let j = foon::answer_json(&approx.approximate(&r), true, 0.0);
            (r.id.clone(), j)
        })
        .collect();
    assert_eq!(picked.len(), ids.len(), "a recipe of {ids:?} is missing");
    picked
}

/// Every object of the tree (inputs and outputs), with the index of its unit.
fn objects(tree: &Value) -> Vec<(usize, &Value)> {
    tree.as_array()
        .unwrap()
        .iter()
        .enumerate()
        .flat_map(|(k, u)| {
            u["inputs"]
                .as_array()
                .unwrap()
                .iter()
                .chain(u["outputs"].as_array().unwrap())
                .map(move |o| (k, o))
        })
        .collect()
}

fn states(o: &Value) -> Vec<&str> {
    o["states"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect()
}

/// Case 13 (pumpkin-spice muffins): the pumpkin goes into the batter as a
/// mash, never in raw chunks cut on the board.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pumpkin_in_a_baked_batter_is_mashed_not_chopped_raw() {
    for (id, j) in recipes(&["010143f655"]) {
        let pumpkins: Vec<Vec<&str>> = objects(&j["tree"])
            .into_iter()
            .filter(|(_, o)| o["label"] == "pumpkin")
            .map(|(_, o)| states(o))
            .collect();
        assert!(!pumpkins.is_empty(), "{id}: no pumpkin in the tree");
        for s in &pumpkins {
            assert!(
                !s.iter()
                    .any(|x| ["chopped", "cut", "diced", "sliced", "cubed"].contains(x)),
                "{id}: a pumpkin cut raw for a batter: {s:?}"
            );
        }
        assert!(
            pumpkins.iter().any(|s| s.contains(&"mashed")),
            "{id}: no mashed pumpkin: {pumpkins:?}"
        );
    }
}

/// Case 117 (chicken noodle soup, `lime (peel)`): the lime is grated (its
/// zest) and joins after the soup's last heating unit, never chopped whole
/// and simmered.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_lime_asked_as_peel_is_zest_laid_on_the_soup() {
    let heating = [
        "cook", "fry", "boil", "simmer", "bake", "heat", "broil", "turn on", "saute",
    ];
    for (id, j) in recipes(&["00439a5d01"]) {
        let tree = j["tree"].as_array().unwrap();
        let limes: Vec<(usize, Vec<&str>)> = objects(&j["tree"])
            .into_iter()
            .filter(|(_, o)| o["label"] == "lime")
            .map(|(k, o)| (k, states(o)))
            .collect();
        assert!(!limes.is_empty(), "{id}: no lime in the tree");
        for (_, s) in &limes {
            assert!(
                !s.iter()
                    .any(|x| ["chopped", "diced", "sliced", "halved"].contains(x)),
                "{id}: the lime cut up: {s:?}"
            );
        }
        // The first unit to put the lime in a mixture with another food
        // takes it grated, after every unit that heats.
        let joins = tree
            .iter()
            .position(|u| {
                u["outputs"].as_array().unwrap().iter().any(|o| {
                    let ing = o["ingredients"].as_array().unwrap();
                    ing.iter().any(|i| i == "lime") && ing.len() > 1
                })
            })
            .unwrap();
        assert!(
            tree[joins]["inputs"]
                .as_array()
                .unwrap()
                .iter()
                .any(|o| o["label"] == "lime" && states(o).contains(&"grated")),
            "{id}: the lime joins at unit {} not grated",
            joins + 1
        );
        let last_heat = tree
            .iter()
            .rposition(|u| {
                let m = u["motion"].as_str().unwrap().trim_end_matches('*');
                heating
                    .iter()
                    .any(|h| m == *h || m.starts_with(&format!("{h} ")))
            })
            .unwrap();
        assert!(
            joins > last_heat,
            "{id}: the lime joins at unit {} before the heat at {}",
            joins + 1,
            last_heat + 1
        );
    }
}
