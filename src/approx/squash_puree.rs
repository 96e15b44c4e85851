//! A pumpkin or winter squash goes into a baked batter as its purée: a
//! cook bakes or steams it soft and mashes it first (or opens a can of
//! it), never stirs raw chunks into a muffin batter that bakes for twenty
//! minutes (session 16's judges, case 13). The FOON has no pumpkin, so the
//! state read here makes the item one the recipe gives, mashed (`mash`;
//! a given food keeps a mashed state, where a `pureed` one would be taken
//! for the recipe's noise), rather than one peeled, cored and chopped raw.

use crate::approx::category;

/// The state a pumpkin or winter squash asked in `state` is taken in where
/// the requested dish type is a baked good (WordNet's `baked goods`: a
/// bread, muffin or cake): `mashed`, unless it is asked mashed or puréed
/// already. `None` elsewhere (a pumpkin rice or soup cooks its pieces).
pub fn in_batter(label: &str, state: &str, dish_type: Option<&str>) -> Option<&'static str> {
    let baked = dish_type
        .and_then(category::of)
        .is_some_and(|e| e.kinds.iter().any(|k| k == "baked goods"));
    let s = state.trim();
    (baked
        && crate::approx::rind_seeds::rind_and_seeds(label)
        && !s.starts_with("mash")
        && !s.starts_with("pure"))
    .then_some("mashed")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pumpkin_in_a_bread_or_cake_is_mashed_elsewhere_cut() {
        assert_eq!(
            in_batter("pumpkin", "whole veg", Some("bread")),
            Some("mashed")
        );
        assert_eq!(
            in_batter("pumpkin", "chopped", Some("cake")),
            Some("mashed")
        );
        assert_eq!(in_batter("pumpkin", "whole veg", Some("rice")), None);
        assert_eq!(in_batter("pumpkin", "whole veg", Some("soup")), None);
        assert_eq!(in_batter("pumpkin", "mashed", Some("bread")), None);
        assert_eq!(in_batter("carrot", "whole veg", Some("bread")), None);
        assert_eq!(in_batter("pumpkin", "whole veg", None), None);
    }
}
