//! A broth or stock joins the pan after the fry, not before it: an onion
//! in a pan of broth simmers, it cannot fry (session 16's judges, case 89:
//! the broth spliced at the onion-frying step of a stir-fried rice). Where
//! the request has raw meat `fry_first` already puts every liquid after its
//! fry; this is the same rule for a broth without meat. Milk and cream are
//! left to their own rules (beaten into the eggs).

use crate::approx::adapt::UnitSpec;
use crate::approx::category;
use crate::approx::fry_first;
use crate::model::object::ObjectSpec;

/// Whether a requested food is a broth, stock or soup (WordNet's soup).
pub fn broth(label: &str) -> bool {
    category::of(label).is_some_and(|e| e.category == "soup")
}

/// Orders a broth's joins: those after which any unit fries the mixture
/// (not only the next heat: the peas' pan later fries the onion), and those
/// onto a board or into a strainer (they hold no liquid: the garlic's
/// cutting board), last,
/// the dish's end apart; the rest keep their order.
pub fn order(joins: &mut [(usize, String)], units: &[UnitSpec]) {
    joins.sort_by_key(|(at, a)| {
        a != "end" && (fry_first::fried_later(units, *at, a) || onto_a_board(&units[*at], a))
    });
}

/// Arranges a broth's joins: after [`order`], where every join but the
/// end is before a fry or onto a board, the last unit before the dish's
/// own that puts something into what becomes the dish, and is itself no
/// such join, comes next (the stir of the rice with its garlic, after the
/// onion fried).
pub fn arrange(
    joins: &mut Vec<(usize, String)>,
    units: &[UnitSpec],
    goal: &ObjectSpec,
    goal_unit: usize,
    may_join: impl Fn(&str) -> bool,
) {
    order(joins, units);
    let flagged =
        |at: usize, a: &str| fry_first::fried_later(units, at, a) || onto_a_board(&units[at], a);
    let good = joins
        .iter()
        .take_while(|(at, a)| a != "end" && !flagged(*at, a))
        .count();
    let after = (0..goal_unit.min(units.len())).rev().find_map(|at| {
        let u = &units[at];
        if !may_join(&u.motion) {
            return None;
        }
        u.outputs
            .iter()
            .filter(|o| o.ingredients.len() >= 2)
            .find_map(|o| beside(u, o, goal))
            .filter(|a| !flagged(at, a))
            .map(|a| (at, a.clone()))
    });
    if let Some(j) = after
        && !joins[..good].iter().any(|x| x.0 == j.0)
    {
        joins.retain(|x| x.0 != j.0);
        joins.insert(good.min(joins.len()), j);
    }
}

/// Whether the unit puts the anchor's mixture on a board (a cutting board,
/// a chopping board) or into a strainer: what holds no liquid.
fn onto_a_board(u: &UnitSpec, anchor: &str) -> bool {
    u.outputs.iter().any(|o| {
        (o.label.ends_with("board")
            || matches!(o.label.as_str(), "strainer" | "colander" | "sieve"))
            && o.ingredients.iter().any(|i| i == anchor)
    })
}

/// The food a join is beside: of the mixture's foods the dish still has,
/// one the unit takes in (the rice, `white rice`), else the first.
fn beside<'a>(u: &UnitSpec, o: &'a ObjectSpec, goal: &ObjectSpec) -> Option<&'a String> {
    let foods = || {
        o.ingredients
            .iter()
            .filter(|i| goal.ingredients.contains(i))
    };
    foods()
        .find(|i| {
            u.inputs
                .iter()
                .any(|x| x.label == **i || x.label.ends_with(&format!(" {i}")))
        })
        .or_else(|| foods().next())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(label: &str, states: &[&str], ingredients: &[&str]) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
            container: None,
        }
    }

    use crate::approx::adapt::unit;

    #[test]
    fn a_broth_joins_after_the_onion_fries_even_where_a_gentler_heat_comes_first() {
        let peas = obj("pan", &[], &["pea", "carrot"]);
        let onion = obj("pan", &[], &["pea", "carrot", "onion"]);
        let with_rice = obj("pan", &[], &["pea", "carrot", "onion", "rice"]);
        let units = vec![
            unit("scrape", vec![obj("pea", &[], &[])], vec![peas.clone()]),
            unit(
                "stir",
                vec![peas.clone(), obj("carrot", &["grated"], &[])],
                vec![peas.clone(), obj("carrot", &["partly cooked"], &[])],
            ),
            unit("scrape", vec![peas.clone()], vec![onion.clone()]),
            unit(
                "stir",
                vec![onion.clone(), obj("onion", &["chopped"], &[])],
                vec![onion.clone(), obj("onion", &["fried"], &[])],
            ),
            unit("pour", vec![onion.clone()], vec![with_rice]),
            unit(
                "scoop and pour",
                vec![obj("garlic", &["minced"], &[])],
                vec![obj("cutting board", &[], &["garlic", "oregano"])],
            ),
        ];
        let mut joins = vec![
            (0, "pea".to_string()),
            (2, "onion".to_string()),
            (5, "garlic".to_string()),
            (4, "rice".to_string()),
        ];
        let mut only_before = joins.clone();
        only_before.retain(|j| j.0 != 4);
        order(&mut joins, &units);
        assert_eq!(joins[0], (4, "rice".to_string()));
        // Without the rice's join, the last transfer into the dish after
        // the fry comes before the onion's and the board's.
        let goal = obj("fried rice", &[], &["pea", "carrot", "onion", "rice"]);
        arrange(&mut only_before, &units, &goal, 5, |_| true);
        assert_eq!(only_before[0], (4, "pea".to_string()));
        assert!(broth("broth") && broth("chicken broth") && !broth("milk") && !broth("oil"));
    }
}
