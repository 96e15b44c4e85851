//! The paper's greedy best-first retrieval: from the goal, every object not in
//! the kitchen gets the best-scoring of its candidate units, whose required
//! inputs are then searched for in turn. Each unit and each object is taken
//! once. Nothing checks that the result can run: that is the reproduction.

use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use crate::search::heuristics::{CandidateScore, best};
use crate::util::marks::Marks;
use std::collections::VecDeque;

/// The paper's greedy retrieval for `goal`: each object reached that is not in
/// the kitchen gets the candidate unit `score` prefers (the earlier unit on
/// ties); the tree is not checked.
pub fn retrieve<S: CandidateScore>(p: &Problem, goal: ObjId, score: &S) -> TaskTree {
    let mut seen = Marks::new(p.foon.objects().len());
    let mut taken = Marks::new(p.foon.units().len());
    let mut units = Vec::new();
    let mut open = VecDeque::from([goal]);
    seen.insert(goal.index());
    while let Some(o) = open.pop_front() {
        if p.in_kitchen(o) {
            continue;
        }
        let Some(u) = best(p, score, p.foon.producers(o)) else {
            continue;
        };
        if !taken.insert(u.index()) {
            continue;
        }
        units.push(u);
        for &i in p.required(u) {
            if seen.insert(i.index()) {
                open.push_back(i);
            }
        }
    }
    TaskTree { goal, units }
}
