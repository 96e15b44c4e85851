//! A salad's fruit and vegetables are served fresh: asked not cooked, they
//! join where the salad is put together, never in a pan that is heated
//! after (the tomato, blueberries and peas cooked with the chicken in its
//! pan: session 14's judges, cases 100 and 103).

use crate::approx::category;

/// Whether a requested food stays raw in the dish asked: a fruit, a
/// vegetable or a legume in a salad, not asked cooked (`cooked` says
/// which states are).
pub fn served_fresh(
    label: &str,
    states: &[String],
    dish_type: Option<&str>,
    cooked: impl Fn(&str) -> bool,
) -> bool {
    let salad = dish_type.is_some_and(|t| {
        let t = t.trim().to_lowercase();
        t == "salad" || category::of(&t).is_some_and(|e| e.name == "salad")
    });
    salad
        && category::of(label)
            .is_some_and(|e| matches!(e.category.as_str(), "edible_fruit" | "vegetable" | "legume"))
        && !states.iter().any(|s| cooked(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_salads_produce_not_asked_cooked() {
        let never = |_: &str| false;
        assert!(served_fresh("tomato", &[], Some("salad"), never));
        assert!(served_fresh("blueberry", &[], Some("salad"), never));
        assert!(!served_fresh("chicken", &[], Some("salad"), never));
        assert!(!served_fresh("tomato", &[], Some("soup"), never));
        let boiled = vec!["boiled".to_string()];
        assert!(!served_fresh("potato", &boiled, Some("salad"), |s| s == "boiled"));
    }
}
