//! Robot and human: for budgets of 0 to M human steps, the tree and the
//! steps handed to a person that make the whole tree most likely to
//! succeed (exact over trees and assignments: see
//! [`crate::search::exact::human`]).

use crate::model::graph::UnitId;
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::problem::Problem;
use crate::model::rates::Rates;
use crate::model::tree::Verdict;
use crate::search::exact::human::{Assignment, sweep};
use crate::search::meal::{MealCannotMake, meal_verdict, why_not};
use crate::search::reachability::Reachability;
use std::time::Instant;

/// The best tree and assignment for each budget from 0 to M.
#[derive(Clone, Debug)]
pub struct HumanPlan {
    /// The goals (each once).
    pub goals: Vec<ObjectSpec>,
    /// The largest budget asked for.
    pub max_human: usize,
    /// The answers, or why the goals cannot be made.
    pub outcome: HumanOutcome,
    /// Time of the whole sweep, in seconds.
    pub seconds: f64,
}

/// The answers of a sweep over budgets.
#[derive(Clone, Debug)]
pub enum HumanOutcome {
    /// Index M: the best tree and assignment with at most M human steps,
    /// each checked. The list may end before the budget asked for: past
    /// the number of units the goal's relaxed task holds (the most any
    /// tree can hand a person), every budget has the last answer.
    Sweep(Vec<(Assignment, Verdict)>),
    /// Some goal cannot be made (at any budget: a person makes nothing the
    /// robot could not), and why.
    CannotMake(MealCannotMake),
}

impl HumanPlan {
    /// The answer for the largest budget.
    pub fn last(&self) -> Option<&(Assignment, Verdict)> {
        match &self.outcome {
            HumanOutcome::Sweep(all) => all.last(),
            HumanOutcome::CannotMake(_) => None,
        }
    }
}

/// For every budget from 0 to `max_human`, the tree for all of `goals` and
/// the at most that many units handed to a person that maximise the
/// probability that every step succeeds, under `rates`.
pub fn run(
    p: &Problem,
    goals: &[(ObjId, ObjectSpec)],
    rates: &Rates,
    max_human: usize,
) -> HumanPlan {
    let start = Instant::now();
    let reach = Reachability::compute(p);
    let mut ids: Vec<ObjId> = Vec::new();
    let mut specs = Vec::new();
    for (g, s) in goals {
        if !ids.contains(g) {
            ids.push(*g);
            specs.push(s.clone());
        }
    }
    let outcome = if let Some(why) = why_not(p, &reach, &ids) {
        HumanOutcome::CannotMake(why)
    } else {
        let answers = if let [g] = ids[..] {
            sweep(p, &reach, g, rates, max_human)
        } else {
            let served = p.with_serve(&ids);
            let sp = &served.problem;
            let sr = Reachability::compute(sp);
            let rates = rates.extended(sp.foon.units().len(), 1.0);
            sweep(sp, &sr, served.meal, &rates, max_human).map(|all| {
                all.into_iter()
                    .map(|a| Assignment {
                        units: served.without_serve(&a.units),
                        human: served.without_serve(&a.human),
                        probability: a.probability,
                    })
                    .collect()
            })
        }
        .expect("every goal can be made");
        HumanOutcome::Sweep(
            answers
                .into_iter()
                .map(|a| {
                    let v = meal_verdict(p, &ids, &a.units);
                    (a, v)
                })
                .collect(),
        )
    };
    HumanPlan {
        goals: specs,
        max_human,
        outcome,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// Who performs `u` in `a`.
pub fn performer(a: &Assignment, u: UnitId) -> crate::model::rates::Performer {
    if a.human.contains(&u) {
        crate::model::rates::Performer::Human
    } else {
        crate::model::rates::Performer::Robot
    }
}
