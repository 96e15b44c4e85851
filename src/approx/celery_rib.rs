//! A `rib` or `stalk` the recipe asks as a vegetable (`whole veg`) is a
//! celery rib, not the FOON's pork ribs: a cook reading "1 rib, whole veg"
//! in a soup's vegetables takes a stick of celery.

/// Words a recipe uses for one stick of celery.
const PARTS: [&str; 4] = ["rib", "ribs", "stalk", "stalks"];

/// `celery` for a rib or stalk asked in a vegetable's state, where the
/// FOON has celery (`has`); `None` otherwise.
pub fn celery_of(label: &str, state: &str, has: impl Fn(&str) -> bool) -> Option<String> {
    let vegetable = state
        .split_whitespace()
        .any(|w| w == "veg" || w == "vegetable");
    (PARTS.contains(&label.trim()) && vegetable && has("celery")).then(|| "celery".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rib_asked_as_a_vegetable_is_celery_a_rib_steak_is_not() {
        let has = |l: &str| l == "celery";
        assert_eq!(
            celery_of("rib", "whole veg", has).as_deref(),
            Some("celery")
        );
        assert_eq!(celery_of("rib", "steaks", has), None);
        assert_eq!(celery_of("carrot", "whole veg", has), None);
        assert_eq!(celery_of("rib", "whole veg", |_| false), None);
    }
}
