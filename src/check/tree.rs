//! A task tree written elsewhere (a language model's, another lab tool's),
//! checked unit by unit in the order written:
//!
//! * *form*: each unit has inputs, a motion and outputs; objects are well
//!   formed; the motion is in the motion list or the FOON;
//! * *flow*: each required input is in the kitchen or an output of an
//!   earlier unit; what no unit makes and no kitchen holds must be at hand
//!   (without a kitchen: the tree's shopping list); units whose outputs
//!   nothing needs, and the goal (the last unit's output, or one given);
//! * *transitions*: each object that changes makes a change the FOON makes
//!   ([`crate::check::transitions`]);
//! * *conservation*: ingredients that appear from no input, or vanish.
//!
//! Then the tree is simulated as the retrieval engine simulates its own
//! ([`TaskTree::check`]) from the kitchen and what must be at hand.

// Messages quote objects cut short: a unit of thousands of ingredients is
// named in a message per ingredient.
use crate::check::describe::brief as describe;
use crate::check::spelling::{dish_key, object_key, phrase_key};
use crate::check::transitions::{Change, Implausible, TransitionModel, same_label_input};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::graph::{Foon, FoonBuilder, Origin, Slot, UnitId};
use crate::model::lists::{SuccessRates, Utensils};
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::tree::{TaskTree, Verdict};
use crate::util::intern::normalize;
use rustc_hash::{FxHashMap, FxHashSet};

/// What a fault is about.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FaultKind {
    /// A unit or object badly formed, or a motion nobody knows.
    Form,
    /// An input not there when the unit runs, a unit nothing needs, a goal
    /// not made.
    Flow,
    /// A change the FOON never makes.
    Transition,
    /// Ingredients appearing from nowhere or vanishing.
    Conservation,
}

impl FaultKind {
    /// The kind's name, as in JSON.
    pub fn name(self) -> &'static str {
        match self {
            FaultKind::Form => "form",
            FaultKind::Flow => "flow",
            FaultKind::Transition => "transition",
            FaultKind::Conservation => "conservation",
        }
    }

    /// Every kind, in report order.
    pub const ALL: [FaultKind; 4] = [
        FaultKind::Form,
        FaultKind::Flow,
        FaultKind::Transition,
        FaultKind::Conservation,
    ];
}

/// An object's identity up to spelling ([`object_key`]).
type SpellingKey = (String, Vec<String>, Vec<String>, Option<String>);

/// What exactly is wrong: what a repair needs to know.
#[derive(Clone, Debug, PartialEq)]
pub enum Detail {
    /// No inputs, no motion, no outputs, or an object badly formed.
    Shape,
    /// An object in itself, containing itself, or listing a word twice.
    Malformed(ObjectSpec),
    /// The motion is in neither the motion list nor the FOON.
    UnknownMotion(String),
    /// A required input only a later unit (or this one) makes.
    Later {
        /// The input.
        input: ObjectSpec,
        /// The unit that makes it (index in the tree).
        maker: usize,
    },
    /// A required input neither the kitchen has nor an earlier unit makes.
    Missing {
        /// The input.
        input: ObjectSpec,
    },
    /// A required input that differs from an earlier output only in
    /// spelling.
    Spelling {
        /// Its place among the unit's inputs.
        input: usize,
        /// The earlier unit (index).
        earlier: usize,
        /// That unit's output, as written.
        output: ObjectSpec,
    },
    /// Nothing later needs the unit's outputs and none is the goal.
    Unneeded,
    /// The unit repeats an earlier one (index).
    Repeat(usize),
    /// No unit makes the goal.
    GoalNotMade,
    /// A change the FOON does not make.
    Change(Implausible),
    /// An ingredient in an output that no input holds or is.
    Appears {
        /// The ingredient.
        ingredient: String,
        /// Its output's place among the unit's outputs.
        output: usize,
    },
    /// An ingredient an input holds that no output holds or is.
    Vanishes {
        /// The ingredient.
        ingredient: String,
        /// Its input's place among the unit's inputs.
        input: usize,
    },
}

/// One fault of a tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    /// The unit's index in the tree (from 0; messages count from 1).
    pub unit: usize,
    /// What it is about.
    pub kind: FaultKind,
    /// What is wrong, for people.
    pub message: String,
    /// The object concerned, if one is; a unit's faults of conservation on
    /// one object carry it in the first of them only ([`Fault::place`]
    /// tells the others).
    pub object: Option<ObjectSpec>,
    /// What exactly is wrong.
    pub detail: Detail,
}

impl Fault {
    /// Where in its unit the object of a fault of conservation is: (an
    /// output, its place) or (an input, its place).
    pub fn place(&self) -> Option<(bool, usize)> {
        match self.detail {
            Detail::Appears { output, .. } => Some((true, output)),
            Detail::Vanishes { input, .. } => Some((false, input)),
            _ => None,
        }
    }
}

/// What the checker knows besides the tree.
#[derive(Clone, Copy, Debug)]
pub struct Context<'a> {
    /// The transition model, learned from a FOON.
    pub model: &'a TransitionModel,
    /// The motion list.
    pub motions: &'a SuccessRates,
    /// Motions known besides the motion list and the FOON (a cost list's),
    /// sorted.
    pub also_known: &'a [String],
    /// The utensils, for the rule of required inputs.
    pub utensils: &'a Utensils,
    /// The kitchen, when one is given; without one, whatever no unit makes
    /// is at hand.
    pub kitchen: Option<&'a [ObjectSpec]>,
    /// The goal, when given; else the last unit's first output it makes.
    pub goal: Option<&'a GoalQuery>,
}

/// A goal as a caller names it for a tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GoalQuery {
    /// A label: the last object of the tree with that label that a unit
    /// makes (up to spelling).
    Label(String),
    /// A whole object (up to spelling).
    Object(ObjectSpec),
}

/// The outcome of checking a tree.
#[derive(Clone, Debug)]
pub struct TreeCheck {
    /// The goal, if there is one.
    pub goal: Option<ObjectSpec>,
    /// Every fault, unit by unit.
    pub faults: Vec<Fault>,
    /// What must be at hand: required inputs no unit makes and no kitchen
    /// holds, each once, in order of first use.
    pub at_hand: Vec<ObjectSpec>,
    /// Outputs of needed units that nothing later takes and are not the
    /// goal: (unit index, object).
    pub unused: Vec<(usize, ObjectSpec)>,
    /// The engine's simulation of the tree from the kitchen and what is at
    /// hand.
    pub verdict: Verdict,
    /// The tree's units, as the simulation's problem holds them.
    pub problem: Problem,
    /// Each written unit's id in [`TreeCheck::problem`] (a repeated unit
    /// shares its first writing's).
    pub ids: Vec<UnitId>,
}

impl TreeCheck {
    /// Whether a tree checked so is no worse than as `before` was: no more
    /// faults, executable if it was, and a goal `same_goal` takes for the
    /// old one (any when it had none): the test every trial fix passes.
    pub fn no_worse_than(
        &self,
        before: &TreeCheck,
        same_goal: impl Fn(&ObjectSpec, &ObjectSpec) -> bool,
    ) -> bool {
        let goal_kept = match (&before.goal, &self.goal) {
            (Some(a), Some(b)) => same_goal(a, b),
            (None, _) => true,
            _ => false,
        };
        self.faults.len() <= before.faults.len()
            && (!before.executable() || self.executable())
            && goal_kept
    }

    /// [`Self::no_worse_than`] with the goal kept as the same object
    /// (its `object_key`): the test of most trial fixes.
    pub fn no_worse_keeping_goal(&self, before: &TreeCheck) -> bool {
        self.no_worse_than(before, |a, b| object_key(a) == object_key(b))
    }

    /// No faults at all.
    pub fn sound(&self) -> bool {
        self.faults.is_empty()
    }

    /// The tree can be run: the simulation succeeds and no fault of form,
    /// flow or conservation remains (transition faults say a change is one
    /// the FOON does not make, not that it cannot be done).
    pub fn executable(&self) -> bool {
        self.verdict.is_executable() && self.faults.iter().all(|f| f.kind == FaultKind::Transition)
    }

    /// Why the tree cannot run, in one line; `None` when it can.
    pub fn why_not(&self) -> Option<String> {
        if self.executable() {
            return None;
        }
        if let Verdict::Blocked(b) = &self.verdict {
            let f = &self.problem.foon;
            let what = describe(&f.object(b.missing).to_spec(&f.names));
            return Some(match b.unit {
                Some(u) => format!(
                    "the simulation stops: the unit of {} needs {what}, which it cannot have first",
                    f.locate(u)
                ),
                None => format!("the simulation stops: no unit makes the goal {what}"),
            });
        }
        let n = self
            .faults
            .iter()
            .filter(|f| f.kind != FaultKind::Transition)
            .count();
        Some(format!(
            "the simulation runs, but {n} {} of form, flow or conservation {}",
            if n == 1 { "fault" } else { "faults" },
            if n == 1 { "remains" } else { "remain" }
        ))
    }

    /// How many faults of `kind`.
    pub fn count(&self, kind: FaultKind) -> usize {
        self.faults.iter().filter(|f| f.kind == kind).count()
    }
}

/// The units of a tree as a FOON of their own, with each unit's id.
pub fn tree_foon(name: &str, units: &[ListedUnit], lines: &[usize]) -> (Foon, Vec<UnitId>) {
    let mut b = FoonBuilder::default();
    let ids = add_units(&mut b, name, units, lines);
    (b.finish(), ids)
}

/// Adds a tree's units to `b` as the file `name`; returns each unit's id
/// (a unit written before, here or in another tree added, gets that id).
pub fn add_units(
    b: &mut FoonBuilder,
    name: &str,
    units: &[ListedUnit],
    lines: &[usize],
) -> Vec<UnitId> {
    let source = b.add_source(name);
    let mut ids = Vec::with_capacity(units.len());
    for (k, u) in units.iter().enumerate() {
        let slots = |b: &mut FoonBuilder, v: &[ObjectSpec]| -> Vec<Slot> {
            v.iter()
                .map(|o| Slot {
                    object: o.draft(&mut b.names),
                    note: None,
                })
                .collect()
        };
        let ins = slots(b, &u.input_nodes);
        let outs = slots(b, &u.output_nodes);
        let motion = b.names.intern(&normalize(&u.motion_node));
        let origin = Origin {
            source,
            line: lines.get(k).copied().unwrap_or(k + 1) as u32,
        };
        ids.push(b.add_unit(motion, None, origin, &ins, &outs).0);
    }
    ids
}

/// A unit's motion as the model keys it: normalized, a trailing `*` left out.
pub(crate) fn motion_of(u: &ListedUnit) -> String {
    let m = normalize(&u.motion_node);
    m.strip_suffix('*').unwrap_or(&m).to_string()
}

/// `unit 9 (pour)`: a unit as messages name it.
fn unit_name(units: &[ListedUnit], k: usize) -> String {
    format!("unit {} ({})", k + 1, cut(&units[k].motion_node))
}

/// A word of the input as a message quotes it: at most 80 characters.
fn cut(s: &str) -> std::borrow::Cow<'_, str> {
    crate::error::excerpt(s)
}

/// Checks a tree: its units in the order written, with their lines and the
/// defects of shape the reader found.
pub fn check(t: &TreeFile, cx: Context) -> TreeCheck {
    let units = &t.units[..];
    let (foon, ids) = tree_foon(&t.name, units, &t.lines);
    let kitchen = cx.kitchen.unwrap_or(&[]);
    let p = Problem::new(foon, kitchen, cx.utensils, cx.motions);
    let mut faults = Vec::new();
    for (k, defects) in t.defects.iter().enumerate() {
        for d in defects {
            faults.push(Fault {
                unit: k,
                kind: FaultKind::Form,
                message: format!("{}: {d}", unit_name(units, k)),
                object: None,
                detail: Detail::Shape,
            });
        }
    }
    form(units, cx, &mut faults);
    let goal = goal_of(&p, &ids, cx);
    let at_hand = flow(units, &p, &ids, cx, &mut faults);
    let unused = needed(units, &p, &ids, goal, &mut faults);
    if let Some(g) = goal
        && !p.in_kitchen(g)
        && !ids.iter().any(|&u| p.foon.made(u).contains(&g))
        && !units.is_empty()
    {
        let k = units.len() - 1;
        let spec = p.foon.object(g).to_spec(&p.foon.names);
        faults.push(Fault {
            unit: k,
            kind: FaultKind::Flow,
            message: format!("no unit makes the goal {}", describe(&spec)),
            object: Some(spec),
            detail: Detail::GoalNotMade,
        });
    }
    // A goal asked for that no object of the tree is: the tree does not
    // make it (and there is nothing to simulate it against).
    let missing_goal = match (goal, cx.goal) {
        (None, Some(q)) => Some(match q {
            GoalQuery::Label(l) => ObjectSpec {
                label: l.clone(),
                ..ObjectSpec::default()
            },
            GoalQuery::Object(o) => o.clone(),
        }),
        _ => None,
    };
    if let Some(spec) = &missing_goal {
        faults.push(Fault {
            unit: units.len().saturating_sub(1),
            kind: FaultKind::Flow,
            message: format!(
                "no unit makes the goal {}: no object of the tree is it",
                describe(spec)
            ),
            object: Some(spec.clone()),
            detail: Detail::GoalNotMade,
        });
    }
    transitions(units, &p, &ids, cx, &mut faults);
    conservation(units, cx.model, &mut faults);
    faults.sort_by_key(|f| (f.unit, f.kind));
    // The simulation: the kitchen and what must be at hand are there.
    let mut have: Vec<ObjectSpec> = kitchen.to_vec();
    have.extend(at_hand.iter().cloned());
    let sim = Problem::new(p.foon.clone(), &have, cx.utensils, cx.motions);
    let mut distinct = Vec::new();
    for &u in &ids {
        if !distinct.contains(&u) {
            distinct.push(u);
        }
    }
    let verdict = match goal {
        Some(g) => TaskTree {
            goal: g,
            units: distinct.iter().rev().copied().collect(),
        }
        .check(&sim),
        None => Verdict::Executable { order: Vec::new() },
    };
    TreeCheck {
        goal: goal
            .map(|g| p.foon.object(g).to_spec(&p.foon.names))
            .or(missing_goal),
        faults,
        at_hand,
        unused,
        verdict,
        problem: sim,
        ids,
    }
}

/// The goal: the one given (found in the tree's objects), else the last
/// unit's first output that it makes, else its first output.
fn goal_of(p: &Problem, ids: &[UnitId], cx: Context) -> Option<ObjId> {
    let f = &p.foon;
    let spec_key = |o: ObjId| object_key(&f.object(o).to_spec(&f.names));
    match cx.goal {
        Some(GoalQuery::Object(g)) => {
            let key = object_key(g);
            f.find_spec(g).or_else(|| {
                (0..f.objects().len() as u32)
                    .map(ObjId)
                    .find(|&o| spec_key(o) == key)
            })
        }
        Some(GoalQuery::Label(l)) => {
            let key = phrase_key(l);
            let label_of = |o: ObjId| phrase_key(f.names.resolve(f.object(o).label()));
            ids.iter()
                .rev()
                .flat_map(|&u| f.made(u).iter().copied())
                .find(|&o| label_of(o) == key)
                .or_else(|| {
                    (0..f.objects().len() as u32)
                        .map(ObjId)
                        .find(|&o| label_of(o) == key)
                })
        }
        None => {
            let &last = ids.last()?;
            if let Some(served) = served_before(f, last) {
                return Some(served);
            }
            // A vessel the unit empties (the blender after the drink is
            // poured out) is no dish: the goal is what holds the food, the
            // glass the drink went into; when the last units only empty,
            // what the one before made.
            let emptied = |u: UnitId, o: ObjId| {
                let s = f.object(o).to_spec(&f.names);
                let label = phrase_key(&s.label);
                s.ingredients.is_empty()
                    && s.states
                        .iter()
                        .any(|x| phrase_key(x) == phrase_key("empty"))
                    && f.inputs(u).iter().any(|&i| {
                        let x = f.object(i).to_spec(&f.names);
                        phrase_key(&x.label) == label && !x.ingredients.is_empty()
                    })
            };
            ids.iter()
                .rev()
                .find_map(|&u| f.made(u).iter().copied().find(|&o| !emptied(u, o)))
                .or_else(|| f.made(last).first().copied())
                .or_else(|| f.outputs(last).first().copied())
        }
    }
}

/// The dish as an earlier unit served it, when the last unit takes it out
/// of that vessel back into the one it was poured from (the shake poured
/// from the glass back into the blender): that step undoes the serving, so
/// the dish in the serving vessel is the goal and the step is one nothing
/// needs. The dish is matched by label and ingredients (the model writes
/// the served shake `liquid`, the one poured back without it).
fn served_before(f: &Foon, last: UnitId) -> Option<ObjId> {
    let spec = |o: ObjId| f.object(o).to_spec(&f.names);
    let place = |o: &ObjectSpec| o.container.as_deref().map(phrase_key);
    let outs: Vec<ObjectSpec> = f.outputs(last).iter().map(|&o| spec(o)).collect();
    f.inputs(last).iter().copied().find(|&i| {
        let x = spec(i);
        let Some(served_in) = place(&x) else {
            return false;
        };
        let dish = dish_key(&x);
        let back: Vec<String> = outs
            .iter()
            .filter(|o| !x.ingredients.is_empty() && dish_key(o) == dish)
            .filter_map(place)
            .filter(|c| *c != served_in)
            .collect();
        !back.is_empty()
            && f.producers(i).iter().any(|&p| {
                p != last
                    && f.inputs(p).iter().any(|&j| {
                        let y = spec(j);
                        dish_key(&y) == dish && place(&y).is_some_and(|c| back.contains(&c))
                    })
            })
    })
}

fn form(units: &[ListedUnit], cx: Context, faults: &mut Vec<Fault>) {
    for (k, u) in units.iter().enumerate() {
        let mut push = |message: String, object: Option<&ObjectSpec>, detail: Detail| {
            faults.push(Fault {
                unit: k,
                kind: FaultKind::Form,
                message,
                object: object.cloned(),
                detail,
            })
        };
        let base = &*motion_of(u);
        if base.is_empty() {
            push(format!("unit {} has no motion", k + 1), None, Detail::Shape);
        } else if !cx.motions.rates.contains_key(base)
            && !cx.model.knows_motion(base)
            && cx
                .also_known
                .binary_search_by(|m| m.as_str().cmp(base))
                .is_err()
        {
            push(
                format!(
                    "{}: the motion `{}` is in neither the motion list nor the FOON",
                    unit_name(units, k),
                    cut(base)
                ),
                None,
                Detail::UnknownMotion(base.to_string()),
            );
        }
        if u.input_nodes.is_empty() {
            push(
                format!("{} has no inputs", unit_name(units, k)),
                None,
                Detail::Shape,
            );
        }
        if u.output_nodes.is_empty() {
            push(
                format!("{} has no outputs", unit_name(units, k)),
                None,
                Detail::Shape,
            );
        }
        for o in u.input_nodes.iter().chain(&u.output_nodes) {
            let label = phrase_key(&o.label);
            let what = if o
                .container
                .as_deref()
                .is_some_and(|c| phrase_key(c) == label)
            {
                Some("is in itself")
            } else if o.ingredients.iter().any(|i| phrase_key(i) == label) {
                Some("contains itself")
            } else if has_repeat(&o.states) || has_repeat(&o.ingredients) {
                Some("lists a state or an ingredient twice")
            } else {
                None
            };
            if let Some(what) = what {
                push(
                    format!("{}: {} {what}", unit_name(units, k), describe(o)),
                    Some(o),
                    Detail::Malformed(o.clone()),
                );
            }
        }
    }
}

fn has_repeat(v: &[String]) -> bool {
    let keys: FxHashSet<String> = v.iter().map(|s| phrase_key(s)).collect();
    keys.len() < v.len()
}

/// Walks the units in order. Returns what must be at hand.
fn flow(
    units: &[ListedUnit],
    p: &Problem,
    ids: &[UnitId],
    cx: Context,
    faults: &mut Vec<Fault>,
) -> Vec<ObjectSpec> {
    let f = &p.foon;
    let mut makers: FxHashMap<ObjId, Vec<usize>> = FxHashMap::default();
    for (k, &u) in ids.iter().enumerate() {
        for &o in f.made(u) {
            makers.entry(o).or_default().push(k);
        }
    }
    let mut made_before: FxHashMap<ObjId, usize> = FxHashMap::default();
    // What earlier units made, by identity up to spelling: the first maker.
    let mut spelled_before: FxHashMap<SpellingKey, (usize, ObjId)> = FxHashMap::default();
    let mut at_hand: Vec<ObjectSpec> = Vec::new();
    let mut at_hand_ids: FxHashSet<ObjId> = FxHashSet::default();
    let mut first_of: FxHashMap<UnitId, usize> = FxHashMap::default();
    for (k, &u) in ids.iter().enumerate() {
        if let Some(&j) = first_of.get(&u) {
            faults.push(Fault {
                unit: k,
                kind: FaultKind::Flow,
                message: format!("{} repeats unit {}", unit_name(units, k), j + 1),
                object: None,
                detail: Detail::Repeat(j),
            });
            continue;
        }
        first_of.insert(u, k);
        for &o in p.required(u) {
            if p.in_kitchen(o) || made_before.contains_key(&o) {
                continue;
            }
            let spec = f.object(o).to_spec(&f.names);
            let d = describe(&spec);
            if let Some(&m) = makers.get(&o).and_then(|v| v.first()) {
                let message = if m == k {
                    format!("{} needs {d}, which only it makes", unit_name(units, k))
                } else {
                    format!(
                        "{} needs {d}, which only {} makes, later",
                        unit_name(units, k),
                        unit_name(units, m)
                    )
                };
                faults.push(Fault {
                    unit: k,
                    kind: FaultKind::Flow,
                    message,
                    object: Some(spec),
                    detail: Detail::Later {
                        input: f.object(o).to_spec(&f.names),
                        maker: m,
                    },
                });
                continue;
            }
            let key = object_key(&spec);
            if let Some(&(j, e)) = spelled_before.get(&key) {
                let output = f.object(e).to_spec(&f.names);
                let input = f.inputs(u).iter().position(|&x| x == o).unwrap_or(0);
                faults.push(Fault {
                    unit: k,
                    kind: FaultKind::Flow,
                    message: format!(
                        "{} needs {d}, which differs only in spelling from the output {} of {}",
                        unit_name(units, k),
                        describe(&output),
                        unit_name(units, j)
                    ),
                    object: Some(spec),
                    detail: Detail::Spelling {
                        input,
                        earlier: j,
                        output,
                    },
                });
                continue;
            }
            if at_hand_ids.insert(o) {
                at_hand.push(spec.clone());
            }
            if cx.kitchen.is_some() {
                faults.push(Fault {
                    unit: k,
                    kind: FaultKind::Flow,
                    message: format!(
                        "{} needs {d}, which neither the kitchen has nor an earlier unit makes",
                        unit_name(units, k)
                    ),
                    object: Some(spec.clone()),
                    detail: Detail::Missing { input: spec },
                });
            }
        }
        for &o in f.made(u) {
            made_before.entry(o).or_insert(k);
            spelled_before
                .entry(object_key(&f.object(o).to_spec(&f.names)))
                .or_insert((k, o));
        }
    }
    at_hand
}

/// Marks the units the goal needs, walking back from the last; every other
/// unit is a fault. Returns the outputs of needed units nothing takes.
fn needed(
    units: &[ListedUnit],
    p: &Problem,
    ids: &[UnitId],
    goal: Option<ObjId>,
    faults: &mut Vec<Fault>,
) -> Vec<(usize, ObjectSpec)> {
    let f = &p.foon;
    let mut wanted: FxHashSet<ObjId> = goal.into_iter().collect();
    let mut is_needed = vec![false; units.len()];
    let mut seen: FxHashSet<UnitId> = FxHashSet::default();
    let mut first: Vec<bool> = Vec::with_capacity(ids.len());
    for &u in ids {
        first.push(seen.insert(u));
    }
    for k in (0..ids.len()).rev() {
        let u = ids[k];
        if !first[k] {
            continue;
        }
        if f.made(u).iter().any(|o| wanted.contains(o)) {
            is_needed[k] = true;
            wanted.extend(p.required(u).iter().copied());
        }
    }
    // The last unit that requires each object.
    let mut last_use: FxHashMap<ObjId, usize> = FxHashMap::default();
    for (k, &u) in ids.iter().enumerate() {
        for &o in p.required(u) {
            last_use.insert(o, k);
        }
    }
    let mut unused = Vec::new();
    for (k, &u) in ids.iter().enumerate() {
        if !first[k] {
            continue;
        }
        if !is_needed[k] {
            // The first few, then how many more: the message stays short
            // for a unit of thousands of outputs.
            const NAMED: usize = 3;
            let made = f.made(u);
            let mut outs: Vec<String> = made
                .iter()
                .take(NAMED)
                .map(|&o| describe(&f.object(o).to_spec(&f.names)))
                .collect();
            if made.len() > NAMED {
                outs.push(format!("and {} more", made.len() - NAMED));
            }
            faults.push(Fault {
                unit: k,
                kind: FaultKind::Flow,
                message: format!(
                    "nothing needs what {} makes ({}), and it is not the goal",
                    unit_name(units, k),
                    if outs.is_empty() {
                        "nothing".to_string()
                    } else {
                        outs.join(crate::util::words::OBJECT_SEP)
                    }
                ),
                object: None,
                detail: Detail::Unneeded,
            });
            continue;
        }
        for &o in f.made(u) {
            let later = last_use.get(&o).is_some_and(|&l| l > k);
            if !later && Some(o) != goal {
                unused.push((k, f.object(o).to_spec(&f.names)));
            }
        }
    }
    unused
}

/// An object's words as the transition model keys them.
fn keyed(o: &ObjectSpec) -> (String, Vec<String>, Vec<String>, String) {
    (
        phrase_key(&o.label),
        o.states.iter().map(|s| phrase_key(s)).collect(),
        o.ingredients.iter().map(|s| phrase_key(s)).collect(),
        o.container.as_deref().map(phrase_key).unwrap_or_default(),
    )
}

fn transitions(
    units: &[ListedUnit],
    p: &Problem,
    ids: &[UnitId],
    cx: Context,
    faults: &mut Vec<Fault>,
) {
    let f = &p.foon;
    let mut maker: FxHashMap<ObjId, usize> = FxHashMap::default();
    for (k, u) in units.iter().enumerate() {
        let motion = motion_of(u);
        let ins: Vec<_> = u.input_nodes.iter().map(keyed).collect();
        for o in &u.output_nodes {
            let out = keyed(o);
            let Some(i) = same_label_input(
                (&out.0, &out.1),
                ins.iter().map(|i| (i, i.0.as_str(), i.1.as_slice())),
            ) else {
                continue;
            };
            let c = Change::between(&out.0, (&i.1, &i.2, &i.3), (&out.1, &out.2, &out.3));
            for bad in cx.model.judge(&motion, &c) {
                let message = implausible_message(units, k, o, &motion, &bad);
                faults.push(Fault {
                    unit: k,
                    kind: FaultKind::Transition,
                    message,
                    object: Some(o.clone()),
                    detail: Detail::Change(bad),
                });
            }
        }
        // The tool the motion needs (a cut with no knife).
        if let Some((tool, taking, of)) = cx.model.tool(&motion)
            && !u.input_nodes.iter().any(|i| is_tool(&i.label, tool))
        {
            let bad = Implausible::NoTool {
                tool: tool.to_string(),
                taking,
                of,
            };
            faults.push(Fault {
                unit: k,
                kind: FaultKind::Transition,
                message: format!(
                    "{} takes no {}, which {taking} of the FOON's {of} `{}` units take",
                    unit_name(units, k),
                    cut(tool),
                    cut(&motion)
                ),
                object: None,
                detail: Detail::Change(bad),
            });
        }
        // Motion successions: what an earlier unit made, taken by this one.
        let u_id = ids[k];
        for &o in p.required(u_id) {
            let Some(&j) = maker.get(&o) else { continue };
            let before = normalize(&units[j].motion_node).into_owned();
            if cx.model.knows_motion(&before)
                && cx.model.knows_motion(&motion)
                && !cx.model.follows(&before, &motion)
            {
                let spec = f.object(o).to_spec(&f.names);
                let bad = Implausible::Succession {
                    before: before.clone(),
                };
                faults.push(Fault {
                    unit: k,
                    kind: FaultKind::Transition,
                    message: format!(
                        "{} takes {} from {}: no `{}` in the FOON takes what a `{}` made",
                        unit_name(units, k),
                        describe(&spec),
                        unit_name(units, j),
                        cut(&motion),
                        cut(&before)
                    ),
                    object: Some(spec),
                    detail: Detail::Change(bad),
                });
            }
        }
        for &o in f.made(u_id) {
            maker.entry(o).or_insert(k);
        }
    }
}

/// Whether an object labelled `label` is the tool `tool` (keyed): the
/// same word up to spelling, or a kind of it (`paring knife`,
/// `breadknife`).
pub fn is_tool(label: &str, tool: &str) -> bool {
    let l = phrase_key(label);
    l == tool || l.ends_with(tool)
}

/// `a knife`, `an onion`: the article by the label's first letter.
fn a_or_an(label: &str) -> String {
    let vowel = label
        .chars()
        .next()
        .is_some_and(|c| "aeiouAEIOU".contains(c));
    format!("{} {}", if vowel { "an" } else { "a" }, cut(label))
}

fn implausible_message(
    units: &[ListedUnit],
    k: usize,
    o: &ObjectSpec,
    motion: &str,
    bad: &Implausible,
) -> String {
    let unit = unit_name(units, k);
    let d = describe(o);
    let motion = cut(motion);
    let list = |v: &[String]| {
        if v.is_empty() {
            "nothing".to_string()
        } else {
            v.iter().map(|s| cut(s)).collect::<Vec<_>>().join(", ")
        }
    };
    let written = |key: &str| {
        cut(&o
            .states
            .iter()
            .find(|s| phrase_key(s) == key)
            .cloned()
            .unwrap_or_else(|| key.to_string()))
        .into_owned()
    };
    match bad {
        Implausible::State {
            state,
            label_seen,
            motion_gives,
            made_by,
        } => format!(
            "{unit}: {d} becomes `{}`, which `{motion}` never makes {} in the FOON; `{motion}` makes {} {}; {}",
            written(state),
            if *label_seen {
                a_or_an(&o.label)
            } else {
                "anything".to_string()
            },
            if *label_seen {
                a_or_an(&o.label)
            } else {
                "things".to_string()
            },
            list(motion_gives),
            if made_by.is_empty() {
                format!("no motion in the FOON makes anything `{}`", written(state))
            } else {
                format!("`{}` comes from {}", written(state), list(made_by))
            }
        ),
        Implausible::Move => {
            format!("{unit}: {d} changes container, which `{motion}` never does in the FOON")
        }
        Implausible::Fill => {
            format!("{unit}: {d} gains ingredients, which `{motion}` never adds in the FOON")
        }
        Implausible::Succession { before } => {
            format!(
                "{unit}: no `{motion}` in the FOON takes what a `{}` made",
                cut(before)
            )
        }
        Implausible::NoTool { tool, taking, of } => format!(
            "{unit} takes no {}, which {taking} of the FOON's {of} `{motion}` units take",
            cut(tool)
        ),
    }
}

/// What a unit's inputs hold or are, and what its outputs hold or are.
/// The FOON's idiom of a container whose contents turn into the product
/// (`blender {strawberry, milk}` → `blender {smoothie}`): for an output
/// and the input container of its label, the ingredients lost and the new
/// ones gained (in no input), when there are both. The new ones are the
/// product, made from the lost ones: neither appears from nowhere nor
/// vanishes. The product is one thing, as in 140 of the FOON's 146 such
/// units: a container whose contents are swapped for several new ones is
/// not the idiom, and each of them is a fault.
fn turned_into(u: &ListedUnit, had: &FxHashSet<String>) -> (FxHashSet<String>, FxHashSet<String>) {
    let (mut made, mut used) = (FxHashSet::default(), FxHashSet::default());
    // The inputs' contents by the key of their label, keyed once: a scan of
    // every input per output was quadratic in a wide unit.
    let mut by_label: FxHashMap<String, Vec<Vec<String>>> = FxHashMap::default();
    for i in &u.input_nodes {
        by_label
            .entry(phrase_key(&i.label))
            .or_default()
            .push(i.ingredients.iter().map(|s| phrase_key(s)).collect());
    }
    for o in &u.output_nodes {
        let label = phrase_key(&o.label);
        let now: FxHashSet<String> = o.ingredients.iter().map(|s| phrase_key(s)).collect();
        let new: Vec<&String> = now.iter().filter(|k| !had.contains(*k)).collect();
        if new.len() != 1 {
            continue;
        }
        for held in by_label.get(&label).map_or(&[][..], |v| v) {
            let lost: Vec<String> = held.iter().filter(|k| !now.contains(*k)).cloned().collect();
            if !lost.is_empty() {
                made.extend(new.iter().map(|k| (*k).clone()));
                used.extend(lost);
            }
        }
    }
    (made, used)
}

fn conservation(units: &[ListedUnit], model: &TransitionModel, faults: &mut Vec<Fault>) {
    for (k, u) in units.iter().enumerate() {
        let pool = |v: &[ObjectSpec]| -> FxHashSet<String> {
            v.iter()
                .flat_map(|o| o.ingredients.iter().chain(std::iter::once(&o.label)))
                .map(|s| phrase_key(s))
                .collect()
        };
        let (had, has) = (pool(&u.input_nodes), pool(&u.output_nodes));
        let (mut made, mut used) = turned_into(u, &had);
        if model.makes_products(&motion_of(u)) {
            // What it makes is made of what it consumed: the ingredients
            // of an input no output is (a mixture blended into a smoothie).
            let outs: FxHashSet<String> = u
                .output_nodes
                .iter()
                .map(|o| phrase_key(&o.label))
                .collect();
            // A product that lists what it is made of (`smoothie (contains
            // {banana, milk})`) is made of that: what else the blender held
            // (the sweetener) is lost, not in it. Only a product that lists
            // nothing (`blender {smoothie}`) is read as made of it all.
            let listed = u
                .output_nodes
                .iter()
                .any(|o| !had.contains(&phrase_key(&o.label)) && !o.ingredients.is_empty());
            if !listed
                && u.output_nodes
                    .iter()
                    .any(|o| !had.contains(&phrase_key(&o.label)))
            {
                for i in u
                    .input_nodes
                    .iter()
                    .filter(|i| !outs.contains(&phrase_key(&i.label)))
                {
                    used.extend(i.ingredients.iter().map(|g| phrase_key(g)));
                }
            }
            if listed {
                // Nor is a blender's contents turning into it (`blender
                // {smoothie}` beside `smoothie (contains {apple, banana})`):
                // the spinach it held is lost.
                used.clear();
            }
            // A blend, a mix: the one new thing in a container is what it
            // made.
            for o in &u.output_nodes {
                let new: Vec<String> = o
                    .ingredients
                    .iter()
                    .map(|g| phrase_key(g))
                    .filter(|g| !had.contains(g))
                    .collect();
                if new.len() == 1 {
                    made.extend(new);
                }
            }
        }
        // What an input holds goes with it into another container
        // (`honey {water}` poured into the blender, which now holds honey).
        // The outputs' labels and contents as sets: a scan of every output
        // per input was quadratic in a unit of thousands of each.
        let out_labels: FxHashSet<String> = u
            .output_nodes
            .iter()
            .map(|o| phrase_key(&o.label))
            .collect();
        let out_held: FxHashSet<String> = u
            .output_nodes
            .iter()
            .flat_map(|o| o.ingredients.iter().map(|g| phrase_key(g)))
            .collect();
        let carried: FxHashSet<String> = u
            .input_nodes
            .iter()
            .filter(|i| {
                let l = phrase_key(&i.label);
                !out_labels.contains(&l) && out_held.contains(&l)
            })
            .flat_map(|i| i.ingredients.iter().map(|g| phrase_key(g)))
            .collect();
        let mut told: FxHashSet<String> = FxHashSet::default();
        for (j, o) in u.output_nodes.iter().enumerate() {
            // The object goes with its first fault only (each fault holding
            // its own copy was quadratic in the object's ingredients).
            let mut first = true;
            for ing in &o.ingredients {
                let key = phrase_key(ing);
                if !had.contains(&key) && !made.contains(&key) && told.insert(key) {
                    faults.push(Fault {
                        unit: k,
                        kind: FaultKind::Conservation,
                        message: format!(
                            "{}: {} appears in the output {} but is in no input",
                            unit_name(units, k),
                            cut(ing),
                            describe(o)
                        ),
                        object: std::mem::take(&mut first).then(|| o.clone()),
                        detail: Detail::Appears {
                            ingredient: ing.clone(),
                            output: j,
                        },
                    });
                }
            }
        }
        for (j, i) in u.input_nodes.iter().enumerate() {
            let mut first = true;
            for ing in &i.ingredients {
                let key = phrase_key(ing);
                if !has.contains(&key)
                    && !used.contains(&key)
                    && !carried.contains(&key)
                    && told.insert(key)
                {
                    faults.push(Fault {
                        unit: k,
                        kind: FaultKind::Conservation,
                        message: format!(
                            "{}: {} in the input {} vanishes: no output holds it",
                            unit_name(units, k),
                            cut(ing),
                            describe(i)
                        ),
                        object: std::mem::take(&mut first).then(|| i.clone()),
                        detail: Detail::Vanishes {
                            ingredient: ing.clone(),
                            input: j,
                        },
                    });
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::unit_list::read_unit_list_str;

    /// A tree as the list form writes it, from `(inputs, motion, outputs)`,
    /// each object `label|state,state|ingredient,ingredient|container`.
    pub(crate) fn tree(units: &[(&[&str], &str, &[&str])]) -> TreeFile {
        let obj = |s: &str| {
            let p: Vec<&str> = s.split('|').collect();
            let list = |i: usize| -> Vec<String> {
                p.get(i)
                    .filter(|x| !x.is_empty())
                    .map(|x| x.split(',').map(String::from).collect())
                    .unwrap_or_default()
            };
            ObjectSpec {
                label: p[0].to_string(),
                states: list(1),
                ingredients: list(2),
                container: p.get(3).filter(|x| !x.is_empty()).map(|x| x.to_string()),
            }
        };
        let units: Vec<ListedUnit> = units
            .iter()
            .map(|(i, m, o)| ListedUnit {
                input_nodes: i.iter().map(|s| obj(s)).collect(),
                motion_node: m.to_string(),
                output_nodes: o.iter().map(|s| obj(s)).collect(),
            })
            .collect();
        let text = crate::format::unit_list::write_unit_list(&units);
        let read = read_unit_list_str(&text, "t.json").unwrap();
        TreeFile {
            name: "t.json".into(),
            form: crate::load::TreeForm::UnitList,
            lines: read.iter().map(|r| r.line).collect(),
            defects: read.iter().map(|r| r.defects.clone()).collect(),
            units,
        }
    }

    pub(crate) const FOON: &str = "//\nO\tonion\nS\twhole\nS\tin\t[cup]\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nS\tin\t[cup]\n//\nO\tonion\nS\tchopped\nS\tin\t[cup]\nO\tbowl\nM\tpour\nO\tbowl\nS\tcontains\t{onion}\n//\n";

    fn run(t: &TreeFile, kitchen: Option<&[ObjectSpec]>) -> TreeCheck {
        run_on(FOON, t, kitchen)
    }

    /// `t` checked against the model learned from the FOON text `foon`.
    fn run_on(foon: &str, t: &TreeFile, kitchen: Option<&[ObjectSpec]>) -> TreeCheck {
        let model = TransitionModel::learn(&crate::format::read_foon_str(foon, "f.txt").unwrap());
        let motions = SuccessRates::default();
        let utensils = Utensils::default();
        check(
            t,
            Context {
                model: &model,
                motions: &motions,
                also_known: &[],
                utensils: &utensils,
                kitchen,
                goal: None,
            },
        )
    }

    fn kinds(c: &TreeCheck) -> Vec<(usize, FaultKind)> {
        c.faults.iter().map(|f| (f.unit, f.kind)).collect()
    }

    #[test]
    fn a_sound_tree_has_no_faults_and_its_shopping_list() {
        let t = tree(&[
            (
                &["onion|whole||cup", "knife"],
                "chop",
                &["onion|chopped||cup"],
            ),
            (&["onion|chopped||cup", "bowl"], "pour", &["bowl||onion"]),
        ]);
        let c = run(&t, None);
        assert!(c.sound(), "{:?}", c.faults);
        assert!(c.executable());
        let labels: Vec<&str> = c.at_hand.iter().map(|o| o.label.as_str()).collect();
        assert_eq!(labels, ["onion", "knife", "bowl"]);
        assert_eq!(c.goal.unwrap().ingredients, ["onion"]);
    }

    #[test]
    fn an_ingredient_from_nowhere_is_a_conservation_fault_at_its_unit() {
        let t = tree(&[
            (&["onion|whole", "knife"], "chop", &["onion|chopped"]),
            (&["onion|chopped", "bowl"], "pour", &["bowl||onion,vinegar"]),
        ]);
        let c = run(&t, None);
        let f = c
            .faults
            .iter()
            .find(|f| f.kind == FaultKind::Conservation)
            .expect("the vinegar");
        assert_eq!(f.unit, 1);
        assert!(f.message.contains("vinegar appears"), "{}", f.message);
        assert!(!c.executable());
    }

    #[test]
    fn contents_turning_into_the_product_are_the_foons_idiom_not_a_fault() {
        // blender {strawberry, milk} -> blender {smoothie}: as the FOON
        // writes a blend.
        let t = tree(&[(
            &[
                "blender||strawberry,milk",
                "strawberry|sliced||blender",
                "milk|liquid||blender",
            ],
            "blend",
            &["blender||smoothie"],
        )]);
        let c = run(&t, None);
        assert!(
            c.faults.iter().all(|f| f.kind != FaultKind::Conservation),
            "{:?}",
            c.faults
        );
        // An ingredient added to contents that are all still there is no
        // product: it appears from nowhere.
        let t = tree(&[(&["bowl||beet,oil"], "pour", &["bowl||beet,oil,vinegar"])]);
        assert!(
            run(&t, None)
                .faults
                .iter()
                .any(|f| f.message.contains("vinegar appears"))
        );
    }

    #[test]
    fn a_product_that_lists_its_contents_is_made_of_those_only() {
        // A FOON whose blends make products (two of two).
        let blend = |fruit: &str| {
            format!(
                "O\tblender\nS\tcontains\t{{{fruit}, milk}}\nM\tblend\nO\tblender\nS\tcontains\t{{shake}}\n//\n"
            )
        };
        let foon = format!("//\n{}{}", blend("kiwi"), blend("pear"));
        let run = |t: &TreeFile| run_on(&foon, t, None);
        let lost = |c: &TreeCheck| {
            c.faults.iter().any(|f| {
                f.message.contains("sweetener in the input") && f.message.contains("vanishes")
            })
        };
        // The smoothie lists banana and milk: the sweetener the blender held
        // is in no output (the blind judge: it never reaches the dish).
        let t = tree(&[(
            &["blender||banana,milk,sweetener"],
            "blend",
            &["smoothie|liquid|banana,milk|blender"],
        )]);
        assert!(lost(&run(&t)), "{:?}", run(&t).faults);
        // Nor beside the blender's contents turning into it.
        let t = tree(&[(
            &["blender||banana,milk,sweetener"],
            "blend",
            &["blender||smoothie", "smoothie|liquid|banana,milk|blender"],
        )]);
        assert!(lost(&run(&t)), "{:?}", run(&t).faults);
        // A product that lists nothing is made of it all, as the FOON
        // writes a blend.
        let t = tree(&[(
            &["blender||banana,milk,sweetener"],
            "blend",
            &["blender||smoothie"],
        )]);
        assert!(!lost(&run(&t)), "{:?}", run(&t).faults);
    }

    #[test]
    fn flow_faults_name_the_later_maker_the_spelling_and_the_unneeded_unit() {
        let t = tree(&[
            (&["onion|chopped", "bowl"], "pour", &["bowl||onion"]),
            (&["onion|whole", "knife"], "chop", &["onion|chopped"]),
        ]);
        let c = run(&t, None);
        assert!(
            c.faults
                .iter()
                .any(|f| matches!(f.detail, Detail::Later { maker: 1, .. })),
            "{:?}",
            c.faults
        );
        let t = tree(&[
            (&["onion|whole", "knife"], "chop", &["onions|Chopped"]),
            (&["tomato|whole", "knife"], "chop", &["tomato|chopped"]),
            (&["onion|chopped", "bowl"], "pour", &["bowl||onion"]),
        ]);
        let c = run(&t, None);
        assert!(matches!(
            c.faults.iter().find(|f| f.unit == 2).map(|f| &f.detail),
            Some(Detail::Spelling { earlier: 0, .. })
        ));
        assert!(
            c.faults
                .iter()
                .any(|f| f.unit == 1 && f.detail == Detail::Unneeded)
        );
    }

    #[test]
    fn with_a_kitchen_what_is_not_there_is_a_flow_fault() {
        let t = tree(&[(&["onion|whole", "knife"], "chop", &["onion|chopped"])]);
        let knife = ObjectSpec {
            label: "knife".into(),
            ..Default::default()
        };
        let c = run(&t, Some(std::slice::from_ref(&knife)));
        assert_eq!(kinds(&c), [(0, FaultKind::Flow)]);
        assert_eq!(c.at_hand.len(), 1);
        assert!(!c.executable());
    }

    #[test]
    fn form_faults_unknown_motions_and_implausible_changes() {
        let t = tree(&[
            (&[], "", &["onion|chopped"]),
            (&["onion|chopped", "knife"], "zap", &["onion|fried"]),
            (&["onion|fried", "knife"], "chop", &["onion|fried,peeled"]),
        ]);
        let c = run(&t, None);
        assert_eq!(c.count(FaultKind::Form), 3, "{:?}", c.faults);
        let tr: Vec<&Fault> = c
            .faults
            .iter()
            .filter(|f| f.kind == FaultKind::Transition)
            .collect();
        assert_eq!(tr.len(), 1, "{tr:?}");
        assert!(tr[0].message.contains("`peeled`"), "{}", tr[0].message);
    }
}
