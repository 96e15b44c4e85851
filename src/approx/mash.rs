//! A food asked mashed is mashed: a banana bread's banana is crushed to a
//! pulp, never stirred in sliced. A splice gives it from the FOON's
//! mashed object of it; where the FOON has none, the item is taken as the
//! recipe gives it, mashed, rather than as slices the tree claims reach
//! the state.

use crate::approx::category;

/// Whether a requested state asks the food mashed: `mashed`, `pureed`,
/// `mush`, and of a fruit `crushed` (a crushed banana or berry is a pulp;
/// crushed garlic or nuts are pieces).
pub fn asked(label: &str, state: &str) -> bool {
    let s = state.trim();
    let fruit = category::of(label).is_some_and(|e| e.category == "edible_fruit");
    s.starts_with("mash") || s.starts_with("pure") || s == "mush" || fruit && s == "crushed"
}

/// Whether an object in `states` is a mash.
pub fn gives(states: &[&str]) -> bool {
    states.iter().any(|s| {
        let s = s.trim();
        s.starts_with("mash") || s.starts_with("pure")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_crushed_banana_is_a_mash_and_slices_are_not() {
        assert!(asked("banana", "mashed"));
        assert!(asked("banana", "crushed"));
        assert!(!asked("garlic", "crushed"));
        assert!(!asked("banana", "sliced"));
        assert!(gives(&["mashed", "in [pot]"]));
        assert!(!gives(&["sliced"]));
    }
}
