//! A sauce alone in a pan's fat goes on the eggs, not under them: poured
//! onto a layer of sauce the beaten egg runs into it and cannot set
//! (session 16's judges, case 74: the spaghetti sauce joined beside an
//! onion that was later dropped, leaving it poured into the buttered pan
//! before the eggs). Where the pour of a sauce is the only thing put into
//! a pan that holds nothing but fat, and the next unit to take that pan
//! pours the eggs in, the sauce's pour moves after the eggs' pour, as a
//! filling or topping. A sauce that joins the pan's other fillings (fried
//! with them) or is beaten into the eggs is left alone.

use crate::approx::adapt::{self, UnitSpec};
use crate::model::object::ObjectSpec;

/// Whether a food is only a pan's fat.
fn fat(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    matches!(
        l.as_str(),
        "butter" | "margarine" | "shortening" | "lard" | "ghee" | "cooking spray"
    ) || l == "oil"
        || l.ends_with(" oil")
}

/// Whether a food is a sauce by its name.
fn sauce(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    l == "sauce" || l.ends_with(" sauce")
}

/// Whether a food is egg (beaten or whole) by its name.
fn egg(label: &str) -> bool {
    let l = label.trim().to_lowercase();
    matches!(l.as_str(), "egg" | "eggs") || l.ends_with(" egg") || l.ends_with(" eggs")
}

/// The units with each such sauce's pour moved after the eggs' pour;
/// `None` when no sauce lies alone in the fat under the eggs.
pub fn sauce_on_the_eggs(units: &[UnitSpec]) -> Option<Vec<UnitSpec>> {
    let mut out = units.to_vec();
    let mut moved = false;
    let mut at = 0;
    while at < out.len() {
        if let Some(next) = move_one(&mut out, at) {
            moved = true;
            at = next;
        } else {
            at += 1;
        }
    }
    moved.then_some(out)
}

/// Moves unit `at` after the eggs' pour when it is a sauce's pour into a
/// pan of fat; the index to go on from.
fn move_one(units: &mut Vec<UnitSpec>, at: usize) -> Option<usize> {
    let u = &units[at];
    // Two inputs: the pan holding only fat, and the sauce.
    let [a, b] = &u.inputs[..] else { return None };
    let (pan, s) = if sauce(&b.label) { (a, b) } else { (b, a) };
    let (pan, s) = (pan.clone(), s.clone());
    if !sauce(&s.label)
        || !s.ingredients.is_empty()
        || pan.ingredients.is_empty()
        || !pan.ingredients.iter().all(|i| fat(i))
    {
        return None;
    }
    let with_sauce = u
        .outputs
        .iter()
        .find(|o| o.label == pan.label && o.ingredients.contains(&s.label))?
        .clone();
    let mut gained: Vec<&String> = with_sauce
        .ingredients
        .iter()
        .filter(|i| !pan.ingredients.contains(i))
        .collect();
    gained.dedup();
    if gained != [&s.label] {
        return None;
    }
    // The next unit to take the pan pours the eggs into it.
    let eggs = (at + 1..units.len())
        .find(|&k| units[k].inputs.iter().any(|o| adapt::same(o, &with_sauce)))?;
    let e = &units[eggs];
    let egg_in =
        e.inputs.iter().any(|o| egg(&o.label)) && !with_sauce.ingredients.iter().any(|i| egg(i));
    let after = e.outputs.iter().find(|o| o.label == pan.label)?.clone();
    if !egg_in || !after.ingredients.iter().any(|i| egg(i)) {
        return None;
    }
    let sauce_unit = units.remove(at);
    let eggs = eggs - 1;
    let without = |o: &ObjectSpec| {
        let mut o = o.clone();
        o.ingredients.retain(|i| *i != s.label);
        o
    };
    let e = &mut units[eggs];
    for o in e.inputs.iter_mut().filter(|o| adapt::same(o, &with_sauce)) {
        *o = pan.clone();
    }
    for o in e.outputs.iter_mut().filter(|o| adapt::same(o, &after)) {
        *o = without(&after);
    }
    // The sauce's pour, now onto the eggs: the pan as the eggs left it,
    // given holding the sauce too, with what else the pour gave.
    let mut poured = sauce_unit.clone();
    poured.inputs = vec![without(&after), s.clone()];
    poured.outputs = std::iter::once(after.clone())
        .chain(
            sauce_unit
                .outputs
                .iter()
                .filter(|o| !adapt::same(o, &with_sauce))
                .cloned(),
        )
        .collect();
    units.insert(eggs + 1, poured);
    Some(eggs + 2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::adapt::{made_of as obj, unit};

    #[test]
    fn the_sauce_goes_on_the_eggs_poured_into_the_buttered_pan() {
        let units = vec![
            unit(
                "scrape and pour",
                vec![obj("pan", &["butter"]), obj("tomato sauce", &[])],
                vec![obj("pan", &["butter", "tomato sauce"])],
            ),
            unit(
                "beat",
                vec![obj("bowl", &["egg white", "egg yolk"])],
                vec![obj("bowl", &["egg"]), obj("egg", &[])],
            ),
            unit(
                "pour",
                vec![obj("pan", &["butter", "tomato sauce"]), obj("egg", &[])],
                vec![obj("pan", &["butter", "egg", "tomato sauce"])],
            ),
            unit(
                "sprinkle",
                vec![
                    obj("pan", &["butter", "egg", "tomato sauce"]),
                    obj("basil", &[]),
                ],
                vec![obj("pan", &["butter", "egg", "tomato sauce", "basil"])],
            ),
        ];
        let got = sauce_on_the_eggs(&units).unwrap();
        let motions: Vec<&str> = got.iter().map(|u| u.motion.as_str()).collect();
        assert_eq!(motions, ["beat", "pour", "scrape and pour", "sprinkle"]);
        assert_eq!(got[1].inputs[0], obj("pan", &["butter"]));
        assert_eq!(got[1].outputs[0], obj("pan", &["butter", "egg"]));
        assert_eq!(got[2].inputs[0], obj("pan", &["butter", "egg"]));
        assert_eq!(got[2].outputs, units[2].outputs);
        assert!(sauce_on_the_eggs(&got).is_none());
        // A sauce fried with the pan's onion is left where it is.
        let mut onion = units.clone();
        onion[0].inputs[0] = obj("pan", &["butter", "onion"]);
        onion[0].outputs[0] = obj("pan", &["butter", "onion", "tomato sauce"]);
        assert!(sauce_on_the_eggs(&onion).is_none());
        assert!(fat("olive oil") && fat("butter") && !fat("boiled water"));
        assert!(egg("egg") && !egg("eggplant"));
    }
}
