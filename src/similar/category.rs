//! The WordNet 3.0 food categories (`food-categories.tsv`, made by
//! `scripts/make_food_categories.py`; WordNet 3.0 Copyright 2006 by
//! Princeton University, used under its licence, whose notice heads the
//! table), looked up: a label's lemma, its category and its hypernyms. Word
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

/// The table: each lemma's line found once (no copy of its text), its
/// entry parsed when it is first looked up. A request asks for a few
/// hundred of the 3,500 lemmas; parsing them all into owned strings up
/// front was a tenth of a `foon approx` process.
pub struct Table {
    lines: FxHashMap<&'static str, (&'static str, OnceLock<Entry>)>,
}

impl Table {
    /// A lemma's entry.
    pub fn get(&self, lemma: &str) -> Option<&Entry> {
        self.lines.get(lemma).map(parsed)
    }

    /// Whether the table files `lemma`.
    pub fn contains_key(&self, lemma: &str) -> bool {
        self.lines.contains_key(lemma)
    }

    /// Every lemma, in no order.
    pub fn keys(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.lines.keys().copied()
    }

    /// Every entry, in no order (each parsed as it comes).
    pub fn values(&self) -> impl Iterator<Item = &Entry> + '_ {
        self.lines.values().map(parsed)
    }
}

/// The table, its lines found once.
pub fn table() -> &'static Table {
    static T: OnceLock<Table> = OnceLock::new();
    T.get_or_init(|| {
        let text = include_str!("food-categories.tsv");
        let mut lines = FxHashMap::with_capacity_and_hasher(4096, Default::default());
        for line in text.lines() {
            if line.starts_with('#') {
                continue;
            }
            let Some((lemma, rest)) = line.split_once('\t') else {
                continue;
            };
            // A line short of its five fields is no entry; a later line
            // of the same lemma replaces an earlier one.
            if rest.split('\t').count() < 4 {
                continue;
            }
            lines.insert(lemma, (rest, OnceLock::new()));
        }
        Table { lines }
    })
}

/// The entry of a lemma's line (the fields after the lemma), parsed once.
fn parsed<'t>(line: &'t (&'static str, OnceLock<Entry>)) -> &'t Entry {
    line.1.get_or_init(|| {
        let f: Vec<&str> = line.0.split('\t').collect();
        Entry {
            name: f[0].to_string(),
            category: f[1].to_string(),
            sub: f[2].to_string(),
            kinds: f[3]
                .split(';')
                .filter(|k| !k.is_empty())
                .map(str::to_string)
                .collect(),
        }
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
                && let Some(e) = t.get(format!("{stem}{rep}").as_str())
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
