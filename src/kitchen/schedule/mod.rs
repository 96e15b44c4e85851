//! Who does what, and when: the schedule of a tree's units over a few
//! agents (a robot and a person, two arms) with the least makespan, exact,
//! and jointly with the choice of tree (`docs/schedule.md`).
//!
//! A unit may start once the units making its inputs have finished, on an
//! agent that can do its motion, and not while another unit handles one of
//! its containers (an object's `in [...]` place, or an object that is such
//! a place). [`solve`] schedules one tree by branch and bound; [`trees`]
//! searches the trees. Both spend one budget of search nodes and poll
//! Ctrl-C and the thread's deadline; an answer cut short says so, with the
//! lower bound that is proven.

pub mod agents;
pub mod loads;
pub mod one_machine;
pub mod quick;
pub mod shapes;
pub mod solve;
#[cfg(test)]
mod solve_oracle;
pub mod trees;

pub use agents::Agent;

use crate::model::graph::UnitId;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::rates::{Performer, Rates};
use crate::model::tree::Verdict;
use crate::search::meal::{MealCannotMake, why_not};
use crate::search::reachability::Reachability;
use crate::util::intern::Sym;
use quick::Quick;
use rustc_hash::{FxHashMap, FxHashSet};
use shapes::Shapes;
use solve::{Budget, CANNOT, Instance, Solved};
use std::time::Instant;
use trees::Choice;

/// The most units a tree to schedule may hold: the walk over trees and the
/// schedule's search go one call deeper per unit (docs/limits.md).
pub const MAX_UNITS: usize = 1_000;

/// A tree past [`MAX_UNITS`] units: refused, not scheduled.
#[derive(Clone, Copy, Debug)]
pub struct TooLarge;

/// The memory a schedule of `p` may take, in bytes, before it starts: the
/// trees' walk keeps a list of open objects per level and the schedule's
/// search a state per placed unit, so it grows with the square of the
/// units a tree can hold (the runnable units, at most [`MAX_UNITS`]).
pub fn memory_bytes(p: &Problem) -> u64 {
    let n = p.foon.unit_ids().count().min(MAX_UNITS) as u64;
    n * n * 16 + n * 4096 + (1 << 20)
}

/// The search nodes a schedule may spend unless told otherwise: the
/// shared goals need far fewer (docs/benchmarks.md), and this many end
/// within seconds in a release build.
pub const DEFAULT_NODES: u64 = 300_000;

/// The nodes each tree may spend in the joint search's passes: the first
/// solves most trees outright, few enough that a hard tree met first does
/// not eat the budget before an easier, shorter one is seen; each later
/// pass, with the shorter incumbent, gives more, and the last has no cap.
const PASS_NODES: [u64; 4] = [256, 4_096, 65_536, u64::MAX];

/// Which trees to schedule.
#[derive(Clone, Debug, PartialEq)]
pub enum TreeChoice {
    /// Every tree that makes the goals: the shortest schedule of any.
    Best,
    /// This tree's units only.
    Given(Vec<UnitId>),
}

/// What to schedule and how.
#[derive(Clone, Debug)]
pub struct Request {
    /// The agents, at least one.
    pub agents: Vec<Agent>,
    /// The tree, or every tree.
    pub tree: TreeChoice,
    /// When given, who performs each unit is fixed: these units by a
    /// person, the others by a robot (the `--human-steps` answer).
    pub human: Option<Vec<UnitId>>,
    /// Search nodes the whole search may spend.
    pub nodes: u64,
}

/// One unit in the schedule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Slot {
    /// The unit.
    pub unit: UnitId,
    /// Index of its agent in the request's agents.
    pub agent: usize,
    /// Start, in milliseconds from the first start.
    pub start: u64,
    /// End, in milliseconds.
    pub end: u64,
    /// Indices (in the schedule's slots) of the units whose outputs it
    /// needs.
    pub after: Vec<usize>,
    /// The containers it handles.
    pub containers: Vec<String>,
}

/// A schedule of one tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    /// The units, by start (then agent).
    pub slots: Vec<Slot>,
    /// The latest end, in milliseconds.
    pub makespan: u64,
    /// The product of each unit's success rate by its agent.
    pub probability: f64,
}

/// A schedule found, with what is proven of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Planned {
    /// The best schedule found.
    pub schedule: Schedule,
    /// A proven lower bound on every schedule of every tree searched
    /// (equal to the makespan when `proven`), in milliseconds.
    pub lower_bound: u64,
    /// The schedule is optimal (over every tree, when the trees were
    /// searched): the search ended by itself, or the bound it proved
    /// equals the makespan.
    pub proven: bool,
    /// Trees scheduled (the others were cut by the bound): in a joint
    /// search of several passes, the most that one pass scheduled.
    pub trees: usize,
    /// Search nodes spent.
    pub nodes: u64,
}

/// What a schedule request gave.
#[derive(Clone, Debug)]
pub enum ScheduleOutcome {
    /// A schedule.
    Scheduled(Planned),
    /// Some goal cannot be made.
    CannotMake(MealCannotMake),
    /// The units (of the given tree, or of every tree) that no agent can
    /// do, or the given tree cannot run (its units need each other);
    /// empty when every agent can do every unit and no tree that makes the
    /// goals can be put in order.
    Unschedulable(Vec<UnitId>),
    /// The budget ran out (or the search was stopped) before any schedule
    /// was found.
    OutOfBudget {
        /// Nodes spent.
        nodes: u64,
    },
}

/// The answer.
#[derive(Clone, Debug)]
pub struct ScheduleAnswer {
    /// The goals, each once.
    pub goals: Vec<ObjectSpec>,
    /// The agents.
    pub agents: Vec<Agent>,
    /// Whether every tree was searched (rather than one given).
    pub joint: bool,
    /// What came of it.
    pub outcome: ScheduleOutcome,
    /// Ctrl-C (or the server's time limit) stopped the search, not the
    /// budget: a schedule found is then not proven, for that reason.
    pub interrupted: bool,
    /// Time of the whole search, in seconds.
    pub seconds: f64,
}

/// Schedules `goals` (one, or a meal) as `req` asks, `rates` giving the
/// robot's and a person's success rates.
pub fn run(
    p: &Problem,
    goals: &[(ObjId, ObjectSpec)],
    rates: &Rates,
    req: &Request,
) -> Result<ScheduleAnswer, TooLarge> {
    let start = Instant::now();
    let mut ids: Vec<ObjId> = Vec::new();
    let mut specs = Vec::new();
    for (g, s) in goals {
        if !ids.contains(g) {
            ids.push(*g);
            specs.push(s.clone());
        }
    }
    let _polling = crate::util::interrupt::polling();
    let (outcome, interrupted) = on_search_stack(|| outcome(p, &ids, rates, req))?;
    Ok(ScheduleAnswer {
        goals: specs,
        agents: req.agents.clone(),
        joint: req.tree == TreeChoice::Best,
        outcome,
        interrupted,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The stack of the thread a schedule is searched on: the walk over trees
/// and, inside its deepest call, the search over start orders each go one
/// call deeper per unit, and at [`MAX_UNITS`] a debug build needs more than
/// a spawned thread's default 2 MiB (docs/limits.md). Only the part the
/// calls reach is ever used.
const SEARCH_STACK: usize = 64 << 20;

/// Runs `f` on a thread of [`SEARCH_STACK`] bytes, under the caller's
/// deadline (Ctrl-C's flag is the process's); on the caller's own thread
/// when no thread can be made.
fn on_search_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let deadline = crate::util::interrupt::deadline();
    let run = move || match deadline {
        Some(d) => crate::util::interrupt::with_deadline(d, f),
        None => f(),
    };
    let slot = std::sync::Mutex::new(Some(run));
    let taken = || slot.lock().ok().and_then(|mut r| r.take());
    let done = std::thread::scope(|s| {
        let worker = std::thread::Builder::new()
            .name("schedule".into())
            .stack_size(SEARCH_STACK)
            .spawn_scoped(s, || taken().map(|run| run()));
        match worker {
            Ok(h) => match h.join() {
                Ok(v) => v,
                Err(panic) => std::panic::resume_unwind(panic),
            },
            Err(_) => None,
        }
    });
    match done {
        Some(v) => v,
        // The thread could not be made: here, as before.
        None => taken().expect("the search not yet run")(),
    }
}

/// Each unit's duration on each agent, [`CANNOT`] where the agent cannot
/// do it or the fixed assignment gives it to another kind.
struct Durations<'a> {
    p: &'a Problem,
    req: &'a Request,
    human: Option<FxHashSet<UnitId>>,
    /// Each (unit, agent)'s duration once looked up: the walk over trees
    /// asks for the same ones at every node, by motion name.
    known: Vec<std::cell::Cell<u64>>,
}

/// A duration not looked up yet (no duration is this long: at most 10^6 s).
const UNKNOWN: u64 = u64::MAX - 1;

impl Durations<'_> {
    fn of(&self, u: UnitId, a: usize) -> u64 {
        let k = u.0 as usize * self.req.agents.len() + a;
        match self.known.get(k).map(std::cell::Cell::get) {
            Some(UNKNOWN) => {
                let d = self.look_up(u, a);
                self.known[k].set(d);
                d
            }
            Some(d) => d,
            None => self.look_up(u, a),
        }
    }

    fn look_up(&self, u: UnitId, a: usize) -> u64 {
        let agent = &self.req.agents[a];
        if let Some(h) = &self.human {
            let kind = if h.contains(&u) {
                Performer::Human
            } else {
                Performer::Robot
            };
            if agent.kind != kind {
                return CANNOT;
            }
        }
        agent.duration(self.p, u).unwrap_or(CANNOT)
    }

    fn fastest(&self, u: UnitId) -> u64 {
        (0..self.req.agents.len())
            .map(|a| self.of(u, a))
            .min()
            .unwrap_or(CANNOT)
    }
}

/// Schedules as [`run`] does, and tells whether Ctrl-C stopped it;
/// [`TooLarge`] for a tree past [`MAX_UNITS`].
fn outcome(
    p: &Problem,
    goals: &[ObjId],
    rates: &Rates,
    req: &Request,
) -> Result<(ScheduleOutcome, bool), TooLarge> {
    if let TreeChoice::Given(units) = &req.tree
        && units.len() > MAX_UNITS
    {
        return Err(TooLarge);
    }
    let mut too_large = false;
    let mut budget = Budget::new(req.nodes);
    let o = outcome_of(p, goals, rates, req, &mut budget, &mut too_large);
    if too_large {
        Err(TooLarge)
    } else {
        Ok((o, budget.interrupted))
    }
}

fn outcome_of(
    p: &Problem,
    goals: &[ObjId],
    rates: &Rates,
    req: &Request,
    budget: &mut Budget,
    too_large: &mut bool,
) -> ScheduleOutcome {
    let reach = Reachability::compute(p);
    let dur = Durations {
        p,
        req,
        human: req.human.as_ref().map(|h| h.iter().copied().collect()),
        known: (0..p.foon.unit_ids().count() * req.agents.len())
            .map(|_| std::cell::Cell::new(UNKNOWN))
            .collect(),
    };
    match &req.tree {
        TreeChoice::Given(units) => {
            let Some(choice) = given_choice(p, goals, units) else {
                return ScheduleOutcome::Unschedulable(units.clone());
            };
            let (inst, names) = instance(p, &choice, &dur);
            let cannot: Vec<UnitId> = choice
                .units
                .iter()
                .copied()
                .filter(|&u| dur.fastest(u) == CANNOT)
                .collect();
            if !cannot.is_empty() {
                return ScheduleOutcome::Unschedulable(cannot);
            }
            let Some(lower) = inst.lower_bound() else {
                return ScheduleOutcome::Unschedulable(units.clone());
            };
            let (best, complete) = inst.solve(None, budget);
            match best {
                Some(s) => ScheduleOutcome::Scheduled(Planned {
                    lower_bound: if complete { s.makespan } else { lower },
                    schedule: schedule_of(p, rates, req, &choice, &inst, &names, &s),
                    // Stopped short at a schedule its bound reaches.
                    proven: complete || lower == s.makespan,
                    trees: 1,
                    nodes: budget.visited,
                }),
                None => ScheduleOutcome::OutOfBudget {
                    nodes: budget.visited,
                },
            }
        }
        TreeChoice::Best => {
            if let Some(why) = why_not(p, &reach, goals) {
                return ScheduleOutcome::CannotMake(why);
            }
            let fastest = |u: UnitId| dur.fastest(u);
            let earliest = trees::earliest(p, &reach, &fastest);
            // Over every tree, no schedule ends before its goals can be had.
            let floor = goals
                .iter()
                .filter(|g| !p.in_kitchen(**g))
                .map(|g| earliest.get(g).copied().unwrap_or(CANNOT))
                .max()
                .unwrap_or(0);
            if floor == CANNOT {
                // Made only by units no agent can do.
                let cannot = p
                    .foon
                    .unit_ids()
                    .filter(|&u| reach.unit_can_run(u) && fastest(u) == CANNOT)
                    .collect();
                return ScheduleOutcome::Unschedulable(cannot);
            }
            // The fewest units any tree of the goals holds is at least its
            // longest chain of makers: refused before the walk when past
            // the bound, as the walk would find only slowly.
            let one = |u: UnitId| if fastest(u) == CANNOT { CANNOT } else { 1 };
            let depth = trees::earliest(p, &reach, &one);
            if goals
                .iter()
                .filter(|g| !p.in_kitchen(**g))
                .any(|g| depth.get(g).is_some_and(|&d| d > MAX_UNITS as u64))
            {
                *too_large = true;
                return ScheduleOutcome::OutOfBudget { nodes: 0 };
            }
            let dur_on = |u: UnitId, a: usize| dur.of(u, a);
            let rate_on = |u: UnitId, a: usize| req.agents[a].rate(rates, p, u);
            let shapes = Shapes::new(p, req.agents.len(), &dur_on, &rate_on);
            let mut best: Option<(Choice, Instance, Vec<String>, Solved)> = None;
            let best_makespan = std::cell::Cell::new(CANNOT);
            let mut trees_done = 0usize;
            // Passes of growing caps per tree (PASS_NODES), so that a short
            // schedule of a later tree can cut a hard earlier one. A pass
            // that saw every tree also bounds them all: each tree is
            // solved, cut by the bound, or no shorter than its own bound.
            let mut over_every_tree: Option<u64> = None;
            let mut complete = false;
            let quick =
                std::cell::RefCell::new(Quick::new(p, &fastest, &earliest, req.agents.len()));
            // The trees a pass searched to the end: the incumbent only
            // falls, so a later pass has nothing to find in them.
            let mut finished: FxHashSet<TreeKey> = FxHashSet::default();
            // The instances searched to the end or cut by their bound, in
            // any pass: none has a schedule below the incumbent.
            let mut solved_instances: FxHashSet<Instance> = FxHashSet::default();
            for cap in PASS_NODES {
                // The instances this pass stopped short of the end, each
                // with the incumbent it was searched below.
                let mut short_instances: FxHashMap<Instance, u64> = FxHashMap::default();
                let mut scheduled = 0usize;
                let mut short = false;
                let mut open_bound = CANNOT;
                let seen = {
                    // The quick bound at each partial tree, then, where it
                    // leaves the tree, the heads of its own instance: the
                    // full bound (tails, loads, Carlier's too) cut few of
                    // those the quick one left, at many times its cost
                    // (docs/benchmarks.md); the heads alone cut most of
                    // macaroni and cheese's.
                    let mut cut = |c: &Choice| {
                        let mut q = quick.borrow_mut();
                        q.bound(c) >= best_makespan.get()
                            || partial_bound(p, c, &dur, &q) >= best_makespan.get()
                    };
                    let mut visit = |c: &Choice, budget: &mut Budget| {
                        let key = tree_key(c);
                        if finished.contains(&key)
                            || quick.borrow_mut().bound(c) >= best_makespan.get()
                        {
                            return true;
                        }
                        // A tree's instance and its own bounds cost about
                        // a node per unit: counted, so that trees cut by
                        // them, or met before, still spend the budget and
                        // the search's time stays bounded.
                        if !budget.spend(c.units.len() as u64) {
                            return false;
                        }
                        let (inst, names) = instance(p, c, &dur);
                        // The same instance as a tree met before (other
                        // makers of the same durations, orders and
                        // containers in the same unit order) has the same
                        // schedules: searched to the end or cut, it has
                        // nothing below the incumbent, which only falls;
                        // stopped short in this pass below the same
                        // incumbent, its search would be the same and its
                        // bound is already counted.
                        if solved_instances.contains(&inst)
                            || short_instances.get(&inst) == Some(&best_makespan.get())
                        {
                            return true;
                        }
                        let Some(bounds) = inst
                            .bounds_below(best_makespan.get())
                            .filter(|b| b.lower < best_makespan.get())
                        else {
                            solved_instances.insert(inst);
                            return true;
                        };
                        let lb = bounds.lower;
                        scheduled += 1;
                        let inst_key = inst.clone();
                        let below = best_makespan.get();
                        // One budget pays for the trees and their schedules.
                        let (found, done) =
                            inst.solve_bounded(&bounds, Some(best_makespan.get()), budget, cap);
                        if let Some(s) = found {
                            best_makespan.set(s.makespan);
                            best = Some((c.clone(), inst, names, s));
                        }
                        if done {
                            finished.insert(key);
                            solved_instances.insert(inst_key);
                        } else {
                            short = true;
                            open_bound = open_bound.min(lb);
                            short_instances.insert(inst_key, below);
                        }
                        !budget.stopped
                    };
                    trees::each_tree(
                        p, &reach, goals, &earliest, &fastest, &shapes, budget, &mut cut,
                        &mut visit,
                    )
                };
                // The most trees one pass scheduled.
                trees_done = trees_done.max(scheduled);
                if seen {
                    let b = open_bound.min(best_makespan.get());
                    over_every_tree = Some(over_every_tree.map_or(b, |o| o.max(b)));
                }
                complete = seen && !short;
                if complete || !seen {
                    break;
                }
            }
            *too_large = budget.too_large;
            let mut proven = complete;
            match best {
                Some((choice, inst, names, s)) => {
                    let schedule = schedule_of(p, rates, req, &choice, &inst, &names, &s);
                    let lower_bound = if proven {
                        s.makespan
                    } else {
                        over_every_tree.unwrap_or(floor).max(floor).min(s.makespan)
                    };
                    // Stopped short, but every tree left unfinished has a
                    // bound no lower than the schedule found: optimal.
                    proven |= lower_bound == s.makespan;
                    ScheduleOutcome::Scheduled(Planned {
                        lower_bound,
                        schedule,
                        proven,
                        trees: trees_done,
                        nodes: budget.visited,
                    })
                }
                None if proven => {
                    let cannot = p
                        .foon
                        .unit_ids()
                        .filter(|&u| reach.unit_can_run(u) && fastest(u) == CANNOT)
                        .collect();
                    ScheduleOutcome::Unschedulable(cannot)
                }
                None => ScheduleOutcome::OutOfBudget {
                    nodes: budget.visited,
                },
            }
        }
    }
}

/// A given tree as a choice: each needed object's maker is the tree's unit
/// that makes it earliest in the tree's execution order. `None` when the
/// tree cannot run or does not make the goals.
fn given_choice(p: &Problem, goals: &[ObjId], units: &[UnitId]) -> Option<Choice> {
    let order = match crate::search::meal::meal_verdict(p, goals, units) {
        Verdict::Executable { order } => order,
        Verdict::Blocked(_) => return None,
    };
    let mut c = Choice::default();
    for &u in &order {
        for &o in p.foon.made(u) {
            if !p.in_kitchen(o) && !p.required(u).contains(&o) {
                c.maker.entry(o).or_insert(u);
            }
        }
        c.units.push(u);
    }
    goals
        .iter()
        .all(|g| p.in_kitchen(*g) || c.maker.contains_key(g))
        .then_some(c)
}

/// The containers of the tree: every place an object of it is in.
fn places(p: &Problem, units: &[UnitId]) -> FxHashSet<Sym> {
    units
        .iter()
        .flat_map(|&u| p.foon.inputs(u).iter().chain(p.foon.outputs(u)))
        .filter_map(|&o| p.foon.object(o).container())
        .collect()
}

/// The containers unit `u` handles: the places of its objects, and its
/// objects that are places of the tree.
fn handled(p: &Problem, u: UnitId, places: &FxHashSet<Sym>) -> Vec<Sym> {
    let mut out: Vec<Sym> = Vec::new();
    for &o in p.foon.inputs(u).iter().chain(p.foon.outputs(u)) {
        let obj = p.foon.object(o);
        for s in obj.container().into_iter().chain(Some(obj.label())) {
            if places.contains(&s) && !out.contains(&s) {
                out.push(s);
            }
        }
    }
    out
}

/// Each unit of the tree by its position in the tree's order.
fn positions(c: &Choice) -> FxHashMap<UnitId, usize> {
    c.units.iter().enumerate().map(|(i, &u)| (u, i)).collect()
}

/// The positions of the units that make what `u` needs (not from the
/// kitchen), each once, in order.
fn makers_of(p: &Problem, c: &Choice, u: UnitId, index: &FxHashMap<UnitId, usize>) -> Vec<usize> {
    let mut ps: Vec<usize> = p
        .required(u)
        .iter()
        .filter(|o| !p.in_kitchen(**o))
        .filter_map(|o| c.maker.get(o))
        .filter(|&&m| m != u)
        .map(|m| index[m])
        .collect();
    ps.sort_unstable();
    ps.dedup();
    ps
}

/// The instance of a tree, and the containers' names by index.
fn instance(p: &Problem, c: &Choice, dur: &Durations) -> (Instance, Vec<String>) {
    let n = c.units.len();
    let agents = dur.req.agents.len();
    let index = positions(c);
    let mut d = Vec::with_capacity(n * agents);
    let mut preds = Vec::with_capacity(n);
    for &u in &c.units {
        for a in 0..agents {
            d.push(dur.of(u, a));
        }
        preds.push(
            makers_of(p, c, u, &index)
                .into_iter()
                .map(|i| i as u32)
                .collect::<Vec<u32>>(),
        );
    }
    let places = places(p, &c.units);
    let mut names: Vec<Sym> = Vec::new();
    let uses = c
        .units
        .iter()
        .map(|&u| {
            handled(p, u, &places)
                .into_iter()
                .map(|s| match names.iter().position(|&x| x == s) {
                    Some(k) => k as u32,
                    None => {
                        names.push(s);
                        (names.len() - 1) as u32
                    }
                })
                .collect()
        })
        .collect();
    let names: Vec<String> = names
        .iter()
        .map(|&s| p.foon.names.resolve(s).to_string())
        .collect();
    (
        Instance {
            n,
            agents,
            dur: d,
            preds,
            uses,
            containers: names.len(),
        },
        names,
    )
}

/// The most units of a partial tree whose own heads the walk computes
/// ([`partial_bound`]): they cost about the square of its units, so past
/// this the quick bound alone keeps a walk node's work bounded.
const PARTIAL_HEADS_UNITS: usize = 64;

/// A lower bound on every tree that holds the partial tree `c`, after
/// `quick` bounded it (its heads and tails are `c`'s): each unit starts no
/// sooner than its quick head nor than its head in `c`'s own instance (its
/// chosen ancestors' chain and their one-machine bound on each container),
/// and its chain of chosen units follows. A completion keeps `c`'s units,
/// makers and containers and only adds units, orders and containers, so
/// each head and chain holds in it. 0 past [`PARTIAL_HEADS_UNITS`].
fn partial_bound(p: &Problem, c: &Choice, dur: &Durations, quick: &Quick) -> u64 {
    if c.units.len() > PARTIAL_HEADS_UNITS {
        return 0;
    }
    let (inst, _) = instance(p, c, dur);
    let Some(head) = inst.heads() else {
        // A unit no agent can do, or makers that need each other: no
        // completion can be scheduled.
        return CANNOT;
    };
    let (quick_head, chain) = (quick.heads(), quick.tails());
    (0..inst.n)
        .map(|i| head[i].max(quick_head[i]) + chain[i])
        .max()
        .unwrap_or(0)
}

/// A tree told apart from every other: its makers (which fix its units).
type TreeKey = Box<[(ObjId, UnitId)]>;

fn tree_key(c: &Choice) -> TreeKey {
    let mut k: Vec<(ObjId, UnitId)> = c.maker.iter().map(|(&o, &u)| (o, u)).collect();
    k.sort_unstable();
    k.into_boxed_slice()
}

fn schedule_of(
    p: &Problem,
    rates: &Rates,
    req: &Request,
    c: &Choice,
    inst: &Instance,
    names: &[String],
    s: &Solved,
) -> Schedule {
    let mut idx: Vec<usize> = (0..inst.n).collect();
    idx.sort_by_key(|&i| (s.start[i], s.agent[i], i));
    let pos: Vec<usize> = {
        let mut pos = vec![0; inst.n];
        for (k, &i) in idx.iter().enumerate() {
            pos[i] = k;
        }
        pos
    };
    let slots: Vec<Slot> = idx
        .iter()
        .map(|&i| {
            let a = s.agent[i];
            let mut after: Vec<usize> = inst.preds[i].iter().map(|&q| pos[q as usize]).collect();
            after.sort_unstable();
            Slot {
                unit: c.units[i],
                agent: a,
                start: s.start[i],
                end: s.start[i] + inst.dur[i * inst.agents + a],
                after,
                containers: inst.uses[i]
                    .iter()
                    .map(|&k| names[k as usize].clone())
                    .collect(),
            }
        })
        .collect();
    let probability = slots
        .iter()
        .map(|sl| req.agents[sl.agent].rate(rates, p, sl.unit))
        .product();
    Schedule {
        slots,
        makespan: s.makespan,
        probability,
    }
}

/// A tree's units in an order in which each can run, and for each the
/// positions (in that order) of the units whose outputs it needs (each
/// needed object's maker: the tree's unit that makes it first). `None`
/// when the tree cannot run or does not make the goals.
pub fn dependencies(
    p: &Problem,
    goals: &[ObjId],
    units: &[UnitId],
) -> Option<(Vec<UnitId>, Vec<Vec<usize>>)> {
    let c = given_choice(p, goals, units)?;
    let index = positions(&c);
    let preds = c
        .units
        .iter()
        .map(|&u| makers_of(p, &c, u, &index))
        .collect();
    Some((c.units, preds))
}
