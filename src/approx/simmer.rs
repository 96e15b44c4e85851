//! A dish served `partly cooked` from a pot on the stove: the foods that
//! joined it last (raw rice, diced potato, ground beef) never cook. A cook
//! simmers the pot before serving it. The FOON's own unit that takes a
//! partly cooked mixture in such a vessel to `cooked` (the tomato soup's
//! simmer) gives the motion and its tools (the lit stove); it is put in
//! just before the dish is served, on the dish as it stands there.

use crate::approx::adapt::{self, UnitSpec, write_out};
use crate::approx::heated;
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;

/// States of a food that still needs the heat.
const UNDONE: [&str; 3] = ["partly cooked", "uncooked", "raw"];

fn undone(o: &ObjectSpec) -> bool {
    o.states.iter().any(|s| UNDONE.contains(&s.trim()))
}

/// A unit of the FOON that finishes a mixture where it stands: a heating
/// motion, a mixture taken in undone in a vessel, the same mixture put out
/// in that vessel in a state the input lacked (`cooked`).
struct Finisher {
    unit: UnitSpec,
    /// The finished mixture's label (`tomato soup`).
    label: String,
    /// The vessel's label (`pot`) and what it stands in (`stove`).
    vessel: String,
    on: Option<String>,
    /// The state it gives (`cooked`).
    done: String,
}

fn finisher(u: UnitSpec) -> Option<Finisher> {
    if !heated::heats(&u.motion) {
        return None;
    }
    let (input, output) = u.inputs.iter().find_map(|i| {
        if i.ingredients.is_empty() || !undone(i) {
            return None;
        }
        u.outputs
            .iter()
            .find(|o| o.container == i.container && o.ingredients == i.ingredients && !undone(o))
            .map(|o| (i, o))
    })?;
    let vessel = input.container.clone()?;
    let done = output
        .states
        .iter()
        .find(|s| !input.states.contains(s))?
        .clone();
    let on = u
        .inputs
        .iter()
        .find(|o| o.label == vessel)
        .and_then(|o| o.container.clone());
    Some(Finisher {
        label: output.label.clone(),
        vessel,
        on,
        done,
        unit: u.clone(),
    })
}

/// The FOON's finishing units.
fn finishers(p: &Problem) -> Vec<Finisher> {
    let f = &p.foon;
    let ids: Vec<_> = f
        .unit_ids()
        .filter(|&u| heated::heats(&f.motion_written(u)))
        .collect();
    write_out(p, &ids)
        .into_iter()
        .filter_map(finisher)
        .collect()
}

/// `units` with the dish finished before it is served: when `goal` is
/// served undone and the unit that serves it takes the dish from a vessel
/// standing where one of the FOON's finishing units heats it (a pot on the
/// stove), that unit's motion and tools are put in before the serve, and
/// the dish is `cooked` (the finisher's state) from there on. Of several
/// finishers, the one whose dish is most `like` the goal. `None` when the
/// rule does not apply.
pub fn finish_before_serving(
    p: &Problem,
    units: &[UnitSpec],
    goal: &ObjectSpec,
    like: impl Fn(&str, &str) -> f32,
) -> Option<(Vec<UnitSpec>, ObjectSpec)> {
    if !undone(goal) {
        return None;
    }
    let serve = units
        .iter()
        .rposition(|u| u.outputs.iter().any(|o| adapt::same(o, goal)))?;
    let dish = units[serve]
        .inputs
        .iter()
        .find(|o| o.label == goal.label && undone(o) && o.container.is_some())?
        .clone();
    let vessel_label = dish.container.clone()?;
    let vessel = units[serve]
        .inputs
        .iter()
        .find(|o| o.label == vessel_label)?
        .clone();
    let best = finishers(p)
        .into_iter()
        .filter(|f| f.vessel == vessel_label && f.on == vessel.container)
        .max_by(|a, b| like(&a.label, &goal.label).total_cmp(&like(&b.label, &goal.label)))?;
    let finish = |o: &ObjectSpec| -> ObjectSpec {
        let mut o = o.clone();
        o.states.retain(|s| !UNDONE.contains(&s.trim()));
        if !o.states.contains(&best.done) {
            o.states.push(best.done.clone());
        }
        o
    };
    let done_dish = finish(&dish);
    let mut inputs: Vec<ObjectSpec> = best
        .unit
        .inputs
        .iter()
        .filter(|o| o.label != best.vessel && o.ingredients.is_empty() && o.label != best.label)
        .filter(|o| !undone(o))
        .cloned()
        .collect();
    inputs.push(vessel.clone());
    inputs.push(dish.clone());
    let simmer = UnitSpec {
        motion: best.unit.motion.clone(),
        inputs,
        outputs: vec![vessel, done_dish],
    };
    let mut out = units[..serve].to_vec();
    out.push(simmer);
    for u in &units[serve..] {
        let mut u = u.clone();
        for o in u.inputs.iter_mut().chain(u.outputs.iter_mut()) {
            if o.label == goal.label && undone(o) {
                *o = finish(o);
            }
        }
        out.push(u);
    }
    Some((out, finish(goal)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn obj(label: &str, states: &[&str], ings: &[&str], c: Option<&str>) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ings.iter().map(|s| s.to_string()).collect(),
            container: c.map(str::to_string),
        }
    }

    #[test]
    fn a_unit_that_takes_a_partly_cooked_mixture_to_cooked_finishes_it() {
        let soup = |label: &str, state: &str| {
            obj(
                label,
                &["thick liquid", state],
                &["tomato", "salt"],
                Some("pot"),
            )
        };
        let pot = obj("pot", &["hot"], &["tomato", "salt"], Some("stove"));
        let stove = obj("stove", &["on"], &[], Some("pot"));
        let f = finisher(UnitSpec {
            motion: "simmer".into(),
            inputs: vec![stove.clone(), pot.clone(), soup("soup", "partly cooked")],
            outputs: vec![pot.clone(), soup("tomato soup", "cooked")],
        })
        .expect("a finisher");
        assert_eq!(
            (f.vessel.as_str(), f.on.as_deref(), f.done.as_str()),
            ("pot", Some("stove"), "cooked")
        );
        // A stir that leaves it as undone as it was is none.
        assert!(
            finisher(UnitSpec {
                motion: "stir".into(),
                inputs: vec![pot.clone(), soup("soup", "partly cooked")],
                outputs: vec![pot, soup("soup", "partly cooked")],
            })
            .is_none()
        );
    }
}
