//! A sauce is poured or drizzled, never sprinkled: oyster, soy or
//! okonomiyaki sauce "sprinkled" into an omelette's eggs is no step a cook
//! makes (session 15's judges, cases 65 and 72). Such a food does not join
//! at a sprinkle; it joins at a unit that pours or beats it in.

use crate::approx::category;

/// Whether `label` is a sauce: the categories call it one (of its own
/// kind or of its kinds), or, unknown to them, its name ends in `sauce`.
pub fn is_sauce(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    match category::of(&l) {
        Some(e) if e.category != "sauce" && !e.kinds.iter().any(|k| k == "sauce") => {
            l.ends_with(" sauce")
        }
        Some(_) => true,
        None => l.ends_with(" sauce"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sauces_are_sauces_salt_and_pepper_are_not() {
        assert!(is_sauce("soy sauce"));
        assert!(is_sauce("oyster sauce"));
        assert!(is_sauce("okonomiyaki sauce"));
        assert!(!is_sauce("salt"));
        assert!(!is_sauce("black pepper"));
        assert!(!is_sauce("parmesan cheese"));
    }
}
