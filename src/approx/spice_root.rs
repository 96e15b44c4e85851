//! A spice root (ginger, turmeric, galangal, horseradish) seasons a dish
//! grated, minced or ground: no cook sprinkles a whole peeled root into
//! beaten eggs or stirs one into a pudding. So the FOON's whole or only
//! peeled root is not spliced in as the seasoning (unless the recipe asks
//! it whole), and one taken as the recipe gives it is at hand grated when
//! the recipe names no form ready to season (`ginger (peeled)`).

use crate::approx::category;

/// WordNet's names of the roots a cook grates or grinds to season.
const ROOTS: &[&str] = &["ginger", "turmeric", "galangal", "horseradish"];

/// Whether a food is a spice root.
pub fn root(label: &str) -> bool {
    category::of(label).is_some_and(|e| ROOTS.contains(&e.name.as_str()))
}

/// Whether a state is one a root seasons in: grated, minced, ground, cut.
fn ready(state: &str) -> bool {
    let s = state.trim();
    category::cut_state(s)
        || [
            "grat", "minc", "ground", "powder", "crush", "flake", "shred", "paste", "juice",
        ]
        .iter()
        .any(|p| s.starts_with(p))
}

/// Whether the FOON object of `label` in `states` is a whole (or only
/// peeled) root that `asked` (the recipe's states) does not ask whole.
pub fn whole_root(label: &str, asked: &[String], states: &[&str]) -> bool {
    root(label) && !asked.iter().any(|s| s.trim() == "whole") && !states.iter().any(|s| ready(s))
}

/// A root taken as the recipe gives it, in no state ready to season, is at
/// hand grated.
pub fn ready_to_season(label: &str, states: &mut Vec<String>) {
    if root(label) && !states.iter().any(|s| ready(s)) {
        states.push("grated".into());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_peeled_root_is_no_seasoning_until_grated() {
        let asked = vec!["peeled".to_string()];
        assert!(whole_root("ginger", &asked, &["peeled"]));
        assert!(whole_root("ginger", &[], &["peeled", "chunk"]));
        assert!(!whole_root("ginger", &asked, &["grated"]));
        assert!(!whole_root("ginger", &["whole".to_string()], &["peeled"]));
        assert!(!whole_root("garlic", &asked, &["peeled"]));
        let mut s = asked.clone();
        ready_to_season("ginger", &mut s);
        assert_eq!(s, ["peeled", "grated"]);
        let mut s = vec!["ground".to_string()];
        ready_to_season("ginger", &mut s);
        assert_eq!(s, ["ground"]);
    }
}
