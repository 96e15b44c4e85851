//! The semantic model on our data: for a hand-labelled sample of recipe
//! ingredients (every fourth-or-so of the shared recipes' 195 distinct
//! ingredient names, in name order), the FOON food label a person takes as
//! the right counterpart, or none. The model's nearest FOON label is judged
//! against it at the threshold; docs/approximate.md gives the figures.

mod common;

use foon::Similarity;

/// (recipe ingredient, the acceptable FOON labels; empty: none is).
const SAMPLE: &[(&str, &[&str])] = &[
    ("almond", &["walnut", "peanut", "pine nut"]),
    ("asparagu", &["green bean"]),
    ("baking powder", &["baking powder"]),
    ("bean", &["green bean", "black bean", "kidney bean"]),
    ("blackberry", &["blueberry", "strawberry", "cranberry"]),
    ("bread", &["bread"]),
    ("brown sugar", &["sugar"]),
    ("cantaloupe", &["watermelon"]),
    ("cauliflower", &["broccoli"]),
    ("cheese", &["cheese"]),
    ("chive", &["chive"]),
    ("clam", &["shrimp", "crayfish"]),
    ("coleslaw", &["coleslaw"]),
    ("coriander", &["coriander"]),
    ("cornstarch", &["corn starch", "cornflour"]),
    ("crouton", &["crouton"]),
    ("date", &["raisin"]),
    ("endive", &["escarole", "arugula", "lettuce"]),
    ("flavoring", &["vanilla extract"]),
    ("gelatin", &[]),
    ("gravy", &["sauce", "cheese sauce", "broth"]),
    ("half and half", &["half-and-half"]),
    ("hoisin sauce", &["sauce", "soy sauce", "oyster sauce"]),
    ("jam", &["jelly"]),
    ("lemon", &["lemon"]),
    ("mango", &["mango"]),
    ("meat", &["beef", "chicken", "ground beef", "ground pork"]),
    ("mozzarella", &["mozzarella"]),
    ("noodle", &["noodle"]),
    ("oil", &["oil"]),
    ("orange", &["orange"]),
    ("paprika", &["paprika"]),
    ("pea", &["green pea"]),
    ("pecan half", &["walnut", "peanut", "pine nut"]),
    ("pineapple", &["pineapple"]),
    ("pumpkin", &["sweet potato", "potato"]),
    ("red snapper", &["salmon", "tuna"]),
    ("saffron", &[]),
    ("sausage", &["sausage"]),
    ("shallot", &["shallot"]),
    ("soy protein concentrate", &[]),
    ("spinach", &["lettuce", "arugula"]),
    ("sriracha sauce", &["sauce", "chili sauce", "hot sauce"]),
    ("sugar", &["sugar"]),
    ("thyme", &["thyme"]),
];

/// The FOON's food labels: what its ingredient lists hold.
fn foods(data: &foon::Dataset) -> Vec<String> {
    let f = &data.problem.foon;
    let mut out: Vec<String> = f
        .objects()
        .iter()
        .flat_map(|o| o.to_spec(&f.names).ingredients)
        .collect();
    out.sort();
    out.dedup();
    out
}

fn nearest(sim: &Similarity, foods: &[String], word: &str) -> (String, f32) {
    let p = sim.phrase(word);
    foods
        .iter()
        .map(|f| (f.clone(), sim.score(&p, &sim.phrase(f))))
        .max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)))
        .expect("the FOON has foods")
}

/// Precision (nearest labels above the threshold that are right) and
/// recall (ingredients with a right counterpart whose nearest label is one
/// and above the threshold), at `threshold`.
fn judged(sim: &Similarity, foods: &[String], threshold: f32) -> (f64, f64) {
    let (mut said, mut right, mut could, mut found) = (0, 0, 0, 0);
    for (word, ok) in SAMPLE {
        let (label, score) = nearest(sim, foods, word);
        let hit = ok.contains(&label.as_str());
        if !ok.is_empty() {
            could += 1;
        }
        if score >= threshold {
            said += 1;
            if hit {
                right += 1;
                found += 1;
            }
        }
    }
    (
        right as f64 / said.max(1) as f64,
        found as f64 / could as f64,
    )
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_nearest_foon_label_is_mostly_right_above_the_threshold() {
    let data = common::shared_dataset();
    let sim = foon::load_similarity(None).unwrap();
    let foods = foods(&data);
    for t in [0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1.0] {
        let (p, r) = judged(&sim, &foods, t);
        println!("threshold {t:.2}: precision {p:.2}, recall {r:.2}");
    }
    let (p, r) = judged(&sim, &foods, foon::APPROX_THRESHOLD);
    let (_, exact) = judged(&sim, &foods, 1.0);
    assert!(p >= 0.8, "precision {p:.2} at the threshold");
    assert!(
        r > exact + 0.15,
        "recall {r:.2} at the threshold, {exact:.2} by equal labels alone"
    );
}
