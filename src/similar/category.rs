//! The WordNet 3.0 food categories (`food-categories.tsv`, made by
//! `scripts/make_food_categories.py`; WordNet 3.0 Copyright 2006 by
//! Princeton University, used under its licence, whose notice heads the
//! table), read: a label's lemma, its category and its hypernyms. Word
//! meaning, like the vectors beside it, so that any layer may ask what a
//! food is (`approx` which foods swap, `check` which product is a drink).

use rustc_hash::FxHashMap;
use std::sync::OnceLock;

/// One lemma's line of the table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    /// The first lemma of its synset (`omelet` for `omelette`).
    pub name: String,
    /// The nearest category among its hypernyms (`cheese`, `vegetable`).
    pub category: String,
    /// The hypernym just below the category (`squash`), or empty.
    pub sub: String,
    /// Its hypernyms' first lemmas, nearest first, and its definition's genus.
    pub kinds: Vec<String>,
}

/// The table, parsed once.
pub fn table() -> &'static FxHashMap<String, Entry> {
    static T: OnceLock<FxHashMap<String, Entry>> = OnceLock::new();
    T.get_or_init(|| {
        let mut m = FxHashMap::default();
        for line in include_str!("food-categories.tsv").lines() {
            if line.starts_with('#') {
                continue;
            }
            let f: Vec<&str> = line.split('\t').collect();
            if f.len() < 5 {
                continue;
            }
            m.insert(
                f[0].to_string(),
                Entry {
                    name: f[1].to_string(),
                    category: f[2].to_string(),
                    sub: f[3].to_string(),
                    kinds: f[4]
                        .split(';')
                        .filter(|k| !k.is_empty())
                        .map(str::to_string)
                        .collect(),
                },
            );
        }
        m
    })
}

/// Singular guesses of a word, the word first.
pub fn forms(w: &str) -> Vec<String> {
    let mut v = vec![w.to_string()];
    for (suf, rep) in [("ies", "y"), ("oes", "o"), ("es", ""), ("s", "")] {
        if let Some(stem) = w.strip_suffix(suf)
            && !stem.is_empty()
        {
            v.push(format!("{stem}{rep}"));
        }
    }
    v
}

/// A label's entry: the label itself (or its singular), else its head noun's.
/// Called for every object of the FOON in places: a label already in
/// lower case costs no allocation unless a singular form is tried.
pub fn of(label: &str) -> Option<&'static Entry> {
    let t = table();
    let trimmed = label.trim();
    let label: std::borrow::Cow<str> = if trimmed
        .chars()
        .any(|c| c == '-' || c == '_' || c.to_lowercase().next() != Some(c))
    {
        std::borrow::Cow::Owned(trimmed.to_lowercase().replace(['-', '_'], " "))
    } else {
        std::borrow::Cow::Borrowed(trimmed)
    };
    // As `forms` orders them: the word, then its singulars.
    let find = |w: &str| -> Option<&'static Entry> {
        if let Some(e) = t.get(w) {
            return Some(e);
        }
        for (suf, rep) in [("ies", "y"), ("oes", "o"), ("es", ""), ("s", "")] {
            if let Some(stem) = w.strip_suffix(suf)
                && !stem.is_empty()
                && let Some(e) = t.get(&format!("{stem}{rep}"))
            {
                return Some(e);
            }
        }
        None
    };
    if let Some(e) = find(&label) {
        return Some(e);
    }
    find(label.split_whitespace().last()?)
}
