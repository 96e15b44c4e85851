//! A vegetable the recipe gives whole (a capsicum, a squash, asparagus)
//! and the FOON cannot give went into the hot pot whole. A cook cuts a
//! vegetable before it cooks in a dish: it is cut first, by the FOON's own
//! cut unit of the vegetable most like it (its motion, board and knife).
//! Leaves (spinach, chard) wilt whole, and peas, beans and corn are cooked
//! as they come: those are left as given.

use crate::approx::adapt::{UnitSpec, write_out};
use crate::approx::category;
use crate::approx::heated;
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;

const CUTS: [&str; 5] = ["chop", "dice", "slice", "cut", "mince"];

/// A vegetable a cook cuts: of the vegetable category but no leaf, or,
/// unknown to the categories, called a whole vegetable by the recipe's
/// state (`whole veg`).
fn cut_vegetable(label: &str, states: &[String]) -> bool {
    match category::of(label) {
        Some(e) => e.category == "vegetable" && e.sub != "greens",
        None => {
            states.iter().any(|s| s.trim() == "whole veg")
                && !label
                    .split_whitespace()
                    .last()
                    .is_some_and(|w| SMALL.iter().any(|f| w.starts_with(f)))
        }
    }
}

/// Foods too small to cut, cooked as they come (a recipe's celery
/// `seed`, asked `whole veg`).
const SMALL: [&str; 6] = ["seed", "berr", "nut", "kernel", "grain", "pea"];

/// States of a vegetable as bought: asked so, it is still whole (a
/// vegetable asked ground, minced or as steaks is prepared already).
const AS_BOUGHT: [&str; 6] = ["whole", "whole veg", "peeled", "raw", "fresh", "washed"];

fn as_bought(states: &[String]) -> bool {
    states
        .iter()
        .all(|s| AS_BOUGHT.contains(&s.trim().to_lowercase().as_str()))
}

/// The FOON's cut of a vegetable: the unit, the food as it goes in and
/// the cut states it gives.
fn cut_of(u: &UnitSpec) -> Option<(&ObjectSpec, Vec<String>)> {
    let m = u.motion.trim_end_matches('*').trim();
    if !CUTS.iter().any(|c| m.starts_with(c)) {
        return None;
    }
    u.inputs.iter().find_map(|i| {
        if !i.ingredients.is_empty() || i.container.is_none() || !cut_vegetable(&i.label, &[]) {
            return None;
        }
        let o = u
            .outputs
            .iter()
            .find(|o| o.label == i.label && o.container == i.container)?;
        let cuts: Vec<String> = o
            .states
            .iter()
            .filter(|s| category::cut_state(s) && !i.states.contains(s))
            .cloned()
            .collect();
        (!cuts.is_empty()).then_some((i, cuts))
    })
}

/// For a vegetable `label` given by the recipe in `states` (no cut among
/// them) that joins a dish whose `units` heat a mixture or hold one hot: the object the
/// recipe gives (`as_given`'s states, on the FOON cut's board), the cut
/// unit, and the cut vegetable that joins. `None` where no cut applies.
pub fn cut_before_joining(
    p: &Problem,
    label: &str,
    asked: &[String],
    as_given: &ObjectSpec,
    units: &[UnitSpec],
    like: impl Fn(&str, &str) -> f32,
) -> Option<(ObjectSpec, UnitSpec, ObjectSpec)> {
    if !cut_vegetable(label, asked) || !as_bought(asked) {
        return None;
    }
    // Heated, or holding food in a hot vessel (the potato soup's pot, which
    // nothing heats after its foods join until it is simmered).
    let cooked = units.iter().any(|u| {
        let holds = |o: &ObjectSpec| !o.ingredients.is_empty();
        heated::heats(&u.motion) && u.inputs.iter().any(holds)
            || u.outputs
                .iter()
                .any(|o| holds(o) && o.states.iter().any(|s| s == "hot"))
    });
    if !cooked {
        return None;
    }
    let f = &p.foon;
    let ids: Vec<_> = f
        .unit_ids()
        .filter(|&u| {
            let m = f.motion_written(u);
            CUTS.iter().any(|c| m.starts_with(c))
        })
        .collect();
    let cuts = write_out(p, &ids);
    let (unit, food, cut_states) = cuts
        .iter()
        .filter_map(|u| cut_of(u).map(|(food, cuts)| (u, food, cuts)))
        .max_by(|a, b| like(&a.1.label, label).total_cmp(&like(&b.1.label, label)))?;
    let whole = ObjectSpec {
        label: label.to_string(),
        states: as_given.states.clone(),
        ingredients: Vec::new(),
        container: food.container.clone(),
    };
    let mut cut = whole.clone();
    cut.states.retain(|s| s != "whole");
    cut.states.extend(cut_states);
    // The food renamed wherever it stands, on the board too (`cutting
    // board {green chilli}` becomes the capsicum's board).
    let swap = |o: &ObjectSpec, by: &ObjectSpec| {
        if o.label == food.label && o.ingredients.is_empty() {
            return by.clone();
        }
        let mut o = o.clone();
        for i in o.ingredients.iter_mut() {
            if *i == food.label {
                *i = label.to_string();
            }
        }
        o
    };
    // The board that holds it is left out: the recipe's vegetable is at
    // hand on it, as a spliced food is at hand in its container.
    let inputs: Vec<ObjectSpec> = unit
        .inputs
        .iter()
        .filter(|o| !o.ingredients.contains(&food.label))
        .map(|o| swap(o, &whole))
        .collect();
    let unit = UnitSpec {
        motion: unit.motion.clone(),
        inputs,
        outputs: unit.outputs.iter().map(|o| swap(o, &cut)).collect(),
    };
    Some((whole, unit, cut))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_squash_or_a_whole_veg_is_cut_a_leaf_or_a_pea_is_not() {
        let none: Vec<String> = Vec::new();
        let veg = vec!["whole veg".to_string()];
        assert!(cut_vegetable("squash", &none));
        assert!(cut_vegetable("capsicum", &veg));
        assert!(!cut_vegetable("spinach", &veg));
        assert!(!cut_vegetable("pea", &veg));
        assert!(!cut_vegetable("corn", &veg));
        assert!(!cut_vegetable("seed", &veg));
        assert!(as_bought(&veg) && !as_bought(&["ground".to_string()]));
    }
}
