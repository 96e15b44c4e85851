//! Feedback a language model can act on: for each fault of a checked tree,
//! one thing to do, typed (the words are `emit::feedback`'s), with the FOON
//! unit that does it that way when there is one.

use crate::check::spelling::phrase_key;
use crate::check::transitions::{Implausible, TransitionModel};
use crate::check::tree::{Detail, Fault, TreeCheck};
use crate::format::unit_list::ListedUnit;
use crate::model::graph::{Foon, UnitId};
use crate::model::object::ObjId;
use crate::model::object::ObjectSpec;
use rustc_hash::FxHashMap;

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
    let mut look = Lookup::new(foon);
    c.faults
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let (action, example) = advice(units, f, &mut look, model);
            Advice {
                fault: i,
                action,
                example,
            }
        })
        .collect()
}

type Found = Option<(ObjectSpec, String)>;

/// The FOON's inputs by the key of their label, built at the first fault
/// that needs it, and the answers already given: a unit of thousands of
/// ingredients has a fault each, and a scan of the whole FOON per fault
/// made the advice the slowest part of a check (issue 27).
struct Lookup<'a> {
    foon: &'a Foon,
    inputs: Option<FxHashMap<String, Vec<(UnitId, ObjId)>>>,
    found: FxHashMap<(String, String, Option<String>), Found>,
    making: FxHashMap<(String, String), Option<String>>,
}

impl<'a> Lookup<'a> {
    fn new(foon: &'a Foon) -> Self {
        Lookup {
            foon,
            inputs: None,
            found: FxHashMap::default(),
            making: FxHashMap::default(),
        }
    }

    fn input(&mut self, motion: &str, ingredient: &str, into: Option<&str>) -> Found {
        let key = (
            motion.to_string(),
            phrase_key(ingredient),
            into.map(phrase_key),
        );
        if let Some(f) = self.found.get(&key) {
            return f.clone();
        }
        let foon = self.foon;
        let inputs = self.inputs.get_or_insert_with(|| {
            let mut m: FxHashMap<String, Vec<(UnitId, ObjId)>> = FxHashMap::default();
            for u in foon.unit_ids() {
                for &i in foon.inputs(u) {
                    let l = phrase_key(foon.names.resolve(foon.object(i).label()));
                    m.entry(l).or_default().push((u, i));
                }
            }
            m
        });
        let f = foon_input(
            foon,
            inputs.get(&key.1).map_or(&[][..], |v| v),
            motion,
            &key.1,
            key.2.as_deref(),
        );
        self.found.insert(key, f.clone());
        f
    }

    fn making(&mut self, motion: &str, state: &str) -> Option<String> {
        let key = (motion.to_string(), phrase_key(state));
        if let Some(f) = self.making.get(&key) {
            return f.clone();
        }
        let f = foon_motion_making(self.foon, motion, &key.1);
        self.making.insert(key, f.clone());
        f
    }
}

fn advice(
    units: &[ListedUnit],
    f: &Fault,
    look: &mut Lookup,
    model: &TransitionModel,
) -> (Action, Option<String>) {
    let u = &units[f.unit];
    let motion = crate::util::intern::normalize(&u.motion_node).into_owned();
    match &f.detail {
        Detail::Appears { ingredient, output } => {
            let into = u.output_nodes.get(*output).map(|o| o.label.as_str());
            match look.input(&motion, ingredient, into) {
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
                to: crate::check::spelling::tidied(o),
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
                Some(m) => (Action::UseMotion(m.clone()), look.making(m, state)),
                None => (Action::AsTheFaultSays, None),
            }
        }
        Detail::Change(Implausible::NoTool { tool, .. }) => {
            let at = look.input(&motion, tool, None).map(|(_, at)| at);
            let plain = ObjectSpec {
                label: tool.clone(),
                ..Default::default()
            };
            (Action::AddInput(plain), at)
        }
        _ => (Action::AsTheFaultSays, None),
    }
}

/// An input of a FOON unit that is the ingredient (key `want`; `of_it`
/// the FOON's inputs of that key, in order): of a unit of this motion
/// putting it into an object of label key `into` first, then of this
/// motion, then of any; with the unit's `file:line`.
fn foon_input(
    foon: &Foon,
    of_it: &[(UnitId, ObjId)],
    motion: &str,
    want: &str,
    into: Option<&str>,
) -> Found {
    let mut best: Option<(u8, ObjId, UnitId)> = None;
    for &(u, i) in of_it {
        let same_motion = foon.motion_name(u) == motion;
        let fills = into.is_some_and(|c| {
            foon.outputs(u).iter().any(|&x| {
                let x = foon.object(x);
                phrase_key(foon.names.resolve(x.label())) == c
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
        if best.is_none_or(|(r, _, _)| rank < r) {
            best = Some((rank, i, u));
            if rank == 0 {
                break;
            }
        }
    }
    best.map(|(_, i, u)| (foon.object(i).to_spec(&foon.names), foon.locate(u)))
}

/// A FOON unit of `motion` that gives something a state of key `want`.
fn foon_motion_making(foon: &Foon, motion: &str, want: &str) -> Option<String> {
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
