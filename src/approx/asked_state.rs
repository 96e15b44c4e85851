//! A requested state read as a cook means it. Some states name a food of
//! their own that the FOON has (`cream (whipped)` is whipped cream,
//! `beef (ground)` ground beef, `chili (ground)` chili powder): the item
//! is that food. Others are a cook's word for a state the FOON writes
//! otherwise (an egg `whipped` or `whisked` is the FOON's `beaten` egg).

use crate::approx::category;

/// The food a state and an ingredient's name together name, when the FOON
/// has a food of that label (`has`): the state before the name (`whipped
/// cream`, `ground beef`), or, ground or powdered, the name's powder
/// (`chili powder`, `garlic powder`). `None` otherwise, or when the name
/// already is such a food.
pub fn food_named(label: &str, state: &str, has: impl Fn(&str) -> bool) -> Option<String> {
    let l = label.trim();
    let s = state.trim();
    if l.is_empty() || s.is_empty() || l.split_whitespace().count() > 2 {
        return None;
    }
    let before = format!("{s} {l}");
    if has(&before) {
        return Some(before);
    }
    // Not of a vegetable or garlic, where the recipes' `ground` is noise
    // of a chopped one (`onion (ground)`).
    let produce = category::of(l).is_some_and(|e| {
        matches!(
            e.category.as_str(),
            "vegetable" | "flavorer" | "edible_fruit"
        )
    });
    let powdered = matches!(s, "ground" | "powder" | "powdered") && !produce;
    let powder = format!("{l} powder");
    (powdered && !l.ends_with("powder") && has(&powder)).then_some(powder)
}

/// The FOON's word for a cook's state of a food, when it writes it
/// otherwise: an egg whipped, whisked or lightly beaten is `beaten`.
pub fn foon_word(label: &str, state: &str) -> Option<&'static str> {
    let egg = category::of(label).is_some_and(|e| e.category == "egg");
    let s = state.trim();
    (egg && matches!(
        s,
        "whipped" | "whisked" | "lightly beaten" | "well beaten" | "beat" | "whip"
    ))
    .then_some("beaten")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_may_name_a_food_or_be_a_cooks_word() {
        let has = |l: &str| {
            [
                "whipped cream",
                "chili powder",
                "ground beef",
                "onion powder",
            ]
            .contains(&l)
        };
        assert_eq!(
            food_named("cream", "whipped", has).as_deref(),
            Some("whipped cream")
        );
        assert_eq!(
            food_named("chili", "ground", has).as_deref(),
            Some("chili powder")
        );
        assert_eq!(food_named("cream", "creamy", has), None);
        assert_eq!(food_named("onion", "ground", has), None);
        assert_eq!(food_named("chili powder", "ground", has), None);
        assert_eq!(foon_word("egg", "whipped"), Some("beaten"));
        assert_eq!(foon_word("cream", "whipped"), None);
    }
}
