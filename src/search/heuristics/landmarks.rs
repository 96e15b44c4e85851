//! Landmarks of the goal's delete-free task: actions every plan contains.
//! The cheapest to find are the forced ones — the only achiever of the
//! goal, and from each such action the only achievers of its
//! preconditions; the exact search starts its hitting sets from them, and
//! finds the rest itself as it grows sets that miss the goal.

use crate::search::relaxed::RelaxedTask;

/// Actions every plan contains: the only achiever of the goal, and, from
/// each such action, the only achievers of its preconditions.
pub fn forced_units(task: &RelaxedTask) -> Vec<u32> {
    let mut achievers = vec![Vec::new(); task.n_facts()];
    for a in 0..task.n_actions() {
        for &f in task.add.row(a) {
            achievers[f as usize].push(a as u32);
        }
    }
    let mut forced = Vec::new();
    let mut taken = vec![false; task.n_actions()];
    let mut seen = vec![false; task.n_facts()];
    let mut stack = vec![task.goal];
    seen[task.goal as usize] = true;
    while let Some(f) = stack.pop() {
        let [a] = achievers[f as usize][..] else {
            continue;
        };
        if std::mem::replace(&mut taken[a as usize], true) {
            continue;
        }
        forced.push(a);
        for &g in task.pre.row(a as usize) {
            if !std::mem::replace(&mut seen[g as usize], true) {
                stack.push(g);
            }
        }
    }
    forced
}
