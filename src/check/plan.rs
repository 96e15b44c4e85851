//! A planner's plan as a task tree: its units become a [`TaskTree`] checked
//! like any other, and the plan's own order is checked too (a planner
//! promises more than that the units can be put in some order).

use crate::format::pddl::plan::PlanStep;
use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::{TaskTree, Verdict};
use rustc_hash::FxHashSet;

/// The outcome of checking a plan.
#[derive(Clone, Debug)]
pub struct PlanCheck {
    /// The plan's distinct units (a repeated step counts once).
    pub tree: TaskTree,
    /// The check of that tree: executable in some order, or where it is
    /// blocked.
    pub verdict: Verdict,
    /// The first step that cannot run where the plan puts it, if any.
    pub out_of_order: Option<OutOfOrder>,
    /// Steps that repeat an earlier step's unit.
    pub repeated: usize,
}

/// A step whose required input neither the kitchen nor an earlier step has.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutOfOrder {
    /// Index into the plan's steps.
    pub step: usize,
    /// The required input the step lacks.
    pub missing: ObjId,
}

impl PlanCheck {
    /// The tree is executable and the plan's order is one that works.
    pub fn is_executable(&self) -> bool {
        self.verdict.is_executable() && self.out_of_order.is_none()
    }
}

/// Checks the plan `steps` for `goal`.
pub fn check(p: &Problem, goal: ObjId, steps: &[PlanStep]) -> PlanCheck {
    let mut units: Vec<UnitId> = Vec::with_capacity(steps.len());
    let mut distinct = FxHashSet::default();
    for s in steps {
        if distinct.insert(s.unit) {
            units.push(s.unit);
        }
    }
    let repeated = steps.len() - units.len();
    // A tree lists its units in the order a search picked them, the reverse
    // of execution; so the checker's preferred order is the plan's.
    let tree = TaskTree {
        goal,
        units: units.iter().rev().copied().collect(),
    };
    let verdict = tree.check(p);
    PlanCheck {
        tree,
        verdict,
        out_of_order: first_out_of_order(p, steps),
        repeated,
    }
}

/// Runs the steps in the plan's order from the kitchen (what a unit outputs
/// is there afterwards, as in [`TaskTree::check`]).
fn first_out_of_order(p: &Problem, steps: &[PlanStep]) -> Option<OutOfOrder> {
    let mut have: FxHashSet<ObjId> = FxHashSet::default();
    for (k, s) in steps.iter().enumerate() {
        if let Some(&missing) = p
            .required(s.unit)
            .iter()
            .find(|&&o| !p.in_kitchen(o) && !have.contains(&o))
        {
            return Some(OutOfOrder { step: k, missing });
        }
        have.extend(p.foon.outputs(s.unit).iter().copied());
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Dataset;
    use crate::search::{exact::cost::UnitCount, exact::optimal, reachability::Reachability};

    fn lemonade() -> (Dataset, ObjId, Vec<PlanStep>) {
        let data = Dataset::example();
        let p = &data.problem;
        let (goal, _) = crate::model::goal::resolve(p, &data.goals, "lemonade").unwrap();
        let o = optimal::solve(p, &Reachability::compute(p), goal, &UnitCount).unwrap();
        let steps = o
            .order()
            .iter()
            .enumerate()
            .map(|(i, &unit)| PlanStep { line: i + 1, unit })
            .collect();
        (data, goal, steps)
    }

    #[test]
    fn the_optimal_order_is_an_executable_plan() {
        let (data, goal, steps) = lemonade();
        let c = check(&data.problem, goal, &steps);
        assert!(c.is_executable(), "{c:?}");
        assert_eq!(c.tree.units.len(), 4);
    }

    #[test]
    fn a_plan_in_the_wrong_order_is_not_executable_though_its_tree_is() {
        let (data, goal, mut steps) = lemonade();
        steps.reverse();
        let c = check(&data.problem, goal, &steps);
        assert!(c.verdict.is_executable());
        assert_eq!(c.out_of_order.as_ref().map(|o| o.step), Some(0));
        assert!(!c.is_executable());
    }

    #[test]
    fn a_plan_short_of_the_goal_is_not_executable() {
        let (data, goal, mut steps) = lemonade();
        steps.pop();
        let c = check(&data.problem, goal, &steps);
        assert!(c.out_of_order.is_none());
        assert!(!c.verdict.is_executable());
    }
}
