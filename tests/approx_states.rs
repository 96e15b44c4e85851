//! Issue 23, session 13: each requested ingredient in the state a cook
//! means, substitutes that take no state a cook would not give the item,
//! and no unit making food from nothing. Read from the printed trees (as
//! `--format json` gives them) with the test's own walks and word lists,
//! written apart from the library's.

mod common;

use foon::{ApproxRequest, Dataset, Inputs};
use serde_json::Value;

/// The best answer's JSON (with its tree) for each request; `None` asks
/// for every shared recipe.
fn answers(lines: Option<&[&str]>) -> Vec<(ApproxRequest, Value)> {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    let requests = match lines {
        Some(l) => l
            .iter()
            .map(|x| ApproxRequest::from_line(x).unwrap())
            .collect(),
        None => foon::read_recipes(&dir.parent().unwrap().join("recipes")).unwrap(),
    };
    requests
        .into_iter()
        .map(|r| {
            let j = foon::answer_json(&approx.approximate(&r), true, 0.0);
            (r, j)
        })
        .collect()
}

fn all_trees() -> Vec<(ApproxRequest, Value)> {
    answers(None)
}

/// The best answers for the shared recipes of these ids.
fn recipes(ids: &[&str]) -> Vec<(ApproxRequest, Value)> {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    let all = foon::read_recipes(&dir.parent().unwrap().join("recipes")).unwrap();
    let picked: Vec<_> = all
        .into_iter()
        .filter(|r| ids.contains(&r.id.as_str()))
        .map(|r| {
            let j = foon::answer_json(&approx.approximate(&r), true, 0.0);
            (r, j)
        })
        .collect();
    assert_eq!(picked.len(), ids.len(), "a recipe of {ids:?} is missing");
    picked
}

fn line(request: &str) -> Value {
    answers(Some(&[request])).remove(0).1
}

/// Every object of the tree (inputs and outputs of every unit).
fn objects(j: &Value) -> Vec<Value> {
    j["tree"]
        .as_array()
        .map(|t| {
            t.iter()
                .flat_map(|u| {
                    let ins = u["inputs"].as_array().cloned().unwrap_or_default();
                    let outs = u["outputs"].as_array().cloned().unwrap_or_default();
                    ins.into_iter().chain(outs)
                })
                .collect()
        })
        .unwrap_or_default()
}

fn strs(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str())
                .map(str::to_string)
                .collect()
        })
        .unwrap_or_default()
}

fn label(o: &Value) -> String {
    o["label"].as_str().unwrap_or("").to_string()
}

/// The requested labels (as the recipe writes them) with their states.
fn asked(r: &ApproxRequest) -> Vec<(String, String)> {
    r.ingredients
        .iter()
        .map(|w| (w.object.clone(), w.state.clone().unwrap_or_default()))
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_state_that_names_a_foon_food_is_that_food() {
    // Whipped cream asked as `cream (whipped)` was creamed unwhipped into
    // the butter; `chili (ground)` was a whole chili pepper in a rice ball.
    let j = line("cake: flour, sugar, egg, butter, cream (whipped)");
    let labels: Vec<String> = objects(&j).iter().map(label).collect();
    assert!(
        labels.iter().any(|l| l == "whipped cream"),
        "no whipped cream in {labels:?}"
    );
    let j = line("rice: rice, water, onion (chopped), chili (ground)");
    let labels: Vec<String> = objects(&j).iter().map(label).collect();
    assert!(
        labels.iter().any(|l| l == "chili powder"),
        "no chili powder in {labels:?}"
    );
    assert!(
        !labels.iter().any(|l| l == "chili pepper" || l == "chili"),
        "a whole chili where ground chili was asked: {labels:?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_egg_asked_whipped_or_beaten_is_never_boiled_whole() {
    // At 294edc0 the kugels' and omelette-like noodles' eggs, asked
    // whipped, were the ramen's egg cracked into the broth and boiled.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let beaten = asked(&r).iter().any(|(o, s)| {
            o.starts_with("egg") && ["whipped", "whisked", "beaten"].contains(&s.as_str())
        });
        if !beaten {
            continue;
        }
        for o in objects(&j) {
            let l = label(&o);
            let st = strs(&o["states"]);
            if l.starts_with("egg")
                && st.iter().any(|s| {
                    ["boiled", "poached", "hardboiled", "hard-boiled"].contains(&s.as_str())
                })
            {
                bad.push(format!("{}: {l} {st:?}", r.id));
                break;
            }
        }
    }
    assert!(bad.is_empty(), "{} eggs boiled whole: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_substitute_asked_ground_is_not_peeled_grated_or_cut() {
    // Cinnamon (ground) ← ginger was peeled and grated like the root.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        for s in j["substitutions"].as_array().unwrap() {
            let to = s["to"].as_str().unwrap();
            if !asked(&r).iter().any(|(o, st)| o == to && st == "ground") {
                continue;
            }
            for o in objects(&j).iter().filter(|o| label(o) == to) {
                let st = strs(&o["states"]);
                if st.iter().any(|x| {
                    ["peeled", "grated", "sliced", "chopped", "halved", "cubed"]
                        .contains(&x.as_str())
                }) {
                    bad.push(format!("{}: {to} {st:?} ← {}", r.id, s["from"]));
                    break;
                }
            }
        }
    }
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Raw meats a cook never serves unheated (crab meat and ham are sold
/// cooked or cured).
const RAW_MEATS: &[&str] = &[
    "chicken",
    "bacon",
    "beef",
    "pork",
    "turkey",
    "sausage",
    "shrimp",
    "lamb",
    "steak",
    "rib",
    "ground round",
    "ground beef",
];

const HEAT: &[&str] = &[
    "cook",
    "fry",
    "boil",
    "simmer",
    "bake",
    "heat",
    "toast",
    "broil",
    "roast",
    "grill",
    "steam",
    "saute",
    "microwave",
];

const COOKED: &[&str] = &[
    "cooked", "fried", "baked", "roasted", "grilled", "boiled", "browned", "smoked", "sauteed",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_raw_meat_in_a_dish_that_heats_nothing_comes_cooked() {
    // At 294edc0: raw sliced bacon laid in a sandwich, chicken only chopped
    // raw and tossed into a salad.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let Some(tree) = j["tree"].as_array() else {
            continue;
        };
        for (item, state) in asked(&r) {
            if !RAW_MEATS.contains(&item.as_str()) || COOKED.iter().any(|c| state.contains(c)) {
                continue;
            }
            // Only dishes that heat no mixture at all (a salad, a
            // sandwich): where a soup heats something but not the meat
            // that joined it is where the meat joins (not checked here).
            let dish_heats = tree.iter().any(|u| {
                let m = u["motion"].as_str().unwrap_or("").trim_end_matches('*');
                (HEAT.iter().any(|h| m.starts_with(h)) || m == "turn on")
                    && u["inputs"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .any(|o| !strs(&o["ingredients"]).is_empty())
            });
            if dish_heats {
                continue;
            }
            let of_it = |o: &Value| label(o) == item || strs(&o["ingredients"]).contains(&item);
            let present = objects(&j).iter().any(of_it);
            let heated = tree.iter().any(|u| {
                let m = u["motion"].as_str().unwrap_or("").trim_end_matches('*');
                (HEAT.iter().any(|h| m.starts_with(h)) || m == "turn on")
                    && u["inputs"].as_array().unwrap().iter().any(of_it)
            });
            let cooked = objects(&j).iter().any(|o| {
                label(o) == item
                    && strs(&o["states"])
                        .iter()
                        .any(|s| COOKED.contains(&s.as_str()))
            });
            if present && !heated && !cooked {
                bad.push(format!("{} ({}): {item} ({state})", r.id, j["dish"]));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} raw meats served raw: {bad:#?}",
        bad.len()
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_unit_makes_food_from_nothing() {
    // At 294edc0 a stir of a spoon alone put out a bowl of coffee, and a
    // fork alone a beaten egg: their foods had been dropped. A unit with no
    // input that is or holds food (a tool alone, an empty vessel) puts out
    // no food.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let Some(tree) = j["tree"].as_array() else {
            continue;
        };
        for u in tree {
            let m = u["motion"].as_str().unwrap_or("");
            let holds_food = |o: &Value| {
                let st = strs(&o["states"]);
                !strs(&o["ingredients"]).is_empty()
                    || o["container"].is_string()
                    || !(st.is_empty()
                        || st.iter().all(|s| {
                            s == "empty"
                                || s.starts_with("off")
                                || s == "on"
                                || s == "hot"
                                || s == "heated"
                        }))
            };
            let food_in = u["inputs"].as_array().unwrap().iter().any(holds_food);
            let in_labels: Vec<String> =
                u["inputs"].as_array().unwrap().iter().map(label).collect();
            // A food put out: a vessel holding something, or a thing in a
            // vessel that was not among the inputs (a pan set on the stove
            // is no food).
            let food_out = u["outputs"].as_array().unwrap().iter().any(|o| {
                !strs(&o["ingredients"]).is_empty()
                    || (o["container"].is_string() && !in_labels.contains(&label(o)))
            });
            // A faucet turned on gives water: it is the kitchen's source.
            let faucet = u["inputs"]
                .as_array()
                .unwrap()
                .iter()
                .any(|o| label(o) == "faucet");
            if !food_in && food_out && !faucet {
                bad.push(format!("{}: {m}", r.id));
            }
        }
        // What the answer reports as made from nothing is such a unit: a
        // raw chicken taken from the kitchen is food.
        for f in strs(&j["from_nothing"]) {
            if f.contains("chicken") {
                bad.push(format!("{}: reported from nothing: {f}", r.id));
            }
        }
    }
    assert!(bad.is_empty(), "{} units: {bad:#?}", bad.len());
}

/// Fruits whose skin a cook throws away.
const SKINNED: &[&str] = &[
    "orange",
    "lemon",
    "lime",
    "grapefruit",
    "avocado",
    "mango",
    "banana",
    "pineapple",
    "melon",
    "watermelon",
    "cantaloupe",
    "kiwi",
    "papaya",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_fruit_goes_into_the_blender_without_its_skin() {
    // At 294edc0 an orange only halved was poured into the smoothie's
    // blender with its peel, an avocado whole.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let Some(tree) = j["tree"].as_array() else {
            continue;
        };
        // Peeled or scooped from the skin anywhere in the tree.
        let peeled: Vec<String> = objects(&j)
            .iter()
            .filter(|o| {
                strs(&o["states"])
                    .iter()
                    .any(|s| s == "peeled" || s == "scooped")
            })
            .map(label)
            .collect();
        for u in tree {
            let into_blender = u["outputs"].as_array().unwrap().iter().any(|o| {
                let l = label(o);
                (l.contains("blender") || l.contains("food processor"))
                    && !strs(&o["ingredients"]).is_empty()
            });
            if !into_blender {
                continue;
            }
            for o in u["inputs"].as_array().unwrap() {
                let l = label(o);
                // The recipe asks the peel itself (lime peel, orange zest).
                let peel_asked = asked(&r).iter().any(|(a, s)| {
                    *a == l && ["peel", "zest", "rind"].iter().any(|p| s.contains(p))
                });
                let st = strs(&o["states"]);
                // A melon chopped is its flesh cut from the rind.
                let melon = l.contains("melon") || l == "cantaloupe";
                let off = st.iter().any(|s| melon && s == "chopped")
                    || st.iter().any(|s| {
                        [
                            "peeled", "juice", "diced", "cubed", "mashed", "scooped", "pureed",
                            "pulp",
                        ]
                        .contains(&s.as_str())
                    });
                if SKINNED.contains(&l.as_str()) && !off && !peeled.contains(&l) && !peel_asked {
                    bad.push(format!("{}: {l} {st:?}", r.id));
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} fruits blended in their skin: {bad:#?}",
        bad.len()
    );
}

/// Soft fresh cheeses: beaten, blended or spooned, never sliced.
const SOFT_FRESH: &[&str] = &[
    "cream cheese",
    "cottage cheese",
    "ricotta",
    "mascarpone",
    "neufchatel",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_soft_fresh_cheese_is_never_a_sliced_or_grated_one() {
    // At ce5b206 the kugels' and the smoothie's cottage cheese, and the
    // cakes' `cheese (creamy)`, were the FOON's packet slices.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let soft: Vec<String> = asked(&r)
            .into_iter()
            .filter(|(o, s)| SOFT_FRESH.contains(&o.as_str()) || o == "cheese" && s == "creamy")
            .map(|(o, _)| o)
            .collect();
        if soft.is_empty() {
            continue;
        }
        seen += 1;
        // What stands for it: a splice's object or a substitution's `to`.
        for s in j["splices"].as_array().into_iter().flatten() {
            let ing = s["ingredient"].as_str().unwrap_or("");
            if !(soft.iter().any(|x| x == ing) || ing == "cream cheese") {
                continue;
            }
            let o = &s["object"];
            let st = strs(&o["states"]);
            let cut = st
                .iter()
                .any(|x| ["sliced", "grated", "shredded", "cubed"].contains(&x.as_str()));
            if !SOFT_FRESH.contains(&label(o).as_str()) && !s["given"].as_bool().unwrap_or(false)
                || cut
            {
                bad.push(format!("{}: {ing} ← {} {st:?}", r.id, label(o)));
            }
        }
        for s in j["substitutions"].as_array().into_iter().flatten() {
            let to = s["to"].as_str().unwrap_or("");
            let from = s["from"].as_str().unwrap_or("");
            if soft.iter().any(|x| x == to || x == from) && !SOFT_FRESH.contains(&from) {
                bad.push(format!("{}: {to} ← {from}", r.id));
            }
        }
    }
    assert!(seen >= 5, "only {seen} recipes ask a soft fresh cheese");
    assert!(bad.is_empty(), "{} hard cheeses: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_fruit_asked_mashed_is_never_only_sliced() {
    // At ce5b206 the banana breads' and the fruit salad's banana, asked
    // mashed or crushed, went in sliced.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let mashed: Vec<String> = asked(&r)
            .into_iter()
            .filter(|(o, s)| {
                ["banana", "strawberry", "avocado"].contains(&o.as_str())
                    && ["mashed", "crushed", "pureed"].contains(&s.as_str())
            })
            .map(|(o, _)| o)
            .collect();
        for fruit in mashed {
            seen += 1;
            let states: Vec<Vec<String>> = objects(&j)
                .iter()
                .filter(|o| label(o) == fruit)
                .map(|o| strs(&o["states"]))
                .collect();
            let pulp = states
                .iter()
                .flatten()
                .any(|s| s.starts_with("mash") || s.starts_with("crush") || s.starts_with("pure"));
            if !pulp {
                bad.push(format!("{}: {fruit} {states:?}", r.id));
            }
        }
    }
    assert!(seen >= 3, "only {seen} fruits asked mashed");
    assert!(bad.is_empty(), "{} fruits not mashed: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_salads_egg_is_never_raw() {
    // At ce5b206 the potato salads' eggs were cracked, beaten and spooned
    // raw into the salad.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let egg = asked(&r).iter().any(|(o, s)| {
            o == "egg" && !["beaten", "whipped", "whisked", "raw"].contains(&s.as_str())
        });
        if r.dish_type.as_deref() != Some("salad") || !egg {
            continue;
        }
        seen += 1;
        for o in objects(&j) {
            let st = strs(&o["states"]);
            if label(&o) == "egg"
                && st
                    .iter()
                    .any(|s| ["beaten", "uncooked", "cracked", "raw"].contains(&s.as_str()))
            {
                bad.push(format!("{}: egg {st:?}", r.id));
                break;
            }
        }
    }
    assert!(seen >= 2, "only {seen} salads ask an egg");
    assert!(bad.is_empty(), "{} raw eggs: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_rice_cooks_dry_and_nothing_is_in_a_wrapper_the_tree_lacks() {
    // At ce5b206 the onigiri's water and seaweed were dropped: the rice
    // cooker was run on dry rice and the ball wrapped "in seaweed" that no
    // unit had.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let Some(tree) = j["tree"].as_array() else {
            continue;
        };
        let objs = objects(&j);
        let labels: Vec<String> = objs.iter().map(label).collect();
        for u in tree {
            let m = u["motion"].as_str().unwrap_or("");
            for o in u["inputs"].as_array().unwrap() {
                let ing = strs(&o["ingredients"]);
                if label(o) == "rice cooker"
                    && (m == "turn on" || m == "cook")
                    && ing.iter().any(|i| i.contains("rice"))
                    && !ing
                        .iter()
                        .any(|i| i.contains("water") || i.contains("broth"))
                {
                    bad.push(format!("{}: {m} of {ing:?}", r.id));
                }
            }
        }
        // A food wrapper an object is in is an object of the tree.
        for o in &objs {
            if let Some(c) = o["container"].as_str()
                && ["seaweed", "tortilla", "bun", "lettuce", "pancake"].contains(&c)
                && !labels.iter().any(|l| l == c)
            {
                bad.push(format!(
                    "{}: {} in [{c}], no {c} in the tree",
                    r.id,
                    label(o)
                ));
            }
        }
    }
    bad.dedup();
    assert!(bad.is_empty(), "{} units: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_onigiri_keeps_its_seaweed_and_its_rice_water() {
    // At ce5b206 a rice ball asked without seaweed was still wrapped "in
    // seaweed", and its rice cooked dry once the water was dropped.
    let j = line("rice: rice, salmon, salt");
    assert_eq!(j["dish"].as_str(), Some("onigiri"), "{}", j["dish"]);
    let objs = objects(&j);
    assert!(objs.iter().any(|o| label(o) == "seaweed"), "no seaweed");
    let kept = strs(&j["kept"]);
    assert!(
        kept.iter().any(|k| k == "seaweed"),
        "seaweed not named kept: {kept:?}"
    );
    assert!(
        objs.iter()
            .any(|o| label(o) == "rice cooker"
                && strs(&o["ingredients"]).iter().any(|i| i == "water")),
        "the rice cooker never holds water"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_rib_asked_as_a_vegetable_is_celery_not_meat() {
    // At ce5b206 a soup's `rib (whole veg)`, a celery rib, was the FOON's
    // packet of pork ribs, salted and simmered.
    let j = line("soup: oil, onion (whole veg), carrot (whole veg), rib (whole veg), noodle, salt");
    let labels: Vec<String> = objects(&j).iter().map(label).collect();
    let meat: Vec<&String> = labels
        .iter()
        .filter(|l| l.contains("rib") || l.contains("pork"))
        .collect();
    assert!(meat.is_empty(), "meat ribs for a celery rib: {meat:?}");
    assert!(
        labels.iter().any(|l| l == "celery"),
        "no celery in {labels:?}"
    );
    let inside: Vec<String> = objects(&j)
        .iter()
        .flat_map(|o| strs(&o["ingredients"]))
        .filter(|i| i.contains("rib"))
        .collect();
    assert!(inside.is_empty(), "a vessel holds ribs: {inside:?}");
}

/// Motions that cut or peel a vegetable.
const CUTTING: [&str; 7] = ["chop", "dice", "slice", "cut", "mince", "peel", "julienne"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_whole_vegetable_from_the_kitchen_is_cut_before_a_hot_dish() {
    // At ce5b206 the noodle soups' onion, asked whole and at hand whole in
    // the kitchen, was poured into the hot pot uncut, and the frittata's
    // whole carrot scraped into the pan.
    for request in [
        "noodle: butter (creamy), broth, garlic (ground), oil, onion (whole), cauliflower (chopped), noodle (baked), cilantro (minced)",
        "omelette: egg (whole), carrot (whole), salt, pepper, oil",
    ] {
        let j = line(request);
        let whole = request
            .split(", ")
            .find(|w| w.ends_with("(whole)") && !w.contains("egg"));
        let veg = whole
            .unwrap()
            .split(" (")
            .next()
            .unwrap()
            .rsplit(' ')
            .next()
            .unwrap();
        let mut joined = false;
        for u in j["tree"].as_array().into_iter().flatten() {
            let motion = u["motion"].as_str().unwrap_or("");
            let ins = u["inputs"].as_array().cloned().unwrap_or_default();
            let takes_whole = ins
                .iter()
                .any(|o| label(o) == veg && strs(&o["states"]).iter().any(|s| s == "whole"));
            let into_vessel = u["outputs"]
                .as_array()
                .into_iter()
                .flatten()
                .any(|o| strs(&o["ingredients"]).iter().any(|i| i == veg));
            if into_vessel {
                joined = true;
            }
            assert!(
                !(takes_whole && into_vessel && !CUTTING.iter().any(|c| motion.starts_with(c))),
                "{request}: a whole {veg} joins by {motion}"
            );
        }
        assert!(joined, "{request}: the {veg} never joins");
    }
}

/// Curd cheeses, as a cook calls them (the test's own list).
const CURD: [&str; 3] = ["cottage cheese", "ricotta", "quark"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_curd_cheese_is_spooned_as_bought_never_a_softened_block() {
    // At 7ea9390 the smoothie's and the kugels' cottage cheese was the
    // FOON's cream cheese: a block from its packet softened in a mixer.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let curd: Vec<String> = asked(&r)
            .into_iter()
            .map(|(o, _)| o)
            .filter(|o| CURD.contains(&o.as_str()))
            .collect();
        if curd.is_empty() {
            continue;
        }
        seen += 1;
        let mut found = false;
        for o in objects(&j) {
            if !curd.contains(&label(&o)) {
                continue;
            }
            found = true;
            let st = strs(&o["states"]);
            if st.iter().any(|s| s == "block" || s == "softened")
                || o["container"].as_str() == Some("packet")
            {
                bad.push(format!(
                    "{}: {} {st:?} in {:?}",
                    r.id,
                    label(&o),
                    o["container"]
                ));
            }
        }
        assert!(found, "{}: no {curd:?} in the tree", r.id);
    }
    assert!(seen >= 3, "only {seen} recipes ask a curd cheese");
    assert!(bad.is_empty(), "{} blocks: {bad:#?}", bad.len());
}

/// Cereal grains a cook does not swap for one another (the test's list).
const GRAINS: [&str; 6] = ["wheat", "corn", "oat", "rice", "barley", "millet"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_grain_stands_for_another() {
    // At 7ea9390 two recipes' wheat flakes were the FOON's frozen corn
    // kernels from a packet.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let grains: Vec<(String, String)> = asked(&r)
            .into_iter()
            .filter(|(o, _)| GRAINS.contains(&o.as_str()))
            .collect();
        if grains.is_empty() {
            continue;
        }
        seen += 1;
        for s in j["splices"].as_array().into_iter().flatten() {
            let ing = s["ingredient"].as_str().unwrap_or("");
            let by = label(&s["object"]);
            let other = GRAINS
                .iter()
                .any(|g| *g != ing && by.split_whitespace().any(|w| w == *g));
            if grains.iter().any(|(g, _)| g == ing) && other {
                bad.push(format!("{}: {ing} ← {by}", r.id));
            }
        }
        for o in objects(&j) {
            let l = label(&o);
            // Frozen kernels are corn's: a frozen wheat is corn renamed.
            let frozen = strs(&o["states"]).iter().any(|s| s == "frozen");
            if frozen
                && l != "corn"
                && grains
                    .iter()
                    .any(|(g, st)| *g == l && !st.contains("frozen"))
            {
                bad.push(format!("{}: {l} frozen", r.id));
            }
        }
    }
    assert!(seen >= 4, "only {seen} recipes ask a grain");
    assert!(bad.is_empty(), "{} grains swapped: {bad:#?}", bad.len());
}

/// States in which a root seasons a dish, and motions that bring it there.
const READY: [&str; 11] = [
    "grated",
    "minced",
    "ground",
    "powder",
    "crushed",
    "flakes",
    "shredded",
    "chopped",
    "sliced",
    "diced",
    "julienned",
];
const ROOT_WORK: [&str; 9] = [
    "grate", "mince", "chop", "slice", "dice", "peel", "crush", "cut", "julienne",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_ginger_root_joins_grated_or_ground_never_whole() {
    // At 7ea9390 three trees sprinkled a whole peeled ginger root into the
    // eggs or poured it onto a pudding.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        if !asked(&r).iter().any(|(o, _)| o.contains("ginger")) {
            continue;
        }
        seen += 1;
        for u in j["tree"].as_array().into_iter().flatten() {
            let motion = u["motion"].as_str().unwrap_or("");
            for o in u["inputs"].as_array().into_iter().flatten() {
                let whole = label(o).contains("ginger")
                    && !strs(&o["states"])
                        .iter()
                        .any(|s| READY.contains(&s.as_str()))
                    && o["ingredients"].as_array().is_none_or(|a| a.is_empty());
                if whole && !ROOT_WORK.iter().any(|w| motion.starts_with(w)) {
                    bad.push(format!(
                        "{}: {} {:?} by {motion}",
                        r.id,
                        label(o),
                        o["states"]
                    ));
                }
            }
        }
    }
    assert!(seen >= 8, "only {seen} recipes ask ginger");
    assert!(bad.is_empty(), "{} whole roots: {bad:#?}", bad.len());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_bean_beside_vanilla_is_no_green_bean() {
    // At 7ea9390 a vanilla shake's `bean (bean)` was a whole green bean
    // blended with the yogurt.
    let j =
        line("drinks: milk (juice), yogurt (creamy), vanilla (juice), sugar (ground), bean (bean)");
    let labels: Vec<String> = objects(&j).iter().map(label).collect();
    let beans: Vec<&String> = labels
        .iter()
        .filter(|l| l.split_whitespace().any(|w| w == "bean" || w == "beans"))
        .collect();
    assert!(beans.is_empty(), "a bean in the vanilla drink: {beans:?}");
    assert!(
        labels.iter().any(|l| l.contains("vanilla")),
        "no vanilla in {labels:?}"
    );
    // A bean with no vanilla in the recipe stays a bean.
    let j = line("noodle: noodle, bean (bean), soy sauce, garlic (minced)");
    let labels: Vec<String> = objects(&j).iter().map(label).collect();
    assert!(
        labels.iter().any(|l| l.contains("bean")),
        "no bean in {labels:?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn vinegar_is_never_creamy_or_squeezed() {
    // At 7ea9390 a potato salad's vinegar was the FOON's mustard: creamy,
    // squeezed from its bottle onto a spoon.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        if !asked(&r).iter().any(|(o, _)| o == "vinegar") {
            continue;
        }
        seen += 1;
        for u in j["tree"].as_array().into_iter().flatten() {
            let motion = u["motion"].as_str().unwrap_or("");
            let ins = u["inputs"].as_array().cloned().unwrap_or_default();
            let outs = u["outputs"].as_array().cloned().unwrap_or_default();
            for o in ins.iter().chain(&outs) {
                if label(o) != "vinegar" {
                    continue;
                }
                let st = strs(&o["states"]);
                if st
                    .iter()
                    .any(|s| s.starts_with("cream") || s.starts_with("thick"))
                    || motion.starts_with("squeeze")
                {
                    bad.push(format!("{}: vinegar {st:?} by {motion}", r.id));
                }
            }
        }
    }
    assert!(seen >= 8, "only {seen} recipes ask vinegar");
    assert!(bad.is_empty(), "{} thick vinegars: {bad:#?}", bad.len());
}

/// Fresh produce a recipe may ask (the test's own list).
const PRODUCE: [&str; 8] = [
    "tomato", "apple", "apricot", "pepper", "mushroom", "plum", "cherry", "mango",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn fresh_produce_is_never_sun_dried() {
    // At 7ea9390 a frittata's fresh tomato (`whole veg`) was the FOON's
    // sun-dried tomato sprinkled from a bowl.
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let fresh: Vec<String> = asked(&r)
            .into_iter()
            .filter(|(o, s)| PRODUCE.contains(&o.as_str()) && !s.contains("dried"))
            .map(|(o, _)| o)
            .collect();
        for o in objects(&j) {
            let dried = strs(&o["states"])
                .iter()
                .any(|s| s.replace(['-', ' '], "").ends_with("dried"));
            if dried && fresh.contains(&label(&o)) {
                bad.push(format!("{}: {} {:?}", r.id, label(&o), o["states"]));
            }
        }
    }
    assert!(bad.is_empty(), "{} dried for fresh: {bad:#?}", bad.len());
}

/// Produce a cook peels (the test's own list).
const PEELED_PRODUCE: [&str; 6] = ["apple", "pear", "peach", "potato", "carrot", "cucumber"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn produce_asked_peeled_never_keeps_its_skin() {
    // At 7ea9390 a cake's and a soup's apple, asked peeled, was halved and
    // chopped from the whole unpeeled fruit; at c4b1fae the potato soup's
    // own potato, asked peeled, was diced unpeeled (107). Only a peel may
    // take it in with its skin.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        let peeled: Vec<String> = asked(&r)
            .into_iter()
            .filter(|(o, s)| s == "peeled" && PEELED_PRODUCE.contains(&o.as_str()))
            .map(|(o, _)| o)
            .collect();
        if peeled.is_empty() {
            continue;
        }
        seen += 1;
        for u in j["tree"].as_array().into_iter().flatten() {
            if u["motion"].as_str().unwrap_or("").starts_with("peel") {
                continue;
            }
            let ins = u["inputs"].as_array().cloned().unwrap_or_default();
            let outs = u["outputs"].as_array().cloned().unwrap_or_default();
            for o in &ins {
                let skin = strs(&o["states"]).iter().any(|s| s == "unpeeled");
                // Moved with its skin on is fine; changed (cut) is not.
                let cut = !outs
                    .iter()
                    .any(|x| label(x) == label(o) && x["states"] == o["states"]);
                if peeled.contains(&label(o)) && skin && cut {
                    bad.push(format!(
                        "{}: {} {:?} {:?}",
                        r.id,
                        label(o),
                        o["states"],
                        u["motion"]
                    ));
                }
            }
        }
    }
    assert!(seen >= 3, "only {seen} trees hold produce asked peeled");
    assert!(bad.is_empty(), "{} with skin: {bad:#?}", bad.len());
}

/// Melons, whose rind and seeds a cook throws away (the test's own list).
const MELONS: [&str; 4] = ["cantaloupe", "honeydew", "melon", "watermelon"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_melon_in_a_drink_loses_its_rind() {
    // At 7ea9390 a smoothie's cantaloupe stood for the FOON's watermelon:
    // sliced, chopped and frozen rind and all, then blended.
    let mut bad = Vec::new();
    let mut seen = 0;
    for (r, j) in all_trees() {
        if r.dish_type.as_deref() != Some("drinks") {
            continue;
        }
        // Also one taken as the recipe gives it: at c4b1fae 45's
        // watermelon went whole into the pitcher.
        for (m, _) in asked(&r)
            .into_iter()
            .filter(|(o, _)| MELONS.contains(&o.as_str()))
        {
            let mut present = false;
            let mut flesh = false;
            for u in j["tree"].as_array().into_iter().flatten() {
                let motion = u["motion"].as_str().unwrap_or("");
                let ins = u["inputs"].as_array().cloned().unwrap_or_default();
                let outs = u["outputs"].as_array().cloned().unwrap_or_default();
                if ins.iter().any(|o| label(o) == m)
                    && ["scoop", "peel"].iter().any(|w| motion.starts_with(w))
                {
                    flesh = true;
                }
                for o in ins.iter().chain(&outs).filter(|o| label(o) == m) {
                    present = true;
                    if strs(&o["states"])
                        .iter()
                        .any(|s| ["juice", "scooped", "peeled", "pulp"].contains(&s.as_str()))
                    {
                        flesh = true;
                    }
                }
            }
            if present {
                seen += 1;
                if !flesh {
                    bad.push(format!("{}: {m} with its rind", r.id));
                }
            }
        }
    }
    assert!(seen >= 1, "no drink's tree holds a melon it asks");
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Fish and shellfish, the test's own list.
const SEA: &[&str] = &[
    "fish",
    "salmon",
    "tuna",
    "cod",
    "red snapper",
    "shrimp",
    "prawn",
    "crab",
    "crabmeat",
    "lobster",
    "squid",
    "mussel",
    "clam",
    "oyster",
    "scallop",
];
/// Land meats, the test's own list.
const LAND: &[&str] = &[
    "chicken", "beef", "pork", "bacon", "ham", "sausage", "turkey", "lamb",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_rib_among_fish_and_shellfish_is_no_meat_rib() {
    let mut seen = 0;
    let mut bad = Vec::new();
    for (r, j) in all_trees() {
        let objects_asked: Vec<String> = asked(&r).into_iter().map(|(o, _)| o).collect();
        let bare_rib = objects_asked.iter().any(|o| o == "rib" || o == "ribs");
        let sea = objects_asked.iter().any(|o| SEA.contains(&o.as_str()));
        let land = objects_asked
            .iter()
            .any(|o| LAND.iter().any(|m| o.contains(m)));
        if !(bare_rib && sea && !land) {
            continue;
        }
        seen += 1;
        for o in objects(&j) {
            let l = label(&o);
            if l.split_whitespace()
                .any(|w| w.starts_with("rib") || w.starts_with("sparerib"))
            {
                bad.push(format!("{}: {l} in a fish dish", r.id));
            }
        }
    }
    assert!(seen >= 1, "no recipe asks a rib among fish");
    bad.dedup();
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The shared recipes asking a pumpkin as a whole vegetable and garlic
/// ground, in a sweet bread and a rice pudding (cases 13 and 88).
const PUMPKIN_RECIPES: [&str; 2] = ["010143f655", "015dabf338"];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_pumpkin_is_peeled_and_seeded_before_the_knife() {
    // At c4b1fae both pumpkins were cut straight to chopped, rind and seeds.
    let cuts = ["chop", "cut", "dice", "slice", "cube", "mince", "grate"];
    for (r, j) in recipes(&PUMPKIN_RECIPES) {
        let mut cut = 0;
        for u in j["tree"].as_array().into_iter().flatten() {
            let motion = u["motion"].as_str().unwrap_or("");
            if !cuts.iter().any(|c| motion.starts_with(c)) {
                continue;
            }
            for o in u["inputs"].as_array().into_iter().flatten() {
                if label(o) != "pumpkin" {
                    continue;
                }
                cut += 1;
                let st = strs(&o["states"]);
                let peeled = st.iter().any(|s| s == "peeled");
                let seeded = st.iter().any(|s| ["cored", "seeded"].contains(&s.as_str()));
                assert!(peeled && seeded, "{}: pumpkin cut as {st:?}", r.id);
            }
        }
        // Or not cut at all: a baked batter's pumpkin goes in mashed
        // (session 17, `squash_puree`).
        let mashed = objects(&j)
            .iter()
            .any(|o| label(o) == "pumpkin" && strs(&o["states"]).iter().any(|s| s == "mashed"));
        assert!(cut >= 1 || mashed, "{}: no pumpkin cut or mashed", r.id);
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn garlic_asked_ground_in_a_sweet_dish_is_a_powder_not_a_clove() {
    // At c4b1fae the pumpkin bread folded in sliced fresh garlic and the
    // rice pudding poured in the garlic rice's fried garlic.
    for (r, j) in recipes(&PUMPKIN_RECIPES) {
        let labels: Vec<String> = objects(&j).iter().map(label).collect();
        assert!(
            !labels.iter().any(|l| l == "garlic"),
            "{}: a fresh garlic clove in a sweet dish",
            r.id
        );
        assert!(
            labels.iter().any(|l| l == "garlic powder"),
            "{}: no garlic powder",
            r.id
        );
    }
}
