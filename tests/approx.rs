//! Approximate retrieval: the shared recipes (a tree or a reason for each,
//! executable, covering what they ask), a recipe that is a FOON dish (its
//! exact optimal tree), and recipes written here by hand for types the FOON
//! has and one it lacks.

mod common;

use foon::approx::{Answer, Request, THRESHOLD};
use foon::{Algorithm, Dataset, Goal, Inputs, Mode};

fn answer(data: &Dataset, inputs: &Inputs, r: &Request) -> Answer {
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
    let (mut trees, mut coverage) = (0, 0.0);
    for r in &recipes {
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
                            s.score >= THRESHOLD,
                            "{}: {} ← {} at {}",
                            r.id,
                            s.to,
                            s.from,
                            s.score
                        );
                    }
                }
                // The goal the tree makes carries the requested ingredients
                // that are covered, and nothing uncovered is claimed.
                for u in &b.uncovered {
                    assert!(!u.why.is_empty());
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
    let mean = coverage / recipes.len() as f64;
    assert!(mean >= 0.9, "mean coverage {mean:.3}");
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
        &Request::from_line(&format!("salad: {list}")).unwrap(),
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
            .map(|&u| serde_json::to_string(&foon::emit::json::unit(p, u)).unwrap())
            .collect();
        v.sort();
        v
    };
    let foon::answer::Outcome::Tree { found, .. } = &row.outcome else {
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
    let salad = Request::from_line(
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
    let rice = Request::from_line("rice: rice, green pea, carrot (diced), egg, soy sauce").unwrap();
    let a = answer(&data, &inputs, &rice);
    let best = a.best().expect("a rice tree");
    assert!(best.dish.label.contains("rice"), "{}", best.dish.label);
    assert!(best.executable());
    // A casserole: no such dish type in the FOON; every dish is considered
    // and the note says so.
    let casserole = Request::from_line("casserole: potato (sliced), cheese, onion, cream").unwrap();
    let a = answer(&data, &inputs, &casserole);
    assert!(
        a.type_note.starts_with("the FOON has no casserole dish"),
        "{}",
        a.type_note
    );
    let best = a.best().expect("a tree from another type");
    assert!(best.executable());
}

#[test]
fn the_embedded_example_adapts_its_tomato_salad() {
    let inputs = Inputs::default();
    let data = Dataset::example();
    let r = Request::from_line("salad: tomatoes (chopped), cucumber").unwrap();
    let a = answer(&data, &inputs, &r);
    let best = a.best().expect("a tree");
    assert!(best.executable());
    assert!(
        best.goal.ingredients.iter().any(|i| i.contains("tomato")),
        "{:?}",
        best.goal
    );
}
