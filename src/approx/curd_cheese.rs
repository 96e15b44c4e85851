//! A curd cheese (cottage cheese, ricotta, quark) comes loose in a tub
//! and is spooned in as it is. The FOON's cream cheese is a block taken
//! from its packet and softened in a mixer: no cook does that to cottage
//! cheese, so only another curd cheese stands for one, and with none it is
//! taken as the recipe gives it.

use crate::approx::category;

/// WordNet's names of the curd cheeses (and any filed under cottage
/// cheese, as pot cheese is).
const CURD: &[&str] = &["cottage cheese", "ricotta", "quark", "fromage frais"];

/// Whether a food is a curd cheese.
pub fn curd(label: &str) -> bool {
    category::of(label).is_some_and(|e| {
        e.category == "cheese"
            && (CURD.contains(&e.name.as_str()) || e.kinds.iter().any(|k| k == "cottage cheese"))
    })
}

/// Whether the FOON food `donor` may stand for `item`: a curd cheese only
/// by another curd cheese.
pub fn donor_fits(item: &str, donor: &str) -> bool {
    !curd(item) || curd(donor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_curd_cheese_is_no_block_of_cream_cheese() {
        assert!(curd("cottage cheese"));
        assert!(curd("ricotta"));
        assert!(!curd("cream cheese"));
        assert!(!curd("cheddar cheese"));
        assert!(!donor_fits("cottage cheese", "cream cheese"));
        assert!(donor_fits("cottage cheese", "ricotta"));
        assert!(donor_fits("cream cheese", "cream cheese"));
        assert!(donor_fits("cheddar cheese", "cheese"));
    }
}
