//! A binding egg: in a noodle or rice dish that also asks for cheese or
//! milk (a kugel, a noodle casserole, a rice pudding) the raw egg binds the
//! cooked noodles or rice with the dairy. A cook stirs it into the starch
//! once that is cooked, never into the donor's hot pot or its water before
//! the noodles are in: there it scrambles or poaches apart (session 15's
//! judges: cases 47, 51, 54, 88).

use crate::approx::adapt::{UnitSpec, same};
use crate::approx::category;
use crate::model::object::ObjectSpec;

/// States that say the egg comes cooked or cut (a diced omelette strip for
/// fried rice, a hard-boiled egg): no binder.
const NOT_RAW: &[&str] = &[
    "cook", "fried", "boil", "hard", "poach", "scrambl", "dice", "chop", "slice", "bak",
];

/// Whether a requested egg binds the dish: an egg, not asked cooked or cut,
/// in a request that also asks for cheese or a dairy food (milk, cream,
/// yogurt). The dish's starch decides the rest: [`with_cooked_starch`]
/// finds no join where the dish cooks no noodles, pasta or rice.
pub fn binds(label: &str, states: &[String], requested: &[&str]) -> bool {
    let egg = category::of(label).is_some_and(|e| e.category == "egg");
    let raw = !states.iter().any(|s| {
        let s = s.trim().to_lowercase();
        NOT_RAW.iter().any(|w| s.starts_with(w))
    });
    let dairy = requested.iter().any(|r| {
        *r != label
            && (category::dairy(r) || category::of(r).is_some_and(|e| e.category == "cheese"))
    });
    egg && raw && dairy
}

/// Whether a food is a starch a dish cooks and an egg binds: noodles,
/// pasta, rice or another grain.
fn starch(label: &str) -> bool {
    category::of(label).is_some_and(|e| matches!(e.category.as_str(), "noodle" | "pasta" | "grain"))
}

/// Whether a state says the food has been cooked through.
fn done(state: &str) -> bool {
    matches!(
        state.trim(),
        "cooked" | "boiled" | "simmered" | "steamed" | "drained"
    )
}

/// The unit a binding egg joins at, as (unit, anchor): the first unit up
/// to `goal_unit` that may take it in (`may_join` of its motion) and takes
/// in the dish's starch (or a mixture holding it) after a unit has put that
/// starch out cooked; the anchor is `end` at the unit that makes the dish,
/// else the starch. `None` when the dish cooks no starch of its own.
pub fn with_cooked_starch(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    goal_unit: usize,
    may_join: impl Fn(&str) -> bool,
) -> Option<(usize, String)> {
    let last = goal_unit.min(units.len().checked_sub(1)?);
    let (cooked_at, food) = units[..=last].iter().enumerate().find_map(|(k, u)| {
        u.outputs.iter().find_map(|o| {
            (starch(&o.label)
                && goal.ingredients.contains(&o.label)
                && o.states.iter().any(|s| done(s)))
            .then(|| (k, o.label.clone()))
        })
    })?;
    let takes_it = |o: &ObjectSpec| o.label == food || o.ingredients.contains(&food);
    let holds_it = |o: &ObjectSpec| o.ingredients.contains(&food);
    (cooked_at + 1..=last).find_map(|at| {
        let u = &units[at];
        (may_join(&u.motion) && u.inputs.iter().any(takes_it) && u.outputs.iter().any(holds_it))
            .then(|| {
                (
                    at,
                    if at == goal_unit {
                        "end".to_string()
                    } else {
                        food.clone()
                    },
                )
            })
    })
}

/// Whether the donor cooks its `food` (an egg) apart from its starch:
/// before any unit puts out the dish's noodles or rice cooked, the food is
/// heated (boiled, poached, fried...) or joins a mixture. The ramen's egg is
/// cracked into the broth and boiled before its noodles go in: a binding
/// egg is no such egg, so it is not matched to it but spliced and joined
/// at the cooked noodles. `false` where the donor cooks no starch.
pub fn cooked_apart(food: &str, units: &[UnitSpec]) -> bool {
    const HEATED: &[&str] = &["boiled", "poached", "cooked", "fried", "scrambled", "baked"];
    let Some(starch_done) = units.iter().position(|u| {
        u.outputs
            .iter()
            .any(|o| starch(&o.label) && o.states.iter().any(|s| done(s)))
    }) else {
        return false;
    };
    units[..starch_done].iter().any(|u| {
        u.outputs.iter().any(|o| {
            (o.label == food && o.states.iter().any(|s| HEATED.contains(&s.as_str())))
                || (o.ingredients.iter().any(|i| i == food) && o.ingredients.len() >= 2)
        })
    })
}

/// Joins `x` at unit `at` into the outputs there that hold `food`, and
/// into what those become: followed object by object through the later
/// units (as [`crate::approx::heated::later`] follows a mixture), not by
/// the food's name, since the pot the noodles were lifted from still
/// lists them. Returns the units and the goal with `x` in.
pub fn join_following(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    at: usize,
    food: &str,
    x: &ObjectSpec,
) -> (Vec<UnitSpec>, ObjectSpec) {
    let add = |o: &mut ObjectSpec| {
        if !o.ingredients.contains(&x.label) {
            o.ingredients.push(x.label.clone());
        }
    };
    let mut rest = units.to_vec();
    let mut held: Vec<ObjectSpec> = Vec::new();
    let mut goal_in = false;
    for (k, u) in rest.iter_mut().enumerate().skip(at) {
        let takes = k == at || u.inputs.iter().any(|i| held.iter().any(|h| same(h, i)));
        if !takes {
            continue;
        }
        for i in u.inputs.iter_mut() {
            if held.iter().any(|h| same(h, i)) {
                add(i);
            }
        }
        for o in u.outputs.iter_mut() {
            let is_goal = same(o, goal);
            if o.ingredients.iter().any(|i| i == food) || is_goal {
                held.push(o.clone());
                goal_in |= is_goal;
                add(o);
            }
        }
    }
    if !rest[at].inputs.iter().any(|i| same(i, x)) {
        rest[at].inputs.push(x.clone());
    }
    let mut g = goal.clone();
    if goal_in || g.ingredients.iter().any(|i| i == food) {
        add(&mut g);
    }
    (rest, g)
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
    fn an_egg_binds_only_beside_cheese_or_milk_and_only_raw() {
        let beaten = vec!["beaten".to_string()];
        assert!(binds("egg", &beaten, &["noodle", "egg", "cottage cheese"]));
        assert!(binds("egg", &[], &["rice", "milk", "egg"]));
        assert!(!binds("egg", &beaten, &["noodle", "egg", "soy sauce"]));
        assert!(!binds("egg", &["diced".to_string()], &["rice", "milk"]));
        assert!(!binds("milk", &[], &["rice", "milk", "cheese"]));
    }

    #[test]
    fn an_egg_boiled_in_the_broth_before_the_noodles_is_cooked_apart() {
        let boiled = unit(
            "cook",
            vec![obj("pot", &[], &["water", "egg"])],
            vec![obj("egg", &["boiled"], &[])],
        );
        let noodles = unit(
            "cook",
            vec![obj("pot", &[], &["water", "noodle"])],
            vec![obj("noodle", &["cooked"], &[])],
        );
        assert!(cooked_apart("egg", &[boiled.clone(), noodles.clone()]));
        assert!(!cooked_apart("egg", &[noodles, boiled.clone()]));
        assert!(!cooked_apart("egg", &[boiled]));
    }

    #[test]
    fn the_egg_joins_the_noodles_once_they_are_cooked() {
        let broth = obj("pot", &[], &["water", "cheese"]);
        let with_noodles = obj("pot", &[], &["water", "cheese", "noodle"]);
        let bowl = obj("bowl", &[], &["noodle"]);
        let dish = obj("raman", &[], &["water", "cheese", "noodle"]);
        let units = vec![
            unit("pour", vec![obj("cheese", &[], &[])], vec![broth.clone()]),
            unit(
                "pick-and-place",
                vec![broth, obj("noodle", &["uncooked"], &[])],
                vec![with_noodles.clone()],
            ),
            unit(
                "cook",
                vec![with_noodles.clone()],
                vec![with_noodles.clone(), obj("noodle", &["cooked"], &[])],
            ),
            unit(
                "pour",
                vec![with_noodles.clone(), obj("noodle", &["cooked"], &[])],
                vec![bowl.clone()],
            ),
            unit(
                "scoop and pour",
                vec![with_noodles, bowl],
                vec![dish.clone()],
            ),
        ];
        let any = |_: &str| true;
        assert_eq!(
            with_cooked_starch(&units, &dish, 4, any),
            Some((3, "noodle".to_string()))
        );
        // Where the pour may not take it, the serving unit does.
        assert_eq!(
            with_cooked_starch(&units, &dish, 4, |m| m != "pour"),
            Some((4, "end".to_string()))
        );
        // No cooked starch before the dish is made: no such join.
        assert_eq!(with_cooked_starch(&units[..2], &dish, 1, any), None);
        // Joined at the bowl: the bowl and the dish hold the egg, the pot
        // the noodles were lifted from does not.
        let egg = obj("egg", &["beaten"], &[]);
        let (joined, goal) = join_following(&units, &dish, 3, "noodle", &egg);
        assert!(joined[3].inputs.contains(&egg));
        assert!(
            joined[3].outputs[0]
                .ingredients
                .contains(&"egg".to_string())
        );
        assert!(joined[4].inputs[1].ingredients.contains(&"egg".to_string()));
        assert!(!joined[4].inputs[0].ingredients.contains(&"egg".to_string()));
        assert!(
            joined[4].outputs[0]
                .ingredients
                .contains(&"egg".to_string())
        );
        assert!(goal.ingredients.contains(&"egg".to_string()));
    }
}
