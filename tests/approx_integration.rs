//! Issue 23, session 12: where a requested ingredient joins the dish, read
//! from the printed trees of the shared recipes with the test's own walks
//! and word lists (written apart from the library's): a drink keeps no main
//! food of its donor, milk is beaten into the eggs, raw meat is cooked
//! where it joins, and a donor's mixture that only bears a requested
//! food's name does not stand for it.

mod common;

use foon::{ApproxRequest, Dataset, Inputs};
use serde_json::Value;

/// The best answer's printed tree (as `--format json` gives it) for each
/// shared recipe of `types`, with the request and the best candidate's JSON.
fn trees_of(types: &[&str]) -> Vec<(ApproxRequest, Value)> {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let recipes = foon::read_recipes(&dir.parent().unwrap().join("recipes")).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    recipes
        .into_iter()
        .filter(|r| r.dish_type.as_deref().is_some_and(|t| types.contains(&t)))
        .map(|r| {
            let a = approx.approximate(&r);
            let j = foon::answer_json(&a, true, 0.0);
            (r, j)
        })
        .collect()
}

fn norm(s: &str) -> String {
    let s = s.trim().to_lowercase().replace('-', " ");
    s.strip_suffix("es")
        .filter(|_| s.ends_with("oes"))
        .or_else(|| s.strip_suffix('s'))
        .map(str::to_string)
        .unwrap_or(s)
}

fn strs(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| a.iter().filter_map(|x| x.as_str()).map(norm).collect())
        .unwrap_or_default()
}

/// Units as (motion, inputs, outputs).
fn units(j: &Value) -> Vec<(String, Vec<Value>, Vec<Value>)> {
    j["tree"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| {
            (
                u["motion"]
                    .as_str()
                    .unwrap()
                    .trim_end_matches('*')
                    .to_string(),
                u["inputs"].as_array().unwrap().clone(),
                u["outputs"].as_array().unwrap().clone(),
            )
        })
        .collect()
}

fn label(o: &Value) -> String {
    norm(o["label"].as_str().unwrap_or(""))
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_drink_holds_only_what_was_asked_and_water_ice_or_sugar() {
    // At f2121f9 the dalgona coffee won 14 of 15 drinks, its instant coffee
    // kept (a unit pouring out the emptied glass of a dropped food blocked
    // every drop) and the fruit whisked into its foam.
    let mut bad = Vec::new();
    for (r, j) in trees_of(&["drinks"]) {
        let mut asked: Vec<String> = r.ingredients.iter().map(|w| norm(&w.object)).collect();
        // A requested food read as another (`cream (whipped)` as whipped
        // cream, session 13) is asked as that one.
        for x in j["read_as"].as_array().into_iter().flatten() {
            asked.extend(x["as"].as_str().map(norm));
        }
        for i in strs(&j["goal_object"]["ingredients"]) {
            let base = ["water", "hot water", "ice", "sugar", "sugar syrup"].contains(&i.as_str());
            // A part of a requested food (the lime juice of a lime).
            let part = asked.iter().any(|a| i.starts_with(&format!("{a} ")));
            if !base && !part && !asked.contains(&i) {
                bad.push(format!("{}: {} ({})", r.id, i, j["dish"]));
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn milk_or_cream_goes_into_the_eggs_not_the_hot_pan() {
    // At f2121f9 the frittata's milk was poured into the hot oiled pan
    // before the onion, never into the eggs.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["omelette"]) {
        let dairy: Vec<String> = r
            .ingredients
            .iter()
            .map(|w| norm(&w.object))
            .filter(|o| ["milk", "cream", "half and half", "heavy cream"].contains(&o.as_str()))
            .collect();
        let us = units(&j);
        for d in dairy {
            // The first unit that takes it in as a food (no contents of its own).
            let Some((motion, ins, _)) = us.iter().find(|(_, ins, _)| {
                ins.iter()
                    .any(|o| label(o) == d && strs(&o["ingredients"]).is_empty())
            }) else {
                continue;
            };
            seen += 1;
            let hot = ins
                .iter()
                .any(|o| strs(&o["states"]).contains(&"hot".into()));
            let eggs = ins.iter().any(|o| {
                strs(&o["ingredients"])
                    .iter()
                    .any(|i| i.split(' ').next() == Some("egg"))
            });
            if hot || !eggs {
                bad.push(format!(
                    "{}: {d} joins at {motion} (hot {hot}, eggs {eggs})",
                    r.id
                ));
            }
        }
    }
    assert!(seen >= 3, "only {seen} omelettes with milk or cream");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn raw_meat_is_heated_after_it_joins_a_dish_that_cooks() {
    // At f2121f9 raw chopped beef was poured into rice already cooked and
    // fluffed (002152a50f), raw chicken into the eggs after the sauté.
    const MEAT: &[&str] = &[
        "beef",
        "ground beef",
        "chicken",
        "chicken breast",
        "pork",
        "lamb",
        "turkey",
        "shrimp",
        "prawn",
        "salmon",
        "tuna",
        "fish",
        "spare rib",
    ];
    const HEAT: &[&str] = &[
        "cook",
        "fry",
        "boil",
        "simmer",
        "bake",
        "heat",
        "broil",
        "roast",
        "turn on",
        "stir and fry",
    ];
    let heats = |m: &str| HEAT.iter().any(|h| m.starts_with(h));
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["rice", "omelette", "noodle", "soup"]) {
        let us = units(&j);
        // Said to be missing: left behind, and the answer says so.
        let uncovered: Vec<String> = j["uncovered"]
            .as_array()
            .unwrap()
            .iter()
            .map(|u| norm(u["ingredient"].as_str().unwrap()))
            .collect();
        if !us.iter().any(|(m, _, _)| heats(m)) {
            continue;
        }
        for w in &r.ingredients {
            let m = norm(&w.object);
            let cooked = w.state.as_deref().is_some_and(|s| {
                [
                    "cook", "fried", "brown", "bak", "roast", "grill", "smok", "boil",
                ]
                .iter()
                .any(|c| s.trim().to_lowercase().starts_with(c))
            });
            if !MEAT.contains(&m.as_str()) || cooked || uncovered.contains(&m) {
                continue;
            }
            // Where it first goes into a mixture: an output holding it.
            let Some(at) = us
                .iter()
                .position(|(_, _, outs)| outs.iter().any(|o| strs(&o["ingredients"]).contains(&m)))
            else {
                continue;
            };
            seen += 1;
            // A mixture the dish renames (the pot's foods stirred into
            // `soup broth`) still holds it: the labels of objects made of it.
            let made_of: Vec<String> = us
                .iter()
                .flat_map(|(_, _, outs)| outs)
                .filter(|o| strs(&o["ingredients"]).contains(&m))
                .map(label)
                .collect();
            let heated = us[at + 1..].iter().any(|(motion, ins, _)| {
                heats(motion)
                    && ins.iter().any(|o| {
                        strs(&o["ingredients"])
                            .iter()
                            .any(|i| *i == m || made_of.contains(i))
                    })
            });
            if !heated {
                bad.push(format!(
                    "{}: {m} joins at unit {} and is never heated",
                    r.id,
                    at + 1
                ));
            }
        }
    }
    assert!(seen >= 5, "only {seen} raw meats");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_donors_mixture_named_like_a_requested_food_does_not_stand_for_it() {
    // At f2121f9 a soup asking for broth got the potato soup's `broth`, a
    // mixture of oil and dairy, and the requested broth was left out
    // (00047059be, 000d94f80b).
    let mut bad = Vec::new();
    for (r, j) in trees_of(&["soup"]) {
        let uncovered: Vec<String> = j["uncovered"]
            .as_array()
            .unwrap()
            .iter()
            .map(|u| norm(u["ingredient"].as_str().unwrap()))
            .collect();
        let objects: Vec<Value> = units(&j)
            .into_iter()
            .flat_map(|(_, i, o)| i.into_iter().chain(o))
            .collect();
        for w in &r.ingredients {
            let l = norm(&w.object);
            let as_mixture = objects
                .iter()
                .any(|o| label(o) == l && !strs(&o["ingredients"]).is_empty());
            let as_food = objects
                .iter()
                .any(|o| label(o) == l && strs(&o["ingredients"]).is_empty());
            if as_mixture && !as_food && !uncovered.contains(&l) {
                bad.push(format!("{}: {l} is only the donor's mixture", r.id));
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_splice_is_a_part_a_cook_throws_away_or_whole_where_cut_was_asked() {
    // At f2121f9 a frittata took the garlic's skin for the garlic
    // (137c355c2e), a cake the peach's stone (006f57f687), and a whole
    // nutmeg or ginger root went in where the recipe grates it.
    const WASTE: &[&str] = &[
        "skin", "seed", "stone", "pit", "peel", "core", "shell", "rind",
    ];
    const CUT: &[&str] = &[
        "grated", "minced", "chopped", "diced", "sliced", "shredded", "cubed",
    ];
    const AS_IT_COMES: &[&str] = &[
        "whole", "peeled", "unpeeled", "washed", "raw", "fresh", "clove", "bulb", "root",
    ];
    let all = [
        "bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup",
    ];
    let mut bad = Vec::new();
    for (r, j) in trees_of(&all) {
        for s in j["splices"].as_array().unwrap() {
            let ing = norm(s["ingredient"].as_str().unwrap());
            let states = strs(&s["object"]["states"]);
            if let Some(w) = states.iter().find(|x| WASTE.contains(&x.as_str())) {
                bad.push(format!("{}: {ing} spliced as its {w}", r.id));
            }
            let asked_cut = r.ingredients.iter().any(|w| {
                norm(&w.object) == ing
                    && w.state
                        .as_deref()
                        .is_some_and(|st| CUT.contains(&st.trim().to_lowercase().as_str()))
            });
            // From the FOON (not taken as the recipe gives it, whose noise
            // states are dropped), in no state but as it comes.
            let from_foon = s["given"] == Value::Bool(false);
            if asked_cut
                && from_foon
                && !states.is_empty()
                && states.iter().all(|x| AS_IT_COMES.contains(&x.as_str()))
            {
                bad.push(format!("{}: {ing} asked cut, spliced {states:?}", r.id));
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

// Session 13: where a spliced ingredient joins (issue 23, item 3).

/// The first unit that puts `item` into a mixture with another food (not
/// only the water it is wetted with, a paste), and that mixture's
/// ingredients.
fn first_mixture(
    us: &[(String, Vec<Value>, Vec<Value>)],
    item: &str,
) -> Option<(usize, Vec<String>)> {
    us.iter().enumerate().find_map(|(k, (_, _, outs))| {
        outs.iter().find_map(|o| {
            let ings = strs(&o["ingredients"]);
            (ings.iter().any(|i| i == item) && ings.iter().any(|i| i != item && i != "water"))
                .then_some((k, ings))
        })
    })
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_omelettes_water_flour_or_sugar_goes_into_the_eggs_not_the_fat() {
    // The test's own list: what a cook beats into the eggs of an omelette.
    const BATTER: &[&str] = &[
        "water",
        "flour",
        "sugar",
        "milk",
        "cornstarch",
        "baking powder",
    ];
    let mut bad = Vec::new();
    for (r, j) in trees_of(&["omelette"]) {
        let us = units(&j);
        for s in j["splices"].as_array().unwrap() {
            let item = norm(s["ingredient"].as_str().unwrap());
            if !BATTER.contains(&item.as_str()) {
                continue;
            }
            if let Some((k, ings)) = first_mixture(&us, &item)
                && !ings.iter().any(|i| i.starts_with("egg"))
            {
                bad.push(format!(
                    "{}: {item} joins {:?} at unit {}",
                    r.id,
                    ings,
                    k + 1
                ));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "batter foods joining beside the fat: {bad:#?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_noodle_dishs_beans_butter_flour_or_milk_cook_with_it_not_on_the_served_bowl() {
    // The test's own lists: foods a cook cooks in the broth or sauce, and
    // the motions and states that say a unit heats.
    const COOKED: &[&str] = &[
        "bean",
        "butter",
        "flour",
        "cornflour",
        "cornstarch",
        "milk",
        "cream",
        "carrot",
        "onion",
        "garlic",
        "mushroom",
        "pea",
    ];
    const HEAT: &[&str] = &["cook", "boil", "simmer", "fry", "heat", "bake", "saute"];
    let mut bad = Vec::new();
    for (r, j) in trees_of(&["noodle"]) {
        let us = units(&j);
        // The last unit that heats a vessel holding food.
        let last_heat = us.iter().rposition(|(m, ins, _)| {
            HEAT.iter().any(|h| m.starts_with(h))
                && ins.iter().any(|o| !strs(&o["ingredients"]).is_empty())
        });
        let Some(last_heat) = last_heat else { continue };
        for s in j["splices"].as_array().unwrap() {
            let item = norm(s["ingredient"].as_str().unwrap());
            let asked_cooked = strs(&s["object"]["states"])
                .iter()
                .any(|st| st.contains("cook") || st.contains("boil"));
            if !COOKED.contains(&item.as_str()) || asked_cooked {
                continue;
            }
            match first_mixture(&us, &item) {
                Some((k, _)) if k < last_heat => {}
                other => bad.push(format!(
                    "{}: {item} joins at {:?}, the last heat is unit {}",
                    r.id,
                    other.map(|o| o.0 + 1),
                    last_heat + 1
                )),
            }
        }
    }
    assert!(
        bad.is_empty(),
        "foods put raw on the finished noodles: {bad:#?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_stir_fried_rices_vegetables_meat_and_egg_fry_in_the_pan_before_the_rice_joins() {
    // The test's own list: what fries in the pan before the rice goes in.
    const FRIED: &[&str] = &[
        "tomato",
        "pea",
        "carrot",
        "onion",
        "sweet pepper",
        "mushroom",
        "celery",
        "scallion",
        "zucchini",
        "cabbage",
        "broccoli",
        "bean",
        "corn",
        "sausage",
        "chicken",
        "meat",
        "beef",
        "egg",
        "shrimp",
        "butter",
        "milk",
    ];
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["rice"]) {
        if j["dish"].as_str() != Some("stir-fried rice") {
            continue;
        }
        let us = units(&j);
        // Where the rice meets the pan's food: a mixture holding rice and
        // something other than its water and salt.
        let rice_joins = us.iter().position(|(_, _, outs)| {
            outs.iter().any(|o| {
                let ings = strs(&o["ingredients"]);
                ings.iter().any(|i| i == "rice")
                    && ings
                        .iter()
                        .any(|i| !["rice", "water", "salt"].contains(&i.as_str()))
            })
        });
        for s in j["splices"].as_array().unwrap() {
            let item = norm(s["ingredient"].as_str().unwrap());
            if !FRIED.contains(&item.as_str()) {
                continue;
            }
            seen += 1;
            let at = first_mixture(&us, &item).map(|m| m.0);
            if !matches!((at, rice_joins), (Some(a), Some(r)) if a < r) {
                bad.push(format!(
                    "{}: {item} joins at {:?}, the rice at {:?}",
                    r.id,
                    at.map(|a| a + 1),
                    rice_joins.map(|r| r + 1)
                ));
            }
        }
    }
    assert!(
        seen >= 5,
        "only {seen} such foods spliced into a stir-fried rice"
    );
    assert!(
        bad.is_empty(),
        "foods stirred into the finished rice: {bad:#?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_topping_joins_the_finished_dish_and_is_never_cooked_or_blended() {
    // At ce5b206 the judges found whipped cream fried with the toast
    // (0017742044, 003e231a46), creamed into a batter and baked
    // (008bc63429), breadcrumbs boiled in the noodles' broth (02841f4a1c),
    // croutons whisked into the soup's pot (00047059be) and grated cheese
    // blended into a soup (0035085436).
    const HEAT: &[&str] = &[
        "cook",
        "fry",
        "boil",
        "simmer",
        "bake",
        "heat",
        "broil",
        "roast",
        "toast",
        "turn on",
        "stir and fry",
        "blend",
        "puree",
        "microwave",
    ];
    let heats = |m: &str| HEAT.iter().any(|h| m.starts_with(h));
    let mut bad = Vec::new();
    let mut seen = 0;
    let all = [
        "bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup",
    ];
    for (r, j) in trees_of(&all) {
        if j["tree"].is_null() {
            continue;
        }
        let us = units(&j);
        let soup = r.dish_type.as_deref() == Some("soup");
        for w in &r.ingredients {
            let o = norm(&w.object);
            let state = w.state.as_deref().unwrap_or("").trim().to_lowercase();
            let m = if o == "cream" && state == "whipped" {
                "whipped cream".to_string()
            } else {
                o
            };
            let words: Vec<&str> = m.split_whitespace().collect();
            let topping = words.iter().any(|w| *w == "whipped" || *w == "whip")
                || m.contains("crouton")
                || m.contains("breadcrumb")
                || m == "bread crumb"
                || (soup
                    && m.ends_with("cheese")
                    && matches!(state.as_str(), "grated" | "shredded"));
            if !topping {
                continue;
            }
            let Some(at) = us
                .iter()
                .position(|(_, _, outs)| outs.iter().any(|o| strs(&o["ingredients"]).contains(&m)))
            else {
                continue;
            };
            seen += 1;
            let made_of: Vec<String> = us
                .iter()
                .flat_map(|(_, _, outs)| outs)
                .filter(|o| strs(&o["ingredients"]).contains(&m))
                .map(label)
                .collect();
            let cooked = us[at..].iter().enumerate().find(|(_, (motion, ins, _))| {
                heats(motion)
                    && ins.iter().any(|o| {
                        label(o) == m
                            || strs(&o["ingredients"])
                                .iter()
                                .any(|i| *i == m || made_of.contains(i))
                    })
            });
            if let Some((k, (motion, _, _))) = cooked {
                bad.push(format!(
                    "{}: the topping {m} joins at unit {} and unit {} ({motion}) cooks it",
                    r.id,
                    at + 1,
                    at + k + 1
                ));
            }
        }
    }
    assert!(seen >= 8, "only {seen} toppings");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_requested_sauce_is_never_spread_out_on_a_tray_before_it_joins() {
    // At ce5b206 a spliced sauce came as the FOON's enchilada sauce spread
    // out on a baking tray, then poured or "sprinkled" from the tray into
    // the dish (09d1bdc14b, 037072f10a, 147013e475, 008b39d845).
    let mut bad = Vec::new();
    let mut sauces = 0;
    for (r, j) in trees_of(&["noodle", "omelette", "rice", "soup", "salad"]) {
        if j["tree"].is_null() {
            continue;
        }
        let asked: Vec<String> = r.ingredients.iter().map(|w| norm(&w.object)).collect();
        sauces += asked.iter().filter(|a| a.ends_with("sauce")).count();
        for (k, (motion, _, outs)) in units(&j).iter().enumerate() {
            for o in outs {
                let l = label(o);
                if asked.contains(&l) && strs(&o["states"]).iter().any(|s| s == "spread out") {
                    bad.push(format!(
                        "{}: unit {} ({motion}) spreads out {l}",
                        r.id,
                        k + 1
                    ));
                }
            }
        }
    }
    assert!(sauces >= 10, "only {sauces} sauces asked");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_salads_fruit_and_vegetables_are_never_cooked_with_its_meat() {
    // At ce5b206 the coleslaws cooked the fresh tomato (00507a8e79) and the
    // blueberries and peas (006e97259c) in the chicken's pan.
    const PRODUCE: &[&str] = &[
        "tomato",
        "blueberry",
        "pea",
        "cucumber",
        "strawberry",
        "apple",
        "grape",
        "carrot",
        "celery",
        "onion",
        "lettuce",
        "spinach",
        "kale",
        "avocado",
        "corn",
    ];
    const HEAT: &[&str] = &[
        "cook", "fry", "boil", "simmer", "bake", "heat", "saute", "turn on",
    ];
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["salad"]) {
        if j["tree"].is_null() {
            continue;
        }
        let us = units(&j);
        for w in &r.ingredients {
            let m = norm(&w.object);
            let state = w.state.as_deref().unwrap_or("").to_lowercase();
            if !PRODUCE.contains(&m.as_str())
                || ["cook", "boil", "fried", "roast"]
                    .iter()
                    .any(|c| state.contains(c))
            {
                continue;
            }
            seen += 1;
            for (k, (motion, ins, _)) in us.iter().enumerate() {
                let holds = ins
                    .iter()
                    .any(|o| label(o) == m || strs(&o["ingredients"]).contains(&m));
                if holds && HEAT.iter().any(|h| motion.starts_with(h)) {
                    bad.push(format!(
                        "{}: unit {} ({motion}) cooks the fresh {m}",
                        r.id,
                        k + 1
                    ));
                }
            }
        }
    }
    assert!(seen >= 10, "only {seen} fresh produce");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn what_a_vessel_held_before_a_pour_is_still_among_what_the_pour_gives() {
    // At ce5b206 the ramens' heated oil was "poured" out of the pot into
    // nothing (the pot came out empty, the bowl bare), so the requested oil
    // never reached the dish (03dbd9643a, 07713c653d). A pour moves food:
    // what the vessel poured into held is still among the outputs, only
    // water (and what is dissolved in it) being poured off.
    let transfers = [
        "pour",
        "sprinkle",
        "scoop and pour",
        "scrape",
        "pour and scrape",
        "scrape and pour",
        "pour and mix",
        "put inside",
        "pick-and-place",
        "add",
        "drizzle",
    ];
    let mut bad = Vec::new();
    let mut checked = 0;
    for (r, j) in trees_of(&["noodle", "soup", "rice", "omelette", "salad", "drinks"]) {
        if j["tree"].is_null() {
            continue;
        }
        for (k, (motion, ins, outs)) in units(&j).iter().enumerate() {
            if !transfers.contains(&motion.as_str()) {
                continue;
            }
            let given: Vec<String> = outs
                .iter()
                .flat_map(|o| std::iter::once(label(o)).chain(strs(&o["ingredients"])))
                .collect();
            for i in ins {
                // The vessel poured into (it comes out again), or one poured
                // out into nothing that holds food.
                let stays = outs.iter().any(|o| label(o) == label(i))
                    || outs.iter().all(|o| strs(&o["ingredients"]).is_empty());
                if !stays {
                    continue;
                }
                let held = strs(&i["ingredients"]);
                // Water poured off takes what is dissolved in it (salt).
                if held.iter().any(|h| h == "water") {
                    continue;
                }
                for held in held {
                    checked += 1;
                    if !given.contains(&held) {
                        bad.push(format!(
                            "{}: unit {} ({motion}) loses the {held} its {} held",
                            r.id,
                            k + 1,
                            label(i)
                        ));
                    }
                }
            }
        }
    }
    assert!(checked >= 200, "only {checked} held foods checked");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_toasts_cracked_egg_is_beaten_with_its_liquids_before_it_meets_the_bread() {
    // At 766bd09 the bread toasts (cases 08, 10) put a cracked egg into the
    // pan beside the bread and poured the milk or cream on after, apart.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["bread"]) {
        let us = units(&j);
        // A whole egg never cracked (case 05) is a fault of its state, not
        // of where it joins: only a tree that cracks its egg is read here.
        let cracks = us.iter().any(|(_, ins, _)| {
            ins.iter()
                .any(|o| label(o) == "egg" && strs(&o["states"]).contains(&"cracked".into()))
        });
        if !cracks {
            continue;
        }
        for (motion, ins, _) in &us {
            let bread = ins
                .iter()
                .any(|o| label(o) == "bread" || strs(&o["ingredients"]).contains(&"bread".into()));
            if !bread {
                continue;
            }
            let egg_held = ins
                .iter()
                .any(|o| label(o) == "bread" && strs(&o["ingredients"]).contains(&"egg".into()));
            for o in ins {
                let bare = strs(&o["ingredients"]).is_empty();
                let cracked = label(o) == "egg" && strs(&o["states"]).contains(&"cracked".into());
                let liquid = ["milk", "cream", "vanilla"].contains(&label(o).as_str());
                if bare && (cracked || (liquid && egg_held)) {
                    bad.push(format!(
                        "{}: {} joins the bread bare at {motion}",
                        r.id,
                        label(o)
                    ));
                }
            }
            if ins.iter().any(|o| label(o) == "egg") {
                seen += 1;
            }
        }
    }
    assert!(seen >= 2, "only {seen} eggs join a bread");
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The first unit at which `food` is in a mixture with another food: where
/// it joins the dish.
fn joins_at(us: &[(String, Vec<Value>, Vec<Value>)], food: &str) -> Option<usize> {
    us.iter().position(|(_, _, outs)| {
        outs.iter().any(|o| {
            let held = strs(&o["ingredients"]);
            held.len() >= 2 && held.iter().any(|i| i == food)
        })
    })
}

/// Motions that heat what they take in (the test's own list).
fn heating(motion: &str) -> bool {
    [
        "cook",
        "fry",
        "boil",
        "simmer",
        "bake",
        "heat",
        "broil",
        "roast",
        "toast",
        "microwave",
        "flip",
        "saute",
        "steam",
    ]
    .iter()
    .any(|h| motion.starts_with(h))
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_jam_or_a_soups_lemon_slices_join_after_the_last_heat() {
    // At 7ea9390 the judges found the jam poured into the raw eggs and
    // broiled (03dd220a0d) and the lemon slices fried with a soup's onions
    // and simmered (000d94f80b).
    let all = [
        "bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup",
    ];
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&all) {
        if j["tree"].is_null() {
            continue;
        }
        let us = units(&j);
        let soup = r.dish_type.as_deref() == Some("soup");
        for w in &r.ingredients {
            let o = norm(&w.object);
            let state = w.state.as_deref().unwrap_or("").trim().to_lowercase();
            let conserve = ["jam", "jelly", "marmalade", "preserve"].contains(&o.as_str());
            let slices = soup
                && ["lemon", "lime"].contains(&o.as_str())
                && ["sliced", "wedges", "wedge"].contains(&state.as_str());
            if !conserve && !slices {
                continue;
            }
            let Some(at) = joins_at(&us, &o) else {
                continue;
            };
            seen += 1;
            if let Some(k) = us[at..].iter().position(|(m, _, _)| heating(m)) {
                bad.push(format!(
                    "{}: {o} joins at unit {} and unit {} ({}) heats after",
                    r.id,
                    at + 1,
                    at + k + 1,
                    us[at + k].0
                ));
            }
        }
    }
    assert!(seen >= 2, "only {seen} jams or lemon slices");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_dish_asked_in_a_dry_state_joins_as_its_mix() {
    // At 7ea9390 `cake: ground` in a cake recipe (00285184ba, 00cc328770)
    // joined no unit: it "named the dish itself", plain flour stood in.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["cake", "bread"]) {
        let t = r.dish_type.clone().unwrap_or_default();
        let asked = r.ingredients.iter().any(|w| {
            norm(&w.object) == t
                && matches!(
                    w.state.as_deref().unwrap_or("").trim(),
                    "ground" | "powder" | "mix"
                )
        });
        if !asked || j["tree"].is_null() {
            continue;
        }
        seen += 1;
        let mix = format!("{t} mix");
        let joined = units(&j)
            .iter()
            .any(|(_, ins, _)| ins.iter().any(|o| label(o) == mix));
        if !joined {
            bad.push(format!("{}: no unit takes in {mix}", r.id));
        }
    }
    assert!(seen >= 2, "only {seen} dishes asked as their mix");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_soups_milk_cream_or_half_and_half_joins_after_its_broth() {
    // At 7ea9390 a soup's half-and-half went into the hot pot with the raw
    // onion, before the broth (00047059be), while its cream joined last.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["soup"]) {
        if j["tree"].is_null() {
            continue;
        }
        let us = units(&j);
        let dish = strs(&j["goal_object"]["ingredients"]);
        let liquid = dish
            .iter()
            .filter(|i| ["broth", "stock", "water", "consomme"].contains(&i.as_str()))
            .filter_map(|i| joins_at(&us, i))
            .min();
        let Some(liquid) = liquid else {
            continue;
        };
        for w in &r.ingredients {
            let o = norm(&w.object);
            let state = w.state.as_deref().unwrap_or("").trim().to_lowercase();
            if !["milk", "cream", "half and half"].contains(&o.as_str()) || state == "whipped" {
                continue;
            }
            // The FOON writes half-and-half with hyphens.
            let Some(at) = joins_at(&us, &o) else {
                continue;
            };
            seen += 1;
            if at < liquid {
                bad.push(format!(
                    "{}: {o} joins at unit {}, before the broth or water (unit {})",
                    r.id,
                    at + 1,
                    liquid + 1
                ));
            }
        }
    }
    assert!(seen >= 3, "only {seen} soups' milk or cream");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_toasts_milk_extract_spices_and_flour_are_beaten_into_the_egg_before_the_bread() {
    // At c6d8ef3 the toasts put a whole uncracked egg beside the bread in
    // the hot pan, pick-and-placed vanilla and spices into it, poured a
    // raw flour paste onto the frying bread and poured the milk twice.
    let soak = [
        "milk",
        "cream",
        "half and half",
        "vanilla",
        "extract",
        "vanilla extract",
        "cinnamon",
        "nutmeg",
        "salt",
        "flour",
        "cornstarch",
    ];
    let holds =
        |o: &Value, w: &str| label(o) == w || strs(&o["ingredients"]).iter().any(|i| i == w);
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["bread"]) {
        let us = units(&j);
        // A toast soaked in egg: some unit gives bread and egg together.
        if !us
            .iter()
            .any(|(_, _, outs)| outs.iter().any(|o| holds(o, "bread") && holds(o, "egg")))
        {
            continue;
        }
        seen += 1;
        let mut milk_pours = 0;
        for (motion, ins, _) in &us {
            let on_bread = ins.iter().any(|o| holds(o, "bread"));
            for o in ins.iter().filter(|o| strs(&o["ingredients"]).is_empty()) {
                let l = label(o);
                if l == "milk" {
                    milk_pours += 1;
                }
                if on_bread && soak.contains(&l.as_str()) {
                    bad.push(format!("{}: {l} joins the bread at {motion}", r.id));
                }
                let st = strs(&o["states"]);
                if on_bread && l == "egg" && !st.iter().any(|s| s == "beaten" || s == "cracked") {
                    bad.push(format!(
                        "{}: an egg {st:?} joins the bread at {motion}",
                        r.id
                    ));
                }
            }
        }
        if milk_pours > 1 {
            bad.push(format!("{}: milk joins {milk_pours} times", r.id));
        }
    }
    assert!(seen >= 3, "only {seen} toasts soaked in egg");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_sauce_is_sprinkled() {
    // At c6d8ef3 okonomiyaki, oyster and soy sauce were "sprinkled" into an
    // omelette's eggs (037072f10a, 137c355c2e): a sauce is poured.
    let mut bad = Vec::new();
    let mut sprinkles = 0;
    for (r, j) in trees_of(&[
        "noodle", "omelette", "rice", "soup", "salad", "cake", "drink",
    ]) {
        if j["tree"].is_null() {
            continue;
        }
        for (k, (motion, ins, _)) in units(&j).iter().enumerate() {
            if motion != "sprinkle" {
                continue;
            }
            sprinkles += 1;
            for o in ins {
                let l = label(o);
                if l.ends_with(" sauce") {
                    bad.push(format!("{}: unit {} sprinkles {l}", r.id, k + 1));
                }
            }
        }
    }
    assert!(sprinkles >= 10, "only {sprinkles} sprinkles");
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The recipe's own words for what it asks, spaces taken out
/// (`brownsugar` and `brown sugar` alike).
fn asked_words(r: &ApproxRequest) -> Vec<String> {
    r.ingredients
        .iter()
        .map(|w| norm(&w.object).replace(' ', ""))
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_cake_made_from_its_mix_takes_in_no_plain_flour() {
    // At a895b4f the cake mix of 00285184ba and 00cc328770 joined the
    // batter, and the brownie's own flour was mixed in beside it ("kept,
    // not requested"): the mix is the dry base.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in trees_of(&["cake"]) {
        let asked = asked_words(&r);
        let mix = r.ingredients.iter().any(|w| {
            norm(&w.object) == "cake"
                && matches!(
                    w.state.as_deref().unwrap_or("").trim(),
                    "ground" | "powder" | "mix"
                )
        });
        if !mix || asked.iter().any(|a| a == "flour") || j["tree"].is_null() {
            continue;
        }
        seen += 1;
        for (k, (motion, ins, _)) in units(&j).iter().enumerate() {
            if ins
                .iter()
                .any(|o| label(o) == "flour" || strs(&o["ingredients"]).contains(&"flour".into()))
            {
                bad.push(format!(
                    "{}: unit {} ({motion}) takes in flour",
                    r.id,
                    k + 1
                ));
            }
        }
    }
    assert!(seen >= 2, "only {seen} cakes asked as their mix");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_unit_makes_a_food_out_of_water_alone() {
    // At a895b4f a spoon stirred the tap water of 00421bfcd3 into "coffee",
    // the FOON's instant coffee dropped.
    let water = |l: &str| l.contains("water") || l == "ice";
    let mut bad = Vec::new();
    let mut with_water = 0;
    for (r, j) in trees_of(&["cake", "drinks"]) {
        if j["tree"].is_null() {
            continue;
        }
        for (k, (motion, ins, outs)) in units(&j).iter().enumerate() {
            // What the unit takes in beside its tools (objects of no state,
            // content or place): all water, and some.
            let held: Vec<&Value> = ins
                .iter()
                .filter(|o| {
                    !(o["states"].as_array().is_none_or(|s| s.is_empty())
                        && o["container"].is_null()
                        && strs(&o["ingredients"]).is_empty())
                })
                .collect();
            let is_water = |o: &&Value| {
                let c = strs(&o["ingredients"]);
                if c.is_empty() {
                    water(&label(o))
                } else {
                    c.iter().all(|i| water(i))
                }
            };
            if !held.iter().any(is_water) {
                continue;
            }
            with_water += 1;
            if !held.iter().all(is_water) {
                continue;
            }
            for o in outs {
                for i in strs(&o["ingredients"]) {
                    if !water(&i) {
                        bad.push(format!(
                            "{}: unit {} ({motion}) makes {i} of water alone",
                            r.id,
                            k + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(with_water >= 3, "only {with_water} units take in water");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_kind_asked_beside_its_general_food_is_not_spliced_as_it() {
    // At a895b4f the brown sugar of 0017742044 came as the FOON's white
    // sugar, which the recipe also asks: two white sugars, no brown one.
    // (Nutmeg beside cinnamon, from cinnamon's shaker, was judged fine.)
    let mut bad = Vec::new();
    let mut splices = 0;
    for (r, j) in trees_of(&["bread", "cake"]) {
        let asked = asked_words(&r);
        for s in j["splices"].as_array().into_iter().flatten() {
            splices += 1;
            let to = norm(s["ingredient"].as_str().unwrap_or("")).replace(' ', "");
            let from = norm(s["object"]["label"].as_str().unwrap_or("")).replace(' ', "");
            // `to` a kind the recipe names by another food it asks (brown
            // sugar, sugar), spliced as that food or another of its name.
            let general = asked
                .iter()
                .any(|a| *a != to && to.ends_with(a.as_str()) && from.ends_with(a.as_str()));
            if from != to && general {
                bad.push(format!("{}: {to} spliced as the asked {from}", r.id));
            }
        }
    }
    assert!(splices >= 30, "only {splices} splices");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_spread_spreads_one_food_on_another() {
    // At a895b4f a knife "spread" the toast of 001f938961 with nothing,
    // the FOON's butter dropped.
    let tool = |o: &Value| {
        o["states"].as_array().is_none_or(|s| s.is_empty())
            && o["container"].is_null()
            && strs(&o["ingredients"]).is_empty()
    };
    let mut bad = Vec::new();
    let mut spreads = 0;
    for (r, j) in trees_of(&["bread"]) {
        if j["tree"].is_null() {
            continue;
        }
        for (k, (motion, ins, _)) in units(&j).iter().enumerate() {
            if !motion.contains("spread") {
                continue;
            }
            spreads += 1;
            let mut foods: Vec<String> = Vec::new();
            for o in ins.iter().filter(|o| !tool(o)) {
                let c = strs(&o["ingredients"]);
                if c.is_empty() {
                    foods.push(label(o));
                } else {
                    foods.extend(c);
                }
            }
            foods.sort();
            foods.dedup();
            if foods.len() < 2 {
                bad.push(format!("{}: unit {} spreads {foods:?} alone", r.id, k + 1));
            }
        }
    }
    assert!(spreads >= 2, "only {spreads} spreads");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_raw_butter_goes_into_a_salad() {
    // At a895b4f cubes of softened butter were poured into the lettuce of
    // 004628ff8d: a salad's butter toasts its nuts or croutons.
    let mut bad = Vec::new();
    let mut asked = 0;
    for (r, j) in trees_of(&["salad"]) {
        if !r.ingredients.iter().any(|w| norm(&w.object) == "butter") {
            continue;
        }
        asked += 1;
        if j["tree"].is_null() {
            continue;
        }
        for (k, (motion, ins, _)) in units(&j).iter().enumerate() {
            let butter = ins.iter().any(|o| {
                label(o) == "butter" || strs(&o["ingredients"]).contains(&"butter".into())
            });
            if butter && !heating(motion) {
                bad.push(format!(
                    "{}: unit {} ({motion}) takes in raw butter",
                    r.id,
                    k + 1
                ));
            }
        }
    }
    assert!(asked >= 1, "no salad asks butter");
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_omelettes_sauce_never_lies_alone_in_the_fat_under_the_eggs() {
    // At a895b4f the spaghetti sauce of 147013e475 was poured into the
    // buttered pan and the eggs poured onto it; 037072f10a's and
    // 137c355c2e's sauces join the pan's fillings, fried before the eggs.
    let fat = |l: &str| l == "butter" || l.ends_with("oil") || l == "cooking spray";
    let mut bad = Vec::new();
    let mut sauces = 0;
    for (r, j) in trees_of(&["omelette"]) {
        if j["tree"].is_null() {
            continue;
        }
        let us = units(&j);
        // The unit pouring the beaten eggs into the pan: one whose output
        // vessel holds egg where none of its inputs held it already.
        let eggs_in = us.iter().position(|(_, ins, outs)| {
            outs.iter().any(|o| {
                strs(&o["ingredients"]).contains(&"egg".into()) && o["label"] != "mixing bowl"
            }) && ins.iter().any(|o| label(o) == "egg")
        });
        let Some(eggs_in) = eggs_in else { continue };
        for (k, (motion, ins, outs)) in us.iter().enumerate().take(eggs_in) {
            for s in ins.iter().map(label).filter(|l| l.ends_with(" sauce")) {
                sauces += 1;
                for o in outs.iter().filter(|o| strs(&o["ingredients"]).contains(&s)) {
                    let held = strs(&o["ingredients"]);
                    let on_fat = held.iter().any(|h| fat(h));
                    if on_fat && held.iter().all(|h| fat(h) || h.ends_with(" sauce")) {
                        bad.push(format!(
                            "{}: unit {} ({motion}) pours {s} into {held:?} before the eggs",
                            r.id,
                            k + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(sauces >= 3, "only {sauces} sauces before the eggs");
    assert!(bad.is_empty(), "{bad:#?}");
}
