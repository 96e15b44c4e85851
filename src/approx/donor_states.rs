//! Whether a dish's food can stand for a requested item given the states
//! the dish's units bring it to: not when the request asks a state the
//! FOON knows for the item that the dish never gives it, while the dish
//! gives it a state of preparation no FOON object of the item's kind has
//! (cinnamon asked ground in ginger's place, so peeled and grated like a
//! root; an egg asked whipped in the ramen egg's place, so boiled whole).
//! Such an item is spliced from the FOON's own object in its state instead.

/// `asked`: the item's requested states; `donor`: the states the dish's
/// units give the food; `noise(state)`: no FOON object of the item's label
/// or category has the state; `alike(a, b)`: two states read the same.
pub fn fit(
    asked: &[String],
    donor: &[String],
    noise: impl Fn(&str) -> bool,
    alike: impl Fn(&str, &str) -> bool,
) -> bool {
    let missed = asked
        .iter()
        .any(|s| !noise(s) && !donor.iter().any(|d| alike(d, s)));
    let foreign = donor
        .iter()
        .any(|d| preparation(d) && noise(d) && !asked.iter().any(|s| alike(d, s)));
    let powder_cut = asked.iter().any(|s| s.trim() == "ground")
        && !noise("ground")
        && donor.iter().any(|d| whole_food_work(d));
    !(missed && foreign || powder_cut)
}

/// Whether a substitute comes cut, peeled or grated for an item asked
/// `ground` (even where no FOON object of the item's kind is ground, so
/// the state is the recipe's noise to [`fit`]): a chopped green onion is
/// no ground onion.
pub fn cut_for_ground(asked: &[String], donor: &[String]) -> bool {
    asked.iter().any(|s| s.trim() == "ground") && donor.iter().any(|d| whole_food_work(d))
}

/// A state only a whole food takes (peeled, grated, cut): never one of a
/// powder, so never of an item asked ground where the FOON grinds it
/// (cinnamon in ginger's place, peeled and grated like the root).
fn whole_food_work(state: &str) -> bool {
    let s = state.trim();
    crate::approx::category::cut_state(s) || s.starts_with("peel") || s.starts_with("grat")
}

/// A state a cook's work gives a food (cut, peeled, grated, boiled...),
/// not one it comes in (`whole`, `raw`, `in [bowl]`).
fn preparation(state: &str) -> bool {
    let s = state.trim();
    crate::approx::category::cut_state(s)
        || [
            "peel", "grat", "boil", "poach", "fri", "fry", "bak", "roast", "mash", "beat", "whip",
            "mince", "crush", "shred", "grill", "steam", "toast", "melt",
        ]
        .iter()
        .any(|p| s.starts_with(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(s: &[&str]) -> Vec<String> {
        s.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn a_state_the_item_cannot_take_refuses_the_match_only_when_one_asked_is_missed() {
        let known = ["ground", "beaten", "cracked", "chopped"];
        let noise = |s: &str| !known.contains(&s);
        let alike = |a: &str, b: &str| a == b;
        assert!(!fit(
            &v(&["ground"]),
            &v(&["peeled", "grated"]),
            noise,
            alike
        ));
        assert!(!fit(&v(&["beaten"]), &v(&["boiled"]), noise, alike));
        // Asked nothing the FOON knows: the dish's states stand.
        assert!(fit(&v(&["whole raw"]), &v(&["boiled"]), noise, alike));
        // The dish's states are ones the item may take.
        assert!(fit(&v(&["beaten"]), &v(&["cracked"]), noise, alike));
        // Asked ground where the FOON grinds it: no peel, grate or cut, even
        // where the dish also gives it the ground state.
        assert!(!fit(
            &v(&["ground"]),
            &v(&["peeled", "ground"]),
            noise,
            alike
        ));
        assert!(fit(&v(&["ground"]), &v(&["ground"]), noise, alike));
        assert!(cut_for_ground(&v(&["ground"]), &v(&["chopped"])));
        assert!(!cut_for_ground(&v(&["chopped"]), &v(&["chopped"])));
    }
}
