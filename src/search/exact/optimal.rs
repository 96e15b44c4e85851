//! Exact optimum: the executable task tree of least total cost (fewest
//! distinct units, highest success probability, or a user's costs). This is
//! optimal delete-free planning (h+), solved by implicit hitting sets in the
//! manner of Haslum, Slaney and Thiébaux: every plan uses some action of each
//! landmark; a cheapest set of actions that meets every landmark found so far
//! is a lower bound, and once such a set makes the goal it is an optimal
//! plan. When it does not, the actions it leaves out contain a new landmark,
//! found by growing the set as far as it can go without making the goal.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use crate::search::exact::cost::UnitCost;
use crate::search::exact::hitting_set;
use crate::search::reachability::Reachability;
use crate::search::relaxed::{Closure, RelaxedTask};

/// An optimal tree.
#[derive(Clone, Debug)]
pub struct Optimum {
    /// Its units, listed so that checking the tree gives their execution
    /// order back.
    pub tree: TaskTree,
}

impl Optimum {
    /// The units in execution order.
    pub fn order(&self) -> Vec<UnitId> {
        self.tree.units.iter().rev().copied().collect()
    }
}

/// `None` when the goal cannot be made at all.
pub fn solve(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    cost: &dyn UnitCost,
) -> Option<Optimum> {
    if p.in_kitchen(goal) {
        return Some(Optimum {
            tree: TaskTree {
                goal,
                units: Vec::new(),
            },
        });
    }
    if !reach.can_make(goal) {
        return None;
    }
    let task = RelaxedTask::build(p, goal, |u| reach.unit_can_run(u), cost)?;
    let (plan, _) = minimal_plan(&task);
    Some(Optimum {
        tree: TaskTree {
            goal,
            // The check prefers the reverse of the listed order.
            units: plan.iter().rev().map(|&a| task.units[a as usize]).collect(),
        },
    })
}

/// A cheapest plan of a task whose goal is reachable: its actions in an
/// order in which each runs after what it needs, and its cost.
///
/// Between exact hitting sets the loop grows its set greedily (one cheapest
/// action of each new landmark), which finds landmarks fast; only a set that
/// makes the goal calls for an exact hitting set, whose cost is a lower bound
/// on every plan. The best plan seen is the incumbent: once the lower bound
/// meets its cost, it is optimal.
///
/// Ctrl-C (under [`crate::interrupt::polling`]) stops it early with the
/// incumbent, a plan but perhaps not a cheapest one.
pub fn minimal_plan(task: &RelaxedTask) -> (Vec<u32>, f64) {
    let (plan, cost, _) = minimal_plan_within(task, u64::MAX);
    (plan, cost)
}

/// [`minimal_plan`] within about `budget` steps of work (steps of the
/// closures, and each node of a hitting-set search counted as the size of
/// its landmarks, which it reads): the plan, its cost, and whether it is
/// proven cheapest. When the budget runs out, or Ctrl-C stops the search,
/// the plan is the best one found so far and the flag is false.
pub fn minimal_plan_within(task: &RelaxedTask, budget: u64) -> (Vec<u32>, f64, bool) {
    let cost_of = |plan: &[u32]| plan.iter().map(|&a| task.cost[a as usize]).sum::<f64>();
    let mut best = crate::search::heuristics::h_add::additive_plan(task);
    let mut best_cost = cost_of(&best);
    // Units that are the only way to make something the goal needs are
    // landmarks on their own: found up front, a long chain costs one round
    // instead of one round per unit.
    let mut landmarks: Vec<Vec<u32>> = crate::search::heuristics::landmarks::forced_units(task)
        .into_iter()
        .map(|a| vec![a])
        .collect();
    let mut hitting: Vec<u32> = landmarks.iter().map(|l| l[0]).collect();
    let mut lower = 0.0;
    // Candidate actions for growing a set: the dearest first, so that the
    // landmarks found are made of cheap actions where possible.
    let mut by_cost: Vec<u32> = (0..task.n_actions() as u32).collect();
    by_cost.sort_by(|&a, &b| {
        task.cost[b as usize]
            .total_cmp(&task.cost[a as usize])
            .then(b.cmp(&a))
    });
    let mut spent = 0u64;
    // Each step below is a closure's move or a hitting-set node, either of
    // which can be long on a large task: the flag is read at every one.
    let stopped = crate::util::interrupt::requested;
    loop {
        if lower >= best_cost - hitting_set::EPS {
            return (best, best_cost, true);
        }
        let mut closure = Closure::new(task);
        for &a in &hitting {
            closure.allow(a, false);
        }
        if closure.goal_reached() {
            let plan = extract(task, &closure);
            let c = cost_of(&plan);
            if c < best_cost {
                best = plan;
                best_cost = c;
            }
            spent = spent.saturating_add(closure.steps());
            // Every plan meets every landmark, so the incumbent is a
            // hitting set to start from.
            let size: u64 = landmarks.iter().map(|l| l.len() as u64 + 1).sum();
            let mut stop = || {
                spent = spent.saturating_add(size);
                spent > budget || stopped()
            };
            let (set, c, proven) =
                super::reduce::solve_until(&task.cost, &landmarks, best.clone(), lower, &mut stop);
            if !proven {
                return (best, best_cost, false);
            }
            hitting = set;
            lower = c;
            continue;
        }
        let mut out_of_time = |c: &Closure| spent.saturating_add(c.steps()) > budget || stopped();
        let Some(landmark) = grow_landmark(&mut closure, &by_cost, &mut out_of_time) else {
            return (best, best_cost, false);
        };
        spent = spent.saturating_add(closure.steps());
        let cheapest = *landmark
            .iter()
            .min_by(|&&a, &&b| task.cost[a as usize].total_cmp(&task.cost[b as usize]))
            .expect("a landmark is never empty when the goal is reachable");
        landmarks.push(landmark);
        hitting.push(cheapest);
    }
}

/// The landmark a closure that does not make the goal leaves out: the
/// closure is grown by each action of `order` it lacks, kept where it does
/// not make the goal, and those that would make it are the landmark (every
/// plan uses one of them). `stop` is asked after each action tried, with
/// the closure as it is; `None` once it says yes.
pub(crate) fn grow_landmark(
    closure: &mut Closure,
    order: &[u32],
    stop: &mut dyn FnMut(&Closure) -> bool,
) -> Option<Vec<u32>> {
    let mut landmark = Vec::new();
    for &a in order {
        if closure.allowed[a as usize] {
            continue;
        }
        let mark = closure.mark();
        closure.allow(a, true);
        if closure.goal_reached() {
            closure.undo_to(mark);
            landmark.push(a);
        }
        if stop(closure) {
            return None;
        }
    }
    Some(landmark)
}

/// The part of a goal-reaching closure that the goal needs: from the goal
/// back through the first action that made each needed fact. Returned in
/// the order the actions fired.
pub(crate) fn extract(task: &RelaxedTask, closure: &Closure) -> Vec<u32> {
    let fired = closure.fired_in_order();
    let mut supporter = vec![u32::MAX; task.n_facts()];
    for &a in &fired {
        for &f in task.add.row(a as usize) {
            if supporter[f as usize] == u32::MAX {
                supporter[f as usize] = a;
            }
        }
    }
    let keep = crate::search::heuristics::h_add::needed(task, &supporter);
    fired.into_iter().filter(|&a| keep[a as usize]).collect()
}
