//! Approximate retrieval: the shared recipes (a tree or a reason for each,
//! executable, covering what they ask), a recipe that is a FOON dish (its
//! exact optimal tree), and recipes written here by hand for types the FOON
//! has and one it lacks.

mod common;

use foon::{APPROX_THRESHOLD, ApproxAnswer, ApproxRequest, Approximation};
use foon::{Algorithm, Dataset, Goal, Inputs, Mode, ObjectSpec};
use std::collections::BTreeSet;

/// An object as a comparable key: label, states and ingredients as sets,
/// container.
type Key = (String, BTreeSet<String>, BTreeSet<String>, Option<String>);

fn key(o: &ObjectSpec) -> Key {
    let set = |v: &[String]| v.iter().map(|s| s.trim().to_lowercase()).collect();
    (
        o.label.trim().to_lowercase(),
        set(&o.states),
        set(&o.ingredients),
        o.container.as_ref().map(|c| c.trim().to_lowercase()),
    )
}

fn spec(v: &serde_json::Value) -> ObjectSpec {
    serde_json::from_value(v.clone()).unwrap()
}

/// The test's own simulation, written apart from the library's: run any
/// unit whose required inputs are all at hand until none is left; an input
/// is not required when it is a utensil holding exactly one ingredient that
/// the unit also takes, in that utensil. Bare outputs (tools handed back)
/// are not made.
fn runs(
    tree: &[serde_json::Value],
    kitchen: &BTreeSet<Key>,
    utensils: &BTreeSet<String>,
    goal: &ObjectSpec,
) -> bool {
    let units: Vec<(Vec<ObjectSpec>, Vec<ObjectSpec>)> = tree
        .iter()
        .map(|u| {
            let list = |k: &str| {
                u[k].as_array()
                    .unwrap()
                    .iter()
                    .map(spec)
                    .collect::<Vec<_>>()
            };
            (list("inputs"), list("outputs"))
        })
        .collect();
    let required = |ins: &[ObjectSpec]| -> Vec<Key> {
        ins.iter()
            .filter(|x| {
                !(utensils.contains(&x.label)
                    && x.ingredients.len() == 1
                    && ins.iter().any(|y| {
                        y.label == x.ingredients[0] && y.container.as_deref() == Some(&x.label)
                    }))
            })
            .map(key)
            .collect()
    };
    let mut have = kitchen.clone();
    let mut done = vec![false; units.len()];
    loop {
        let next = (0..units.len())
            .find(|&i| !done[i] && required(&units[i].0).iter().all(|k| have.contains(k)));
        let Some(i) = next else { break };
        done[i] = true;
        for o in &units[i].1 {
            if !(o.states.is_empty() && o.ingredients.is_empty() && o.container.is_none()) {
                have.insert(key(o));
            }
        }
    }
    done.iter().all(|&d| d) && have.contains(&key(goal))
}

/// The labels (and the ingredients they hold) of the objects that reach the
/// goal in a printed tree, walked here apart from the library: the goal
/// reaches it, and so does every input of a unit with an output that does,
/// until nothing changes (the units' order is not trusted). Lower case.
fn reaching_labels(tree: &[serde_json::Value], goal: &ObjectSpec) -> BTreeSet<String> {
    let units: Vec<(Vec<ObjectSpec>, Vec<ObjectSpec>)> = tree
        .iter()
        .map(|u| {
            let list = |k: &str| u[k].as_array().unwrap().iter().map(spec).collect();
            (list("inputs"), list("outputs"))
        })
        .collect();
    let mut reach: BTreeSet<Key> = BTreeSet::from([key(goal)]);
    loop {
        let before = reach.len();
        for (ins, outs) in &units {
            if outs.iter().any(|o| reach.contains(&key(o))) {
                reach.extend(ins.iter().map(key));
            }
        }
        if reach.len() == before {
            break;
        }
    }
    reach
        .into_iter()
        .flat_map(|(l, _, i, _)| std::iter::once(l).chain(i))
        .collect()
}

/// The kitchen as the rule has it: the kitchen file's objects, and for the
/// dish's substitutions (together) and each splice's (alone) the same
/// objects with the replaced label written as the requested one, and each
/// ingredient taken as the recipe gives it (`given`).
fn kitchen_of(kitchen: &[ObjectSpec], a: &Approximation) -> BTreeSet<Key> {
    let rename = |k: &ObjectSpec, map: &[(&str, &str)]| {
        let r = |s: &String| {
            map.iter()
                .find(|m| m.0 == s)
                .map_or(s.clone(), |m| m.1.to_string())
        };
        ObjectSpec {
            label: r(&k.label),
            states: k.states.clone(),
            ingredients: k.ingredients.iter().map(r).collect(),
            container: k.container.as_ref().map(r),
        }
    };
    let subs: Vec<(&str, &str)> = a
        .substitutions
        .iter()
        .map(|s| (s.from.as_str(), s.to.as_str()))
        .collect();
    let mut out: BTreeSet<Key> = kitchen.iter().map(key).collect();
    out.extend(kitchen.iter().map(|k| key(&rename(k, &subs))));
    for s in &a.splices {
        let one = [(s.object.label.as_str(), s.ingredient.as_str())];
        out.extend(kitchen.iter().map(|k| key(&rename(k, &one))));
        // An ingredient the FOON cannot give is at hand as the recipe
        // gives it.
        if s.given {
            out.insert(key(&s.object));
        }
    }
    out
}

fn answer(data: &Dataset, inputs: &Inputs, r: &ApproxRequest) -> ApproxAnswer {
    let sim = foon::load_similarity(None).unwrap();
    data.approximator(inputs, &sim).unwrap().approximate(r)
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_shared_recipe_gets_an_executable_tree_or_a_reason() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let recipes = foon::read_recipes(&dir.parent().unwrap().join("recipes")).unwrap();
    assert_eq!(recipes.len(), 120);
    let sim = foon::load_similarity(None).unwrap();
    let approx = data.approximator(&inputs, &sim).unwrap();
    let kitchen: Vec<ObjectSpec> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("kitchen.json")).unwrap()).unwrap();
    let utensils: BTreeSet<String> = std::fs::read_to_string(dir.join("utensils.txt"))
        .unwrap()
        .lines()
        .map(|l| l.trim().to_lowercase())
        .filter(|l| !l.is_empty())
        .collect();
    // A debug build (CI's) takes every third recipe, 40 of 120, in about a
    // third of the time (the whole run took 75 to 150 s on the shared
    // cores); `cargo test --release --test approx`, or FOON_APPROX_ALL=1,
    // takes all 120.
    let all = !cfg!(debug_assertions) || std::env::var_os("FOON_APPROX_ALL").is_some();
    let recipes: Vec<&ApproxRequest> = recipes
        .iter()
        .enumerate()
        .filter(|(i, _)| all || i % 3 == 0)
        .map(|(_, r)| r)
        .collect();
    let (mut trees, mut coverage) = (0, 0.0);
    for r in recipes.iter().copied() {
        let a = approx.approximate(r);
        match a.best() {
            Some(b) => {
                trees += 1;
                coverage += b.coverage;
                for c in &a.candidates {
                    assert!(
                        c.executable(),
                        "{}: {} is not executable",
                        r.id,
                        c.dish.label
                    );
                    for s in &c.substitutions {
                        assert!(
                            s.score >= APPROX_THRESHOLD,
                            "{}: {} ← {} at {}",
                            r.id,
                            s.to,
                            s.from,
                            s.score
                        );
                    }
                }
                // The printed tree (as `--format json` gives it) runs in the
                // test's own simulation, from the kitchen the rule gives.
                let j = foon::answer_json(&a, true, 0.0);
                let tree = j["tree"].as_array().unwrap();
                assert!(
                    runs(tree, &kitchen_of(&kitchen, b), &utensils, &b.goal),
                    "{}: the tree from {} does not run",
                    r.id,
                    b.dish.label
                );
                for u in &b.uncovered {
                    assert!(!u.why.is_empty());
                }
                // Issue 23's structural checks: substitutes of one WordNet
                // kind, no unit whose outputs reach nothing.
                for s in &b.substitutions {
                    assert!(
                        foon::ingredients_swappable(&s.to, &s.from).is_ok(),
                        "{}: {} ← {} ({} ← {})",
                        r.id,
                        s.to,
                        s.from,
                        s.to_category,
                        s.from_category
                    );
                }
                assert!(b.dangling.is_empty(), "{}: {:?}", r.id, b.dangling);
                // Every requested ingredient is in the final dish, or said
                // to be missing (`uncovered`) or not to reach it
                // (`unreached`). Labels compared lower-case, hyphens as
                // spaces, a plural `s`/`es` dropped.
                let forms = |l: &str| -> Vec<String> {
                    let l = l.trim().to_lowercase().replace('-', " ");
                    let mut v = vec![l.clone()];
                    for suf in ["es", "s"] {
                        if let Some(x) = l.strip_suffix(suf) {
                            v.push(x.to_string());
                        }
                    }
                    v
                };
                let mut said: Vec<String> = b
                    .goal
                    .ingredients
                    .iter()
                    .chain(std::iter::once(&b.goal.label))
                    .chain(b.uncovered.iter().map(|u| &u.ingredient))
                    .chain(&b.unreached)
                    .chain(b.used_in_cooking.iter().map(|u| &u.ingredient))
                    .flat_map(|l| forms(l))
                    .collect();
                said.sort();
                // `unreached` agrees with the test's own walk of the printed
                // tree: an ingredient it names does not reach the dish (a
                // brownie's cracked egg, named there before, does).
                let reached: BTreeSet<String> = reaching_labels(tree, &b.goal)
                    .iter()
                    .flat_map(|l| forms(l))
                    .collect();
                // What is said to be used in the cooking does reach the
                // dish, by the test's walk, and the dish does not name it.
                for u in &b.used_in_cooking {
                    assert!(
                        forms(&u.ingredient).iter().any(|f| reached.contains(f)),
                        "{}: '{}' is said to be used in the cooking, but reaches nothing",
                        r.id,
                        u.ingredient
                    );
                    assert!(
                        !b.goal
                            .ingredients
                            .iter()
                            .any(|g| forms(g).iter().any(|f| forms(&u.ingredient).contains(f))),
                        "{}: '{}' is said to be used in the cooking, but the dish names it",
                        r.id,
                        u.ingredient
                    );
                    assert!(!u.joins.is_empty() && !u.why.is_empty(), "{}: {u:?}", r.id);
                }
                for u in &b.unreached {
                    assert!(
                        !forms(u).iter().any(|f| reached.contains(f)),
                        "{}: '{u}' is said not to reach the dish, but it does",
                        r.id
                    );
                }
                // A splice joins at a unit that puts one thing into
                // another, never at one that acts on a single food (but
                // a batter's milk, water, stock, flour or sugar is beaten
                // into the eggs; session 13).
                for s in &b.splices {
                    let motion = s.joins.split(" → ").next().unwrap_or("");
                    let batter = [
                        "milk",
                        "cream",
                        "half and half",
                        "heavy cream",
                        "yogurt",
                        "water",
                        "stock",
                        "broth",
                        "sake",
                        "flour",
                        "sugar",
                        "potato starch",
                        "cornstarch",
                        "baking powder",
                        "salt",
                        "pepper",
                    ]
                    .contains(&s.ingredient.as_str())
                        // A sauce is poured or beaten into the eggs, never
                        // sprinkled (session 15, `approx::poured_sauce`).
                        || s.ingredient.ends_with(" sauce");
                    assert!(
                        (batter && motion == "beat")
                            || ![
                                "crack", "grate", "beat", "grind", "slice", "chop", "dice", "cut",
                                "peel", "bake", "brew", "squeeze", "mash"
                            ]
                            .contains(&motion),
                        "{}: {} joins at {}",
                        r.id,
                        s.ingredient,
                        s.joins
                    );
                }
                for w in &r.ingredients {
                    // A cut `pepper` read as a sweet pepper is in the dish
                    // under the FOON's name (`read_as`).
                    let read: Vec<String> = a
                        .read_as
                        .iter()
                        .filter(|(from, _)| *from == w.object)
                        .flat_map(|(_, to)| forms(to))
                        .collect();
                    // Under a longer name of the dish's counts too: the egg
                    // cracked into a brownie's batter, which the dish names
                    // as its white and yolk. Reaching the dish through the
                    // units does not (issue 23's item 6): the muffin pan's
                    // oil must be said to be used in the cooking.
                    let words: Vec<String> = forms(&w.object)
                        .iter()
                        .chain(&read)
                        .map(|f| f.to_string())
                        .collect();
                    let longer = b.goal.ingredients.iter().any(|g| {
                        let g: Vec<String> =
                            g.to_lowercase().split(' ').map(String::from).collect();
                        words.iter().any(|f| {
                            let f: Vec<&str> = f.split(' ').collect();
                            g.len() > f.len() && f.iter().all(|x| g.iter().any(|y| y == x))
                        })
                    });
                    assert!(
                        longer || words.iter().any(|f| said.binary_search(f).is_ok()),
                        "{}: '{}' is neither in the dish, nor said to be missing, nor said to be used in the cooking",
                        r.id,
                        w.object
                    );
                }
            }
            None => assert!(
                a.refusal.as_deref().is_some_and(|w| !w.is_empty()),
                "{}",
                r.id
            ),
        }
    }
    assert!(
        trees * 100 >= 95 * recipes.len(),
        "{trees} trees of {}",
        recipes.len()
    );
    // Honest coverage: an ingredient with no substitute of its kind is
    // uncovered rather than stood in for (0.94 before issue 23, 0.85 after).
    let mean = coverage / recipes.len() as f64;
    assert!(mean >= 0.8, "mean coverage {mean:.3}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_recipe_that_is_a_foon_dish_gets_its_exact_optimal_tree() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let row = data
        .search(&Goal::from("greek salad"), Algorithm::Optimal, Mode::Sound)
        .unwrap();
    let list = row.goal.ingredients.join(", ");
    let a = answer(
        &data,
        &inputs,
        &ApproxRequest::from_line(&format!("salad: {list}")).unwrap(),
    );
    let best = a.best().expect("a tree");
    // The FOON's greek salad unit makes `greek salad` and a `salad` of the
    // same ingredients: either is the dish, with the same tree.
    assert!(
        ["greek salad", "salad"].contains(&best.dish.label.as_str()),
        "{}",
        best.dish.label
    );
    assert!(best.substitutions.is_empty(), "{:?}", best.substitutions);
    assert!(best.splices.is_empty() && best.dropped.is_empty() && best.uncovered.is_empty());
    let mut want = row.goal.ingredients.clone();
    let mut got = best.goal.ingredients.clone();
    want.sort();
    got.sort();
    assert_eq!(got, want);
    assert_eq!(Some(best.units()), row.units());
    // The same units, as `foon search -a optimal --format json` gives them.
    let units_of = |p: &foon::Problem, ids: &[foon::UnitId]| {
        let mut v: Vec<String> = ids
            .iter()
            .map(|&u| serde_json::to_string(&foon::print::json::unit(p, u)).unwrap())
            .collect();
        v.sort();
        v
    };
    let foon::Outcome::Tree { found, .. } = &row.outcome else {
        panic!("greek salad can be made")
    };
    assert_eq!(
        units_of(&best.checked.problem, &best.checked.tree.units),
        units_of(&data.problem, &found.tree.units)
    );
    assert!(best.executable());
    assert_eq!(best.coverage, 1.0);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn hand_written_recipes_of_types_the_foon_has_and_lacks() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    // A salad with zucchini, which the FOON's salads do not have.
    let salad = ApproxRequest::from_line(
        "salad: zucchini (sliced), tomato (chopped), feta cheese, olive oil, lemon",
    )
    .unwrap();
    let a = answer(&data, &inputs, &salad);
    let best = a.best().expect("a salad tree");
    assert!(
        a.type_note.starts_with("salad dishes of the FOON"),
        "{}",
        a.type_note
    );
    assert!(best.dish.label.contains("salad"), "{}", best.dish.label);
    assert!(best.executable());
    assert!(best.coverage >= 0.8, "{}", best.coverage);
    // Rice with peas.
    let rice =
        ApproxRequest::from_line("rice: rice, green pea, carrot (diced), egg, soy sauce").unwrap();
    let a = answer(&data, &inputs, &rice);
    let best = a.best().expect("a rice tree");
    // A rice dish of the FOON (onigiri counts: WordNet does not know it, its
    // rice makes it one).
    assert!(
        a.type_note.contains(&format!("{} (", best.dish.label)),
        "{} not in {}",
        best.dish.label,
        a.type_note
    );
    assert!(best.executable());
    // A casserole: no such dish type in the FOON: a refusal that says so,
    // not a dish of another kind (issue 23).
    let casserole =
        ApproxRequest::from_line("casserole: potato (sliced), cheese, onion, cream").unwrap();
    let a = answer(&data, &inputs, &casserole);
    assert!(
        a.type_note.starts_with("the FOON has no casserole dish"),
        "{}",
        a.type_note
    );
    assert!(a.best().is_none());
    assert!(
        a.refusal
            .as_deref()
            .is_some_and(|r| r.contains("no casserole dish")),
        "{:?}",
        a.refusal
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_issues_pancake_and_pasta_get_their_kind_or_a_reason() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    // A pancake: the FOON's pancake, or a refusal naming why; never its
    // batter or a dish of another kind.
    let pancake =
        ApproxRequest::from_line("pancake: banana (mashed), flour, egg, milk, butter, maple syrup")
            .unwrap();
    let a = answer(&data, &inputs, &pancake);
    match a.best() {
        Some(b) => assert!(b.dish.label.ends_with("pancake"), "{}", b.dish.label),
        None => assert!(
            a.refusal.as_deref().is_some_and(|r| r.contains("pancake")),
            "{:?}",
            a.refusal
        ),
    }
    // Pasta: a dish WordNet files under pasta, no salad; spaghetti in the
    // dish or said to be missing, with the reason.
    let pasta = ApproxRequest::from_line(
        "pasta: spaghetti, tomato (chopped), garlic (minced), olive oil, parmesan cheese (grated)",
    )
    .unwrap();
    let a = answer(&data, &inputs, &pasta);
    let b = a.best().expect("a pasta dish");
    assert!(
        foon::dish_of_kind(&b.dish.label, "pasta"),
        "{}",
        b.dish.label
    );
    assert!(!b.dish.label.contains("salad"));
    assert!(
        b.goal.ingredients.iter().any(|i| i == "spaghetti")
            || b.uncovered
                .iter()
                .any(|u| u.ingredient == "spaghetti" && !u.why.is_empty()),
        "{:?} {:?}",
        b.goal.ingredients,
        b.uncovered
    );
    // garlic is never an onion again.
    assert!(
        !b.substitutions
            .iter()
            .any(|s| s.to == "garlic" && s.from == "onion")
    );
}

#[test]
fn the_embedded_example_adapts_its_tomato_salad() {
    let inputs = Inputs::default();
    let data = Dataset::example();
    let r = ApproxRequest::from_line("salad: tomatoes (chopped), cucumber").unwrap();
    let a = answer(&data, &inputs, &r);
    let best = a.best().expect("a tree");
    assert!(best.executable());
    assert!(
        best.goal.ingredients.iter().any(|i| i.contains("tomato")),
        "{:?}",
        best.goal
    );
}

/// An ingredient the FOON has no object for is taken as the recipe gives it
/// (`given`), joined beside a food of its role, and reaches the dish: not
/// left in no unit (session 10; before, it was only listed as uncovered).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_ingredient_the_foon_lacks_is_taken_as_the_recipe_gives_it() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let a = answer(
        &data,
        &inputs,
        &ApproxRequest::from_line("salad: lettuce (chopped), tomato (sliced), honey").unwrap(),
    );
    let b = a.best().expect("a tree");
    assert!(b.executable());
    let honey = b
        .splices
        .iter()
        .find(|s| s.ingredient == "honey")
        .unwrap_or_else(|| panic!("no splice of honey: {:?}", b.uncovered));
    assert!(honey.given, "{honey:?}");
    assert_eq!(honey.units, 0);
    assert!(
        b.goal.ingredients.iter().any(|i| i == "honey"),
        "{:?}",
        b.goal
    );
    assert!(b.uncovered.iter().all(|u| u.ingredient != "honey"));
    // It joins beside a food of the dish, not at the unit that makes it.
    assert_ne!(honey.role, "end", "{honey:?}");
}

/// Two `pepper` items, one cut and one crushed, are a sweet pepper and
/// black pepper: two items, the cut one read as the FOON's vegetable and
/// said so (`read_as`), each in the dish or said to be missing (session 11;
/// before, they were merged and the cut one was in no unit).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_cut_pepper_is_the_vegetable_beside_the_ground_one() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let r = ApproxRequest::from_line(
        "rice: rice (uncooked), beef (ground), onion (chopped), pepper (chopped), pepper (crushed)",
    )
    .unwrap();
    let a = answer(&data, &inputs, &r);
    // `beef (ground)` is read as the FOON's ground beef too (session 13).
    let (asked, read) = a
        .read_as
        .iter()
        .find(|(asked, _)| asked == "pepper")
        .expect("the cut pepper read as a vegetable");
    assert_eq!(asked, "pepper");
    assert_ne!(read, "pepper");
    assert!(read.ends_with("pepper"), "{read}");
    // Not the seasoning under another name.
    assert!(
        foon::ingredients_swappable(read, "black pepper").is_err(),
        "{read}"
    );
    let b = a.best().expect("a rice tree");
    let in_dish_or_said = |l: &str| {
        b.goal.ingredients.iter().any(|i| i == l) || b.uncovered.iter().any(|u| u.ingredient == l)
    };
    assert!(in_dish_or_said(read), "{:?} {:?}", b.goal, b.uncovered);
    assert!(in_dish_or_said("pepper"), "{:?} {:?}", b.goal, b.uncovered);
}

/// An ingredient taken as the recipe gives it keeps the cut the recipe
/// asks of it (`herb` minced, `chive` chopped, `edamame` peeled), even
/// where no FOON object of its kind has that state: a cook has it at hand
/// cut, not whole (session 12, round 2; before, such a state was dropped as
/// noise). The recipe's noise on a liquid (`extract` juice) stays dropped.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_given_ingredient_keeps_the_cut_the_recipe_asks() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let a = answer(
        &data,
        &inputs,
        &ApproxRequest::from_line(
            "salad: lettuce (chopped), tomato (sliced), herb (minced), chive (chopped), \
             edamame (peeled), extract (juice)",
        )
        .unwrap(),
    );
    let b = a.best().expect("a tree");
    assert!(b.executable());
    let given: Vec<_> = b.splices.iter().filter(|s| s.given).collect();
    let state_of = |name: &str| {
        given
            .iter()
            .find(|s| s.ingredient == name)
            .map(|s| s.object.states.clone())
    };
    let mut seen = 0;
    for (name, state) in [
        ("herb", "minced"),
        ("chive", "chopped"),
        ("edamame", "peeled"),
    ] {
        if let Some(states) = state_of(name) {
            seen += 1;
            assert!(
                states.iter().any(|s| s == state),
                "{name} given without {state}: {states:?}"
            );
        }
    }
    assert!(seen >= 2, "too few given: {given:?}");
    if let Some(states) = state_of("extract") {
        assert!(states.is_empty(), "noise kept: {states:?}");
    }
}

/// Every food in the adapted dish is asked for or named as kept: a toast's
/// bread, or a muffin's chocolate chips, that the request does not ask for
/// is a main food the dish keeps (session 12, round 2; before, a food the
/// donor also names a mixture by, as the toast names its buttered bread,
/// was neither matched, dropped nor kept, so a quick bread became toast
/// with its batter poured over, unranked down).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_food_of_the_dish_is_asked_for_or_kept() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    for line in [
        "bread: butter, sugar, egg, baking powder, baking soda, salt, flour, strawberry (chopped)",
        "bread: flour, yeast, salt, water, beer, vinegar, honey",
        "bread: banana (mashed), margarine, sugar, egg, vanilla, baking soda, salt, flour",
    ] {
        let r = ApproxRequest::from_line(line).unwrap();
        let asked: Vec<String> = r.ingredients.iter().map(|i| i.object.clone()).collect();
        let a = answer(&data, &inputs, &r);
        for c in &a.candidates {
            for g in &c.goal.ingredients {
                // The test's own reading of "asked": the word itself, its
                // plural, or a part named after it (`egg white and yolk`).
                let is_asked = asked.iter().any(|w| {
                    g == w
                        || *g == format!("{w}s")
                        || *w == format!("{g}s")
                        || g.starts_with(&format!("{w} "))
                });
                assert!(
                    is_asked || c.kept.iter().any(|k| k == g),
                    "{line}: {} has {g:?}, neither asked for nor kept {:?}",
                    c.dish.label,
                    c.kept
                );
            }
        }
    }
}

/// A fruit the recipe asks for whole is not spliced with its skin on where
/// the FOON has it peeled: a cook peels the banana of a smoothie (session
/// 12, round 2; before, "whole" took the FOON's whole unpeeled banana into
/// the blender, judged a state error at seed 2316).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_fruit_asked_whole_is_not_blended_in_its_skin() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let a = answer(
        &data,
        &inputs,
        &ApproxRequest::from_line(
            "drinks: strawberry (frozen), banana (whole), coconut (creamy), ice (cubes)",
        )
        .unwrap(),
    );
    let b = a.best().expect("a tree");
    assert!(b.executable());
    let banana = b
        .splices
        .iter()
        .find(|s| s.ingredient == "banana")
        .unwrap_or_else(|| panic!("no banana spliced: {:?}", b.splices));
    assert!(
        !banana.object.states.iter().any(|s| s == "unpeeled"),
        "{banana:?}"
    );
}

/// A recipe's `fish (sauce)` or `oyster (sauce)` is the sauce of that name,
/// not the fish: read as `fish sauce` and said so (`read_as`), and no unit
/// of the tree handles a fish (session 12, round 2; before, the fish was
/// picked and placed into a ramen's pot, judged a substitution at seed 2316).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_food_asked_as_sauce_is_the_sauce_of_its_name() {
    let dir = common::shared_data();
    let inputs = Inputs::dir(&dir);
    let data = Dataset::load(&inputs).unwrap();
    let a = answer(
        &data,
        &inputs,
        &ApproxRequest::from_line(
            "noodle: noodle, shrimp, fish (sauce), oyster (sauce), garlic (minced), carrot (chopped)",
        )
        .unwrap(),
    );
    for asked in ["fish", "oyster"] {
        assert!(
            a.read_as
                .iter()
                .any(|(w, as_)| w == asked && *as_ == format!("{asked} sauce")),
            "{:?}",
            a.read_as
        );
    }
    let b = a.best().expect("a tree");
    assert!(b.executable());
    let labels: Vec<&str> = b
        .splices
        .iter()
        .map(|s| s.ingredient.as_str())
        .chain(b.goal.ingredients.iter().map(|s| s.as_str()))
        .collect();
    assert!(
        !labels.iter().any(|l| *l == "fish" || *l == "oyster"),
        "{labels:?}"
    );
}
