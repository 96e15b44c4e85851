//! Spelling that does not change what a word names: case, singular and
//! plural, word order, and the hyphens and spaces between words. Two objects
//! with the same [`object_key`] are the same object written differently
//! (`tomatoes (diced)` and `Tomato (diced)`, `ground pepper` and `pepper
//! ground`). Used by the tree checker to match an input to an earlier output
//! and by consolidation to find the candidates' common goal.

use crate::model::object::ObjectSpec;

/// A word in the singular: `tomatoes` → `tomato`, `berries` → `berry`,
/// `leaves` stays (too irregular to guess), `glass` stays.
fn singular(w: &str) -> &str {
    let n = w.len();
    if n > 4 && (w.ends_with("ches") || w.ends_with("shes") || w.ends_with("sses")) {
        return &w[..n - 2];
    }
    if n > 3 && (w.ends_with("oes") || w.ends_with("xes")) {
        return &w[..n - 2];
    }
    if n > 3 && w.ends_with('s') && !w.ends_with("ss") && !w.ends_with("us") && !w.ends_with("is") {
        return &w[..n - 1];
    }
    w
}

/// Phrases keyed so far on this thread: a check keys the same few words
/// hundreds of times, and a FOON's words thousands.
const CACHE_MAX: usize = 1 << 16;

thread_local! {
    static KEYS: std::cell::RefCell<rustc_hash::FxHashMap<Box<str>, Box<str>>> =
        Default::default();
}

/// The key of a phrase: lower case, words split at anything not a letter or
/// digit, each in the singular, sorted.
pub fn phrase_key(s: &str) -> String {
    KEYS.with(|cache| {
        let mut cache = cache.borrow_mut();
        if let Some(k) = cache.get(s) {
            return k.to_string();
        }
        let k = compute_key(s);
        if cache.len() >= CACHE_MAX {
            cache.clear();
        }
        cache.insert(s.into(), k.as_str().into());
        k
    })
}

fn compute_key(s: &str) -> String {
    let lower = s.to_lowercase();
    let mut words: Vec<String> = lower
        .split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(|w| {
            // `y` and `ie` are one ending (berry, berries; cookie, cookies).
            let w = singular(w);
            match w.strip_suffix('y') {
                Some(stem) if stem.len() > 1 => format!("{stem}ie"),
                _ => w.to_string(),
            }
        })
        .collect();
    words.sort();
    words.join(" ")
}

/// Keys of a list, sorted and each once: lists compare as sets.
fn set_key(items: &[String]) -> Vec<String> {
    let mut v: Vec<String> = items.iter().map(|s| phrase_key(s)).collect();
    v.sort();
    v.dedup();
    v
}

/// An object as spelling aside: label, states, ingredients, container.
pub type ObjectKey = (String, Vec<String>, Vec<String>, Option<String>);

/// The identity of an object up to spelling: label, states, ingredients and
/// container, each by [`phrase_key`].
pub fn object_key(o: &ObjectSpec) -> ObjectKey {
    (
        phrase_key(&o.label),
        set_key(&o.states),
        set_key(&o.ingredients),
        o.container.as_deref().map(phrase_key),
    )
}

/// What a dish is up to spelling and states: its label and ingredients.
/// Candidate trees for one recipe agree on this more than on states.
pub fn dish_key(o: &ObjectSpec) -> (String, Vec<String>) {
    (phrase_key(&o.label), set_key(&o.ingredients))
}

/// Whether two objects are the same up to spelling.
pub fn same_object(a: &ObjectSpec, b: &ObjectSpec) -> bool {
    object_key(a) == object_key(b)
}

/// An object without itself as container or ingredient, each word once (a
/// state may be the label's own word, `water` of water: only repeats go).
pub(crate) fn tidied(o: &ObjectSpec) -> ObjectSpec {
    let label = phrase_key(&o.label);
    let once = |v: &[String], drop_label: bool| -> Vec<String> {
        let mut seen = rustc_hash::FxHashSet::default();
        v.iter()
            .filter(|w| !(drop_label && phrase_key(w) == label) && seen.insert(phrase_key(w)))
            .cloned()
            .collect()
    };
    ObjectSpec {
        label: o.label.clone(),
        states: once(&o.states, false),
        ingredients: once(&o.ingredients, true),
        container: o.container.clone().filter(|c| phrase_key(c) != label),
    }
}

/// Letters and digits only, lower case: `olive oil` and `oliveoil`,
/// `pick-and-place` and `pick and place` alike.
pub(crate) fn compact(s: &str) -> String {
    s.chars()
        .filter(|c| c.is_alphanumeric())
        .collect::<String>()
        .to_lowercase()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plural_case_and_order_do_not_matter() {
        assert_eq!(phrase_key("Tomatoes"), phrase_key("tomato"));
        assert_eq!(phrase_key("berries"), phrase_key("berry"));
        assert_eq!(phrase_key("ground pepper"), phrase_key("pepper, ground"));
        assert_eq!(phrase_key("peaches"), "peach");
        assert_eq!(phrase_key("cookies"), phrase_key("cookie"));
        assert_eq!(phrase_key("glass"), "glass");
        assert_ne!(phrase_key("ground pepper"), phrase_key("pepper"));
    }

    #[test]
    fn objects_compare_up_to_spelling() {
        let o = |l: &str, s: &[&str]| ObjectSpec {
            label: l.into(),
            states: s.iter().map(|x| x.to_string()).collect(),
            ..Default::default()
        };
        assert!(same_object(
            &o("Onions", &["chopped", "raw"]),
            &o("onion", &["raw", "Chopped"])
        ));
        assert!(!same_object(
            &o("onion", &["chopped"]),
            &o("onion", &["sliced"])
        ));
    }
}
