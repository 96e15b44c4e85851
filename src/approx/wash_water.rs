//! The water a food is washed in goes down the sink, not into the dish: a
//! recipe's water is not already in the dish because a unit washes celery
//! under the tap, so it is spliced where the dish takes its liquid.

/// Whether a unit of `motion` uses its water only to clean a food.
pub fn washes(motion: &str) -> bool {
    matches!(motion.trim().trim_end_matches('*'), "wash" | "rinse")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wash_or_rinse_uses_water_a_pour_does_not_wash() {
        assert!(washes("wash"));
        assert!(washes("rinse*"));
        assert!(!washes("pour"));
        assert!(!washes("boil"));
    }
}
