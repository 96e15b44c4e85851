//! A quick lower bound on every tree that holds a partial tree: asked at
//! every node of the walk over trees before the full bound of `solve.rs`
//! (which rebuilds the partial tree's instance, heads and tails), so that
//! most partial trees are cut in time linear in their size.
//!
//! Every unit of the partial tree cannot start before its chosen makers
//! have finished, nor before an input still without a maker can be had at
//! all ([`super::trees::earliest`]: the soonest over every tree, at the
//! fastest pace, with any number of agents); after its start come its own
//! duration and the chain of chosen units that need its outputs. Every
//! container's units run one after another: Jackson's preemptive
//! one-machine bound over them with those heads and tails. The chosen units' work
//! is spread over the agents. Each of these holds in every completion: a
//! completion keeps the chosen units and makers, and only adds units,
//! edges and containers.

use super::solve::{CANNOT, Jackson};
use super::trees::Choice;
use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::util::intern::Sym;
use rustc_hash::FxHashMap;

/// What the bound reads of a unit, looked up once.
struct Facts {
    fast: u64,
    /// Its required inputs not in the kitchen.
    needs: Vec<ObjId>,
    /// The places its objects are in.
    places: Vec<Sym>,
    /// Its objects' places and labels: the containers it handles, where
    /// they are places of the tree.
    syms: Vec<Sym>,
}

/// The quick bound's inputs and buffers, kept between calls.
pub struct Quick<'a> {
    facts: FxHashMap<UnitId, Facts>,
    p: &'a Problem,
    fastest: &'a dyn Fn(UnitId) -> u64,
    earliest: &'a FxHashMap<ObjId, u64>,
    agents: u64,
    index: FxHashMap<UnitId, usize>,
    fast: Vec<u64>,
    head: Vec<u64>,
    tail: Vec<u64>,
    indeg: Vec<usize>,
    succs: Vec<Vec<usize>>,
    order: Vec<usize>,
    places: Vec<Sym>,
    /// Per container of the tree, its units as (head, duration, time
    /// after).
    jobs: Vec<Vec<(u64, u64, u64)>>,
    jackson: Jackson,
}

impl<'a> Quick<'a> {
    /// The bound for trees of `p` on `agents` agents, `fastest` giving
    /// each unit's fastest duration and `earliest` each object's soonest.
    pub fn new(
        p: &'a Problem,
        fastest: &'a dyn Fn(UnitId) -> u64,
        earliest: &'a FxHashMap<ObjId, u64>,
        agents: usize,
    ) -> Quick<'a> {
        Quick {
            facts: FxHashMap::default(),
            p,
            fastest,
            earliest,
            agents: agents.max(1) as u64,
            index: FxHashMap::default(),
            fast: Vec::new(),
            head: Vec::new(),
            tail: Vec::new(),
            indeg: Vec::new(),
            succs: Vec::new(),
            order: Vec::new(),
            places: Vec::new(),
            jobs: Vec::new(),
            jackson: Jackson::default(),
        }
    }

    /// A lower bound on the makespan of every tree that holds `c` (its
    /// units and makers); [`CANNOT`] when none can be scheduled (a unit
    /// no agent can do, an input no tree makes, makers that need each
    /// other).
    pub fn bound(&mut self, c: &Choice) -> u64 {
        let p = self.p;
        for &u in &c.units {
            self.facts
                .entry(u)
                .or_insert_with(|| facts(p, self.fastest, u));
        }
        let n = c.units.len();
        self.index.clear();
        self.index
            .extend(c.units.iter().enumerate().map(|(i, &u)| (u, i)));
        self.fast.clear();
        self.head.clear();
        self.tail.clear();
        self.indeg.clear();
        self.indeg.resize(n, 0);
        if self.succs.len() < n {
            self.succs.resize_with(n, Vec::new);
        }
        self.succs[..n].iter_mut().for_each(Vec::clear);
        self.places.clear();
        let mut work = 0u64;
        for (i, &u) in c.units.iter().enumerate() {
            let f = &self.facts[&u];
            if f.fast == CANNOT {
                return CANNOT;
            }
            work += f.fast;
            self.fast.push(f.fast);
            for &s in &f.places {
                if !self.places.contains(&s) {
                    self.places.push(s);
                }
            }
            let mut release = 0u64;
            for &o in &f.needs {
                match c.maker.get(&o) {
                    Some(&m) if m != u => {
                        let Some(&k) = self.index.get(&m) else {
                            continue;
                        };
                        if !self.succs[k].contains(&i) {
                            self.succs[k].push(i);
                            self.indeg[i] += 1;
                        }
                    }
                    Some(_) => {}
                    None => match self.earliest.get(&o) {
                        Some(&t) if t != CANNOT => release = release.max(t),
                        _ => return CANNOT,
                    },
                }
            }
            self.head.push(release);
        }
        // Kahn's order; a cycle cannot be scheduled in any completion.
        self.order.clear();
        self.order.extend((0..n).filter(|&i| self.indeg[i] == 0));
        let mut k = 0;
        while k < self.order.len() {
            let i = self.order[k];
            k += 1;
            let end = self.head[i] + self.fast[i];
            for j in 0..self.succs[i].len() {
                let s = self.succs[i][j];
                self.head[s] = self.head[s].max(end);
                self.indeg[s] -= 1;
                if self.indeg[s] == 0 {
                    self.order.push(s);
                }
            }
        }
        if self.order.len() < n {
            return CANNOT;
        }
        self.tail.resize(n, 0);
        let mut lb = work.div_ceil(self.agents);
        for k in (0..n).rev() {
            let i = self.order[k];
            let after = self.succs[i]
                .iter()
                .map(|&s| self.tail[s])
                .max()
                .unwrap_or(0);
            self.tail[i] = self.fast[i] + after;
            lb = lb.max(self.head[i] + self.tail[i]);
        }
        if self.jobs.len() < self.places.len() {
            self.jobs.resize_with(self.places.len(), Vec::new);
        }
        self.jobs.iter_mut().for_each(Vec::clear);
        for (i, u) in c.units.iter().enumerate() {
            for &s in &self.facts[u].syms {
                if let Some(k) = self.places.iter().position(|&x| x == s) {
                    self.jobs[k].push((self.head[i], self.fast[i], self.tail[i] - self.fast[i]));
                }
            }
        }
        // One unit alone is already counted by its head and tail.
        for js in &mut self.jobs {
            if js.len() > 1 {
                lb = lb.max(self.jackson.bound(js));
            }
        }
        lb
    }

    /// Each unit's head from the last [`Quick::bound`] (in the order of
    /// its choice's units): its chosen makers' chain and its open inputs'
    /// soonest.
    pub fn heads(&self) -> &[u64] {
        &self.head
    }

    /// Each unit's tail from the last [`Quick::bound`]: its duration and
    /// the chain of chosen units after it.
    pub fn tails(&self) -> &[u64] {
        &self.tail
    }
}

fn facts(p: &Problem, fastest: &dyn Fn(UnitId) -> u64, u: UnitId) -> Facts {
    let mut places = Vec::new();
    let mut syms = Vec::new();
    for &o in p.foon.inputs(u).iter().chain(p.foon.outputs(u)) {
        let obj = p.foon.object(o);
        if let Some(s) = obj.container()
            && !places.contains(&s)
        {
            places.push(s);
        }
        for s in obj.container().into_iter().chain(Some(obj.label())) {
            if !syms.contains(&s) {
                syms.push(s);
            }
        }
    }
    Facts {
        fast: fastest(u),
        needs: p
            .required(u)
            .iter()
            .copied()
            .filter(|&o| !p.in_kitchen(o))
            .collect(),
        places,
        syms,
    }
}
