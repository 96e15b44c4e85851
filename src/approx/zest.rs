//! A citrus fruit asked as its peel is its zest: the recipe wants the
//! outer rind grated off, not the whole fruit chopped, pith, flesh and
//! all, and simmered in the pot (session 16's judges, case 117: a lime
//! asked `peel` chopped whole into a soup). The FOON writes a zest as the
//! fruit `grated` (its lemon grated into `lemon zest`), so that is the
//! state asked. Like citrus slices (`garnish`), the zest finishes a soup:
//! it is laid on the served dish, not boiled with it.

use crate::approx::category;

fn citrus(label: &str) -> bool {
    category::of(label).is_some_and(|e| e.sub == "citrus")
}

/// The FOON's state for a citrus fruit asked in a peel's state (`peel`,
/// `zest`, `rind`, `zested`): `grated`. `None` for another state or food.
pub fn grated(label: &str, state: &str) -> Option<&'static str> {
    let peel = matches!(
        state.trim().to_lowercase().as_str(),
        "peel" | "peels" | "zest" | "zested" | "rind"
    );
    (citrus(label) && peel).then_some("grated")
}

/// Whether a requested citrus fruit is asked as its zest (`grated`).
pub fn asked(label: &str, states: &[String]) -> bool {
    citrus(label) && states.iter().any(|s| s.trim() == "grated")
}

/// Whether a FOON object in `states` is a zest: grated or zested (not the
/// chopped or halved fruit).
pub fn gives<'a>(mut states: impl Iterator<Item = &'a str>) -> bool {
    states.any(|s| matches!(s.trim(), "grated" | "zested"))
}

/// Whether a requested citrus fruit is a zest (asked grated) that finishes
/// a soup.
pub fn on_soup(label: &str, states: &[String], dish_type: Option<&str>) -> bool {
    asked(label, states) && dish_type.is_some_and(|t| t.trim().eq_ignore_ascii_case("soup"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_citrus_peel_is_grated_and_finishes_a_soup() {
        assert_eq!(grated("lime", "peel"), Some("grated"));
        assert_eq!(grated("lemon", "zest"), Some("grated"));
        assert_eq!(grated("lime", "sliced"), None);
        assert_eq!(grated("potato", "peel"), None);
        let g = vec!["grated".to_string()];
        assert!(on_soup("lime", &g, Some("soup")));
        assert!(!on_soup("lime", &g, Some("cake")));
        assert!(!on_soup("lime", &["sliced".to_string()], Some("soup")));
        assert!(!on_soup("cheese", &g, Some("soup")));
        assert!(gives(["grated", "in [bowl]"].into_iter()));
        assert!(!gives(["chopped"].into_iter()));
    }
}
