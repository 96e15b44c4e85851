//! A recipe asking a food and a kind of it (sugar and brown sugar) tells
//! the two apart: the kind the FOON lacks is not spliced in as the general
//! food the recipe already has, nor as another kind of it (session 15's
//! judges, case 01: "brown sugar: white, granulated" poured beside the
//! sugar, a second white sugar; the FOON's next, powdered sugar, is white
//! too). Lacking it, the cook has it at hand as the recipe gives it.
//! Foods of one kind asked side by side (nutmeg beside cinnamon) are left
//! to the swap rules: neither names the other's kind.

use crate::approx::category;

/// Whether the FOON's food `food` may not stand for the requested `item`:
/// another requested food (`others`) is the kind `item` is one of, and
/// `food` is that food or another of its kind.
pub fn another_asked(food: &str, item: &str, others: &[String]) -> bool {
    let (Some(f), Some(i)) = (category::of(food), category::of(item)) else {
        return false;
    };
    if f.name == i.name {
        return false;
    }
    others.iter().filter_map(|o| category::of(o)).any(|o| {
        o.name != i.name
            && i.kinds.contains(&o.name)
            && (f.name == o.name || f.kinds.contains(&o.name))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_white_sugar_asked_is_no_brown_sugar() {
        let others = vec!["sugar".to_string(), "egg".to_string()];
        assert!(another_asked("sugar", "brown sugar", &others));
        assert!(another_asked("powdered sugar", "brown sugar", &others));
        assert!(!another_asked("brown sugar", "brown sugar", &others));
        assert!(!another_asked("sugar", "brown sugar", &[]));
        // Nutmeg is no kind of cinnamon: the swap rules decide.
        assert!(!another_asked(
            "cinnamon",
            "nutmeg",
            &["cinnamon".to_string()]
        ));
    }
}
