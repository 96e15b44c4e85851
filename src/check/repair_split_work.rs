//! A unit that writes a second piece of work its motion never does: a
//! rinse that gives the beet `washed, peeled` (the judges of `d5319c8`,
//! case 02: a rinse cannot peel). The checker takes the step from the
//! lab's state list (a washed beet is then peeled), so it flags nothing;
//! but the FOON's rinses never peel. The unit keeps its own change (the
//! beet washed) and a unit of the motion the FOON does that work with (a
//! peel, with its tool) comes right after, taking what the unit now gives
//! and giving what it gave; where the FOON goes from the one motion to the
//! other only through a pick-and-place (onto the cutting board), that
//! placing comes between. The dish is the same; the step a cook does is
//! written. Only when the tree checked after has no more faults and keeps
//! its goal.

use crate::check::describe::brief as describe;
use crate::check::repair::{Fix, RepairContext, insert_unit};
use crate::check::repair_transfer::bridge_with_place;
use crate::check::spelling::phrase_key;
use crate::check::tree::{FaultKind, TreeCheck, check, is_tool, motion_of};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::object::ObjectSpec;
use crate::util::intern::normalize;
use rustc_hash::FxHashSet;

/// Trial checks of the whole tree at most: bounded for trees of thousands
/// of units.
const MAX_TRIES: usize = 16;

/// Splits each unit so found, first to last; each split is a fix in
/// `fixes`, and `c` is kept current.
pub fn split_the_work(
    t: &mut TreeFile,
    c: &mut TreeCheck,
    rc: RepairContext,
    fixes: &mut Vec<Fix>,
) {
    let mut tries = 0;
    let mut k = 0;
    while k < t.units.len() && tries < MAX_TRIES {
        if let Some((next, d, fix)) = split(t, c, k, rc, &mut tries) {
            fixes.push(Fix {
                unit: k,
                line: t.lines.get(k).copied().unwrap_or(0),
                kind: FaultKind::Transition,
                fix,
                reason: format!(
                    "unit {} ({}) does work its motion never does in the FOON",
                    k + 1,
                    t.units[k].motion_node
                ),
            });
            *t = next;
            *c = d;
            // The new units come next; each does one piece of work.
            k += 1;
        }
        k += 1;
    }
}

/// The tree with unit `k` split, its check and the fix's words: an output
/// of `k` gains, beside a state `k`'s motion gives in the FOON, exactly one
/// state it never gives any object, and another motion that the FOON or
/// the lab's lists show after `k`'s gives that state.
fn split(
    t: &TreeFile,
    c: &TreeCheck,
    k: usize,
    rc: RepairContext,
    tries: &mut usize,
) -> Option<(TreeFile, TreeCheck, String)> {
    let model = rc.cx.model;
    let u = &t.units[k];
    let m = motion_of(u);
    let gives = model.gives_anything(&m);
    if gives.is_empty() || model.mostly_moves(&m) {
        return None;
    }
    for (j, o) in u.output_nodes.iter().enumerate() {
        let label = phrase_key(&o.label);
        let Some(came) = u.input_nodes.iter().find(|i| phrase_key(&i.label) == label) else {
            continue;
        };
        let had: Vec<String> = came.states.iter().map(|s| phrase_key(s)).collect();
        let gained: Vec<(usize, String)> = o
            .states
            .iter()
            .enumerate()
            .map(|(n, s)| (n, phrase_key(s)))
            .filter(|(_, s)| !had.contains(s))
            .collect();
        let (own, other): (Vec<_>, Vec<_>) = gained.iter().partition(|(_, s)| gives.contains(s));
        let [(at, state)] = other.as_slice() else {
            continue;
        };
        if own.is_empty() {
            continue;
        }
        for m2 in model.motions_giving(&label, state) {
            if m2 == m || model.mostly_moves(&m2) {
                continue;
            }
            if *tries >= MAX_TRIES {
                return None;
            }
            *tries += 1;
            let mut first = o.clone();
            first.states.remove(*at);
            let mut input_nodes = vec![first.clone()];
            if let Some((tool, _, _)) = model.tool(&m2) {
                // The tree's own tool, else one at hand.
                let own_tool = t
                    .units
                    .iter()
                    .flat_map(|v| v.input_nodes.iter())
                    .find(|x| is_tool(&x.label, tool) && x.ingredients.is_empty())
                    .cloned();
                input_nodes.push(own_tool.unwrap_or_else(|| ObjectSpec {
                    label: tool.to_string(),
                    ..ObjectSpec::default()
                }));
            } else if let Some(own_tool) = own_tool_the_foon_uses(t, rc, &m2) {
                input_nodes.push(own_tool);
            }
            let work = ListedUnit {
                input_nodes,
                motion_node: model.spelled(&m2).to_string(),
                output_nodes: vec![o.clone()],
            };
            let mut with = t.clone();
            with.units[k].output_nodes[j] = first.clone();
            insert_unit(&mut with, k + 1, work);
            let motion = with.units[k + 1].motion_node.clone();
            // Where the FOON goes from the one motion to the other only
            // through a pick-and-place (a rinse, onto the board, a peel),
            // that placing comes between.
            let bridged = if model.follows(&m, &m2) {
                String::new()
            } else {
                match bridge_with_place(&mut with, k + 1, &first, model) {
                    Some(why) => format!("; {why}"),
                    None => continue,
                }
            };
            let d = check(&with, rc.cx);
            if !d.no_worse_keeping_goal(c) {
                continue;
            }
            let fix = format!(
                "unit {} now gives {}, and a new unit ({motion}) takes it and gives {}: the FOON's `{}` makes nothing `{}`, and its `{motion}` does{bridged}",
                k + 1,
                describe(&first),
                describe(o),
                u.motion_node,
                o.states[*at],
            );
            return Some((with, d, fix));
        }
    }
    None
}

/// For a motion the FOON does with no one tool (most of its peels are by
/// hand; 7 of 32 take a knife, 9 a peeler): the tree's own tool, one a
/// unit of the tree takes as its motion's tool (the cut's knife), that
/// some FOON unit of the motion takes too. A beet is not peeled by hand.
fn own_tool_the_foon_uses(t: &TreeFile, rc: RepairContext, motion: &str) -> Option<ObjectSpec> {
    let f = rc.foon;
    let taken: FxHashSet<String> = f
        .unit_ids()
        .filter(|&u| normalize(f.motion_name(u)) == motion)
        .flat_map(|u| {
            f.inputs(u)
                .iter()
                .map(|&x| phrase_key(&f.object(x).to_spec(&f.names).label))
        })
        .collect();
    t.units.iter().find_map(|v| {
        let (tool, _, _) = rc.cx.model.tool(&motion_of(v))?;
        v.input_nodes
            .iter()
            .find(|x| {
                is_tool(&x.label, tool)
                    && x.ingredients.is_empty()
                    && taken.contains(&phrase_key(&x.label))
            })
            .cloned()
    })
}
