//! A tree as objects written out (labels, states, ingredients, container),
//! so that it can be rewritten: labels substituted everywhere they occur,
//! ingredients dropped, sub-trees spliced in. A rewritten tree becomes a
//! small FOON of its own and is checked by [`crate::model::tree`]'s
//! simulation, from a kitchen rewritten the same way.

use crate::model::graph::{FoonBuilder, Origin, Slot, UnitId};
use crate::model::level::Level;
use crate::model::lists::{SuccessRates, Utensils};
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;
use crate::model::tree::{TaskTree, Verdict};
use rustc_hash::{FxHashMap, FxHashSet};

/// A unit written out.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnitSpec {
    /// The motion as written (`pour`, `pour*`).
    pub motion: String,
    /// Its inputs.
    pub inputs: Vec<ObjectSpec>,
    /// Its outputs.
    pub outputs: Vec<ObjectSpec>,
}

/// A unit from its motion and objects, for the rules' unit tests.
#[cfg(test)]
pub(crate) fn unit(motion: &str, inputs: Vec<ObjectSpec>, outputs: Vec<ObjectSpec>) -> UnitSpec {
    UnitSpec {
        motion: motion.into(),
        inputs,
        outputs,
    }
}

/// An object from its label, states, ingredients and container, for the
/// rules' unit tests.
#[cfg(test)]
pub(crate) fn object(
    label: &str,
    states: &[&str],
    ingredients: &[&str],
    container: Option<&str>,
) -> ObjectSpec {
    ObjectSpec {
        label: label.into(),
        states: states.iter().map(|s| s.to_string()).collect(),
        ingredients: ingredients.iter().map(|s| s.to_string()).collect(),
        container: container.map(str::to_string),
    }
}

/// An object of no state and no container made of `ingredients`, for the
/// rules' unit tests.
#[cfg(test)]
pub(crate) fn made_of(label: &str, ingredients: &[&str]) -> ObjectSpec {
    object(label, &[], ingredients, None)
}

/// The units of a tree of `p`, written out in `order`.
pub fn write_out(p: &Problem, order: &[UnitId]) -> Vec<UnitSpec> {
    let f = &p.foon;
    let spec = |o: &crate::model::object::ObjId| f.object(*o).to_spec(&f.names);
    order
        .iter()
        .map(|&u| UnitSpec {
            motion: f.motion_written(u).into_owned(),
            inputs: f.inputs(u).iter().map(spec).collect(),
            outputs: f.outputs(u).iter().map(spec).collect(),
        })
        .collect()
}

/// Labels replaced (`from` → `to`) and labels dropped.
#[derive(Clone, Debug, Default)]
pub struct Rewrite {
    /// Each label to its replacement.
    pub replace: FxHashMap<String, String>,
    /// Labels removed: objects of that label leave the units, and the label
    /// leaves every ingredient list.
    pub drop: FxHashSet<String>,
}

impl Rewrite {
    /// The object rewritten; `None` when its label is dropped.
    pub fn object(&self, o: &ObjectSpec) -> Option<ObjectSpec> {
        if self.drop.contains(&o.label) {
            return None;
        }
        let r = |s: &String| self.label(s).unwrap_or_else(|| s.clone());
        let mut ingredients: Vec<String> = Vec::with_capacity(o.ingredients.len());
        for i in &o.ingredients {
            if !self.drop.contains(i) {
                let i = r(i);
                if !ingredients.contains(&i) {
                    ingredients.push(i);
                }
            }
        }
        Some(ObjectSpec {
            label: r(&o.label),
            states: o.states.clone(),
            ingredients,
            container: o.container.as_ref().map(r),
        })
    }

    /// A label's replacement: its own, or a part's of a replaced food (the
    /// `lemon juice` of a lemon replaced by a lime is `lime juice`).
    pub fn label(&self, s: &str) -> Option<String> {
        if let Some(to) = self.replace.get(s) {
            return Some(to.clone());
        }
        let (food, part) = s.rsplit_once(' ')?;
        let to = self.replace.get(food)?;
        PARTS.contains(&part).then(|| format!("{to} {part}"))
    }

    /// The units rewritten, without the units that no longer do anything
    /// (no output left, or every output one of its inputs).
    pub fn units(&self, units: &[UnitSpec]) -> Vec<UnitSpec> {
        units
            .iter()
            .filter_map(|u| {
                // A vessel that held only dropped foods is emptied: nothing
                // to take in (the glass of tea a dropped tea was poured from).
                let inputs: Vec<ObjectSpec> = u
                    .inputs
                    .iter()
                    .filter_map(|o| self.object(o).filter(|x| !is_bare(x) || is_bare(o)))
                    .collect();
                let outputs: Vec<ObjectSpec> =
                    u.outputs.iter().filter_map(|o| self.object(o)).collect();
                let does_something = outputs
                    .iter()
                    .any(|o| !is_bare(o) && !inputs.iter().any(|i| same(i, o)));
                does_something.then(|| UnitSpec {
                    motion: u.motion.clone(),
                    inputs: dedup(inputs),
                    outputs: dedup(outputs),
                })
            })
            .collect()
    }
}

/// The words after a food's name that name a part of it, not another food
/// (`lemon juice`, but `tomato paste` is a food of its own).
const PARTS: &[&str] = &[
    "juice", "zest", "pulp", "wedge", "wedges", "slice", "slices", "half", "halves", "leaves",
];

/// A unit that claims to make a plain food out of nothing like it: an
/// output with no ingredients whose label shares no word with any input's
/// label or ingredients (chopping parsley giving chive), where turning a
/// lemon into lemon zest or juice shares one.
pub fn from_elsewhere(u: &UnitSpec) -> bool {
    let words = |s: &str| s.split_whitespace().map(str::to_string).collect::<Vec<_>>();
    let mut seen: FxHashSet<String> = FxHashSet::default();
    for i in &u.inputs {
        seen.extend(words(&i.label));
        for x in &i.ingredients {
            seen.extend(words(x));
        }
    }
    let takes_food = u
        .inputs
        .iter()
        .any(|i| i.ingredients.is_empty() && i.container.is_some());
    takes_food
        && u.outputs.iter().any(|o| {
            o.ingredients.is_empty()
                && !is_bare(o)
                && !u.inputs.iter().any(|i| i.label == o.label)
                && o.container.is_some()
                && !words(&o.label).iter().any(|w| seen.contains(w))
        })
}

/// A unit that puts out food with no food among its inputs (a spoon alone
/// stirring out a bowl of coffee): `food` tells a food's object from a
/// utensil's.
pub fn from_nothing(u: &UnitSpec, food: impl Fn(&ObjectSpec) -> bool) -> bool {
    !u.inputs.iter().any(&food) && u.outputs.iter().any(&food)
}

/// Units whose food inputs were all dropped and that move no food any more
/// (pouring an empty bowl into the pan): each is taken out and the objects
/// it put out are, in the units after it, the ones it took in, so the pan
/// goes on as it was. `food` tells a food's object from a utensil's.
pub fn bypass_empty(units: Vec<UnitSpec>, food: impl Fn(&ObjectSpec) -> bool) -> Vec<UnitSpec> {
    let mut out: Vec<UnitSpec> = Vec::with_capacity(units.len());
    let mut map: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
    for mut u in units {
        for o in u.inputs.iter_mut() {
            if let Some((_, to)) = map.iter().rev().find(|(from, _)| same(from, o)) {
                *o = to.clone();
            }
        }
        let moves_food = u.inputs.iter().chain(&u.outputs).any(&food);
        let transfer = matches!(
            u.motion.trim_end_matches('*'),
            "pour"
                | "sprinkle"
                | "scoop and pour"
                | "scoop"
                | "scrape"
                | "pour and scrape"
                | "put inside"
                | "pick-and-place"
                | "add"
                | "drizzle"
        );
        if !moves_food && transfer {
            let mut all = true;
            for o in &u.outputs {
                match u.inputs.iter().find(|i| i.label == o.label) {
                    Some(i) => map.push((o.clone(), i.clone())),
                    None => all = false,
                }
            }
            if all {
                continue;
            }
        }
        out.push(u);
    }
    out
}

/// Units of a tool that acts on one food (a grind, a grate) left with no
/// such food: every food it takes in is a mixture (the pepper mill and its
/// pepper dropped, the grind over the served soup still marking it
/// cooked). Each is taken out, the objects it put out being, after it, the
/// ones it took in; the goal too, when the unit made it.
pub fn bypass_idle_tools(
    units: Vec<UnitSpec>,
    goal: &ObjectSpec,
    food: impl Fn(&ObjectSpec) -> bool,
) -> (Vec<UnitSpec>, ObjectSpec) {
    bypass(units, goal, |u| {
        let one_food_tool = matches!(u.motion.trim_end_matches('*'), "grind" | "grate");
        let foods: Vec<&ObjectSpec> = u.inputs.iter().filter(|o| food(o)).collect();
        one_food_tool && !foods.is_empty() && foods.iter().all(|o| !o.ingredients.is_empty())
    })
}

/// The units without each one `idle` calls idle whose every output is one
/// of its inputs changed: later units (and the goal) take that input
/// instead, as the unit found it.
pub fn bypass(
    units: Vec<UnitSpec>,
    goal: &ObjectSpec,
    idle: impl Fn(&UnitSpec) -> bool,
) -> (Vec<UnitSpec>, ObjectSpec) {
    let mut out: Vec<UnitSpec> = Vec::with_capacity(units.len());
    let mut map: Vec<(ObjectSpec, ObjectSpec)> = Vec::new();
    let mut goal = goal.clone();
    for mut u in units {
        for o in u.inputs.iter_mut() {
            if let Some((_, to)) = map.iter().rev().find(|(from, _)| same(from, o)) {
                *o = to.clone();
            }
        }
        if idle(&u) {
            let pairs: Option<Vec<(ObjectSpec, ObjectSpec)>> = u
                .outputs
                .iter()
                .map(|o| {
                    u.inputs
                        .iter()
                        .find(|i| i.label == o.label)
                        .map(|i| (o.clone(), i.clone()))
                })
                .collect();
            if let Some(pairs) = pairs {
                if let Some((_, to)) = pairs.iter().find(|(from, _)| same(from, &goal)) {
                    goal = to.clone();
                }
                map.extend(pairs);
                continue;
            }
        }
        out.push(u);
    }
    (out, goal)
}

/// An object with no state, ingredient or container: a tool.
pub fn is_bare(o: &ObjectSpec) -> bool {
    o.states.is_empty() && o.ingredients.is_empty() && o.container.is_none()
}

/// The same object: lists compared as sets.
pub fn same(a: &ObjectSpec, b: &ObjectSpec) -> bool {
    a.label == b.label
        && a.container == b.container
        && same_set(&a.states, &b.states)
        && same_set(&a.ingredients, &b.ingredients)
}

/// Lists without repeats (as objects keep them) compared as sets.
fn same_set(a: &[String], b: &[String]) -> bool {
    a.len() == b.len() && a.iter().all(|x| b.contains(x))
}

fn dedup(v: Vec<ObjectSpec>) -> Vec<ObjectSpec> {
    let mut out: Vec<ObjectSpec> = Vec::with_capacity(v.len());
    for o in v {
        if !out.iter().any(|x| same(x, &o)) {
            out.push(o);
        }
    }
    out
}

/// The units needed for `goal`, walking back from it: a unit stays when it
/// makes (as a non-tool output) something a unit that stays needs, or the
/// goal. `units` are in execution order, and so is the result.
pub fn needed(units: &[UnitSpec], goal: &ObjectSpec) -> Vec<UnitSpec> {
    let mut wanted: Vec<&ObjectSpec> = vec![goal];
    let mut keep = vec![false; units.len()];
    for (i, u) in units.iter().enumerate().rev() {
        let makes_wanted = u
            .outputs
            .iter()
            .any(|o| !is_bare(o) && wanted.iter().any(|w| same(w, o)));
        if makes_wanted {
            keep[i] = true;
            wanted.extend(u.inputs.iter());
        }
    }
    units
        .iter()
        .zip(keep)
        .filter(|&(_, k)| k)
        .map(|(u, _)| u.clone())
        .collect()
}

/// The objects that reach `goal` through the units: the goal, and every
/// input of a unit that makes (as a non-tool output) an object that does.
pub fn reaching<'u>(units: &'u [UnitSpec], goal: &'u ObjectSpec) -> Vec<&'u ObjectSpec> {
    let mut wanted: Vec<&ObjectSpec> = vec![goal];
    for u in units.iter().rev() {
        if u.outputs
            .iter()
            .any(|o| !is_bare(o) && wanted.iter().any(|w| same(w, o)))
        {
            wanted.extend(u.inputs.iter());
        }
    }
    wanted
}

/// A written-out tree made a problem of its own and checked.
#[derive(Clone, Debug)]
pub struct Checked {
    /// The tree's units as a FOON, with the kitchen.
    pub problem: Problem,
    /// The tree (the goal and every unit).
    pub tree: TaskTree,
    /// The simulation's verdict.
    pub verdict: Verdict,
}

/// Builds the FOON of `units` with `kitchen`, and checks the tree of all of
/// them for `goal`. `None` when no unit makes the goal and the kitchen
/// lacks it (the goal is no object of that FOON).
pub fn check(
    units: &[UnitSpec],
    goal: &ObjectSpec,
    kitchen: &[ObjectSpec],
    utensils: &Utensils,
    motions: &SuccessRates,
) -> Option<Checked> {
    let mut b = FoonBuilder::at_level(Level::Full);
    let source = b.add_source("adapted tree");
    let mut ids = Vec::with_capacity(units.len());
    for (n, u) in units.iter().enumerate() {
        let mut slots = |v: &[ObjectSpec]| -> Vec<Slot> {
            v.iter()
                .map(|o| Slot {
                    object: o.draft(&mut b.names),
                    note: None,
                })
                .collect()
        };
        let inputs = slots(&u.inputs);
        let outputs = slots(&u.outputs);
        let motion = b.names.intern(&crate::util::intern::normalize(&u.motion));
        let origin = Origin {
            source,
            line: n as u32 + 1,
        };
        let (id, new) = b.add_unit(motion, None, origin, &inputs, &outputs);
        if new {
            ids.push(id);
        }
    }
    let foon = b.finish();
    let goal_id = foon.find_spec(goal)?;
    let problem = Problem::new(foon, kitchen, utensils, motions);
    // The check prefers the reverse of the given order: give it reversed.
    let tree = TaskTree {
        goal: goal_id,
        units: ids.into_iter().rev().collect(),
    };
    let verdict = tree.check(&problem);
    Some(Checked {
        problem,
        tree,
        verdict,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn o(label: &str, states: &[&str], ings: &[&str], c: Option<&str>) -> ObjectSpec {
        ObjectSpec {
            label: label.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
            ingredients: ings.iter().map(|s| s.to_string()).collect(),
            container: c.map(str::to_string),
        }
    }

    #[test]
    fn substitution_reaches_labels_lists_and_containers_and_drops_leave_no_op_units() {
        let pour = UnitSpec {
            motion: "pour".into(),
            inputs: vec![
                o("bowl", &[], &["oregano"], None),
                o("oregano", &["dried"], &[], Some("bowl")),
                o("mixing bowl", &[], &["cucumber"], None),
            ],
            outputs: vec![o("mixing bowl", &[], &["cucumber", "oregano"], None)],
        };
        let mut r = Rewrite::default();
        r.replace.insert("cucumber".into(), "zucchini".into());
        let u = r.units(std::slice::from_ref(&pour));
        assert_eq!(u[0].inputs[2], o("mixing bowl", &[], &["zucchini"], None));
        assert_eq!(
            u[0].outputs[0],
            o("mixing bowl", &[], &["zucchini", "oregano"], None)
        );
        let mut lime = Rewrite::default();
        lime.replace.insert("lemon".into(), "lime".into());
        assert_eq!(lime.label("lemon juice").as_deref(), Some("lime juice"));
        lime.replace.insert("tomato".into(), "zucchini".into());
        assert_eq!(lime.label("tomato paste"), None, "a food of its own");
        r.drop.insert("oregano".into());
        assert!(r.units(&[pour]).is_empty(), "pouring nothing does nothing");
    }
}
