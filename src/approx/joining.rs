//! Which units an ingredient may join a dish at: a unit whose motion puts
//! one thing into another (pour, add, mix, stir, pick-and-place). A motion
//! that acts on one food (crack, grate, beat, slice, bake, grind) does not
//! take in another (but the milk, water, flour or seasoning of a batter,
//! beaten into the eggs): a spare rib "beaten" into the eggs or beans pulled
//! in by the crack of an egg is no step a cook makes. A sprinkle or a spread takes
//! in only what a cook sprinkles or spreads: seasonings, herbs, dry goods,
//! cheese (a sprinkle), fats and sauces (a spread), never whole produce or
//! hot water.

use crate::approx::category;

/// Motions that move food into a vessel or combine what is in it.
const TRANSFER: &[&str] = &[
    "pour",
    "pick-and-place",
    "mix",
    "stir",
    "scoop and pour",
    "scoop",
    "scrape",
    "pour and scrape",
    "scrape and pour",
    "cook and stir",
    "put inside",
    "place",
    "insert",
    "fold",
    "fill",
    "pour and stir",
    "pour and mix",
    "add",
    "combine",
    "toss",
    "whisk",
    "dip",
    "tear and place",
];

/// Whether `item` may join the dish at a unit of motion `motion`.
pub fn may_join(motion: &str, item: &str) -> bool {
    let m = motion.trim().to_lowercase();
    if TRANSFER.contains(&m.as_str()) {
        return true;
    }
    let part = category::part(item);
    let cat = category::of(item).map(|e| e.category.as_str());
    match m.as_str() {
        // A sauce is poured, not sprinkled (`poured_sauce`).
        "sprinkle" if crate::approx::poured_sauce::is_sauce(item) => false,
        "sprinkle" => {
            matches!(part, Some("seasoning" | "dry"))
                || cat == Some("cheese")
                || crate::approx::topping::crumbly(item)
        }
        "spread" | "pour and spread" | "scoop and spread" => {
            matches!(part, Some("seasoning" | "fat"))
        }
        // Milk, water, flour, sugar or a seasoning is beaten into the
        // eggs (the batter); no piece is.
        "beat" => category::dairy(item) || matches!(part, Some("liquid" | "dry" | "seasoning")),
        _ => false,
    }
}

/// Whether `anchor`, a food of the dish, is the eggs a liquid or dry good
/// `item` is beaten into where the dish has no food of the item's own part:
/// an omelette's water or flour goes into the eggs, not the hot fat.
pub fn into_the_eggs(item: &str, anchor: &str) -> bool {
    matches!(category::part(item), Some("liquid" | "dry"))
        && category::of(anchor).is_some_and(|e| e.category == "egg")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_transfer_takes_anything_a_one_food_motion_nothing() {
        assert!(may_join("pour", "carrot"));
        assert!(may_join("pick-and-place", "egg"));
        assert!(!may_join("crack", "bean"));
        assert!(!may_join("beat", "spare rib"));
        assert!(may_join("beat", "milk"));
        assert!(!may_join("beat", "banana"));
        assert!(may_join("beat", "flour"));
        assert!(may_join("beat", "water"));
        assert!(into_the_eggs("water", "egg"));
        assert!(!into_the_eggs("onion", "egg"));
        assert!(!into_the_eggs("water", "olive oil"));
        assert!(!may_join("grate", "honey"));
        assert!(may_join("sprinkle", "salt"));
        assert!(!may_join("sprinkle", "carrot"));
        assert!(!may_join("sprinkle", "water"));
        assert!(may_join("sprinkle", "parmesan cheese"));
    }
}
