//! A soup with pieces to bite keeps its cut vegetables in pieces. Where the
//! request asks meat, fish, noodles, rice or hamburger (foods a cook never
//! purées, `kept_whole` and `category::kept_out_of_the_blender`), the soup
//! is a chunky one: the vegetables it asks diced, chopped, sliced or cubed
//! go into the pot cut, beside the meat, and only the rest (the tomato the
//! donor blends, what the recipe asks puréed) is blended.

use crate::approx::category;

/// Whether the request, by its labels, has a piece a cook never blends.
pub fn chunky<'a>(requested: impl IntoIterator<Item = &'a str>) -> bool {
    requested.into_iter().any(|l| {
        category::kept_out_of_the_blender(l) || crate::approx::kept_whole::grain_or_ground_meat(l)
    })
}

/// Whether `label` asked in `states` is a vegetable cut to bite-size pieces
/// (a halved leek or a whole onion is not: a cook blends those).
pub fn cut_vegetable(label: &str, states: &[String]) -> bool {
    let bite = |s: &String| {
        let s = s.trim().to_lowercase();
        ["dice", "chop", "slice", "cube"]
            .iter()
            .any(|c| s.starts_with(c))
    };
    category::of(label).is_some_and(|e| matches!(e.category.as_str(), "vegetable" | "legume"))
        && states.iter().any(bite)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_soup_with_meat_or_rice_keeps_diced_vegetables_in_pieces() {
        assert!(chunky(["tomato", "hamburger", "onion"]));
        assert!(chunky(["rice", "carrot"]));
        assert!(!chunky(["tomato", "onion", "basil"]));
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        assert!(cut_vegetable("onion", &s(&["diced"])));
        assert!(cut_vegetable("carrot", &s(&["sliced"])));
        assert!(!cut_vegetable("leek", &s(&["halved"])));
        assert!(!cut_vegetable("onion", &s(&["whole veg"])));
        assert!(!cut_vegetable("garlic", &s(&["chopped"])));
    }
}
