//! Garlic or onion asked ground in a sweet dish is its powder from the
//! shaker: a pumpkin bread or a rice pudding never takes a fresh clove
//! sliced or fried. (In a savoury dish the recipes' `ground` garlic is as
//! often a minced clove, and is left as `asked_state` reads it.)

use crate::approx::category;

/// Sweeteners and the sweet spices and flavourings that mark a sweet dish.
const SWEETENERS: [&str; 5] = ["sugar", "brown sugar", "honey", "maple syrup", "molasses"];
const SWEET_SPICES: [&str; 6] = [
    "cinnamon", "nutmeg", "vanilla", "allspice", "clove", "cloves",
];

/// Whether a recipe of these ingredients is sweet: a sweetener and a sweet
/// spice or vanilla, and no meat, poultry, fish or seafood.
pub fn sweet_dish<'a>(ingredients: impl Iterator<Item = &'a str> + Clone) -> bool {
    let has = |list: &[&str]| ingredients.clone().any(|i| list.contains(&i.trim()));
    let flesh = ingredients.clone().any(|i| {
        category::of(i)
            .is_some_and(|e| matches!(e.category.as_str(), "meat" | "poultry" | "fish" | "seafood"))
    });
    has(&SWEETENERS) && has(&SWEET_SPICES) && !flesh
}

/// The powder a bulb's name means asked ground in a sweet dish, when the
/// FOON has it (`has`): `garlic (ground)` is garlic powder.
pub fn powder_of(
    label: &str,
    state: &str,
    sweet: bool,
    has: impl Fn(&str) -> bool,
) -> Option<String> {
    let l = label.trim();
    let bulb = matches!(l, "garlic" | "onion");
    let powder = format!("{l} powder");
    (sweet && bulb && matches!(state.trim(), "ground" | "powder" | "powdered") && has(&powder))
        .then_some(powder)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ground_garlic_in_a_sweet_bread_is_garlic_powder() {
        let bread = ["flour", "sugar", "cinnamon", "garlic", "pumpkin"];
        let stew = ["beef", "sugar", "cinnamon", "garlic"];
        assert!(sweet_dish(bread.iter().copied()));
        assert!(!sweet_dish(stew.iter().copied()));
        assert!(!sweet_dish(["rice", "sugar", "garlic"].iter().copied()));
        let has = |l: &str| l == "garlic powder";
        assert_eq!(
            powder_of("garlic", "ground", true, has).as_deref(),
            Some("garlic powder")
        );
        assert_eq!(powder_of("garlic", "ground", false, has), None);
        assert_eq!(powder_of("garlic", "minced", true, has), None);
    }
}
