//! Foods a soup keeps whole that the category file does not call meat:
//! rice and barley, which a cook simmers in the soup rather than grinds
//! raw in the blender, and hamburger, which a recipe's ingredient list
//! means as ground beef (WordNet's second sense of the word; the category
//! file holds only the first, the sandwich).

use crate::approx::category;

/// Whether `label` is a grain a soup cooks whole (rice, barley), or
/// hamburger meat: like a noodle or a piece of meat, it joins the pot
/// after the blend. Corn and oats are not: a cook purées corn into a
/// chowder and blends oats into a drink.
pub fn grain_or_ground_meat(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    if l == "hamburger" || l.ends_with(" hamburger") {
        return true;
    }
    category::of(&l).is_some_and(|e| {
        e.category == "grain"
            && (e.sub == "rice"
                || e.sub == "barley"
                || e.name.ends_with("rice")
                || e.name == "barley")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rice_barley_and_hamburger_kept_whole_corn_and_oats_not() {
        assert!(grain_or_ground_meat("rice"));
        assert!(grain_or_ground_meat("brown rice"));
        assert!(grain_or_ground_meat("pearl barley"));
        assert!(grain_or_ground_meat("hamburger"));
        assert!(!grain_or_ground_meat("corn"));
        assert!(!grain_or_ground_meat("oat"));
        assert!(!grain_or_ground_meat("hamburger bun"));
        assert!(!grain_or_ground_meat("tomato"));
    }
}
