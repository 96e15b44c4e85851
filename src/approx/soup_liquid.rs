//! A soup is cooked in a liquid. Where the recipe names none (no water,
//! broth, stock, milk or cream) and the donor's liquid would be dropped as
//! an unrequested extra, the soup keeps the donor's broth (else its water,
//! else its milk or cream) as its base, the way flour stays in a bread:
//! session 15's judges found spinach, raw rice and yogurt (case 108) and
//! fried chicken with noodles (117) "simmered" into a soup with no liquid
//! at all. A liquid the donor only washes with never reaches the dish and
//! is not kept. The sauce, oil or yogurt a recipe asks is no soup's base
//! (fish sauce is seasoning; yogurt boiled from the start curdles).

use crate::approx::{category, topping};

/// The order a soup's base liquid is kept in: broth or stock (0), water
/// (1), milk or cream (2); `None` for a food that is no soup's base.
fn base_rank(label: &str) -> Option<u8> {
    match category::of(label)?.category.as_str() {
        "soup" => Some(0),
        "water" => Some(1),
        "milk" | "cream" => Some(2),
        _ => None,
    }
}

/// Whether a food is cooked in a soup's liquid rather than giving it: a
/// vegetable, legume, grain, noodle, meat or fish. A soup of fruit alone
/// (a melon soup) is its fruit's juice and wants no broth.
fn cooked_in_liquid(label: &str) -> bool {
    category::of(label).is_some_and(|e| {
        matches!(
            e.category.as_str(),
            "vegetable" | "legume" | "grain" | "noodle" | "meat" | "poultry" | "fish" | "seafood"
        )
    })
}

/// Whether the request for a soup dish names no base liquid of its own
/// and asks a food that is cooked in one.
pub fn wants_a_base<'a>(dish: &str, requested: impl Iterator<Item = &'a str>) -> bool {
    if !topping::soup(dish) {
        return false;
    }
    let (mut liquid, mut cooked) = (false, false);
    for r in requested {
        liquid |= base_rank(r).is_some();
        cooked |= cooked_in_liquid(r);
    }
    cooked && !liquid
}

/// The donor's extra a soup keeps as its liquid: of the extras that reach
/// the dish (`in_dish`), the first by `base_rank`, when the request wants a
/// base.
pub fn kept_base<'a>(
    dish: &str,
    requested: impl Iterator<Item = &'a str>,
    extras: &[String],
    in_dish: &[String],
) -> Option<String> {
    if !wants_a_base(dish, requested) {
        return None;
    }
    extras
        .iter()
        .filter(|e| in_dish.contains(e))
        .filter_map(|e| Some((base_rank(e)?, e)))
        .min_by_key(|(r, _)| *r)
        .map(|(_, e)| e.clone())
}

/// Whether a kept food is a soup's base liquid, not an extra a cook objects
/// to (so the ranking does not count it against the dish).
pub fn is_kept_base<'a>(dish: &str, kept: &str, requested: impl Iterator<Item = &'a str>) -> bool {
    base_rank(kept).is_some() && wants_a_base(dish, requested)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_soup_without_liquid_keeps_the_donors_broth_first() {
        let extras = ["heavy cream", "chicken broth", "potato", "water"].map(String::from);
        let req = ["spinach", "rice", "yogurt", "fish sauce"];
        let got = kept_base("potato soup", req.into_iter(), &extras, &extras);
        assert_eq!(got.as_deref(), Some("chicken broth"));
        // Water only where no broth reaches the dish.
        let in_dish = ["heavy cream", "potato", "water"].map(String::from);
        let got = kept_base("potato soup", req.into_iter(), &extras, &in_dish);
        assert_eq!(got.as_deref(), Some("water"));
        // A recipe naming its own liquid, or a dish that is no soup, keeps none.
        let with_water = ["spinach", "water"];
        assert_eq!(
            kept_base("potato soup", with_water.into_iter(), &extras, &extras),
            None
        );
        assert_eq!(
            kept_base("fried rice", req.into_iter(), &extras, &extras),
            None
        );
        // A soup of fruit alone is its fruit's juice.
        let melon = ["melon", "cilantro", "hot sauce", "salt"];
        assert_eq!(
            kept_base("tomato soup", melon.into_iter(), &extras, &extras),
            None
        );
    }
}
