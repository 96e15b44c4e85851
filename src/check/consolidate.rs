//! Several candidate trees for one recipe, consolidated: the units of the
//! executable ones are merged into one FOON (a "mini-FOON", as Sakib & Sun
//! call it), their common goal is found by label and ingredients (tolerant
//! of order and spelling), and the engine's exact search retrieves from it
//! the best executable tree (`min-cost` under the motion costs; `optimal`
//! and `max-success` too). Every executable candidate is a tree of the
//! merged FOON for that goal, so the `min-cost` tree costs no more than the
//! best of them.

use crate::check::spelling::dish_key;
use crate::check::tree::{TreeCheck, add_units};
use crate::format::unit_list::ListedUnit;
use crate::load::TreeFile;
use crate::model::graph::{FoonBuilder, UnitId};
use crate::model::lists::{MotionCosts, SuccessRates, Utensils};
use crate::model::object::ObjectSpec;
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::reachability::Reachability;
use crate::search::{Algorithm, Mode, Retrieval};
use rustc_hash::FxHashSet;

/// One candidate's part in a consolidation.
#[derive(Clone, Debug)]
pub struct CandidateReport {
    /// Its file.
    pub file: String,
    /// Whether it is executable and makes the common goal.
    pub executable: bool,
    /// Its cost: the motion costs of its distinct units.
    pub cost: f64,
    /// Why it takes no part, when it does not.
    pub why_not: Option<String>,
}

/// The consolidated tree.
#[derive(Clone, Debug)]
pub struct Consolidated {
    /// Its units in the merged FOON, in execution order.
    pub order: Vec<UnitId>,
    /// Its cost under the motion costs.
    pub cost: f64,
    /// For each unit, the candidate (index) it came from: the first that
    /// wrote it.
    pub from: Vec<usize>,
    /// Its units, written out.
    pub units: Vec<ListedUnit>,
    /// The goal it makes.
    pub goal: ObjectSpec,
    /// That goal in [`Consolidation::problem`].
    pub goal_id: crate::model::object::ObjId,
}

/// A consolidation of several candidates.
#[derive(Clone, Debug)]
pub struct Consolidation {
    /// Each candidate, in the order given.
    pub candidates: Vec<CandidateReport>,
    /// The common goal, as the first candidate of its group writes it.
    pub goal: Option<ObjectSpec>,
    /// The merged FOON with the kitchen it runs from.
    pub problem: Problem,
    /// The best tree, when some candidate is executable.
    pub tree: Option<Consolidated>,
}

impl Consolidation {
    /// The cheapest executable candidate's index and cost.
    pub fn best_candidate(&self) -> Option<(usize, f64)> {
        self.candidates
            .iter()
            .enumerate()
            .filter(|(_, c)| c.executable)
            .map(|(i, c)| (i, c.cost))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }
}

/// What consolidation needs besides the candidates.
#[derive(Clone, Copy, Debug)]
pub struct Settings<'a> {
    /// The cost of each motion.
    pub costs: &'a MotionCosts,
    /// The kitchen, when given; else each executable candidate's shopping
    /// list is at hand.
    pub kitchen: Option<&'a [ObjectSpec]>,
    /// The utensils, for required inputs.
    pub utensils: &'a Utensils,
    /// The motion list, for `max-success`.
    pub motions: &'a SuccessRates,
    /// Which search picks the tree.
    pub algorithm: Algorithm,
}

/// The cost of a checked tree: its distinct units' motion costs.
pub fn tree_cost(c: &TreeCheck, costs: &MotionCosts) -> f64 {
    let distinct: FxHashSet<UnitId> = c.ids.iter().copied().collect();
    distinct.iter().map(|&u| costs.of(&c.problem, u)).sum()
}

/// Consolidates checked candidates (as read or repaired).
pub fn consolidate(cands: &[(TreeFile, TreeCheck)], s: Settings) -> Consolidation {
    // The common goal: the dish most candidates make (the first such).
    let keys: Vec<Option<(String, Vec<String>)>> = cands
        .iter()
        .map(|(_, c)| c.goal.as_ref().map(dish_key))
        .collect();
    let mut best: Option<(usize, &(String, Vec<String>))> = None;
    for k in keys.iter().flatten() {
        let n = keys.iter().filter(|x| x.as_ref() == Some(k)).count();
        if best.is_none_or(|(m, _)| n > m) {
            best = Some((n, k));
        }
    }
    let common = best.map(|(_, k)| k.clone());
    let goal = cands
        .iter()
        .zip(&keys)
        .find(|(_, k)| k.is_some() && *k == &common)
        .and_then(|((_, c), _)| c.goal.clone());
    let mut candidates = Vec::with_capacity(cands.len());
    let mut valid = Vec::new();
    for (i, (t, c)) in cands.iter().enumerate() {
        let why_not = if !c.executable() {
            c.why_not()
        } else if keys[i] != common {
            Some("its goal is another dish than the common goal".to_string())
        } else {
            None
        };
        if why_not.is_none() {
            valid.push(i);
        }
        candidates.push(CandidateReport {
            file: t.name.clone(),
            executable: why_not.is_none(),
            cost: tree_cost(c, s.costs),
            why_not,
        });
    }
    // The merged FOON: every executable candidate's units, each once.
    let mut b = FoonBuilder::default();
    let mut from: Vec<usize> = Vec::new();
    let mut kitchen: Vec<ObjectSpec> = s.kitchen.map(<[_]>::to_vec).unwrap_or_default();
    for &i in &valid {
        let (t, c) = &cands[i];
        for id in add_units(&mut b, &t.name, &t.units, &t.lines) {
            if id.index() == from.len() {
                from.push(i);
            }
        }
        if s.kitchen.is_none() {
            kitchen.extend(c.at_hand.iter().cloned());
        }
    }
    let p = Problem::new(b.finish(), &kitchen, s.utensils, s.motions);
    let goals: Vec<_> = {
        let mut v = Vec::new();
        for &i in &valid {
            if let Some(g) = cands[i].1.goal.as_ref().and_then(|g| p.foon.find_spec(g))
                && !v.contains(&g)
            {
                v.push(g);
            }
        }
        v
    };
    let reach = Reachability::compute(&p);
    let mut tree: Option<Consolidated> = None;
    for g in goals {
        let Retrieval::Tree(found) =
            crate::search::retrieve(&p, &reach, g, s.algorithm, Mode::Sound, Some(s.costs))
        else {
            continue;
        };
        let Verdict::Executable { order } = found.tree.check(&p) else {
            continue;
        };
        let cost: f64 = order.iter().map(|&u| s.costs.of(&p, u)).sum();
        let better = match &tree {
            None => true,
            Some(t) => match s.algorithm {
                Algorithm::Optimal => (order.len(), cost) < (t.order.len(), t.cost),
                Algorithm::MaxSuccess => {
                    let pr = |o: &[UnitId]| o.iter().map(|&u| p.success(u)).product::<f64>();
                    pr(&order) > pr(&t.order) || (pr(&order) == pr(&t.order) && cost < t.cost)
                }
                _ => cost < t.cost,
            },
        };
        if better {
            let f = &p.foon;
            let spec = |o: &crate::model::object::ObjId| f.object(*o).to_spec(&f.names);
            tree = Some(Consolidated {
                from: order.iter().map(|u| from[u.index()]).collect(),
                units: order
                    .iter()
                    .map(|&u| ListedUnit {
                        input_nodes: f.inputs(u).iter().map(spec).collect(),
                        motion_node: f.motion_written(u).into_owned(),
                        output_nodes: f.outputs(u).iter().map(spec).collect(),
                    })
                    .collect(),
                goal: spec(&g),
                goal_id: g,
                order,
                cost,
            });
        }
    }
    Consolidation {
        candidates,
        goal,
        problem: p,
        tree,
    }
}
