//! A food the FOON spreads out (an enchilada sauce poured over a baking
//! tray, garlic spread over the pot's floor) is in a state the donor's
//! own dish needs, not one a spliced sauce is wanted in: the okonomiyaki
//! sauce poured onto a tray and then "sprinkled" from it into the eggs is
//! no step a cook makes (session 14's judges: cases 60, 65, 74, 80). Of
//! the FOON's objects for a spliced food, one spread out comes after one
//! as it comes (the sauce in its bottle).

/// Whether an object's states say it was spread out over a tray or pan.
pub fn spread_out<'s>(mut states: impl Iterator<Item = &'s str>) -> bool {
    states.any(|s| s.trim() == "spread out")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spread_out_state_and_no_other() {
        assert!(spread_out(["spread out"].into_iter()));
        assert!(!spread_out(["liquid", "in bottle"].into_iter()));
        assert!(!spread_out(std::iter::empty()));
    }
}
