//! A `rib` or `stalk` the recipe asks as a vegetable (`whole veg`) is a
//! celery rib, not the FOON's pork ribs: a cook reading "1 rib, whole veg"
//! in a soup's vegetables takes a stick of celery. So does one reading a
//! bare "rib" among fish and shellfish: pork ribs go in no fish soup.

/// Words a recipe uses for one stick of celery.
const PARTS: [&str; 4] = ["rib", "ribs", "stalk", "stalks"];

/// `celery` for a rib or stalk asked in a vegetable's state, where the
/// FOON has celery (`has`); `None` otherwise.
pub fn celery_of(label: &str, state: &str, has: impl Fn(&str) -> bool) -> Option<String> {
    let vegetable = state
        .split_whitespace()
        .any(|w| w == "veg" || w == "vegetable");
    (PARTS.contains(&label.trim()) && vegetable && has("celery")).then(|| "celery".to_string())
}

/// Categories of `food-categories.tsv` that are the flesh of a land animal.
const LAND_MEAT: [&str; 2] = ["meat", "poultry"];
/// Categories that are fish or shellfish.
const SEA_FOOD: [&str; 2] = ["fish", "seafood"];

/// `celery` for a bare rib or stalk (whatever its state) in a dish whose
/// other flesh (`others`) is all fish or shellfish, at least one, where the
/// FOON has celery (`has`); `None` otherwise.
pub fn celery_among_seafood<'a>(
    label: &str,
    others: impl IntoIterator<Item = &'a str>,
    has: impl Fn(&str) -> bool,
) -> Option<String> {
    if !PARTS.contains(&label.trim()) || !has("celery") {
        return None;
    }
    let mut sea = false;
    for other in others {
        if PARTS.contains(&other.trim()) {
            continue;
        }
        let Some(e) = crate::approx::category::of(other) else {
            continue;
        };
        if LAND_MEAT.contains(&e.category.as_str()) {
            return None;
        }
        sea |= SEA_FOOD.contains(&e.category.as_str());
    }
    sea.then(|| "celery".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rib_asked_as_a_vegetable_is_celery_a_rib_steak_is_not() {
        let has = |l: &str| l == "celery";
        assert_eq!(
            celery_of("rib", "whole veg", has).as_deref(),
            Some("celery")
        );
        assert_eq!(celery_of("rib", "steaks", has), None);
        assert_eq!(celery_of("carrot", "whole veg", has), None);
        assert_eq!(celery_of("rib", "whole veg", |_| false), None);
    }

    #[test]
    fn a_rib_among_fish_and_shellfish_is_celery_beside_pork_it_is_not() {
        let has = |l: &str| l == "celery";
        assert_eq!(
            celery_among_seafood("rib", ["fish", "clam", "onion"], has).as_deref(),
            Some("celery")
        );
        assert_eq!(celery_among_seafood("rib", ["fish", "chicken"], has), None);
        assert_eq!(celery_among_seafood("rib", ["onion", "salt"], has), None);
        assert_eq!(celery_among_seafood("lobster", ["fish"], has), None);
    }
}
