//! A fruit whose skin a cook throws away is blended without it: an orange
//! halved and poured into the blender with its peel, an avocado whole,
//! is no drink a cook makes. Where a dish blends, such a fruit is spliced
//! from the FOON's object of it peeled, juiced or cut from its skin first.

use crate::approx::adapt::UnitSpec;
use crate::approx::category;

/// Whether the dish's `units` blend (a blend or purée, in a blender or a
/// food processor).
pub fn blends(units: &[UnitSpec]) -> bool {
    units.iter().any(|u| {
        let m = u.motion.trim_end_matches('*').trim();
        m.starts_with("blend") || m.starts_with("puree") || m.starts_with("pulse")
    })
}

/// Whether a sub-tree takes the skin off on the way (a banana peeled, then
/// sliced).
pub fn peeled_on_the_way(units: &[UnitSpec]) -> bool {
    units.iter().any(|u| {
        u.motion.trim_end_matches('*').trim().starts_with("peel")
            || u.outputs
                .iter()
                .any(|o| o.states.iter().any(|s| s == "peeled"))
    })
}

/// Whether a fruit's skin is thrown away: a citrus fruit, a melon, or one
/// of the fruits a cook peels or stones before eating.
pub fn skin_thrown_away(label: &str) -> bool {
    category::of(label).is_some_and(|e| {
        e.category == "edible_fruit"
            && (e.sub == "citrus"
                || e.kinds.iter().any(|k| k == "melon" || k == "citrus")
                || matches!(
                    e.name.as_str(),
                    "avocado" | "mango" | "banana" | "pineapple" | "kiwi" | "papaya" | "melon"
                ))
    })
}

/// Whether an object's states say its skin is off: peeled, juiced, its
/// flesh scooped, diced or mashed (not `squeezed`: the FOON's squeezed
/// lemon halves are what the squeezer leaves).
pub fn skin_off(states: &[&str]) -> bool {
    states.iter().any(|s| {
        let s = s.trim();
        [
            "peeled", "juice", "juiced", "scooped", "pulp", "flesh", "segment", "diced", "cubed",
            "mashed", "pureed",
        ]
        .iter()
        .any(|p| s.starts_with(p))
    })
}

/// Whether a dish that blends keeps the skin on its food `food`, so that
/// it may not stand for `item`, a fruit whose skin is thrown away: the
/// smoothie slices and chops its watermelon rind and all, and a
/// cantaloupe in its place would go into the blender with rind and seeds.
/// The item is then spliced, from the FOON's object of it without skin.
pub fn donor_keeps_skin(item: &str, food: &str, units: &[UnitSpec]) -> bool {
    if !blends(units) || !skin_thrown_away(item) {
        return false;
    }
    let objects = units
        .iter()
        .flat_map(|u| u.inputs.iter().chain(&u.outputs))
        .filter(|o| o.label == food);
    let mut any = false;
    for o in objects {
        any = true;
        let states: Vec<&str> = o.states.iter().map(String::as_str).collect();
        if skin_off(&states) {
            return false;
        }
    }
    any && !units.iter().any(|u| {
        u.motion.trim_end_matches('*').trim().starts_with("peel")
            && u.inputs.iter().any(|o| o.label == food)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn citrus_and_melons_lose_their_skin_berries_keep_it() {
        assert!(skin_thrown_away("orange"));
        assert!(skin_thrown_away("lime"));
        assert!(skin_thrown_away("avocado"));
        assert!(!skin_thrown_away("strawberry"));
        assert!(!skin_thrown_away("carrot"));
        assert!(skin_off(&["juice"]));
        assert!(!skin_off(&["halved", "whole"]));
        assert!(!skin_off(&["halved", "squeezed"]));
    }
}
