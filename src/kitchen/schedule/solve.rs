//! The shortest schedule of one tree's units on a few agents: branch and
//! bound over the order in which units are started.
//!
//! A decision appends a unit to an agent's line, started at the earliest
//! time its inputs' makers have finished, the agent is free and every
//! container it handles is free of the units already placed. Every
//! schedule is matched or beaten by one built so, and (pushing starts
//! earlier until nothing moves) by one whose decisions come in increasing
//! order of (start, unit): the search keeps only such orders. Two agents
//! that are alike (the same duration of every unit) and free at the same
//! time are interchangeable, so only the first is tried. A node is cut when
//! its lower bound — each unit left's head and tail (the chains before and
//! after it, and the one-machine bound of its ancestors or descendants on
//! each container), the work left shared by the agents (for two agents of
//! different speeds, their fractional loads: `loads.rs`), each container's
//! preemptive one-machine bound over its units left — reaches the best
//! makespan found. A whole tree's bound also takes each container's exact
//! one-machine bound (`one_machine.rs`). Times are whole milliseconds, so
//! every comparison is exact.

use crate::util::interrupt::Poll;
use rustc_hash::FxHashMap;

/// The most partial schedules kept for the dominance test.
const MEMO_CAP: usize = 400_000;

/// A duration that means "this agent cannot do this unit".
pub const CANNOT: u64 = u64::MAX;

/// The scheduling problem of one tree.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Instance {
    /// How many units.
    pub n: usize,
    /// How many agents.
    pub agents: usize,
    /// `dur[i * agents + a]`: unit i's duration on agent a, or [`CANNOT`].
    pub dur: Vec<u64>,
    /// The units whose outputs unit i needs.
    pub preds: Vec<Vec<u32>>,
    /// The containers unit i handles (indices below `containers`).
    pub uses: Vec<Vec<u32>>,
    /// How many containers.
    pub containers: usize,
}

/// The work a search may do, shared by every tree of a joint search.
#[derive(Debug)]
pub struct Budget {
    /// Nodes left.
    pub nodes: u64,
    /// Nodes visited.
    pub visited: u64,
    /// Whether the budget ran out or the search was interrupted.
    pub stopped: bool,
    /// Whether Ctrl-C (or the thread's deadline) stopped the search,
    /// rather than the budget.
    pub interrupted: bool,
    /// Whether a tree grew past [`super::MAX_UNITS`] units (the search
    /// then stopped).
    pub too_large: bool,
    poll: Poll,
}

impl Budget {
    /// A budget of `nodes` search nodes.
    pub fn new(nodes: u64) -> Budget {
        Budget {
            nodes,
            visited: 0,
            stopped: false,
            interrupted: false,
            too_large: false,
            poll: Poll::new(),
        }
    }

    /// Counts one node; false once the budget is spent or Ctrl-C (or the
    /// thread's deadline) asked to stop.
    pub fn step(&mut self) -> bool {
        if self.stopped {
            return false;
        }
        self.visited += 1;
        if self.nodes == 0 {
            self.stopped = true;
            return false;
        }
        if self.poll.stop() {
            self.stopped = true;
            self.interrupted = true;
            return false;
        }
        self.nodes -= 1;
        true
    }

    /// Counts `k` nodes for work that costs about as much as `k` search
    /// nodes (a complete tree's bounds: its heads, tails and one-machine
    /// bounds); false once the budget is spent.
    pub fn spend(&mut self, k: u64) -> bool {
        if !self.step() {
            return false;
        }
        let more = k.saturating_sub(1).min(self.nodes);
        self.nodes -= more;
        self.visited += more;
        true
    }
}

/// An instance's heads, tails and lower bound.
#[derive(Clone, Debug)]
pub struct Bounds {
    /// No schedule starts the unit sooner.
    pub head: Vec<u64>,
    /// No schedule ends sooner after the unit's start.
    pub tail: Vec<u64>,
    /// No schedule ends sooner.
    pub lower: u64,
}

/// A schedule of an instance.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Solved {
    /// Start of each unit.
    pub start: Vec<u64>,
    /// Agent of each unit.
    pub agent: Vec<usize>,
    /// The latest end.
    pub makespan: u64,
}

impl Instance {
    fn d(&self, i: usize, a: usize) -> u64 {
        self.dur[i * self.agents + a]
    }

    /// The fastest agent's duration of each unit ([`CANNOT`] when none
    /// can do it).
    pub fn fastest(&self) -> Vec<u64> {
        (0..self.n)
            .map(|i| {
                (0..self.agents)
                    .map(|a| self.d(i, a))
                    .min()
                    .unwrap_or(CANNOT)
            })
            .collect()
    }

    /// The units in an order in which each comes after its predecessors;
    /// `None` when they form a cycle.
    pub fn topological(&self) -> Option<Vec<usize>> {
        let mut indeg: Vec<usize> = self.preds.iter().map(Vec::len).collect();
        let mut succs = vec![Vec::new(); self.n];
        for (i, ps) in self.preds.iter().enumerate() {
            for &p in ps {
                succs[p as usize].push(i);
            }
        }
        let mut order: Vec<usize> = (0..self.n).filter(|&i| indeg[i] == 0).collect();
        let mut k = 0;
        while k < order.len() {
            let i = order[k];
            k += 1;
            for &s in &succs[i] {
                indeg[s] -= 1;
                if indeg[s] == 0 {
                    order.push(s);
                }
            }
        }
        (order.len() == self.n).then_some(order)
    }

    /// The successors of each unit (the units that need its outputs).
    fn succs(&self) -> Vec<Vec<u32>> {
        let mut succs = vec![Vec::new(); self.n];
        for (i, ps) in self.preds.iter().enumerate() {
            for &p in ps {
                succs[p as usize].push(i as u32);
            }
        }
        succs
    }

    /// Each unit's head and tail, valid in every schedule: the unit cannot
    /// start before `head` nor the schedule end less than `tail` (its own
    /// duration included) after its start. Both are the longer of the
    /// chain through the unit and, per container, the one-machine bound of
    /// the unit's ancestors (heads) or descendants (tails) on it: the
    /// lemon's last cut on the board is followed by two mixing-bowl units
    /// that no chain holds both of. `None` for a cycle or a unit no agent
    /// can do.
    pub fn heads_tails(&self) -> Option<(Vec<u64>, Vec<u64>)> {
        let order = self.topological()?;
        let fast = self.fastest();
        if fast.contains(&CANNOT) {
            return None;
        }
        let succs = self.succs();
        let tail = reach_bound(&fast, &order, &succs, &self.uses, self.containers);
        let rev: Vec<usize> = order.iter().rev().copied().collect();
        let before = reach_bound(&fast, &rev, &self.preds, &self.uses, self.containers);
        let head = before.iter().zip(&fast).map(|(b, f)| b - f).collect();
        Some((head, tail))
    }

    /// Each unit's head as [`Instance::heads_tails`] gives it (the chain
    /// before it and the one-machine bound of its ancestors on each
    /// container), without the tails: the walk over trees asks it of
    /// partial trees, whose ancestors every completion keeps. `None` as
    /// there.
    pub fn heads(&self) -> Option<Vec<u64>> {
        let order = self.topological()?;
        let fast = self.fastest();
        if fast.contains(&CANNOT) {
            return None;
        }
        let rev: Vec<usize> = order.iter().rev().copied().collect();
        let before = reach_bound(&fast, &rev, &self.preds, &self.uses, self.containers);
        Some(before.iter().zip(&fast).map(|(b, f)| b - f).collect())
    }

    /// A lower bound on every schedule's makespan: each unit's head and
    /// tail together, the whole work shared by the agents, each
    /// container's one-machine bound with those heads and tails (exact,
    /// without preemption, within a node limit). `None`
    /// when some unit no agent can do, or the units form a cycle.
    pub fn lower_bound(&self) -> Option<u64> {
        self.bounds().map(|b| b.lower)
    }

    /// Each unit's head and tail ([`Instance::heads_tails`]) and the lower
    /// bound they give ([`Instance::lower_bound`]), computed once for the
    /// bound and the search.
    pub fn bounds(&self) -> Option<Bounds> {
        self.bounds_below(CANNOT)
    }

    /// As [`Instance::bounds`], the exact one-machine bounds (Carlier's)
    /// only asked for while the bound is below `cut`: a tree whose cheaper
    /// bounds already reach the best makespan found needs no more.
    pub fn bounds_below(&self, cut: u64) -> Option<Bounds> {
        let (head, tail) = self.heads_tails()?;
        let lower = self.lower_bound_of(&head, &tail, cut);
        Some(Bounds { head, tail, lower })
    }

    fn lower_bound_of(&self, head: &[u64], tail: &[u64], cut: u64) -> u64 {
        let fast = self.fastest();
        let through = (0..self.n).map(|i| head[i] + tail[i]).max().unwrap_or(0);
        let work: u64 = fast.iter().sum();
        let spread = if self.agents == 2 {
            let order = super::loads::ratio_order(self.n, &self.dur);
            super::loads::two_agents([0, 0], &self.dur, order.into_iter())
        } else {
            work.div_ceil(self.agents.max(1) as u64)
        };
        let mut lb = through.max(spread);
        if lb < cut {
            let after: Vec<u64> = tail.iter().zip(&fast).map(|(t, f)| t - f).collect();
            lb = lb.max(super::loads::between_heads_and_tails(
                self.agents,
                &self.dur,
                head,
                &after,
            ));
        }
        let mut jobs = vec![Vec::new(); self.containers];
        for (i, us) in self.uses.iter().enumerate() {
            for &c in us {
                jobs[c as usize].push((head[i], fast[i], tail[i] - fast[i]));
            }
        }
        // Jackson's preemptive bound first; the exact one-machine bound
        // only while the bound is below the cut, on the containers whose
        // preemptive bound is closest to it.
        let mut pre: Vec<(u64, usize)> = Vec::new();
        for (c, js) in jobs.iter_mut().enumerate() {
            if js.len() > 1 {
                let b = jackson(js);
                lb = lb.max(b);
                // Without preemption a container's bound grows by less
                // than its longest unit.
                let longest = js.iter().map(|j| j.1).max().unwrap_or(0);
                pre.push((b + longest, c));
            }
        }
        pre.sort_unstable_by(|x, y| y.cmp(x));
        let mut scratch = super::one_machine::Scratch::default();
        for (most, c) in pre {
            if lb >= cut || most <= lb {
                break;
            }
            lb = lb.max(super::one_machine::bound(&jobs[c], &mut scratch));
        }
        lb
    }

    /// The schedule with the least makespan below `below` (every schedule
    /// when `None`), as far as `budget` allows: `(best found, complete)`,
    /// where complete means the search ended by itself, so that the best
    /// found is optimal (or, when none was found, that none is below
    /// `below`).
    pub fn solve(&self, below: Option<u64>, budget: &mut Budget) -> (Option<Solved>, bool) {
        self.solve_within(below, budget, u64::MAX)
    }

    /// As [`Instance::solve`], spending at most `cap` of the budget's
    /// nodes on this instance; complete is false when the cap ran out.
    pub fn solve_within(
        &self,
        below: Option<u64>,
        budget: &mut Budget,
        cap: u64,
    ) -> (Option<Solved>, bool) {
        match self.bounds() {
            Some(b) => self.solve_bounded(&b, below, budget, cap),
            None => (None, true),
        }
    }

    /// As [`Instance::solve_within`], with the instance's [`Bounds`]
    /// already computed.
    pub fn solve_bounded(
        &self,
        bounds: &Bounds,
        below: Option<u64>,
        budget: &mut Budget,
        cap: u64,
    ) -> (Option<Solved>, bool) {
        let Some(order) = self.topological() else {
            return (None, true);
        };
        let (head, tail) = (bounds.head.clone(), bounds.tail.clone());
        let fast = self.fastest();
        let succs = self.succs();
        // Agents alike: the first agent with the same column of durations.
        let like: Vec<usize> = (0..self.agents)
            .map(|a| {
                (0..a)
                    .find(|&b| (0..self.n).all(|i| self.d(i, a) == self.d(i, b)))
                    .unwrap_or(a)
            })
            .collect();
        let alike = (0..self.agents).all(|a| like[a] == 0);
        let mut s = State {
            inst: self,
            order,
            fast,
            head,
            tail,
            like,
            ratio: if self.agents == 2 {
                super::loads::ratio_order(self.n, &self.dur)
            } else {
                Vec::new()
            },
            start: vec![0; self.n],
            end: vec![0; self.n],
            agent: vec![usize::MAX; self.n],
            placed: vec![false; self.n],
            unmet: self.preds.iter().map(Vec::len).collect(),
            succs,
            free: vec![0; self.agents],
            cfree: vec![0; self.containers],
            best: None,
            best_makespan: below.unwrap_or(CANNOT),
            est: vec![0; self.n],
            jobs: Vec::new(),
            scratch: Jackson::default(),
            members: {
                let mut m = vec![Vec::new(); self.containers];
                for (i, us) in self.uses.iter().enumerate() {
                    for &c in us {
                        m[c as usize].push(i as u32);
                    }
                }
                m
            },
            undo: Vec::new(),
            memo: FxHashMap::default(),
            memo_len: 0,
            alike,
            cap,
        };
        s.dive(0, (0, 0), 0, budget);
        (s.best, !budget.stopped && s.cap > 0)
    }
}

struct State<'a> {
    inst: &'a Instance,
    order: Vec<usize>,
    fast: Vec<u64>,
    head: Vec<u64>,
    tail: Vec<u64>,
    like: Vec<usize>,
    /// With two agents, the units in the order the load bound gives them
    /// to agent 0 ([`super::loads::ratio_order`]).
    ratio: Vec<u32>,
    start: Vec<u64>,
    end: Vec<u64>,
    agent: Vec<usize>,
    placed: Vec<bool>,
    unmet: Vec<usize>,
    succs: Vec<Vec<u32>>,
    free: Vec<u64>,
    cfree: Vec<u64>,
    best: Option<Solved>,
    best_makespan: u64,
    est: Vec<u64>,
    jobs: Vec<(u64, u64, u64)>,
    scratch: Jackson,
    /// The units that handle each container.
    members: Vec<Vec<u32>>,
    /// The containers' free times before each decision, to restore them.
    undo: Vec<u64>,
    memo: FxHashMap<Box<[u64]>, Vec<Box<[u64]>>>,
    memo_len: usize,
    alike: bool,
    /// Nodes this instance may still spend; at 0 the search stops short.
    cap: u64,
}

impl State<'_> {
    /// The bound of the node: `(start, unit)` of the last decision (every
    /// later start is at least that start), `makespan` so far.
    fn bound(&mut self, last_start: u64, makespan: u64, left: usize) -> u64 {
        let inst = self.inst;
        let mut lb = makespan;
        if left == 0 {
            return lb;
        }
        let mut work = 0u64;
        for &i in &self.order {
            if self.placed[i] {
                continue;
            }
            let mut e = last_start.max(self.head[i]);
            let mut soonest_agent = CANNOT;
            for a in 0..inst.agents {
                if inst.d(i, a) != CANNOT {
                    soonest_agent = soonest_agent.min(self.free[a]);
                }
            }
            e = e.max(soonest_agent);
            for &p in &inst.preds[i] {
                let p = p as usize;
                let ready = if self.placed[p] {
                    self.end[p]
                } else {
                    self.est[p] + self.fast[p]
                };
                e = e.max(ready);
            }
            for &c in &inst.uses[i] {
                e = e.max(self.cfree[c as usize]);
            }
            self.est[i] = e;
            lb = lb.max(e + self.tail[i]);
            work += self.fast[i];
        }
        if inst.agents == 2 {
            let placed = &self.placed;
            let left = self.ratio.iter().copied().filter(|&i| !placed[i as usize]);
            lb = lb.max(super::loads::two_agents(
                [self.free[0], self.free[1]],
                &inst.dur,
                left,
            ));
        } else {
            let busy: u64 = self.free.iter().sum();
            lb = lb.max((busy + work).div_ceil(inst.agents as u64));
        }
        if lb >= self.best_makespan {
            return lb;
        }
        // Each container's units left run one after another: the
        // preemptive one-machine bound with heads and tails (Jackson's).
        for c in 0..inst.containers {
            self.jobs.clear();
            for &i in &self.members[c] {
                let i = i as usize;
                if !self.placed[i] {
                    let head = self.est[i].max(self.cfree[c]);
                    self.jobs
                        .push((head, self.fast[i], self.tail[i] - self.fast[i]));
                }
            }
            // One unit alone is already counted by its head and tail.
            if self.jobs.len() > 1 {
                lb = lb.max(self.scratch.bound(&mut self.jobs));
                if lb >= self.best_makespan {
                    return lb;
                }
            }
        }
        lb
    }

    /// Whether this very state was met before (the same units placed, the
    /// same last decision, and the same times everywhere the rest can
    /// see: agents, containers, the ends later units wait for, the
    /// makespan); if not, it is kept. The same state has the same
    /// completions.
    fn seen(&mut self, last: (u64, usize), makespan: u64) -> bool {
        let inst = self.inst;
        let mut key = vec![0u64; inst.n.div_ceil(64)];
        for i in 0..inst.n {
            if self.placed[i] {
                key[i / 64] |= 1 << (i % 64);
            }
        }
        let mut sig: Vec<u64> = Vec::with_capacity(1 + inst.agents + inst.containers + inst.n);
        sig.push(makespan);
        sig.push(last.0);
        sig.push(last.1 as u64);
        let from = sig.len();
        sig.extend_from_slice(&self.free);
        if self.alike {
            sig[from..].sort_unstable();
        }
        sig.extend_from_slice(&self.cfree);
        // What the rest can see of the placed units: for each unit left,
        // the earliest start its placed inputs and its containers allow
        // (containers only get busier, so the larger of the two is all
        // that matters).
        for j in 0..inst.n {
            if self.placed[j] {
                sig.push(0);
                continue;
            }
            let r = inst.preds[j]
                .iter()
                .filter(|&&q| self.placed[q as usize])
                .map(|&q| self.end[q as usize])
                .chain(inst.uses[j].iter().map(|&c| self.cfree[c as usize]))
                .max()
                .unwrap_or(0);
            sig.push(r);
        }
        let key = key.into_boxed_slice();
        let list = self.memo.entry(key).or_default();
        if list.iter().any(|o| **o == sig[..]) {
            return true;
        }
        if self.memo_len < MEMO_CAP {
            list.push(sig.into_boxed_slice());
            self.memo_len += 1;
        }
        false
    }

    fn dive(&mut self, placed: usize, last: (u64, usize), makespan: u64, budget: &mut Budget) {
        let inst = self.inst;
        if placed == inst.n {
            if makespan < self.best_makespan {
                self.best_makespan = makespan;
                self.best = Some(Solved {
                    start: self.start.clone(),
                    agent: self.agent.clone(),
                    makespan,
                });
            }
            return;
        }
        if self.cap == 0 || !budget.step() {
            return;
        }
        self.cap -= 1;
        if self.bound(last.0, makespan, inst.n - placed) >= self.best_makespan {
            return;
        }
        if self.seen(last, makespan) {
            return;
        }
        // The decisions open here: (start, -tail, unit, agent).
        let mut open: Vec<(u64, u64, usize, usize)> = Vec::new();
        for i in 0..inst.n {
            if self.placed[i] || self.unmet[i] > 0 {
                continue;
            }
            let ready = inst.preds[i]
                .iter()
                .map(|&p| self.end[p as usize])
                .chain(inst.uses[i].iter().map(|&c| self.cfree[c as usize]))
                .max()
                .unwrap_or(0);
            for a in 0..inst.agents {
                let d = inst.d(i, a);
                if d == CANNOT {
                    continue;
                }
                let l = self.like[a];
                if l != a && (l..a).any(|b| self.like[b] == l && self.free[b] == self.free[a]) {
                    continue;
                }
                let s = ready.max(self.free[a]);
                let later = (s, i) > last || (placed == 0 && (s, i) >= last);
                if later && s + d < self.best_makespan {
                    open.push((s, CANNOT - self.tail[i], i, a));
                }
            }
        }
        open.sort_unstable();
        for (s, _, i, a) in open {
            let d = inst.d(i, a);
            if s + d >= self.best_makespan {
                continue;
            }
            let old_free = self.free[a];
            let mark = self.undo.len();
            self.undo
                .extend(inst.uses[i].iter().map(|&c| self.cfree[c as usize]));
            self.placed[i] = true;
            self.start[i] = s;
            self.end[i] = s + d;
            self.agent[i] = a;
            self.free[a] = s + d;
            for &c in &inst.uses[i] {
                self.cfree[c as usize] = s + d;
            }
            for k in 0..self.succs[i].len() {
                self.unmet[self.succs[i][k] as usize] -= 1;
            }
            self.dive(placed + 1, (s, i), makespan.max(s + d), budget);
            for k in 0..self.succs[i].len() {
                self.unmet[self.succs[i][k] as usize] += 1;
            }
            for (k, &c) in inst.uses[i].iter().enumerate() {
                self.cfree[c as usize] = self.undo[mark + k];
            }
            self.undo.truncate(mark);
            self.free[a] = old_free;
            self.agent[i] = usize::MAX;
            self.placed[i] = false;
            if budget.stopped || self.cap == 0 {
                return;
            }
        }
    }
}

/// For each unit, its duration plus the least time that must follow its
/// end along `next` (successors for tails, predecessors for heads): the
/// longest chain, and per container the one-machine bound of the units
/// reachable from it that use the container, each released at its chain
/// distance from the unit's end and followed by its own bound. `order`
/// lists every unit before the units `next` reaches from it.
fn reach_bound(
    fast: &[u64],
    order: &[usize],
    next: &[Vec<u32>],
    uses: &[Vec<u32>],
    containers: usize,
) -> Vec<u64> {
    const NONE: u64 = u64::MAX;
    let n = fast.len();
    let mut q = vec![0u64; n];
    // dist[j]: the least time from the unit's end to j's start.
    let mut dist = vec![NONE; n];
    let mut jobs: Vec<Vec<(u64, u64, u64)>> = vec![Vec::new(); containers];
    for (k, &i) in order.iter().enumerate().rev() {
        dist.iter_mut().for_each(|d| *d = NONE);
        for &s in &next[i] {
            dist[s as usize] = 0;
        }
        for &j in &order[k + 1..] {
            if dist[j] == NONE {
                continue;
            }
            let out = dist[j] + fast[j];
            for &s in &next[j] {
                let s = s as usize;
                if dist[s] == NONE || dist[s] < out {
                    dist[s] = out;
                }
            }
        }
        let mut after = next[i].iter().map(|&s| q[s as usize]).max().unwrap_or(0);
        jobs.iter_mut().for_each(Vec::clear);
        for j in 0..n {
            if dist[j] != NONE {
                for &c in &uses[j] {
                    jobs[c as usize].push((dist[j], fast[j], q[j] - fast[j]));
                }
            }
        }
        for js in &mut jobs {
            if !js.is_empty() {
                after = after.max(jackson(js));
            }
        }
        q[i] = fast[i] + after;
    }
    q
}

/// The preemptive one-machine bound: jobs `(head, length, tail)` run one
/// at a time, each from its head on, interrupted whenever a job with a
/// longer tail is free; the latest end plus tail is a lower bound on every
/// schedule of them (Jackson's rule is optimal for the preemptive case).
pub fn jackson(jobs: &mut [(u64, u64, u64)]) -> u64 {
    Jackson::default().bound(jobs)
}

/// [`jackson`]'s buffers, kept between calls: the search asks for it at
/// every node.
#[derive(Debug, Default)]
pub(super) struct Jackson {
    left: Vec<u64>,
    free: std::collections::BinaryHeap<(u64, usize)>,
}

impl Jackson {
    pub(super) fn bound(&mut self, jobs: &mut [(u64, u64, u64)]) -> u64 {
        jobs.sort_unstable();
        let left = &mut self.left;
        left.clear();
        left.extend(jobs.iter().map(|j| j.1));
        // Free jobs by tail (largest first).
        let free = &mut self.free;
        free.clear();
        run_jackson(jobs, left, free)
    }
}

fn run_jackson(
    jobs: &[(u64, u64, u64)],
    left: &mut [u64],
    free: &mut std::collections::BinaryHeap<(u64, usize)>,
) -> u64 {
    let mut t = 0u64;
    let mut k = 0;
    let mut lb = 0u64;
    while k < jobs.len() || !free.is_empty() {
        if free.is_empty() {
            t = t.max(jobs[k].0);
        }
        while k < jobs.len() && jobs[k].0 <= t {
            free.push((jobs[k].2, k));
            k += 1;
        }
        let (q, j) = free.pop().expect("a free job");
        // Run j until it ends or the next head arrives.
        let next = if k < jobs.len() { jobs[k].0 } else { u64::MAX };
        let run = left[j].min(next - t);
        t += run;
        left[j] -= run;
        if left[j] == 0 {
            lb = lb.max(t + q);
        } else {
            free.push((q, j));
        }
    }
    lb
}
