//! A soup's milk, cream or half-and-half joins it at the end, where the
//! soup takes its cream or its broth, never fried in the hot pot with the
//! raw onion before any broth is in (session 15's judges, case 106: the
//! half-and-half went in with the onion and squash while the tree's own
//! cream joined after the broth). Such a food is therefore not sought a
//! join that the dish heats after (`approx::heated`): the soup's finishing
//! simmer heats it.

use crate::approx::category;

/// Whether a requested food is a dairy liquid that a soup takes in last.
pub fn joins_late(label: &str, dish_type: Option<&str>) -> bool {
    // The recipes write `half and half`, the table `half-and-half` (which
    // `category::of` reads as its last word, `half`).
    let hyphened = label.trim().to_lowercase().replace(' ', "-");
    let entry = category::table()
        .get(&hyphened)
        .or_else(|| category::of(label));
    dish_type.is_some_and(crate::approx::topping::soup)
        && entry.is_some_and(|e| matches!(e.category.as_str(), "milk" | "cream" | "dairy_product"))
}

/// Where in a soup a late dairy liquid is tried first: beside the soup's
/// other milk or cream (0), then its broth, stock or water (1), then
/// beside anything else (2).
pub fn rank(anchor: &str) -> u8 {
    match category::of(anchor).map(|e| e.category.as_str()) {
        Some("milk" | "cream" | "dairy_product") => 0,
        Some("soup" | "water") => 1,
        _ => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_soups_dairy_liquids_join_late() {
        assert!(joins_late("half-and-half", Some("soup")));
        assert!(joins_late("milk", Some("soup")));
        assert!(joins_late("half and half", Some("soup")));
        assert!(joins_late("cream", Some("soup")));
        assert!(!joins_late("milk", Some("rice")));
        assert!(!joins_late("onion", Some("soup")));
        assert!(!joins_late("cheese", Some("soup")));
        assert!(rank("cream") < rank("broth") && rank("broth") < rank("oil"));
    }
}
