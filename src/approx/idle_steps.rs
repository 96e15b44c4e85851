//! Steps that do nothing a cook would do, left by the foods the request
//! dropped or by the FOON's own writing: a pour that gives back only what
//! it took (and the empty bowl of a dropped food), and the
//! uncovering of a pot whose lid no unit put on. They go; the objects they
//! gave are, after them, the ones they took.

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

/// An output vessel `empty` that no input is (the bowl of a dropped food).
fn left_empty(u: &UnitSpec, o: &ObjectSpec) -> bool {
    o.ingredients.is_empty()
        && o.container.is_none()
        && o.states.iter().any(|s| s == "empty")
        && !u.inputs.iter().any(|i| i.label == o.label)
}

fn is_lid(label: &str) -> bool {
    label.ends_with(" lid") || label == "lid"
}

/// An uncover whose lid no earlier unit gives: the lid was never put on.
fn uncovers_nothing(earlier: &[UnitSpec], u: &UnitSpec) -> bool {
    let lids: Vec<&str> = u
        .inputs
        .iter()
        .filter(|i| is_lid(&i.label))
        .map(|i| i.label.as_str())
        .collect();
    u.motion.trim_end_matches('*') == "uncover"
        && !lids.is_empty()
        && !earlier
            .iter()
            .any(|e| e.outputs.iter().any(|o| lids.contains(&o.label.as_str())))
        && u.outputs
            .iter()
            .all(|o| u.inputs.iter().any(|i| i.label == o.label))
}

/// The units without their idle steps; `None` when there is none.
pub fn without_idle_steps(
    units: &[UnitSpec],
    food: impl Fn(&ObjectSpec) -> bool,
) -> Option<Vec<UnitSpec>> {
    let mut out: Vec<UnitSpec> = units.to_vec();
    let mut changed = false;
    // A pour left giving back only what it took, and maybe the empty bowl
    // of a dropped food, changes nothing: it goes (the kitchen's bowls
    // serve whoever took that one; the check says whether they do).
    let mut k = 0;
    while k < out.len() {
        let u = &out[k];
        let kept = |o: &ObjectSpec| u.inputs.iter().any(|i| same(i, o));
        let idle = transfer(&u.motion)
            && u.outputs.iter().any(kept)
            && u.inputs
                .iter()
                .all(|i| !food(i) || u.outputs.iter().any(|o| same(o, i)))
            && u.outputs.iter().all(|o| kept(o) || left_empty(u, o));
        if idle {
            out.remove(k);
            changed = true;
        } else {
            k += 1;
        }
    }
    // An uncover of a lid never put on: what it gave is what it took.
    let mut k = 0;
    while k < out.len() {
        if !uncovers_nothing(&out[..k], &out[k]) {
            k += 1;
            continue;
        }
        let u = out.remove(k);
        let map: Vec<(ObjectSpec, ObjectSpec)> = u
            .outputs
            .iter()
            .filter_map(|o| {
                let i = u.inputs.iter().find(|i| i.label == o.label)?;
                Some((o.clone(), i.clone()))
            })
            .collect();
        for v in out.iter_mut().skip(k) {
            for i in v.inputs.iter_mut() {
                if let Some((_, to)) = map.iter().find(|(from, _)| same(from, i)) {
                    *i = to.clone();
                }
            }
        }
        changed = true;
    }
    changed.then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::approx::adapt::object as obj;

    fn food(o: &ObjectSpec) -> bool {
        !o.ingredients.is_empty() || o.label == "soup"
    }

    #[test]
    fn a_pour_of_nothing_and_an_uncover_of_no_lid_go() {
        let jar = obj("blender jar", &[], &["tomato"], Some("blender"));
        let nothing = UnitSpec {
            motion: "pour".into(),
            inputs: vec![jar.clone()],
            outputs: vec![jar.clone(), obj("bowl", &["empty"], &[], None)],
        };
        let hot = obj("pot", &["hot"], &["soup"], Some("stove"));
        let cool = obj("pot", &[], &["soup"], Some("stove"));
        let uncover = UnitSpec {
            motion: "uncover".into(),
            inputs: vec![hot.clone(), obj("pot lid", &[], &[], Some("pot"))],
            outputs: vec![cool.clone(), obj("pot lid", &[], &[], None)],
        };
        let serve = UnitSpec {
            motion: "scoop and pour".into(),
            inputs: vec![cool.clone(), obj("ladle", &[], &[], None)],
            outputs: vec![obj("bowl", &[], &["soup"], None)],
        };
        let out = without_idle_steps(&[nothing, uncover, serve.clone()], food).unwrap();
        assert_eq!(out.len(), 1);
        assert!(
            same(&out[0].inputs[0], &hot),
            "the ladle takes the pot as it was"
        );
        // A pour that moves a food stays, and so does an uncover of a lid
        // a unit put on.
        let cover = UnitSpec {
            motion: "cover".into(),
            inputs: vec![hot.clone(), obj("pot lid", &[], &[], None)],
            outputs: vec![hot.clone(), obj("pot lid", &[], &[], Some("pot"))],
        };
        let uncover = UnitSpec {
            motion: "uncover".into(),
            inputs: vec![hot.clone(), obj("pot lid", &[], &[], Some("pot"))],
            outputs: vec![cool.clone(), obj("pot lid", &[], &[], None)],
        };
        assert!(without_idle_steps(&[cover, uncover, serve], food).is_none());
    }
}
