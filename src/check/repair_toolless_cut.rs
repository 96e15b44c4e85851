//! A state only a tool's work gives, given by a unit without the tool: the
//! toss that turns the beet's thin pieces `diced` (the judges of
//! `d5319c8`, case 02: a toss cannot dice). Every motion that gives the
//! state in the FOON takes a tool (a dice, a chop, a cut: a knife) and the
//! unit takes none and is of none of them; so the food comes out in the
//! states it came in, the ones the unit wrote over put back (`cut in
//! pieces`), and so in the later units. Only when the tree checked after
//! has no more faults and keeps its goal.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext};
use crate::check::repair_state::carry_on;
use crate::check::spelling::phrase_key;
use crate::check::transitions::TransitionModel;
use crate::check::tree::{FaultKind, TreeCheck, check, is_tool, motion_of};
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// The tool the FOON's units of `motion` take; for a motion with too few
/// units to learn one from, the tool of its first word's motion (`cut off
/// skin`: a cut's knife).
fn tool_of<'a>(model: &'a TransitionModel, motion: &str) -> Option<&'a str> {
    model.tool(motion).map(|(tool, _, _)| tool).or_else(|| {
        let head = motion.split(' ').next()?;
        (head != motion).then(|| model.tool(head).map(|(tool, _, _)| tool))?
    })
}

/// Mends each unit so found, first to last; each is a fix in `fixes`, each
/// rewritten object in `renamed`; `c` is kept current.
pub fn keep_the_cut(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
    renamed: &mut Vec<(ObjectSpec, ObjectSpec)>,
) {
    let model = rc.cx.model;
    let mut tries = 0;
    for k in 0..t.units.len() {
        let u = &t.units[k];
        let m = motion_of(u);
        for j in 0..u.output_nodes.len() {
            let u = &t.units[k];
            let o = &u.output_nodes[j];
            let label = phrase_key(&o.label);
            let Some(came) = u.input_nodes.iter().find(|i| phrase_key(&i.label) == label) else {
                continue;
            };
            let had: Vec<String> = came.states.iter().map(|s| phrase_key(s)).collect();
            let kept: Vec<String> = o.states.iter().map(|s| phrase_key(s)).collect();
            let Some(state) = kept.iter().find(|s| {
                if had.contains(s) {
                    return false;
                }
                let makers = model.motions_giving(&label, s);
                !makers.is_empty()
                    && !makers.contains(&m)
                    && makers.iter().all(|mk| {
                        tool_of(model, mk).is_some_and(|tool| {
                            !u.input_nodes.iter().any(|x| is_tool(&x.label, tool))
                        })
                    })
            }) else {
                continue;
            };
            if tries >= MAX_TRIES {
                return;
            }
            tries += 1;
            // The states it came in that the unit wrote over.
            let lost: Vec<String> = came
                .states
                .iter()
                .filter(|s| !kept.contains(&phrase_key(s)))
                .cloned()
                .collect();
            let state = state.clone();
            let mended = |x: &ObjectSpec| -> ObjectSpec {
                let mut new = x.clone();
                let Some(at) = new.states.iter().position(|s| phrase_key(s) == state) else {
                    return new;
                };
                new.states.remove(at);
                for (n, s) in lost.iter().enumerate() {
                    if !new.states.iter().any(|x| phrase_key(x) == phrase_key(s)) {
                        new.states.insert((at + n).min(new.states.len()), s.clone());
                    }
                }
                new
            };
            let old = o.clone();
            let mut with = t.clone();
            let mut renames = Vec::new();
            carry_on(&mut with, (k, j), (&label, &state), &mended, &mut renames);
            let d = check(&with, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            let written = old
                .states
                .iter()
                .find(|s| phrase_key(s) == state)
                .cloned()
                .unwrap_or_default();
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix: format!(
                    "wrote {} as {}, as it came in, and so in the later units: every motion that makes things `{written}` in the FOON does it with a tool the unit does not take",
                    describe(&old),
                    describe(&with.units[k].output_nodes[j])
                ),
                reason: format!(
                    "unit {} ({}) makes {} `{written}` with no tool",
                    k + 1,
                    t.units[k].motion_node,
                    old.label
                ),
            });
            renamed.extend(renames);
            *t = with;
            *c = d;
        }
    }
}
