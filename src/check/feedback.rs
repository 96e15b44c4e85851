//! Feedback a language model can act on: for each fault of a checked tree,
//! one thing to do, typed (the words are `emit::feedback`'s), with the FOON
//! unit that does it that way when there is one.

use crate::check::spelling::phrase_key;
use crate::check::transitions::{Implausible, TransitionModel};
use crate::check::tree::{Detail, Fault, TreeCheck};
use crate::format::unit_list::ListedUnit;
use crate::model::graph::Foon;
use crate::model::object::ObjectSpec;

/// What to do about one fault.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Add this object among the unit's inputs.
    AddInput(ObjectSpec),
    /// Add the ingredient to the output at this place.
    KeepIn {
        /// The ingredient.
        ingredient: String,
        /// The output's place among the unit's outputs.
        output: usize,
    },
    /// Add this object among the unit's outputs.
    AddOutput(ObjectSpec),
    /// Move that unit (index) before this one.
    MoveBefore(usize),
    /// Write the input at this place as the object.
    WriteInput {
        /// Its place among the inputs.
        input: usize,
        /// As written elsewhere.
        object: ObjectSpec,
    },
    /// Write the object (as it is written in this unit) as the other.
    Rewrite {
        /// As written.
        from: ObjectSpec,
        /// As it should be.
        to: ObjectSpec,
    },
    /// Keep only the form's keys in each object of the unit.
    OnlyFormKeys,
    /// Remove the unit.
    RemoveUnit,
    /// Write the unit's motion as this one.
    UseMotion(String),
    /// Nothing this module can say more precisely than the fault.
    AsTheFaultSays,
}

/// The advice for one fault.
#[derive(Clone, Debug, PartialEq)]
pub struct Advice {
    /// The fault's place in [`TreeCheck::faults`].
    pub fault: usize,
    /// What to do.
    pub action: Action,
    /// A FOON unit that does it so (`file:line`), when one was found.
    pub example: Option<String>,
}

/// The advice for every fault of `c`, a check of `units`, with examples
/// from `foon`.
pub fn advise(
    units: &[ListedUnit],
    c: &TreeCheck,
    foon: &Foon,
    model: &TransitionModel,
) -> Vec<Advice> {
    c.faults
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let (action, example) = advice(units, f, foon, model);
            Advice {
                fault: i,
                action,
                example,
            }
        })
        .collect()
}

fn advice(
    units: &[ListedUnit],
    f: &Fault,
    foon: &Foon,
    model: &TransitionModel,
) -> (Action, Option<String>) {
    let u = &units[f.unit];
    let motion = crate::util::intern::normalize(&u.motion_node).into_owned();
    match &f.detail {
        Detail::Appears { ingredient, output } => {
            let into = u.output_nodes.get(*output).map(|o| o.label.as_str());
            match foon_input(foon, &motion, ingredient, into) {
                Some((spec, at)) => (Action::AddInput(spec), Some(at)),
                None => (
                    Action::AddInput(ObjectSpec {
                        label: ingredient.clone(),
                        ..Default::default()
                    }),
                    None,
                ),
            }
        }
        Detail::Vanishes { ingredient, input } => {
            let Some(c) = u.input_nodes.get(*input) else {
                return (Action::AsTheFaultSays, None);
            };
            let key = phrase_key(&c.label);
            match u
                .output_nodes
                .iter()
                .position(|o| phrase_key(&o.label) == key)
            {
                Some(output) => (
                    Action::KeepIn {
                        ingredient: ingredient.clone(),
                        output,
                    },
                    None,
                ),
                None => {
                    let mut out = c.clone();
                    out.states.retain(|s| phrase_key(s) != "empty");
                    (Action::AddOutput(out), None)
                }
            }
        }
        Detail::Later { maker, .. } if *maker > f.unit => (Action::MoveBefore(*maker), None),
        Detail::Spelling { input, output, .. } => (
            Action::WriteInput {
                input: *input,
                object: output.clone(),
            },
            None,
        ),
        Detail::Malformed(o) => (
            Action::Rewrite {
                from: o.clone(),
                to: well_formed(o),
            },
            None,
        ),
        Detail::Shape if f.message.contains("has a key") => (Action::OnlyFormKeys, None),
        Detail::Unneeded | Detail::Repeat(_) => (Action::RemoveUnit, None),
        Detail::Change(Implausible::State { state, .. }) => {
            let label = f
                .object
                .as_ref()
                .map_or(String::new(), |o| phrase_key(&o.label));
            match model.motions_giving(&label, state).first() {
                Some(m) => (
                    Action::UseMotion(m.clone()),
                    foon_motion_making(foon, m, state),
                ),
                None => (Action::AsTheFaultSays, None),
            }
        }
        _ => (Action::AsTheFaultSays, None),
    }
}

/// The object without repeated words, without itself among its
/// ingredients, and not in itself.
fn well_formed(o: &ObjectSpec) -> ObjectSpec {
    let key = phrase_key(&o.label);
    let dedup = |v: &[String]| {
        let mut seen = Vec::new();
        let mut out = Vec::new();
        for s in v {
            let k = phrase_key(s);
            if k != key && !seen.contains(&k) {
                seen.push(k);
                out.push(s.clone());
            }
        }
        out
    };
    ObjectSpec {
        label: o.label.clone(),
        states: {
            // A state may be the label's own word (`water` of water): only
            // repeats go.
            let mut seen = Vec::new();
            o.states
                .iter()
                .filter(|s| {
                    let k = phrase_key(s);
                    let new = !seen.contains(&k);
                    seen.push(k);
                    new
                })
                .cloned()
                .collect()
        },
        ingredients: dedup(&o.ingredients),
        container: o.container.clone().filter(|c| phrase_key(c) != key),
    }
}

/// An input of a FOON unit that is the ingredient: of a unit of this motion
/// putting it into an object of label `into` first, then of this motion,
/// then of any; with the unit's `file:line`.
fn foon_input(
    foon: &Foon,
    motion: &str,
    ingredient: &str,
    into: Option<&str>,
) -> Option<(ObjectSpec, String)> {
    let want = phrase_key(ingredient);
    let into = into.map(phrase_key);
    let mut best: Option<(u8, ObjectSpec, String)> = None;
    for u in foon.unit_ids() {
        let same_motion = foon.motion_name(u) == motion;
        for &i in foon.inputs(u) {
            let o = foon.object(i);
            if phrase_key(foon.names.resolve(o.label())) != want {
                continue;
            }
            let fills = into.as_ref().is_some_and(|c| {
                foon.outputs(u).iter().any(|&x| {
                    let x = foon.object(x);
                    phrase_key(foon.names.resolve(x.label())) == *c
                        && x.ingredients()
                            .iter()
                            .any(|&g| phrase_key(foon.names.resolve(g)) == want)
                })
            });
            let rank = match (same_motion, fills) {
                (true, true) => 0,
                (true, false) => 1,
                (false, true) => 2,
                (false, false) => 3,
            };
            if best.as_ref().is_none_or(|(r, _, _)| rank < *r) {
                best = Some((rank, o.to_spec(&foon.names), foon.locate(u)));
                if rank == 0 {
                    break;
                }
            }
        }
        if best.as_ref().is_some_and(|(r, _, _)| *r == 0) {
            break;
        }
    }
    best.map(|(_, s, at)| (s, at))
}

/// A FOON unit of `motion` that gives something `state`.
fn foon_motion_making(foon: &Foon, motion: &str, state: &str) -> Option<String> {
    let want = phrase_key(state);
    foon.unit_ids()
        .filter(|&u| foon.motion_name(u) == motion)
        .find(|&u| {
            foon.outputs(u).iter().any(|&o| {
                foon.object(o)
                    .states()
                    .iter()
                    .any(|&s| phrase_key(foon.names.resolve(s)) == want)
            })
        })
        .map(|u| foon.locate(u))
}
