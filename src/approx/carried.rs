//! A transfer gives only what it carries. A pour or scoop that puts out, in
//! the vessel it fills, a food none of its inputs is (the tomato soup's
//! scoop of the donor's paste, written `tomato (paste)`, once the paste is
//! dropped and the spoon carries the recipe's peppers instead) makes that
//! food from nothing: the food goes from its outputs and from the units
//! that took it after.

use crate::approx::adapt::{UnitSpec, same};
use crate::model::object::ObjectSpec;

/// Motions that move food from one vessel into another.
fn transfer(motion: &str) -> bool {
    matches!(
        motion.trim_end_matches('*'),
        "pour"
            | "scoop and pour"
            | "scoop"
            | "scrape"
            | "pour and scrape"
            | "scrape and pour"
            | "sprinkle"
    )
}

/// Whether two labels name one food or a part of the other (`egg` and
/// `egg white and yolk`, `lime juice` and `lime`).
fn related(a: &str, b: &str) -> bool {
    let words = |s: &str| s.split_whitespace().map(str::to_string).collect::<Vec<_>>();
    let (wa, wb) = (words(a), words(b));
    wa.iter().any(|w| wb.contains(w))
}

/// Whether output `o` of transfer `u` is a food made from nothing: in a
/// vessel, no input of that food or a part of it, and no other vessel
/// among the inputs holding it (a broth ladled from its pot is carried).
fn from_nothing(u: &UnitSpec, o: &ObjectSpec, food: &impl Fn(&ObjectSpec) -> bool) -> bool {
    let Some(into) = o.container.as_deref() else {
        return false;
    };
    food(o)
        && o.ingredients.is_empty()
        && !u.inputs.iter().any(|i| related(&i.label, &o.label))
        && !u
            .inputs
            .iter()
            .any(|i| i.label != into && i.ingredients.contains(&o.label))
}

/// The units with every food a transfer makes from nothing taken out;
/// `None` when there is none.
pub fn only_what_is_carried(
    units: &[UnitSpec],
    food: impl Fn(&ObjectSpec) -> bool,
) -> Option<Vec<UnitSpec>> {
    let mut out = units.to_vec();
    let mut changed = false;
    for k in 0..out.len() {
        if !transfer(&out[k].motion) {
            continue;
        }
        let made: Vec<ObjectSpec> = out[k]
            .outputs
            .iter()
            .filter(|o| from_nothing(&out[k], o, &food))
            .cloned()
            .collect();
        for m in &made {
            out[k].outputs.retain(|o| !same(o, m));
            // Later takers lose it, up to a unit that makes it again.
            for u in out.iter_mut().skip(k + 1) {
                u.inputs.retain(|i| !same(i, m));
                if u.outputs.iter().any(|o| same(o, m)) {
                    break;
                }
            }
            changed = true;
        }
    }
    changed.then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::approx::adapt::object as obj;

    fn food(o: &ObjectSpec) -> bool {
        !["blender jar", "bowl", "spoon", "pot", "ladle", "blender"].contains(&o.label.as_str())
    }

    #[test]
    fn a_scoop_of_peppers_makes_no_paste_and_a_ladle_carries_the_broth() {
        let paste = obj("tomato", &["paste"], &[], Some("blender jar"));
        let scoop = UnitSpec {
            motion: "scoop and pour".into(),
            inputs: vec![
                obj("blender jar", &[], &["tomato"], Some("blender")),
                obj("spoon", &[], &[], None),
                obj("sweet pepper", &["diced"], &[], Some("cutting board")),
            ],
            outputs: vec![
                obj(
                    "blender jar",
                    &[],
                    &["tomato", "sweet pepper"],
                    Some("blender"),
                ),
                paste.clone(),
                obj("bowl", &["empty"], &[], None),
            ],
        };
        let blend = UnitSpec {
            motion: "blend".into(),
            inputs: vec![
                obj(
                    "blender jar",
                    &[],
                    &["tomato", "sweet pepper"],
                    Some("blender"),
                ),
                paste.clone(),
            ],
            outputs: vec![obj(
                "mixture",
                &["blended"],
                &["tomato"],
                Some("blender jar"),
            )],
        };
        let out = only_what_is_carried(&[scoop, blend], food).unwrap();
        assert_eq!(out[0].outputs.len(), 2, "the jar and the paste's bowl");
        assert!(!out[0].outputs.iter().any(|o| same(o, &paste)));
        assert!(!out[1].inputs.iter().any(|i| same(i, &paste)));
        // The FOON's own ladle of broth from the pot into a bowl stays.
        let ladle = UnitSpec {
            motion: "scoop and pour".into(),
            inputs: vec![
                obj("pot", &[], &["soup broth"], None),
                obj("ladle", &[], &[], None),
                obj("bowl", &["empty"], &[], None),
            ],
            outputs: vec![obj("soup broth", &[], &[], Some("bowl"))],
        };
        assert!(only_what_is_carried(&[ladle], food).is_none());
        // The crack's egg poured into a bowl is its white and yolk.
        let egg = UnitSpec {
            motion: "pour".into(),
            inputs: vec![
                obj("bowl", &["empty"], &[], None),
                obj("egg", &["cracked"], &[], Some("bowl")),
            ],
            outputs: vec![obj("egg white and yolk", &[], &[], Some("bowl"))],
        };
        assert!(only_what_is_carried(&[egg], food).is_none());
    }
}
