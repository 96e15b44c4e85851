//! "Cannot be made because…": for a goal the kitchen cannot lead to, a short
//! derivation a person can follow, in the manner of pubgrub's reports —
//! causes first, each numbered, the conclusion last — the objects on which
//! every route fails, and the fewest objects whose addition to the kitchen
//! would make the goal possible.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::exact::cost::Free;
use crate::search::exact::optimal::minimal_plan_within;
use crate::search::reachability::Reachability;
use crate::search::relaxed::RelaxedTask;
use crate::util::csr::Csr;
use rustc_hash::FxHashMap;

/// Why a goal cannot be made. Structure only: `emit::why_not` words it.
#[derive(Clone, Debug)]
pub struct CannotMake {
    /// The goal that cannot be made.
    pub goal: ObjId,
    /// The derivation, causes first: each cause cites only earlier ones
    /// (or, where a cycle closes, one still being explained), and the last
    /// is the goal's. It holds the chain from the goal to every blocking
    /// object, each shared step once, as far as `MAX_CAUSES` allows.
    pub causes: Vec<Cause>,
    /// Objects that cannot be made on the chains left out (beyond
    /// `MAX_CAUSES`), not counting the blocking objects they lead to.
    pub hidden: usize,
    /// Blocking objects whose chains are left out (beyond `MAX_CAUSES`).
    pub unexplained: usize,
    /// Objects on which every route fails: one object of each part of the
    /// failure where every route ends (made by no unit, or a cycle that only
    /// its own objects could break), nearest the goal first, that object
    /// being a kitchen addition where the part holds one, else the part's
    /// object nearest the goal; then the additions in no such part.
    pub blockers: Vec<ObjId>,
    /// The fewest objects to add to the kitchen for the goal to become
    /// possible, when that was cheap to find.
    pub additions: Option<Vec<ObjId>>,
}

/// Why one object cannot be made.
#[derive(Clone, Debug)]
pub struct Cause {
    /// The object that cannot be made.
    pub object: ObjId,
    /// The units that make it, each with what it lacks; those that lead on
    /// to the derivation's other causes first. Empty when no unit makes it.
    pub units: Vec<Lack>,
}

/// A unit that makes the object being explained, and the required inputs
/// it lacks that the derivation follows.
#[derive(Clone, Debug)]
pub struct Lack {
    /// A unit that makes the object.
    pub unit: UnitId,
    /// A required input it lacks: the first that the derivation explains,
    /// or, when it explains none, the first that cannot be made.
    pub input: ObjId,
    /// How that input is accounted for.
    pub cite: Cite,
    /// The other required inputs it lacks that the derivation explains
    /// (they lead to other blocking objects), each with its citation.
    pub also: Vec<(ObjId, Cite)>,
}

impl Lack {
    /// Every input named, `input` first.
    pub fn needs(&self) -> impl Iterator<Item = (ObjId, Cite)> + '_ {
        std::iter::once((self.input, self.cite)).chain(self.also.iter().copied())
    }
}

/// How a lacking input is accounted for.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Cite {
    /// It is the object being explained: the unit needs its own output.
    Itself,
    /// By the cause at this index of `causes`.
    Cause(usize),
    /// It needs, in turn, the object being explained: a cycle (its cause
    /// comes later, or is being explained).
    Cycle,
    /// Not among the causes shown.
    Hidden,
}

/// At most this many causes are kept; the rest are counted.
pub const MAX_CAUSES: usize = 12;

/// What cannot be made on the way to the goal: every object that cannot
/// be made reached from the goal through every required input that each of
/// its makers lacks, in breadth-first order (node 0 is the goal), with the
/// shortest chain to each (its parent) and the edges object -> lacking input.
struct Failure {
    objects: Vec<ObjId>,
    node: FxHashMap<ObjId, u32>,
    parent: Vec<u32>,
    edges: Csr<u32>,
    /// Strongly connected component of each node ([`crate::util::scc`]).
    component: Vec<u32>,
}

const NO_PARENT: u32 = u32::MAX;

impl Failure {
    fn explore(p: &Problem, reach: &Reachability, goal: ObjId) -> Failure {
        let mut objects = vec![goal];
        let mut node = FxHashMap::default();
        node.insert(goal, 0u32);
        let mut parent = vec![NO_PARENT];
        let mut edges = Csr::new();
        let mut i = 0;
        while i < objects.len() {
            let o = objects[i];
            for &u in p.foon.producers(o) {
                for x in lacking(p, reach, u) {
                    let n = *node.entry(x).or_insert_with(|| {
                        objects.push(x);
                        parent.push(i as u32);
                        objects.len() as u32 - 1
                    });
                    edges.push(n);
                }
            }
            edges.end_row();
            i += 1;
        }
        let component = crate::util::scc::components(&edges);
        Failure {
            objects,
            node,
            parent,
            edges,
            component,
        }
    }

    /// One node of each part where every route ends: a strongly connected
    /// component with no edge out of it, represented by its node nearest
    /// the goal.
    fn ends(&self) -> Vec<u32> {
        let component = &self.component;
        let n_components = component.iter().map(|&c| c + 1).max().unwrap_or(0);
        let mut sink = vec![true; n_components as usize];
        for v in 0..self.objects.len() {
            for &w in self.edges.row(v) {
                if component[v] != component[w as usize] {
                    sink[component[v] as usize] = false;
                }
            }
        }
        let mut taken = vec![false; n_components as usize];
        (0..self.objects.len() as u32)
            .filter(|&v| {
                let c = component[v as usize] as usize;
                sink[c] && !std::mem::replace(&mut taken[c], true)
            })
            .collect()
    }

    /// The nodes of the shortest cycle from `t` back to `t` within its
    /// component, `t` first; just `t` when it lies on none.
    fn cycle(&self, t: u32) -> Vec<u32> {
        let c = self.component[t as usize];
        let mut from: FxHashMap<u32, u32> = FxHashMap::default();
        let mut queue = std::collections::VecDeque::from([t]);
        while let Some(v) = queue.pop_front() {
            for &w in self.edges.row(v as usize) {
                if w == t {
                    let mut out = vec![v];
                    let mut x = v;
                    while x != t {
                        x = from[&x];
                        out.push(x);
                    }
                    out.reverse();
                    return out;
                }
                if self.component[w as usize] == c && !from.contains_key(&w) {
                    from.insert(w, v);
                    queue.push_back(w);
                }
            }
        }
        vec![t]
    }

    /// The nodes of the shortest chain from the goal to `v`, `v` first.
    fn chain(&self, mut v: u32) -> Vec<u32> {
        let mut out = vec![v];
        while self.parent[v as usize] != NO_PARENT {
            v = self.parent[v as usize];
            out.push(v);
        }
        out
    }
}

/// The required inputs of `u` that cannot be made, in order, each once.
fn lacking(p: &Problem, reach: &Reachability, u: UnitId) -> Vec<ObjId> {
    let mut out: Vec<ObjId> = Vec::new();
    // Repeats told by a scan while the list is short, by a set past that (a
    // unit of 200,000 missing inputs took seconds to scan).
    let mut seen: rustc_hash::FxHashSet<ObjId> = Default::default();
    for &i in p.required(u) {
        if reach.can_make(i) {
            continue;
        }
        let new = if out.len() < 32 {
            !out.contains(&i)
        } else {
            if seen.is_empty() {
                seen.extend(out.iter().copied());
            }
            seen.insert(i)
        };
        if new {
            out.push(i);
        }
    }
    out
}

/// Explains why `goal`, which the kitchen cannot lead to, cannot be made.
pub fn cannot_make(p: &Problem, reach: &Reachability, goal: ObjId) -> CannotMake {
    let failure = Failure::explore(p, reach, goal);
    let additions = kitchen_additions(p, reach, goal);
    let ends = failure.ends();
    // The chains to show: the additions' first (what a user would act on),
    // then the other ends, nearest first; a chain shares what it can with
    // those before it, and one that does not fit is counted.
    // (Membership by flags, not by searching the list: a unit of 40,000
    // missing inputs has as many ends.)
    let n = failure.objects.len();
    let mut targets: Vec<u32> = Vec::new();
    let mut is_target = vec![false; n];
    for &o in additions.iter().flatten() {
        if let Some(&v) = failure.node.get(&o)
            && !std::mem::replace(&mut is_target[v as usize], true)
        {
            targets.push(v);
        }
    }
    for &v in &ends {
        if !std::mem::replace(&mut is_target[v as usize], true) {
            targets.push(v);
        }
    }
    let mut shown = vec![false; n];
    shown[0] = true;
    let mut n_shown = 1;
    let mut left_out: Vec<u32> = Vec::new();
    for &t in &targets {
        // The chain, and the cycle that closes at its end where there is
        // one (so that the derivation says why the last object cannot be
        // made either); the chain alone where both do not fit.
        let chain = failure.chain(t);
        let with_cycle: Vec<u32> = chain.iter().copied().chain(failure.cycle(t)).collect();
        let fits = [with_cycle, chain].into_iter().find_map(|nodes| {
            let mut new: Vec<u32> = nodes.into_iter().filter(|&v| !shown[v as usize]).collect();
            new.sort_unstable();
            new.dedup();
            (n_shown + new.len() <= MAX_CAUSES).then_some(new)
        });
        match fits {
            Some(new) => {
                n_shown += new.len();
                for v in new {
                    shown[v as usize] = true;
                }
            }
            None => left_out.push(t),
        }
    }
    // What the chains left out pass through, beyond their blocking objects.
    let mut counted = shown.clone();
    let mut hidden = 0;
    for &t in &left_out {
        counted[t as usize] = true;
        for v in failure.chain(t).into_iter().skip(1) {
            if !std::mem::replace(&mut counted[v as usize], true) {
                hidden += 1;
            }
        }
    }
    let causes = derivation(p, reach, &failure, &shown);
    // One object of each part where every route ends: an addition where the
    // part holds one (fried rice's two bottles of water are one cycle, and
    // the addition is the opened one), else its object nearest the goal.
    let mut first_addition: rustc_hash::FxHashMap<u32, ObjId> = Default::default();
    for &o in additions.iter().flatten() {
        if let Some(&w) = failure.node.get(&o) {
            first_addition
                .entry(failure.component[w as usize])
                .or_insert(o);
        }
    }
    let mut blockers: Vec<ObjId> = ends
        .iter()
        .map(|&v| {
            let part = failure.component[v as usize];
            first_addition
                .get(&part)
                .copied()
                .unwrap_or(failure.objects[v as usize])
        })
        .collect();
    let mut is_blocker: rustc_hash::FxHashSet<ObjId> = blockers.iter().copied().collect();
    for &o in additions.iter().flatten() {
        if is_blocker.insert(o) {
            blockers.push(o);
        }
    }
    CannotMake {
        goal,
        causes,
        hidden,
        unexplained: left_out.len(),
        blockers,
        additions,
    }
}

/// The causes of the `shown` objects, in the post-order of a depth-first
/// walk from the goal over the shown objects: each object comes after the
/// objects it cites, except where a cycle closes.
fn derivation(p: &Problem, reach: &Reachability, failure: &Failure, shown: &[bool]) -> Vec<Cause> {
    let n = failure.objects.len();
    let mut place: Vec<Option<usize>> = vec![None; n];
    let mut on_stack = vec![false; n];
    let mut causes: Vec<Cause> = Vec::new();
    // (node, position in its edge row)
    let mut work: Vec<(u32, usize)> = vec![(0, 0)];
    on_stack[0] = true;
    while let Some(&mut (v, ref mut i)) = work.last_mut() {
        let row = failure.edges.row(v as usize);
        if *i < row.len() {
            let w = row[*i] as usize;
            *i += 1;
            if shown[w] && place[w].is_none() && !on_stack[w] {
                on_stack[w] = true;
                work.push((w as u32, 0));
            }
            continue;
        }
        work.pop();
        on_stack[v as usize] = false;
        let o = failure.objects[v as usize];
        let cite = |x: ObjId| -> Option<Cite> {
            if x == o {
                return Some(Cite::Itself);
            }
            let w = *failure.node.get(&x)? as usize;
            if !shown[w] {
                return None;
            }
            Some(match place[w] {
                Some(k) => Cite::Cause(k),
                None => Cite::Cycle,
            })
        };
        let mut units: Vec<Lack> = p
            .foon
            .producers(o)
            .iter()
            .filter_map(|&u| {
                let lacks = lacking(p, reach, u);
                let first = *lacks.first()?;
                let named: Vec<(ObjId, Cite)> = lacks
                    .iter()
                    .filter_map(|&x| cite(x).map(|c| (x, c)))
                    .collect();
                let mut named = named.into_iter();
                let (input, cite) = named.next().unwrap_or((first, Cite::Hidden));
                Some(Lack {
                    unit: u,
                    input,
                    cite,
                    also: named.collect(),
                })
            })
            .collect();
        // Units that lead on to other causes first, so that a bound on the
        // units named never cuts a chain.
        units.sort_by_key(|l| !l.needs().any(|(_, c)| matches!(c, Cite::Cause(_))));
        place[v as usize] = Some(causes.len());
        causes.push(Cause { object: o, units });
    }
    causes
}

/// Beyond this many units relevant to the goal, additions are not sought.
pub const ADDITIONS_LIMIT: usize = 5_000;

/// Nor when finding the fewest takes more than this many steps of the exact
/// search (about a tenth of a second in a release build; the goals of the
/// shared data take at most 230 000): on a tangle of cycles below the limit
/// above the landmarks can be as many as the objects, each costing a pass
/// over the task, which took minutes for 1 600 objects and 4 800 units.
const ADDITIONS_BUDGET: u64 = 40_000_000;

/// The fewest kitchen additions that make `goal` possible: the optimal plan
/// of the delete-free task in which every unit is free and putting an
/// object in the kitchen costs 1 (a tie-break towards fewer units, units at
/// 1e-6, made the search prove the fewest units among all the fewest
/// additions: 180 ms for two dishes of the shared FOON instead of 1 ms).
/// What may be put there: objects that no unit makes, and objects that can only be made from themselves (they lie
/// on a cycle of objects that cannot be made) — things a kitchen could
/// stock, not the goal or a half-made dish, either of which would trivially
/// do.
fn kitchen_additions(p: &Problem, reach: &Reachability, goal: ObjId) -> Option<Vec<ObjId>> {
    let mut task = RelaxedTask::build_within(p, goal, |_| true, &Free, ADDITIONS_LIMIT)?;
    let on_cycle = on_unreachable_cycle(&task, reach);
    let buyable: Vec<bool> = task
        .facts
        .iter()
        .enumerate()
        .map(|(f, &o)| o != goal && (on_cycle[f] || p.foon.producers(o).is_empty()))
        .collect();
    task.add_purchases(1.0, &buyable);
    if !closure_reaches_goal(&task) {
        return None;
    }
    let (plan, _, proven) = minimal_plan_within(&task, ADDITIONS_BUDGET);
    if !proven {
        return None;
    }
    Some(task.purchased(&plan))
}

/// Which facts lie on a cycle of facts that cannot be made (each needs,
/// through the units that make it, another fact of the cycle): Tarjan's
/// strongly connected components ([`crate::util::scc`]).
pub(crate) fn on_unreachable_cycle(task: &RelaxedTask, reach: &Reachability) -> Vec<bool> {
    let n = task.n_facts();
    let dead = |f: u32| !reach.can_make(task.facts[f as usize]);
    // Edges fact -> the unmakeable facts its makers need.
    let mut pairs = Vec::new();
    for a in 0..task.units.len() {
        for &f in task.add.row(a) {
            if dead(f) {
                for &g in task.pre.row(a) {
                    if dead(g) {
                        pairs.push((f, g));
                    }
                }
            }
        }
    }
    crate::util::scc::on_cycle(&crate::util::csr::Csr::from_pairs(n, &pairs))
}

pub(crate) fn closure_reaches_goal(task: &RelaxedTask) -> bool {
    let mut c = crate::search::relaxed::Closure::new(task);
    for a in 0..task.n_actions() as u32 {
        c.allow(a, true);
    }
    c.goal_reached()
}
