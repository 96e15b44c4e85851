//! The additive heuristic h_add over the goal's delete-free task: each
//! fact's cost is that of its cheapest achiever plus the costs of what the
//! achiever needs (Bonet and Geffner). Its achievers give a plan, not
//! optimal but good, which seeds the exact search's incumbent.

use crate::search::heuristics::Rate;
use crate::search::relaxed::RelaxedTask;

/// A good plan to start from: every fact gets the achiever of least
/// additive cost (cost of the action plus the costs of what it needs, by
/// Dijkstra), and the plan is what the goal needs of those achievers. With
/// costs of at least 0 a fact's achiever is fixed before any fact popped
/// later can offer a cheaper one, so the plan has no cycle.
pub fn additive_plan(task: &RelaxedTask) -> Vec<u32> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let n = task.n_facts();
    let mut h = vec![f64::INFINITY; n];
    let mut achiever = vec![u32::MAX; n];
    let mut unmet: Vec<u32> = (0..task.n_actions())
        .map(|a| task.pre.row(a).len() as u32)
        .collect();
    let mut sum = vec![0.0f64; task.n_actions()];
    let mut heap = BinaryHeap::new();
    let mut done = vec![false; n];
    let push = |a: u32,
                sum: &[f64],
                h: &mut [f64],
                achiever: &mut [u32],
                heap: &mut BinaryHeap<(Reverse<Rate>, u32)>| {
        let c = task.cost[a as usize] + sum[a as usize];
        for &f in task.add.row(a as usize) {
            if c < h[f as usize] {
                h[f as usize] = c;
                achiever[f as usize] = a;
                heap.push((Reverse(Rate(c)), f));
            }
        }
    };
    for a in 0..task.n_actions() as u32 {
        if unmet[a as usize] == 0 {
            push(a, &sum, &mut h, &mut achiever, &mut heap);
        }
    }
    while let Some((_, f)) = heap.pop() {
        if std::mem::replace(&mut done[f as usize], true) {
            continue;
        }
        for &a in task.consumers.row(f as usize) {
            sum[a as usize] += h[f as usize];
            unmet[a as usize] -= 1;
            if unmet[a as usize] == 0 {
                push(a, &sum, &mut h, &mut achiever, &mut heap);
            }
        }
    }
    let keep = needed(task, &achiever);
    let mut plan: Vec<u32> = (0..task.n_actions() as u32)
        .filter(|&a| keep[a as usize])
        .collect();
    let level = |a: u32| task.cost[a as usize] + sum[a as usize];
    plan.sort_by(|&a, &b| level(a).total_cmp(&level(b)));
    plan
}

/// The actions the goal needs when each fact is made by `achiever[fact]`:
/// back from the goal through the achievers and their preconditions.
pub(crate) fn needed(task: &RelaxedTask, achiever: &[u32]) -> Vec<bool> {
    let mut keep = vec![false; task.n_actions()];
    let mut seen = vec![false; task.n_facts()];
    let mut stack = vec![task.goal];
    seen[task.goal as usize] = true;
    while let Some(f) = stack.pop() {
        let a = achiever[f as usize];
        debug_assert!(a != u32::MAX, "every needed fact has an achiever");
        if std::mem::replace(&mut keep[a as usize], true) {
            continue;
        }
        for &g in task.pre.row(a as usize) {
            if !std::mem::replace(&mut seen[g as usize], true) {
                stack.push(g);
            }
        }
    }
    keep
}
