//! A fruit or vegetable the recipe asks peeled goes in without its skin:
//! an apple halved and chopped with its peel and core is not the peeled
//! apple of a cake. Of the FOON's objects of it, one peeled, or one whose
//! own tree peels it, comes before one cut from the whole fruit.

use crate::approx::category;

/// Whether the recipe asks the produce `label` peeled.
pub fn wanted(label: &str, asked: &[String]) -> bool {
    asked.iter().any(|s| s.trim() == "peeled")
        && category::of(label)
            .is_some_and(|e| matches!(e.category.as_str(), "vegetable" | "edible_fruit"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_peeled_apple_is_asked_peeled_a_peeled_shrimp_is_no_produce() {
        let peeled = vec!["peeled".to_string()];
        assert!(wanted("apple", &peeled));
        assert!(!wanted("apple", &["chopped".to_string()]));
        assert!(!wanted("shrimp", &peeled));
    }
}
