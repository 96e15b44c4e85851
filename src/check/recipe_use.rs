//! Which ingredients a recipe asks for that a tree never uses: a model that
//! writes a tree for a recipe may leave one out (the mango of a
//! mango-banana smoothie) without any unit being wrong.

use crate::check::spelling::{compact, phrase_key};
use crate::load::TreeFile;

/// Whether the tree's word `word` names the requested `ingredient`: the
/// same up to spelling, or the one written inside the other (`liquidmilk`,
/// `blendedmango` for milk and mango; `oliveoil` for olive oil), at least
/// three letters of it.
fn names(word: &str, ingredient: &str) -> bool {
    if phrase_key(word) == phrase_key(ingredient) {
        return true;
    }
    let w = compact(&phrase_key(word).replace(' ', ""));
    let i = compact(&phrase_key(ingredient).replace(' ', ""));
    let (w2, i2) = (compact(word), compact(ingredient));
    let inside = |a: &str, b: &str| b.len() >= 3 && a.contains(b);
    inside(&w, &i) || inside(&w2, &i2) || inside(&w2, &i)
}

/// The places (in `wanted`) of the requested ingredients that no object of
/// the tree names, as a label, an ingredient it holds or a state it is
/// written with (`smoothie (milk)`).
pub fn unused(wanted: &[String], t: &TreeFile) -> Vec<usize> {
    let mut words: Vec<&str> = Vec::new();
    for u in &t.units {
        for o in u.input_nodes.iter().chain(u.output_nodes.iter()) {
            words.push(&o.label);
            words.extend(o.ingredients.iter().map(String::as_str));
            words.extend(o.states.iter().map(String::as_str));
        }
    }
    wanted
        .iter()
        .enumerate()
        .filter(|(_, w)| !words.iter().any(|x| names(x, w)))
        .map(|(k, _)| k)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::names;

    #[test]
    fn an_ingredient_is_named_up_to_spelling_or_inside_a_word() {
        assert!(names("strawberries", "strawberry"));
        assert!(names("liquidmilk", "milk"));
        assert!(names("oliveoil", "olive oil"));
        assert!(!names("banana", "mango"));
        assert!(!names("milk", "almond milk"));
    }
}
