//! PDDL identifiers from FOON labels: lower-case ASCII letters, digits and
//! `-`, starting with a letter, never a PDDL keyword, and unique within a
//! file. Readable first (`onion-chopped-in-bowl`), unique second (a numeric
//! suffix on a clash).

use rustc_hash::FxHashSet;

/// Longest name before the uniqueness suffix: objects with many ingredients
/// would otherwise give names of several hundred characters.
const MAX_LEN: usize = 100;

/// Words a predicate or action may not be called, in the PDDL subsets that
/// Fast Downward and the `pddl` package read.
const RESERVED: &[&str] = &[
    "and",
    "or",
    "not",
    "imply",
    "exists",
    "forall",
    "when",
    "either",
    "define",
    "domain",
    "problem",
    "object",
    "number",
    "increase",
    "decrease",
    "total-cost",
    "minimize",
    "maximize",
    "at",
    "over",
    "start",
    "end",
    "all",
];

/// `words` joined by `-`, each reduced to `[a-z0-9]` runs; starts with a
/// letter (`x-` is put in front otherwise). Never empty.
pub fn sanitize<'a>(words: impl IntoIterator<Item = &'a str>) -> String {
    let mut out = String::new();
    for w in words {
        for c in w.chars() {
            let c = c.to_ascii_lowercase();
            if c.is_ascii_alphanumeric() {
                out.push(c);
            } else if !out.is_empty() && !out.ends_with('-') {
                out.push('-');
            }
        }
        if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    while out.ends_with('-') {
        out.pop();
    }
    if out.len() > MAX_LEN {
        out.truncate(MAX_LEN);
        while out.ends_with('-') {
            out.pop();
        }
    }
    if !out.starts_with(|c: char| c.is_ascii_lowercase()) {
        out.insert_str(0, if out.is_empty() { "x" } else { "x-" });
    }
    out
}

/// Hands out names that are unique and not reserved.
#[derive(Default)]
pub struct UniqueNames {
    taken: FxHashSet<String>,
}

impl UniqueNames {
    /// `base` itself when free, otherwise `base-2`, `base-3`, ...
    pub fn claim(&mut self, base: String) -> String {
        let base = if RESERVED.contains(&base.as_str()) {
            format!("{base}-obj")
        } else {
            base
        };
        if self.taken.insert(base.clone()) {
            return base;
        }
        (2..)
            .map(|k| format!("{base}-{k}"))
            .find(|n| self.taken.insert(n.clone()))
            .expect("some suffix is free")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sanitize_keeps_words_and_drops_punctuation() {
        assert_eq!(
            sanitize(["olive oil", "in", "bottle"]),
            "olive-oil-in-bottle"
        );
        assert_eq!(sanitize(["Crème  fraîche!"]), "cr-me-fra-che");
        assert_eq!(sanitize(["7up"]), "x-7up");
        assert_eq!(sanitize(["", "?"]), "x");
    }

    #[test]
    fn long_names_are_cut() {
        let long = "a".repeat(300);
        assert_eq!(sanitize([long.as_str()]).len(), MAX_LEN);
    }

    #[test]
    fn clashes_and_keywords_get_suffixes() {
        let mut n = UniqueNames::default();
        assert_eq!(n.claim("onion".into()), "onion");
        assert_eq!(n.claim("onion".into()), "onion-2");
        assert_eq!(n.claim("onion".into()), "onion-3");
        assert_eq!(n.claim("not".into()), "not-obj");
        assert_eq!(n.claim("not".into()), "not-obj-2");
    }
}
