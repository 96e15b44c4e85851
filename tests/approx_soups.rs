//! Issue 23, session 13: soups a cook would accept and cakes that are
//! cakes. Read from the printed trees (as `--format json` gives them) with
//! the test's own walks and word lists, written apart from the library's.

mod common;

use foon::{ApproxRequest, Dataset, Inputs};
use serde_json::Value;

/// The best answer's JSON (with its tree) for every shared recipe.
fn all_trees() -> Vec<(ApproxRequest, Value)> {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    foon::read_recipes(&dir.parent().unwrap().join("recipes"))
        .unwrap()
        .into_iter()
        .map(|r| {
            let j = foon::answer_json(&approx.approximate(&r), true, 0.0);
            (r, j)
        })
        .collect()
}

fn units(j: &Value) -> Vec<Value> {
    j["tree"].as_array().cloned().unwrap_or_default()
}

fn list(v: &Value) -> Vec<Value> {
    v.as_array().cloned().unwrap_or_default()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_grind_or_grate_has_a_food_to_grind() {
    // At 84d3d8f nine soups ended with a grind over the served bowl whose
    // pepper mill and pepper were dropped: grinding nothing marked the
    // soup cooked. A grind or grate takes one plain food.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        for (i, u) in units(&j).iter().enumerate() {
            let motion = u["motion"].as_str().unwrap_or("");
            if !["grind", "grate"].contains(&motion.trim_end_matches('*')) {
                continue;
            }
            // A plain food: no ingredients of its own, and in something or
            // in some state other than empty (a peeled ginger in the hand;
            // a grater or ladle has neither).
            let plain_food = list(&u["inputs"]).iter().any(|o| {
                let states = list(&o["states"]);
                list(&o["ingredients"]).is_empty()
                    && (!o["container"].is_null()
                        || states.iter().any(|s| s.as_str() != Some("empty")))
            });
            if !plain_food {
                bad.push(format!(
                    "{} unit {}: {motion} with nothing to grind",
                    r.id,
                    i + 1
                ));
            }
        }
    }
    assert!(bad.is_empty(), "{} idle grinds: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_cake_recipe_gets_a_cake_not_a_cookie_or_pancake() {
    // At 84d3d8f two mug cakes got the FOON's chocolate chip cookie; the
    // judges count a cookie as another kind of dish (a brownie, a sheet
    // cake, counts as a cake).
    let other_kinds = ["cookie", "cookies", "pancake", "pancakes", "biscuit"];
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        if r.dish_type.as_deref() != Some("cake") {
            continue;
        }
        let dish = j["dish"].as_str().unwrap_or("");
        let head = dish.split_whitespace().last().unwrap_or("");
        if other_kinds.contains(&head) {
            bad.push(format!("{}: {dish}", r.id));
        }
    }
    assert!(
        bad.is_empty(),
        "{} cakes of another kind: {bad:#?}",
        bad.len()
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_noodle_meat_seafood_egg_or_whipped_cream_is_blended() {
    // At 84d3d8f the tomato-soup donor's blender took the recipe's
    // noodles, seafood and raw ribs: a cook purées the vegetables and adds
    // these to the pot after.
    let bites = [
        "noodle",
        "spaghetti",
        "pasta",
        "rib",
        "fish",
        "shrimp",
        "prawn",
        "clam",
        "crab",
        "crabmeat",
        "squid",
        "mussel",
        "lobster",
        "snapper",
        "chicken",
        "beef",
        "pork",
        "egg",
        "whipped cream",
    ];
    let is_bite = |x: &str| {
        bites
            .iter()
            .any(|b| x == *b || x.ends_with(&format!(" {b}")) || x == format!("{b}s"))
    };
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        for (i, u) in units(&j).iter().enumerate() {
            if !["blend", "puree"].contains(&u["motion"].as_str().unwrap_or("")) {
                continue;
            }
            for o in list(&u["inputs"]) {
                for x in list(&o["ingredients"]) {
                    let x = x.as_str().unwrap_or("");
                    if is_bite(x) {
                        bad.push(format!("{} unit {}: {x} blended", r.id, i + 1));
                    }
                }
            }
        }
    }
    assert!(bad.is_empty(), "{} foods blended: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_rice_barley_or_hamburger_is_blended() {
    // At 5992754 the judges found raw hamburger and dry rice puréed in the
    // blender of two soups (cases 109, 110): a cook simmers the rice whole
    // and adds the meat to the pot after the blend.
    let whole = |x: &str| {
        x == "hamburger"
            || x.ends_with(" hamburger")
            || x == "rice"
            || x.ends_with(" rice")
            || x.ends_with("barley")
    };
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        for (i, u) in units(&j).iter().enumerate() {
            if !["blend", "puree"]
                .contains(&u["motion"].as_str().unwrap_or("").trim_end_matches('*'))
            {
                continue;
            }
            for o in list(&u["inputs"]) {
                for x in list(&o["ingredients"]) {
                    let x = x.as_str().unwrap_or("");
                    if whole(x) {
                        bad.push(format!("{} unit {}: {x} blended", r.id, i + 1));
                    }
                }
            }
        }
    }
    assert!(bad.is_empty(), "{} foods blended: {bad:#?}", bad.len());
}

/// Whether an object holds `food` (in its ingredient list).
fn holds(o: &Value, food: &str) -> bool {
    list(&o["ingredients"])
        .iter()
        .any(|i| i.as_str() == Some(food))
}

fn states(o: &Value) -> Vec<String> {
    list(&o["states"])
        .iter()
        .filter_map(|s| s.as_str().map(str::to_string))
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn what_joins_a_soup_pot_raw_is_cooked_before_it_is_served() {
    // At ce5b206 the potato-soup donor put raw rice, diced potato and
    // ground beef into the hot pot and ladled the soup out "partly cooked"
    // (cases 108, 109, 110, 115, 119, 120 of the judges). A soup is not
    // served undone, and such a food is followed by a unit that heats it.
    let raw_foods = [
        "rice",
        "potato",
        "carrot",
        "hamburger",
        "beef",
        "ground beef",
        "meat",
        "pork",
        "chicken",
    ];
    let heat = ["simmer", "boil", "cook", "heat", "fry", "cook and stir"];
    let undone = ["partly cooked", "uncooked", "raw"];
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        if r.dish_type.as_deref() != Some("soup") {
            continue;
        }
        let us = units(&j);
        let dish = j["dish"].as_str().unwrap_or("");
        if let Some(last) = us.last() {
            for o in list(&last["outputs"]) {
                if o["label"].as_str() == Some(dish)
                    && states(&o).iter().any(|s| undone.contains(&s.as_str()))
                {
                    bad.push(format!("{}: {dish} served {:?}", r.id, states(&o)));
                }
            }
        }
        for (i, u) in us.iter().enumerate() {
            for o in list(&u["inputs"]) {
                let label = o["label"].as_str().unwrap_or("");
                if !raw_foods.contains(&label) || !list(&o["ingredients"]).is_empty() {
                    continue;
                }
                if states(&o)
                    .iter()
                    .any(|s| s.starts_with("cook") || s == "fried")
                {
                    continue;
                }
                // Joined a hot mixture here.
                let joined_hot = list(&u["outputs"])
                    .iter()
                    .any(|m| holds(m, label) && states(m).iter().any(|s| s == "hot"));
                if !joined_hot {
                    continue;
                }
                let heated_after = us[i + 1..].iter().any(|v| {
                    heat.contains(&v["motion"].as_str().unwrap_or("").trim_end_matches('*'))
                        && list(&v["inputs"]).iter().any(|m| holds(m, label))
                });
                if !heated_after {
                    bad.push(format!("{} unit {}: raw {label} never heated", r.id, i + 1));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{} undone soups: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_vegetable_is_cut_before_it_joins_a_hot_soup_pot() {
    // At ce5b206 a capsicum, asparagus and a peeled squash the recipe gave
    // whole went into the hot pot whole (cases 106, 112, 120).
    let cut_by_a_cook = [
        "capsicum",
        "asparagu",
        "asparagus",
        "squash",
        "zucchini",
        "eggplant",
        "bell pepper",
        "celery",
        "leek",
        "potato",
        "carrot",
    ];
    let cut = [
        "chop", "dice", "slice", "minc", "cube", "cut", "halve", "quarter", "julienne", "grat",
        "shred", "mash", "puree",
    ];
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        if r.dish_type.as_deref() != Some("soup") {
            continue;
        }
        for (i, u) in units(&j).iter().enumerate() {
            for o in list(&u["inputs"]) {
                let label = o["label"].as_str().unwrap_or("");
                if !cut_by_a_cook.contains(&label) || !list(&o["ingredients"]).is_empty() {
                    continue;
                }
                let into_hot = list(&u["outputs"])
                    .iter()
                    .any(|m| holds(m, label) && states(m).iter().any(|s| s == "hot"));
                if into_hot
                    && !states(&o)
                        .iter()
                        .any(|s| cut.iter().any(|c| s.starts_with(c)))
                {
                    bad.push(format!(
                        "{} unit {}: {label} {:?} into the hot pot",
                        r.id,
                        i + 1,
                        states(&o)
                    ));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{} uncut vegetables: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_soup_of_vegetables_grain_or_meat_simmers_in_a_liquid() {
    // At 7f73057 two soups whose recipes name no water or broth (cases 108,
    // 117: spinach and raw rice; chicken and noodles) dropped the donor's
    // broth and water and "simmered" the pot dry. Where a soup's recipe
    // asks such foods and no liquid, the last heat of the pot takes in a
    // mixture holding broth, stock, water, milk or cream.
    let liquid = |f: &str| {
        f.contains("broth")
            || f.contains("stock")
            || f.contains("water")
            || f.contains("milk")
            || f.contains("cream")
            || f.contains("bouillon")
    };
    let cooked_in_it = [
        "rice",
        "noodle",
        "pasta",
        "barley",
        "spinach",
        "potato",
        "carrot",
        "celery",
        "onion",
        "chicken",
        "beef",
        "pork",
        "hamburger",
        "bean",
        "lentil",
        "pea",
        "cabbage",
    ];
    let heat = ["simmer", "boil", "cook", "heat"];
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let asked: Vec<&str> = r.ingredients.iter().map(|w| w.object.as_str()).collect();
        if r.dish_type.as_deref() != Some("soup")
            || asked.iter().any(|a| liquid(a))
            || !asked.iter().any(|a| cooked_in_it.contains(a))
        {
            continue;
        }
        let us = units(&j);
        let Some(last_heat) = us
            .iter()
            .rev()
            .find(|u| heat.contains(&u["motion"].as_str().unwrap_or("").trim_end_matches('*')))
        else {
            bad.push(format!("{}: the soup is never heated", r.id));
            continue;
        };
        let wet = list(&last_heat["inputs"]).iter().any(|o| {
            list(&o["ingredients"])
                .iter()
                .any(|i| i.as_str().is_some_and(liquid))
        });
        if !wet {
            bad.push(format!("{}: {} with no liquid", r.id, last_heat["motion"]));
        }
    }
    assert!(bad.is_empty(), "{} dry soups: {bad:#?}", bad.len());
}

/// The best answers of the named shared recipes only (a whole-corpus walk
/// costs ~10 s in debug; these rules concern the tomato-soup soups).
fn trees_of(ids: &[&str]) -> Vec<(ApproxRequest, Value)> {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    foon::read_recipes(&dir.parent().unwrap().join("recipes"))
        .unwrap()
        .into_iter()
        .filter(|r| ids.contains(&r.id.as_str()))
        .map(|r| {
            let j = foon::answer_json(&approx.approximate(&r), true, 0.0);
            (r, j)
        })
        .collect()
}

/// The judges' soups of session 16 made from the FOON's blended tomato soup.
const TOMATO_SOUPS: &[&str] = &["0017bcd23f", "00181ba854", "00202f23e5", "0049525d87"];

fn label(o: &Value) -> &str {
    o["label"].as_str().unwrap_or("")
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pour_into_a_vessel_gives_only_the_foods_it_carries() {
    // At a895b4f a scoop of peppers (109), of cabbage and carrot (110) and
    // of celery and onion (118) gave `tomato (paste) in [blender jar]`,
    // the donor's dropped paste, which the blend then took. A food a pour
    // gives into a vessel is one it takes, a part of one (an egg's white
    // and yolk), or one another vessel it takes holds.
    let transfers = [
        "pour",
        "scoop and pour",
        "scrape",
        "pour and scrape",
        "sprinkle",
    ];
    let mut bad = Vec::new();
    for (r, j) in trees_of(TOMATO_SOUPS) {
        for (k, u) in units(&j).iter().enumerate() {
            let m = u["motion"].as_str().unwrap_or("");
            if !transfers.contains(&m) {
                continue;
            }
            let inputs = list(&u["inputs"]);
            for o in list(&u["outputs"]) {
                let Some(into) = o["container"].as_str() else {
                    continue;
                };
                if !list(&o["ingredients"]).is_empty() {
                    continue;
                }
                let words: Vec<&str> = label(&o).split(' ').collect();
                let carried = inputs.iter().any(|i| {
                    label(i).split(' ').any(|w| words.contains(&w))
                        || (label(i) != into && holds(i, label(&o)))
                });
                if !carried {
                    bad.push(format!(
                        "{} unit {}: {m} gives {} from nothing",
                        r.id,
                        k + 1,
                        label(&o)
                    ));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_pour_of_nothing_and_no_uncover_of_a_lid_never_put_on() {
    // At a895b4f the tomato soups poured an empty bowl's nothing into the
    // blender jar (109, 110, 118) and uncovered a pot no unit had covered.
    let mut bad = Vec::new();
    for (r, j) in trees_of(TOMATO_SOUPS) {
        let us = units(&j);
        for (k, u) in us.iter().enumerate() {
            let m = u["motion"].as_str().unwrap_or("");
            let (ins, outs) = (list(&u["inputs"]), list(&u["outputs"]));
            if m == "pour" && ins.len() == 1 && outs.iter().any(|o| o == &ins[0]) {
                bad.push(format!("{} unit {}: a pour of nothing", r.id, k + 1));
            }
            if m == "uncover" {
                let lid = ins.iter().find(|i| label(i).ends_with("lid")).map(label);
                let put_on = us[..k]
                    .iter()
                    .any(|e| list(&e["outputs"]).iter().any(|o| Some(label(o)) == lid));
                if lid.is_some() && !put_on {
                    bad.push(format!(
                        "{} unit {}: uncovers a lid never put on",
                        r.id,
                        k + 1
                    ));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_chunky_soup_keeps_its_cut_vegetables_out_of_the_blender_and_gets_its_water() {
    // At a895b4f the hamburger-rice soup (109) and the beef-rice soup (110)
    // blended their diced, chopped and sliced vegetables raw; 109's water
    // only washed the celery. A cook puts them into the pot cut, and the
    // recipe's water reaches the pot.
    let cut = ["onion", "sweet pepper", "celery", "cabbage", "carrot"];
    let mut bad = Vec::new();
    for (r, j) in trees_of(&["0017bcd23f", "00181ba854"]) {
        let us = units(&j);
        for (k, u) in us.iter().enumerate() {
            if u["motion"].as_str() != Some("blend") {
                continue;
            }
            for o in list(&u["outputs"]) {
                for v in cut.iter().filter(|v| holds(&o, v)) {
                    bad.push(format!("{} unit {}: blends the cut {v}", r.id, k + 1));
                }
            }
        }
        let soup_water = us.iter().any(|u| {
            list(&u["outputs"])
                .iter()
                .any(|o| label(o) == "pot" && holds(o, "water"))
        });
        if !soup_water {
            bad.push(format!("{}: no water reaches the pot", r.id));
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_raw_melon_soup_is_not_heated() {
    // At a895b4f the melon soup with cilantro and hot sauce (111) was
    // heated, cooked and simmered; a raw fruit soup is served cold.
    let (r, j) = trees_of(&["00202f23e5"]).pop().unwrap();
    let heated: Vec<String> = units(&j)
        .iter()
        .filter(|u| {
            list(&u["inputs"])
                .iter()
                .any(|o| ["stove", "oven", "microwave"].contains(&label(o)))
        })
        .map(|u| u["motion"].as_str().unwrap_or("").to_string())
        .collect();
    assert!(!units(&j).is_empty(), "{}: no tree", r.id);
    assert!(heated.is_empty(), "{}: {heated:?}", r.id);
}
