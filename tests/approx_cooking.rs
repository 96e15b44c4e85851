//! Issue 23, session 15: cooking order in pots and pans. Read from the
//! printed trees (as `--format json` gives them) with the test's own walks
//! and word lists, written apart from the library's.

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

fn label(o: &Value) -> &str {
    o["label"].as_str().unwrap_or("")
}

fn states(o: &Value) -> Vec<String> {
    list(&o["states"])
        .iter()
        .filter_map(|s| s.as_str().map(str::to_string))
        .collect()
}

/// The recipe asks for this word (as its object), in none of `not` states.
fn asks(r: &ApproxRequest, words: &[&str], not: &[&str]) -> bool {
    r.ingredients.iter().any(|w| {
        words.contains(&w.object.as_str())
            && !w
                .state
                .as_deref()
                .is_some_and(|s| not.iter().any(|n| s.starts_with(n)))
    })
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_binding_egg_meets_the_noodles_or_rice_only_once_they_are_cooked() {
    // At 7ea9390 the kugels' and casseroles' beaten egg went into the
    // ramen's hot pot and water before the noodles were in (cases 47, 51,
    // 54), and a rice pudding's egg into the pot with the dry rice (88):
    // it scrambles apart instead of binding the cooked starch and cheese.
    let starches = ["noodle", "rice", "pasta", "spaghetti", "macaroni"];
    let dairy = [
        "cheese",
        "cottage cheese",
        "cream cheese",
        "ricotta",
        "milk",
        "cream",
        "half and half",
        "yogurt",
        "sour cream",
    ];
    let mut bad = Vec::new();
    let mut checked = 0;
    for (r, j) in all_trees() {
        let raw_egg = asks(
            &r,
            &["egg", "eggs"],
            &["cooked", "hard", "boiled", "fried", "diced", "chopped"],
        );
        if !raw_egg || !asks(&r, &dairy, &[]) {
            continue;
        }
        let tree = units(&j);
        // The first unit putting out the dish's noodles or rice cooked.
        let cooked_at = tree.iter().position(|u| {
            list(&u["outputs"]).iter().any(|o| {
                starches.contains(&label(o))
                    && states(o)
                        .iter()
                        .any(|s| ["cooked", "boiled", "simmered", "steamed"].contains(&s.as_str()))
            })
        });
        let Some(cooked_at) = cooked_at else {
            continue;
        };
        checked += 1;
        // The first unit where the egg is in a mixture with another food.
        let egg_joins = tree.iter().position(|u| {
            list(&u["outputs"]).iter().any(|o| {
                let ing = list(&o["ingredients"]);
                ing.iter().any(|i| i.as_str() == Some("egg")) && ing.len() >= 2
            })
        });
        if let Some(at) = egg_joins
            && at <= cooked_at
        {
            let inputs = list(&tree[at]["inputs"]);
            let with: Vec<&str> = inputs.iter().map(label).collect();
            bad.push(format!(
                "{} unit {}: the egg joins {with:?} before the starch is cooked (unit {})",
                r.id,
                at + 1,
                cooked_at + 1
            ));
        }
    }
    assert!(checked >= 3, "only {checked} recipes checked");
    assert!(bad.is_empty(), "{} eggs cooked apart: {bad:#?}", bad.len());
}

/// Whether a unit fries something: puts out a food fried, sauteed or
/// browned that came in without.
fn fries(u: &Value) -> bool {
    let inputs = list(&u["inputs"]);
    list(&u["outputs"]).iter().any(|o| {
        states(o).iter().any(|s| {
            ["fried", "sauteed", "browned"].contains(&s.as_str())
                && !inputs
                    .iter()
                    .any(|i| label(i) == label(o) && states(i).contains(s))
        })
    })
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn raw_meat_joins_the_pan_before_its_fry_not_after() {
    // At 7ea9390 raw chicken went into the frittata's pan with the raw
    // eggs after the vegetables were sauteed (case 72), and raw hamburger
    // into a creamy sauce after the onion was fried (86): a cook browns the
    // meat in the hot fat first.
    let meats = [
        "chicken",
        "beef",
        "hamburger",
        "pork",
        "turkey",
        "lamb",
        "meat",
    ];
    let cooked = [
        "cooked", "fried", "browned", "baked", "roasted", "grilled", "smoked", "cured", "boiled",
    ];
    let mut bad = Vec::new();
    // Session 16: a broth in the pan while an onion "fries" (case 89: the
    // broth spliced at the stir-fried rice's onion step), or poured onto a
    // cutting board or into a strainer, neither of which holds a liquid.
    let broth = |i: &Value| {
        i.as_str()
            .is_some_and(|i| i.ends_with("broth") || i.ends_with("stock") || i == "consomme")
    };
    let mut broth_bad = Vec::new();
    // Session 16: a soup's noodles first join a mixture with its broth or
    // water (case 117: dry noodles fried with the raw chicken in a pan).
    let wet = |i: &Value| broth(i) || i.as_str() == Some("water");
    let mut noodle_bad = Vec::new();
    for (r, j) in all_trees() {
        let tree = units(&j);
        let noodle = |i: &Value| {
            i.as_str()
                .is_some_and(|i| i.ends_with("noodle") || i == "pasta")
        };
        if r.dish_type.as_deref() == Some("soup")
            && let Some(k) = tree.iter().position(|u| {
                list(&u["outputs"]).iter().any(|o| {
                    let ing = list(&o["ingredients"]);
                    ing.iter().any(noodle) && ing.len() >= 2
                })
            })
        {
            let joined_wet = list(&tree[k]["outputs"]).iter().any(|o| {
                let ing = list(&o["ingredients"]);
                ing.iter().any(noodle) && ing.iter().any(wet)
            });
            if !joined_wet {
                noodle_bad.push(format!("{} unit {}: noodles join no broth", r.id, k + 1));
            }
        }
        for (k, u) in tree.iter().enumerate() {
            let in_broth = list(&u["inputs"])
                .iter()
                .any(|i| list(&i["ingredients"]).iter().any(broth));
            if fries(u) && in_broth {
                broth_bad.push(format!("{} unit {}: fries in a broth", r.id, k + 1));
            }
            let held_dry = list(&u["outputs"]).iter().any(|o| {
                let l = label(o);
                (l.ends_with("board") || ["strainer", "colander", "sieve"].contains(&l))
                    && list(&o["ingredients"]).iter().any(broth)
            });
            if held_dry {
                broth_bad.push(format!(
                    "{} unit {}: broth on a board or in a strainer",
                    r.id,
                    k + 1
                ));
            }
        }
        for w in &r.ingredients {
            let raw = !w
                .state
                .as_deref()
                .is_some_and(|s| cooked.iter().any(|c| s.starts_with(c)));
            if !meats.contains(&w.object.as_str()) || !raw {
                continue;
            }
            let meat = w.object.as_str();
            // The unit that first puts the meat into a mixture.
            let Some(joins) = tree.iter().position(|u| {
                list(&u["outputs"]).iter().any(|o| {
                    let ing = list(&o["ingredients"]);
                    ing.iter().any(|i| i.as_str() == Some(meat)) && ing.len() >= 2
                })
            }) else {
                continue;
            };
            // The vessels the meat joins (a pan on the stove): a fry in
            // one of them before, none after.
            let vessels: Vec<String> = list(&tree[joins]["outputs"])
                .iter()
                .filter(|o| {
                    list(&o["ingredients"])
                        .iter()
                        .any(|i| i.as_str() == Some(meat))
                })
                .map(|o| label(o).to_string())
                .collect();
            let in_vessel = |u: &&Value| {
                list(&u["inputs"])
                    .iter()
                    .any(|i| vessels.iter().any(|v| v == label(i)))
            };
            let fried_before = tree[..joins].iter().filter(in_vessel).any(fries);
            let fried_after = tree[joins..].iter().any(fries);
            if fried_before && !fried_after {
                bad.push(format!(
                    "{} unit {}: raw {meat} joins after the pan's fry",
                    r.id,
                    joins + 1
                ));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} raw meats not browned: {bad:#?}",
        bad.len()
    );
    assert!(
        noodle_bad.is_empty(),
        "{} soups' noodles cooked apart: {noodle_bad:#?}",
        noodle_bad.len()
    );
    assert!(
        broth_bad.is_empty(),
        "{} broths where they cannot be: {broth_bad:#?}",
        broth_bad.len()
    );
}
