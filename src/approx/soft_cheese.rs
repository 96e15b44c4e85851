//! A soft fresh cheese (cream cheese, cottage cheese, ricotta,
//! mascarpone) is beaten into a batter, blended or spooned; a hard cheese
//! comes sliced or grated from a packet. No cook beats packet slices into
//! a cake for cream cheese, so a soft fresh cheese stands in only for
//! another; with none, it is taken as the recipe gives it. A recipe's
//! `cheese (creamy)` is cream cheese.

use crate::approx::category;

/// WordNet's names of the soft fresh cheeses (besides those filed under
/// cream cheese, as mascarpone is).
const SOFT_FRESH: &[&str] = &[
    "cream cheese",
    "cottage cheese",
    "ricotta",
    "mascarpone",
    "neufchatel",
    "quark",
    "fromage frais",
];

/// Whether a food is a soft fresh cheese.
pub fn soft_fresh(label: &str) -> bool {
    category::of(label).is_some_and(|e| {
        e.category == "cheese" && (SOFT_FRESH.contains(&e.name.as_str()) || e.sub == "cream cheese")
    })
}

/// The cheese a plain `cheese` in a soft state names: cream cheese. `None`
/// for any other food or state.
pub fn named_by_state(label: &str, state: &str) -> Option<&'static str> {
    // The word itself, not a kind WordNet reads by its head noun (feta).
    let plain = matches!(label.trim().to_lowercase().as_str(), "cheese" | "cheeses");
    let soft = matches!(
        state.trim(),
        "creamy" | "cream" | "soft" | "softened" | "spreadable" | "whipped"
    );
    (plain && soft).then_some("cream cheese")
}

/// Whether the FOON food `donor`, in `states`, may stand for `item`: a
/// soft fresh cheese only by another, never by one sliced, grated or
/// shredded.
pub fn donor_fits(item: &str, donor: &str, states: &[&str]) -> bool {
    if !crate::approx::curd_cheese::donor_fits(item, donor) {
        return false;
    }
    if !soft_fresh(item) {
        return true;
    }
    soft_fresh(donor)
        && !states.iter().any(|s| {
            let s = s.trim();
            category::cut_state(s) || s.starts_with("grat") || s.starts_with("shred")
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_soft_fresh_cheese_is_no_packet_slice() {
        assert!(soft_fresh("cottage cheese"));
        assert!(soft_fresh("mascarpone"));
        assert!(!soft_fresh("cheese"));
        assert!(!soft_fresh("cheddar cheese"));
        assert!(!donor_fits("cottage cheese", "cheese", &["sliced"]));
        assert!(!donor_fits("cream cheese", "ricotta", &["grated"]));
        assert!(donor_fits("cottage cheese", "ricotta", &["softened"]));
        assert!(donor_fits("cheddar cheese", "cheese", &["sliced"]));
        assert_eq!(named_by_state("cheese", "creamy"), Some("cream cheese"));
        assert_eq!(named_by_state("cheese", "grated"), None);
        assert_eq!(named_by_state("feta cheese", "creamy"), None);
    }
}
