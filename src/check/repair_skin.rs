//! A fruit is blended without its skin: a tree that slits or halves an
//! avocado and puts it into the blender serves a drink with the skin and
//! the stone in it. Where the FOON goes on with that fruit in that state
//! (pulls it apart, peels it, dices it; makes slits in a mango half and
//! cuts off its skin), its own units are inserted before the move into the
//! blender, and the move puts the prepared fruit in. Where the FOON does
//! not know how, the fruit is left as written and said so: nothing is
//! invented.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::spelling::{object_key, phrase_key};
use crate::check::tree::{FaultKind, TreeCheck, check, is_tool, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::graph::{Foon, UnitId};
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// The FOON's steps at most from the tree's state to the fruit out of its
/// skin and cut from its stone.
const MAX_STEPS: usize = 6;

/// States that only say where the fruit is in its preparation, not what it
/// is: the FOON writes an avocado `slit` and `slit, unpeeled` alike.
const SKIN_ON: &str = "unpeeled";

/// The parts of a fruit a cook throws away, as the FOON writes them.
fn thrown_away(state: &str) -> bool {
    matches!(state, "skin" | "peel" | "seed" | "pit" | "stone")
}

/// Whether a motion blends (a blend, a purée, a pulse).
fn blends(m: &str) -> bool {
    m.starts_with("blend") || m.starts_with("puree") || m.starts_with("pulse")
}

/// An object's states as a set to compare, without `unpeeled`.
pub(crate) fn state_set(states: &[String]) -> Vec<String> {
    let mut v: Vec<String> = states
        .iter()
        .map(|s| phrase_key(s))
        .filter(|s| s != SKIN_ON)
        .collect();
    v.sort();
    v.dedup();
    v
}

/// Whether a state set says the fruit is still whole or in halves.
pub(crate) fn in_halves(set: &[String]) -> bool {
    set.iter()
        .any(|s| s == "whole" || s.starts_with("half") || s.starts_with("halve"))
}

/// One FOON step: the unit, the fruit it makes, the other inputs (the
/// tool), the parts thrown away, and whether it takes the skin off.
pub(crate) struct Step {
    pub(crate) unit: UnitId,
    pub(crate) made: ObjectSpec,
    tools: Vec<ObjectSpec>,
    parts: Vec<ObjectSpec>,
    skin_off: bool,
}

/// The FOON's units that take the fruit `label` in the state `from` (and
/// tools only) and make it in another state, each with what it makes.
fn steps_from(f: &Foon, label: &str, from: &[String]) -> Vec<Step> {
    let spec = |x| f.object(x).to_spec(&f.names);
    let mut out = Vec::new();
    for u in f.unit_ids() {
        let ins: Vec<ObjectSpec> = f.inputs(u).iter().map(|&x| spec(x)).collect();
        let Some(fi) = ins
            .iter()
            .position(|i| phrase_key(&i.label) == label && state_set(&i.states) == from)
        else {
            continue;
        };
        // Only the fruit and its tools: a unit that mixes it with another
        // food is not a step of its preparation.
        // The FOON writes a mango twice in one unit, once with no states:
        // one mango is cut, so that one is not read as a second food. The
        // board holding the fruit alone is its place, which the tree's is.
        let place = |i: &ObjectSpec| {
            !i.ingredients.is_empty() && i.ingredients.iter().all(|g| phrase_key(g) == label)
        };
        let tools: Vec<ObjectSpec> = ins
            .iter()
            .enumerate()
            .filter(|&(j, i)| {
                j != fi && !(phrase_key(&i.label) == label && i.states.is_empty()) && !place(i)
            })
            .map(|(_, i)| i.clone())
            .collect();
        if tools
            .iter()
            .any(|t| !t.ingredients.is_empty() || phrase_key(&t.label) == label || tools.len() > 1)
        {
            continue;
        }
        let outs: Vec<ObjectSpec> = f.outputs(u).iter().map(|&x| spec(x)).collect();
        let (parts, fruit): (Vec<ObjectSpec>, Vec<ObjectSpec>) = outs
            .into_iter()
            .filter(|o| phrase_key(&o.label) == label)
            .partition(|o| o.states.iter().any(|s| thrown_away(&phrase_key(s))));
        let [made] = fruit.as_slice() else {
            continue;
        };
        if state_set(&made.states) == from {
            continue;
        }
        let skin_off = made.states.iter().any(|s| phrase_key(s) == "peeled")
            || parts.iter().any(|p| {
                p.states
                    .iter()
                    .any(|s| matches!(phrase_key(s).as_str(), "skin" | "peel"))
            });
        out.push(Step {
            unit: u,
            made: made.clone(),
            tools,
            parts,
            skin_off,
        });
    }
    out
}

/// The FOON's shortest way from the fruit `label` in the states `from`
/// through taking its skin off to the fruit cut with a knife from its stone
/// or core (no longer whole or in halves); `None` when the fruit in that state is not one the
/// FOON goes on to peel (a berry, an apple the FOON slices in its skin), or
/// the FOON does not know it.
pub(crate) fn way_out_of_the_skin(f: &Foon, label: &str, from: &[String]) -> Option<Vec<Step>> {
    // Breadth first over state sets; each set is reached once.
    let mut seen: Vec<Vec<String>> = vec![from.to_vec()];
    // (state set, the steps to it, skin off, cut with a knife since).
    type Reached = (Vec<String>, Vec<Step>, bool, bool);
    let mut frontier: Vec<Reached> = vec![(from.to_vec(), Vec::new(), false, false)];
    for _ in 0..MAX_STEPS {
        let mut next = Vec::new();
        for (set, path, off, cut) in frontier {
            for s in steps_from(f, label, &set) {
                let to = state_set(&s.made.states);
                if seen.contains(&to) {
                    continue;
                }
                seen.push(to.clone());
                let off = off || s.skin_off;
                let cut = off && (cut || s.tools.iter().any(|t| is_tool(&t.label, "knife")));
                let mut p: Vec<Step> = path.iter().map(copy_step).collect();
                p.push(s);
                if cut && !in_halves(&to) {
                    return Some(p);
                }
                next.push((to, p, off, cut));
            }
        }
        if next.is_empty() {
            return None;
        }
        frontier = next;
    }
    None
}

fn copy_step(s: &Step) -> Step {
    Step {
        unit: s.unit,
        made: s.made.clone(),
        tools: s.tools.clone(),
        parts: s.parts.clone(),
        skin_off: s.skin_off,
    }
}

/// A fruit moved into a blender in its skin: unit `m` (a move) takes `x`
/// from another place into vessel `v` (its output of `x`'s label is in
/// `v`, or `v` is the only vessel it fills), which a later unit blends.
/// Returns (index of `x` among `m`'s inputs, the vessel).
fn moved_into_a_blend(t: &TreeFile, m: usize, rc: RepairContext) -> Vec<(usize, String)> {
    let u = &t.units[m];
    if !rc.cx.model.mostly_moves(&motion_of(u)) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (xi, x) in u.input_nodes.iter().enumerate() {
        let l = phrase_key(&x.label);
        // The vessel it goes into: an output vessel that now holds it.
        let Some(v) = u
            .output_nodes
            .iter()
            .find(|o| o.ingredients.iter().any(|g| phrase_key(g) == l))
            .map(|o| phrase_key(&o.label))
        else {
            continue;
        };
        if x.container.as_deref().map(phrase_key) == Some(v.clone()) {
            continue;
        }
        let blended = t.units[m + 1..].iter().any(|w| {
            blends(&phrase_key(&motion_of(w)))
                && w.input_nodes.iter().any(|i| phrase_key(&i.label) == v)
        });
        if blended {
            out.push((xi, v));
        }
    }
    out
}

/// A unit of the FOON's step, on the fruit `fruit` where the tree has it.
pub(crate) fn step_unit(
    f: &Foon,
    s: &Step,
    fruit: &ObjectSpec,
    place: &Option<String>,
) -> (ListedUnit, ObjectSpec) {
    let here = |o: &ObjectSpec| ObjectSpec {
        container: place.clone(),
        ..o.clone()
    };
    // `unpeeled` only where the tree wrote it: the checker's model reads a
    // state the fruit gains as the motion's work.
    let mut made = here(&s.made);
    if !fruit.states.iter().any(|x| phrase_key(x) == SKIN_ON) {
        made.states.retain(|x| phrase_key(x) != SKIN_ON);
    }
    let mut inputs = vec![fruit.clone()];
    inputs.extend(s.tools.iter().map(|t| ObjectSpec {
        container: None,
        ..t.clone()
    }));
    let mut outputs = vec![made.clone()];
    outputs.extend(s.parts.iter().map(here));
    (
        ListedUnit {
            input_nodes: inputs,
            motion_node: f.motion_written(s.unit).into_owned(),
            output_nodes: outputs,
        },
        made,
    )
}

/// A fruit left in its skin going into a blend, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InSkin {
    /// The unit that moves it into the blender (an index of the repaired
    /// tree, from 0).
    pub unit: usize,
    /// What is left.
    pub message: String,
    /// Why the repair left it.
    pub why: String,
}

/// Whether the FOON ever takes the skin off a `label` (peels it, or cuts
/// its skin off).
fn foon_peels(f: &Foon, label: &str) -> bool {
    f.unit_ids().any(|u| {
        f.outputs(u).iter().any(|&o| {
            let o = f.object(o).to_spec(&f.names);
            phrase_key(&o.label) == label
                && o.states
                    .iter()
                    .any(|s| matches!(phrase_key(s).as_str(), "peeled" | "skin" | "peel"))
        })
    })
}

/// The fruits the repaired tree `t` still moves into a blend in their
/// skin (whole, halved or slit, of a kind the FOON peels), each with why
/// the repair left it: the FOON does not go on from that state, or its way
/// was tried and left the tree with more faults.
pub fn left_in_skin(t: &TreeFile, rc: RepairContext) -> Vec<InSkin> {
    let f = rc.foon;
    let mut out = Vec::new();
    for m in 0..t.units.len() {
        for (xi, v) in moved_into_a_blend(t, m, rc) {
            let x = &t.units[m].input_nodes[xi];
            let l = phrase_key(&x.label);
            let from = state_set(&x.states);
            let skin_on = in_halves(&from) || from.iter().any(|s| s == "slit");
            if !skin_on || from.iter().any(|s| s == "peeled") || !foon_peels(f, &l) {
                continue;
            }
            let why = match way_out_of_the_skin(f, &l, &from) {
                Some(_) if worked_on_in_place(t, m, x) => {
                    "the tree works on it before the move without changing its state (its stone taken out), and the FOON's steps, which open it, would have to come before that work: the repair does not reorder the tree's own steps".to_string()
                }
                Some(way) => {
                    let (next, _, _, lines) = prepared(t, m, xi, &way, f);
                    let now = check(t, rc.cx);
                    let d = check(&next, rc.cx);
                    let new = d
                        .faults
                        .iter()
                        .find(|g| !now.faults.iter().any(|h| h.message == g.message))
                        .map_or_else(|| "a fault".to_string(), |g| format!("\"{}\"", g.message));
                    format!(
                        "the FOON prepares it so ({}), but with those units inserted the checker finds {new} (unit numbers of that tree): the repair does not change the tree's own steps to make room",
                        lines.join(", then "),
                    )
                }
                None => format!(
                    "the FOON shows no way from {} {} through taking its skin off to the {} cut with a knife (it peels the {} from other states): the repair invents no steps",
                    if from.is_empty() {
                        "a".to_string()
                    } else {
                        format!("a {}", from.join(", "))
                    },
                    x.label,
                    x.label,
                    x.label,
                ),
            };
            out.push(InSkin {
                unit: m,
                message: format!(
                    "unit {} ({}) puts {} into the {} as it is, whole, halved or slit in its skin",
                    m + 1,
                    t.units[m].motion_node,
                    describe(x),
                    v,
                ),
                why,
            });
        }
    }
    out
}

/// Whether the tree's own unit that gave `x` to the move `m` took it in the
/// same states (a `remove` of the avocado's stone): the FOON's steps,
/// inserted before the move, would come after that work, which needs the
/// fruit opened first (the stone taken out of a closed avocado).
pub(crate) fn worked_on_in_place(t: &TreeFile, m: usize, x: &ObjectSpec) -> bool {
    let key = object_key(x);
    t.units[..m]
        .iter()
        .rev()
        .find(|u| u.output_nodes.iter().any(|o| object_key(o) == key))
        .is_some_and(|u| {
            u.input_nodes.iter().any(|i| {
                phrase_key(&i.label) == phrase_key(&x.label)
                    && state_set(&i.states) == state_set(&x.states)
            })
        })
}

/// The tree `t` with the FOON's steps `way` inserted before unit `m`, which
/// then moves the prepared fruit (its input `xi`) into the blender, as do
/// the later units that take it from there. Returns the tree, the move's
/// new index, the prepared fruit, and each step's motion and FOON line.
pub(crate) fn prepared(
    t: &TreeFile,
    m: usize,
    xi: usize,
    way: &[Step],
    f: &Foon,
) -> (TreeFile, usize, ObjectSpec, Vec<String>) {
    let x = t.units[m].input_nodes[xi].clone();
    let l = phrase_key(&x.label);
    let mut next = t.clone();
    let mut fruit = x.clone();
    let mut lines = Vec::new();
    for (j, s) in way.iter().enumerate() {
        let (unit, made) = step_unit(f, s, &fruit, &x.container);
        lines.push(format!(
            "{} ({})",
            f.motion_written(s.unit),
            f.locate(s.unit)
        ));
        insert_unit(&mut next, m + j, unit);
        fruit = made;
    }
    let k = m + way.len();
    // The move takes the prepared fruit, and it is so in the vessel
    // and in every later unit that takes it from there.
    next.units[k].input_nodes[xi] = fruit.clone();
    let old_in: Vec<ObjectSpec> = next.units[k]
        .output_nodes
        .iter()
        .filter(|o| phrase_key(&o.label) == l && o.ingredients.is_empty())
        .cloned()
        .collect();
    for u in &mut next.units[k..] {
        for o in u.input_nodes.iter_mut().chain(u.output_nodes.iter_mut()) {
            if phrase_key(&o.label) == l
                && o.ingredients.is_empty()
                && old_in.iter().any(|w| w.states == o.states)
                && o.container != x.container
            {
                o.states = fruit.states.clone();
            }
        }
    }
    (next, k, fruit, lines)
}

/// Prepares each fruit a tree blends in its skin through the FOON's own
/// units before the move that puts it into the blender; each only when the
/// tree checked after has no more faults, stays executable when it was, and
/// keeps its goal. Each is a fix in `fixes`; `c` is kept current.
pub fn peel_before_blend(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let f = rc.foon;
    let mut tries = 0;
    let mut m = 0;
    while m < t.units.len() {
        let mut done = false;
        for (xi, _v) in moved_into_a_blend(t, m, rc) {
            let x = t.units[m].input_nodes[xi].clone();
            let l = phrase_key(&x.label);
            let from = state_set(&x.states);
            let Some(way) = way_out_of_the_skin(f, &l, &from) else {
                continue;
            };
            if worked_on_in_place(t, m, &x) {
                continue;
            }
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            let (next, k, fruit, lines) = prepared(t, m, xi, &way, f);
            let d = check(&next, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            fixes.push(Fix {
                unit: m,
                line: t.lines.get(m).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "inserted before it the FOON's own preparation of {}: {}; unit {} ({}) now moves {} into the blender",
                    describe(&x),
                    lines.join(", then "),
                    k + 1,
                    t.units[m].motion_node,
                    describe(&fruit),
                ),
                reason: format!(
                    "unit {} ({}) puts {} into the blender in its skin, and the FOON goes on from there to take the skin off",
                    m + 1,
                    t.units[m].motion_node,
                    describe(&x),
                ),
            });
            *t = next;
            *c = d;
            m = k + 1;
            done = true;
            break;
        }
        if !done {
            m += 1;
        }
    }
}
