//! The delete-free task behind one goal: only the units that can run and are
//! relevant to the goal, with local dense ids, preconditions that leave out
//! what the kitchen has, and a cost per unit. Small (a few hundred units for
//! the largest goal of the universal FOON) and flat, so the exact search can
//! afford to look at it many times.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::exact::cost::UnitCost;
use crate::util::csr::Csr;
use rustc_hash::FxHashMap;

/// The delete-free task of one goal, with local ids: fact `f` is the object
/// `facts[f]` and action `a` the unit `units[a]` (or, past the units, a
/// purchase).
pub struct RelaxedTask {
    /// Global object of each local fact.
    pub facts: Vec<ObjId>,
    /// Global unit of each local action.
    pub units: Vec<UnitId>,
    /// Per action, the facts it requires (kitchen objects left out).
    pub pre: Csr<u32>,
    /// Per action, the facts it makes.
    pub add: Csr<u32>,
    /// Actions needing each fact.
    pub consumers: Csr<u32>,
    /// Per action, its cost: the unit's, or the purchase cost for the actions
    /// [`RelaxedTask::add_purchases`] appends.
    pub cost: Vec<f64>,
    /// The goal's fact (always 0).
    pub goal: u32,
}

impl RelaxedTask {
    /// Collects, backwards from the goal, every unit that `include` admits
    /// and that makes a relevant object, and the required inputs of those
    /// units. Kitchen objects are true from the start, so they are no facts.
    /// `None` when the goal is in the kitchen.
    pub fn build(
        p: &Problem,
        goal: ObjId,
        include: impl Fn(UnitId) -> bool,
        cost: &dyn UnitCost,
    ) -> Option<RelaxedTask> {
        Self::build_within(p, goal, include, cost, usize::MAX)
    }

    /// [`RelaxedTask::build`], giving up (`None`) as soon as more than
    /// `max_units` units are relevant, so that a caller that only wants a
    /// small task does not pay for collecting a large one.
    pub fn build_within(
        p: &Problem,
        goal: ObjId,
        include: impl Fn(UnitId) -> bool,
        cost: &dyn UnitCost,
        max_units: usize,
    ) -> Option<RelaxedTask> {
        if p.in_kitchen(goal) {
            return None;
        }
        let mut fact_of: FxHashMap<ObjId, u32> = FxHashMap::default();
        let mut facts = vec![goal];
        fact_of.insert(goal, 0);
        let mut action_of: FxHashMap<UnitId, u32> = FxHashMap::default();
        let mut units = Vec::new();
        let mut next = 0;
        while next < facts.len() {
            let o = facts[next];
            next += 1;
            for &u in p.foon.producers(o) {
                if action_of.contains_key(&u) || !include(u) {
                    continue;
                }
                action_of.insert(u, units.len() as u32);
                units.push(u);
                if units.len() > max_units {
                    return None;
                }
                for &i in p.required(u) {
                    if !p.in_kitchen(i) && !fact_of.contains_key(&i) {
                        fact_of.insert(i, facts.len() as u32);
                        facts.push(i);
                    }
                }
            }
        }
        let pre = Csr::from_rows(units.iter().map(|&u| {
            p.required(u)
                .iter()
                .filter(|i| !p.in_kitchen(**i))
                .map(|i| fact_of[i])
                .collect::<Vec<u32>>()
        }));
        let add = Csr::from_rows(units.iter().map(|&u| {
            p.foon
                .made(u)
                .iter()
                .filter_map(|o| fact_of.get(o).copied())
                .collect::<Vec<u32>>()
        }));
        let mut pairs = Vec::new();
        for a in 0..units.len() {
            for &f in pre.row(a) {
                pairs.push((f, a as u32));
            }
        }
        let consumers = Csr::from_pairs(facts.len(), &pairs);
        let cost = units.iter().map(|&u| cost.cost(p, u)).collect();
        Some(RelaxedTask {
            facts,
            units,
            pre,
            add,
            consumers,
            cost,
            goal: 0,
        })
    }

    /// Appends one action per fact that makes it from nothing at `cost`
    /// ("put it in the kitchen"). Action `n_actions() + f` buys fact `f`;
    /// facts not `buyable` get an action that makes nothing.
    pub fn add_purchases(&mut self, cost: f64, buyable: &[bool]) {
        let real = self.n_actions();
        let n = self.n_facts();
        self.pre = Csr::from_rows(
            (0..real)
                .map(|a| self.pre.row(a).to_vec())
                .chain((0..n).map(|_| Vec::new())),
        );
        self.add = Csr::from_rows((0..real).map(|a| self.add.row(a).to_vec()).chain(
            (0..n as u32).map(|f| {
                if buyable[f as usize] {
                    vec![f]
                } else {
                    Vec::new()
                }
            }),
        ));
        self.cost.extend(std::iter::repeat_n(cost, n));
    }

    /// How many actions the task has, purchases included.
    pub fn n_actions(&self) -> usize {
        self.cost.len()
    }

    /// How many facts the task has.
    pub fn n_facts(&self) -> usize {
        self.facts.len()
    }

    /// The objects `plan` buys (its actions past the units, once
    /// [`RelaxedTask::add_purchases`] has appended them), sorted.
    pub fn purchased(&self, plan: &[u32]) -> Vec<ObjId> {
        let real = self.n_actions() - self.n_facts();
        let mut bought: Vec<ObjId> = plan
            .iter()
            .filter(|&&a| a as usize >= real)
            .map(|&a| self.facts[a as usize - real])
            .collect();
        bought.sort();
        bought
    }
}

/// Forward closure from the kitchen using only some actions, with an undo
/// log so that a tentative step can be taken back. A counter of unmet
/// preconditions per action; linear in the task.
pub struct Closure<'a> {
    task: &'a RelaxedTask,
    /// Per fact, whether the allowed actions make it.
    pub reached: Vec<bool>,
    unmet: Vec<u32>,
    /// Per action, whether the closure may fire it.
    pub allowed: Vec<bool>,
    fired: Vec<bool>,
    log: Vec<Undo>,
    queue: Vec<u32>,
    /// Work done so far, for callers that bound it: see [`Closure::steps`].
    steps: u64,
}

enum Undo {
    Reached(u32),
    Fired(u32),
    Allowed(u32),
}

impl<'a> Closure<'a> {
    /// A closure of `task` in which no action is allowed and no fact reached
    /// yet.
    pub fn new(task: &'a RelaxedTask) -> Self {
        let unmet = (0..task.n_actions())
            .map(|a| task.pre.row(a).len() as u32)
            .collect();
        Closure {
            task,
            reached: vec![false; task.n_facts()],
            unmet,
            allowed: vec![false; task.n_actions()],
            fired: vec![false; task.n_actions()],
            log: Vec::new(),
            queue: Vec::new(),
            steps: (task.n_actions() + task.n_facts()) as u64,
        }
    }

    /// The work this closure has done, in steps (an action fired, a counter
    /// changed, an entry of the log undone, ...): proportional to its time.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Whether the allowed actions make the goal.
    pub fn goal_reached(&self) -> bool {
        self.reached[self.task.goal as usize]
    }

    /// A mark to [`Closure::undo_to`].
    pub fn mark(&self) -> usize {
        self.log.len()
    }

    /// Allows action `a` and fires whatever becomes possible. Stops early
    /// once the goal is reached when `stop_at_goal`.
    pub fn allow(&mut self, a: u32, stop_at_goal: bool) {
        if self.allowed[a as usize] {
            return;
        }
        self.allowed[a as usize] = true;
        self.log.push(Undo::Allowed(a));
        self.steps += 1;
        if self.unmet[a as usize] == 0 {
            self.fire(a, stop_at_goal);
        }
    }

    fn fire(&mut self, a: u32, stop_at_goal: bool) {
        let t = self.task;
        self.queue.clear();
        self.queue.push(a);
        while let Some(a) = self.queue.pop() {
            if self.fired[a as usize] {
                continue;
            }
            self.fired[a as usize] = true;
            self.log.push(Undo::Fired(a));
            self.steps += 1;
            for &f in t.add.row(a as usize) {
                if self.reached[f as usize] {
                    continue;
                }
                self.reached[f as usize] = true;
                self.log.push(Undo::Reached(f));
                self.steps += 1 + t.consumers.row(f as usize).len() as u64;
                // Counters first, so that undoing `Reached` is exact.
                for &b in t.consumers.row(f as usize) {
                    self.unmet[b as usize] -= 1;
                    if self.unmet[b as usize] == 0 && self.allowed[b as usize] {
                        self.queue.push(b);
                    }
                }
                if stop_at_goal && f == t.goal {
                    self.queue.clear();
                    return;
                }
            }
        }
    }

    /// Takes back everything done since `mark`.
    pub fn undo_to(&mut self, mark: usize) {
        let t = self.task;
        while self.log.len() > mark {
            self.steps += 1;
            match self.log.pop().expect("non-empty") {
                Undo::Reached(f) => {
                    self.reached[f as usize] = false;
                    self.steps += t.consumers.row(f as usize).len() as u64;
                    for &b in t.consumers.row(f as usize) {
                        self.unmet[b as usize] += 1;
                    }
                }
                Undo::Fired(a) => self.fired[a as usize] = false,
                Undo::Allowed(a) => self.allowed[a as usize] = false,
            }
        }
    }

    /// Actions that fired, in an order in which each fired after what it
    /// needs: the order of the log.
    pub fn fired_in_order(&self) -> Vec<u32> {
        self.log
            .iter()
            .filter_map(|u| match u {
                Undo::Fired(a) => Some(*a),
                _ => None,
            })
            .collect()
    }
}
