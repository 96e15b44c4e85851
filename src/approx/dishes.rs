//! The FOON's finished dishes and what they are made of, learnt from the
//! FOON itself: a finished dish is an object that some unit makes and no
//! unit needs, that is not a utensil or a container of other objects, and
//! that holds ingredients. Its type (salad, soup, …) is judged by meaning:
//! how close its label, or one of its ingredients, comes to the type's word.

use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::similar::Similarity;
use crate::similar::phrase::Phrase;
use rustc_hash::FxHashSet;

/// A finished dish of the FOON.
#[derive(Clone, Debug)]
pub struct Dish {
    /// The dish object.
    pub id: ObjId,
    /// Its label.
    pub label: String,
    /// The label, prepared for comparison.
    pub phrase: Phrase,
}

/// The FOON's finished dishes, in object order.
pub fn finished(p: &Problem, sim: &Similarity) -> Vec<Dish> {
    let f = &p.foon;
    let containers: FxHashSet<_> = f.objects().iter().filter_map(|o| o.container()).collect();
    let mut seen_label = FxHashSet::default();
    let mut out = Vec::new();
    for (i, o) in f.objects().iter().enumerate() {
        let id = ObjId(i as u32);
        let made = !f.producers(id).is_empty();
        let needed = !p.consumers(id).is_empty();
        if !made || needed || p.in_kitchen(id) || o.ingredients().is_empty() {
            continue;
        }
        if containers.contains(&o.label()) {
            continue;
        }
        let label = f.names.resolve(o.label()).to_string();
        // One dish per label: a second object of the same label is the same
        // dish in another container or state.
        if !seen_label.insert(label.clone()) {
            continue;
        }
        out.push(Dish {
            id,
            phrase: sim.phrase(&label),
            label,
        });
    }
    out
}

/// How close a dish comes to a type word: its label's similarity to the
/// word, or 0.8 when one of its ingredients is that word (a `raman` the
/// model does not place among noodles is still a noodle dish by its
/// noodles); a merely similar ingredient says little of the dish.
pub fn type_score(sim: &Similarity, dish: &Phrase, foods: &[Phrase], dish_type: &Phrase) -> f32 {
    let by_label = sim.score(dish, dish_type);
    let by_food = foods
        .iter()
        .map(|f| sim.score(f, dish_type))
        .fold(0.0f32, f32::max);
    if by_food >= 0.95 {
        by_label.max(0.8)
    } else {
        by_label
    }
}

/// Whether a label names a dish on its way rather than a finished one: its
/// head noun is a batter, a dough or a mixture (`pancake batter`).
pub fn intermediate(label: &str) -> bool {
    let head = label.split_whitespace().last().unwrap_or(label);
    matches!(
        head,
        "batter" | "dough" | "mixture" | "mix" | "filling" | "marinade"
    )
}
