//! Where a topping joins: on the finished dish, after its cooking. Whipped
//! cream or a whipped topping, croutons, breadcrumbs, a frosting, icing or
//! glaze (and grated cheese on a soup) is laid on what the dish has become,
//! never cooked in it: whipped cream fried with the toast, creamed into a
//! cake's batter and baked, croutons whisked into the soup's pot or
//! breadcrumbs boiled in the noodles' broth are no steps a cook makes
//! (session 14's judges: cases 01, 05, 24, 26, 48, 54, 106, 114, 116, 120).

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::approx::heated;
use crate::model::object::ObjectSpec;

/// Words of a topping's name: what a cook lays on a finished dish.
const TOPPING_WORDS: &[&str] = &["crouton", "breadcrumb", "frosting", "glaze", "topping"];

/// Whether a requested food is a topping, laid on the finished dish:
/// whipped cream, a whipped topping, croutons, breadcrumbs, a frosting,
/// icing or glaze by its name (never icing sugar, a sugar); grated or
/// shredded cheese where the dish asked for is a soup.
pub fn is_topping(label: &str, states: &[String], dish_type: Option<&str>) -> bool {
    let l = label.trim().to_lowercase();
    // Whipped cream, cool whip; never whipping cream, cooked in sauces.
    let whipped = l.split_whitespace().any(|w| w == "whipped" || w == "whip");
    let by_name = whipped
        || TOPPING_WORDS.iter().any(|w| l.contains(w))
        || l.split_whitespace().any(|w| w == "icing") && !l.ends_with("sugar")
        || l == "bread crumb"
        || l == "bread crumbs";
    let cheese_on_soup = category::of(&l).is_some_and(|e| e.category == "cheese")
        && states
            .iter()
            .any(|s| matches!(s.trim(), "grated" | "shredded"))
        && dish_type.is_some_and(soup);
    by_name || cheese_on_soup
}

/// Whether a topping is one a cook sprinkles (crumbs, croutons), as a
/// sprinkle of seasoning or cheese is.
pub fn crumbly(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    l.contains("crouton") || l.contains("crumb")
}

/// Whether a unit after the topping's join heats what it takes in: its
/// motion heats, or it leaves a food fried, toasted, baked, boiled...
/// that came in without (a stir in the hot pan). Not a bare `cooked`: the
/// FOON calls the potato soup "cooked" where pepper is ground over the
/// served bowl, and that grind heats nothing.
pub(crate) fn heats_later(u: &UnitSpec) -> bool {
    const HEATED: &[&str] = &[
        "fried", "sauteed", "browned", "baked", "toasted", "roasted", "boiled", "simmered",
        "steamed", "melted",
    ];
    heated::heats(&u.motion)
        || u.outputs.iter().any(|o| {
            o.states.iter().any(|s| {
                HEATED.contains(&s.as_str())
                    && !u
                        .inputs
                        .iter()
                        .any(|i| i.label == o.label && i.states.contains(s))
            })
        })
}

/// Whether a dish type is a soup (by its word or WordNet's kinds).
pub(crate) fn soup(dish_type: &str) -> bool {
    let t = dish_type.trim().to_lowercase();
    t == "soup" || category::of(&t).is_some_and(|e| e.name == "soup" || e.category == "soup")
}

/// The unit a topping joins at, as (unit, anchor): the last unit up to
/// `goal_unit` that may take it in (`may_join` of its motion), does not
/// heat, puts out a mixture of the dish's foods and after which nothing
/// heats what it makes; the anchor is `end` at the unit that makes the
/// dish, else the dish's food in that mixture. `None` when the dish heats
/// after every such unit (a cake whose last unit bakes it).
pub fn on_top(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    goal_unit: usize,
    may_join: impl Fn(&str) -> bool,
) -> Option<(usize, String)> {
    (0..=goal_unit.min(units.len().checked_sub(1)?))
        .rev()
        .find_map(|at| {
            let u = &units[at];
            if !may_join(&u.motion) || heated::heats(&u.motion) {
                return None;
            }
            let anchor = u.outputs.iter().find_map(|o| {
                (o.ingredients.len() >= 2)
                    .then(|| o.ingredients.iter().find(|i| goal.ingredients.contains(i)))
                    .flatten()
            })?;
            if heated::later(units, at, anchor, heats_later) {
                return None;
            }
            Some((
                at,
                if at == goal_unit {
                    "end".to_string()
                } else {
                    anchor.clone()
                },
            ))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn toppings_by_name_and_cheese_only_on_a_soup() {
        let grated = vec!["grated".to_string()];
        assert!(is_topping("whipped cream", &[], Some("bread")));
        assert!(is_topping("cool whip", &[], Some("cake")));
        assert!(is_topping("crouton", &[], Some("soup")));
        assert!(is_topping("breadcrumb", &[], Some("noodle")));
        assert!(!is_topping("icing sugar", &[], Some("cake")));
        assert!(!is_topping("cream", &[], Some("soup")));
        assert!(!is_topping("whipping cream", &[], Some("soup")));
        assert!(is_topping("cheese", &grated, Some("soup")));
        assert!(!is_topping("cheese", &grated, Some("omelette")));
        assert!(!is_topping("cheese", &[], Some("soup")));
        assert!(crumbly("breadcrumb") && crumbly("crouton") && !crumbly("whipped cream"));
    }

    #[test]
    fn a_topping_joins_after_the_last_heat() {
        let batter = obj("bowl", &["flour", "egg"]);
        let cake = obj("cake", &["flour", "egg"]);
        let plated = obj("plate", &["flour", "egg"]);
        let units = vec![
            unit("mix", vec![obj("bowl", &["flour"])], vec![batter.clone()]),
            unit("bake", vec![batter], vec![cake.clone()]),
            unit("pick-and-place", vec![cake], vec![plated.clone()]),
        ];
        let any = |_: &str| true;
        assert_eq!(
            on_top(&units, &plated, 2, any),
            Some((2, "end".to_string()))
        );
        // The dish's last unit bakes: no place after its cooking.
        assert_eq!(
            on_top(&units[..2], &obj("cake", &["flour", "egg"]), 1, any),
            None
        );
        // A grind at the table that calls the soup "cooked" heats nothing.
        let mut served = plated.clone();
        served.states.push("partly cooked".into());
        let mut ground = served.clone();
        ground.states = vec!["cooked".into()];
        let grind = unit("grind", vec![served.clone()], vec![ground]);
        let mut at_table = units.clone();
        at_table[2].outputs = vec![served.clone()];
        at_table.push(grind);
        assert_eq!(
            on_top(&at_table, &served, 2, |m| m != "grind"),
            Some((2, "end".to_string()))
        );
        // The mix is baked later: never there.
        let only_mix = |m: &str| m == "mix";
        assert_eq!(on_top(&units, &plated, 2, only_mix), None);
    }
}
