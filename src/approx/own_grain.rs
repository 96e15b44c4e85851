//! A cereal grain stands only for itself or a kind of it: wheat flakes,
//! rolled oats, rice and frozen corn kernels are cooked and eaten
//! differently, though WordNet files each plainly as a grain. Brown rice
//! for white rice (both filed under rice) is still a swap a cook makes.

use crate::approx::category::Entry;

/// Whether two foods are different grains with no narrower kind in
/// common: wheat and corn, oat and rice.
pub fn different_grains(x: &Entry, y: &Entry) -> bool {
    x.category == "grain"
        && y.category == "grain"
        && x.name != y.name
        && x.sub.is_empty()
        && y.sub.is_empty()
}

/// Whether a grain's state is the form it is bought in (`wheat (flakes)`),
/// kept where the grain is taken as the recipe gives it though no FOON
/// object has it: wheat at hand as flakes, not as kernels.
pub fn bought_form(label: &str, state: &str) -> bool {
    crate::approx::category::of(label).is_some_and(|e| e.category == "grain")
        && state.trim().starts_with("flake")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::category;

    #[test]
    fn wheat_is_no_corn_brown_rice_is_rice() {
        let e = |l: &str| category::of(l).unwrap();
        assert!(different_grains(e("wheat"), e("corn")));
        assert!(different_grains(e("oat"), e("rice")));
        assert!(!different_grains(e("wheat"), e("wheat")));
        assert!(!different_grains(e("brown rice"), e("white rice")));
        assert!(!different_grains(e("tomato"), e("potato")));
        assert!(bought_form("wheat", "flakes"));
        assert!(!bought_form("wheat", "ground"));
        assert!(!bought_form("potato", "flakes"));
    }
}
