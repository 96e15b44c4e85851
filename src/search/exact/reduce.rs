//! Reductions of a hitting-set instance before its branch and bound
//! ([`super::hitting_set`]), each keeping the least cost: a landmark of one
//! action forces it; a landmark that holds another is met whenever the
//! other is and goes; an action whose landmarks are all landmarks of
//! another action that costs no more (an equal one of lower id, among
//! equals) is never needed and goes. Repeated until nothing changes. The
//! implicit hitting sets of the exact search find landmarks one at a time
//! and many hold earlier ones; without them, the branch and bound took most
//! of the time of the menu of the shared FOON.

use super::hitting_set;

/// A cheapest set of actions meeting every landmark, as
/// [`hitting_set::solve_until`] gives, found on the reduced instance, with
/// the same stop: `start` is a known solution and `floor` a lower bound;
/// `stop` is asked before each round of the reduction (each reads the whole
/// instance, as a node of the branch and bound does) and then before each
/// node. Once it says yes the answer is the best set known so far (`start`,
/// if the reduction had not finished) and the flag, true when the set is
/// proven cheapest, is false.
pub fn solve_until(
    cost: &[f64],
    landmarks: &[Vec<u32>],
    start: Vec<u32>,
    floor: f64,
    stop: &mut dyn FnMut() -> bool,
) -> (Vec<u32>, f64, bool) {
    let n = cost.len();
    let mut lms = sorted(landmarks);
    let mut chosen = vec![false; n];
    let mut excluded = vec![false; n];
    loop {
        if stop() {
            let c = start.iter().map(|&a| cost[a as usize]).sum();
            return (start, c, false);
        }
        let mut changed = false;
        for l in &lms {
            if let [a] = l[..]
                && !chosen[a as usize]
            {
                chosen[a as usize] = true;
                changed = true;
            }
        }
        lms.retain(|l| !l.iter().any(|&a| chosen[a as usize]));
        for l in &mut lms {
            l.retain(|&a| !excluded[a as usize]);
        }
        let before = lms.len();
        lms = without_supersets(lms, n);
        changed |= lms.len() < before;
        changed |= exclude_dominated(cost, &lms, &mut excluded);
        if !changed {
            break;
        }
    }
    for l in &mut lms {
        l.retain(|&a| !excluded[a as usize]);
    }
    let fixed: Vec<u32> = (0..n as u32).filter(|&a| chosen[a as usize]).collect();
    let fixed_cost: f64 = fixed.iter().map(|&a| cost[a as usize]).sum();
    // The known solution, less what is fixed, mended where a reduced
    // landmark lost the action it used: still a solution, so still a bound.
    let mut rest: Vec<u32> = start
        .into_iter()
        .filter(|&a| !chosen[a as usize] && !excluded[a as usize])
        .collect();
    let mut have = vec![false; n];
    for &a in &rest {
        have[a as usize] = true;
    }
    for l in &lms {
        if !l.iter().any(|&a| have[a as usize]) {
            let &a = l
                .iter()
                .min_by(|&&a, &&b| cost[a as usize].total_cmp(&cost[b as usize]))
                .expect("a reduced landmark is never empty");
            have[a as usize] = true;
            rest.push(a);
        }
    }
    let (mut set, _, proven) = hitting_set::solve_until(cost, &lms, rest, floor - fixed_cost, stop);
    set.extend(fixed);
    set.sort_unstable();
    let total = set.iter().map(|&a| cost[a as usize]).sum();
    (set, total, proven)
}

/// Each landmark's actions in order, each once: the form the reductions
/// work on.
pub(crate) fn sorted(landmarks: &[Vec<u32>]) -> Vec<Vec<u32>> {
    landmarks
        .iter()
        .map(|l| {
            let mut l = l.clone();
            l.sort_unstable();
            l.dedup();
            l
        })
        .collect()
}

/// The landmarks that hold no other (of two equal ones, the first stays).
pub(crate) fn without_supersets(mut lms: Vec<Vec<u32>>, n: usize) -> Vec<Vec<u32>> {
    lms.sort_by_key(Vec::len);
    // Kept landmarks by their smallest action: a kept landmark inside `l`
    // has its smallest action in `l`.
    let mut by_first: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut kept: Vec<Vec<u32>> = Vec::with_capacity(lms.len());
    for l in lms {
        let inside = l.iter().any(|&e| {
            by_first[e as usize]
                .iter()
                .any(|&k| kept[k].iter().all(|a| l.binary_search(a).is_ok()))
        });
        if !inside {
            if let Some(&first) = l.first() {
                by_first[first as usize].push(kept.len());
            }
            kept.push(l);
        }
    }
    kept
}

/// Excludes each action whose landmarks are all landmarks of another
/// action that costs no more; returns whether any was.
fn exclude_dominated(cost: &[f64], lms: &[Vec<u32>], excluded: &mut [bool]) -> bool {
    let n = cost.len();
    let mut inl: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (i, l) in lms.iter().enumerate() {
        for &a in l {
            inl[a as usize].push(i as u32);
        }
    }
    let mut changed = false;
    for a in 0..n {
        if excluded[a] || inl[a].is_empty() {
            continue;
        }
        // A dominating action is in every landmark of `a`: look in the
        // smallest.
        let smallest = inl[a]
            .iter()
            .min_by_key(|&&l| lms[l as usize].len())
            .copied()
            .expect("a has a landmark");
        let dominated = lms[smallest as usize].iter().any(|&b| {
            let b = b as usize;
            b != a
                && !excluded[b]
                && (cost[b] < cost[a]
                    || cost[b] == cost[a] && (inl[b].len() > inl[a].len() || b < a))
                && inl[a].iter().all(|l| inl[b].binary_search(l).is_ok())
        });
        if dominated {
            excluded[a] = true;
            changed = true;
        }
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every set of actions, cheapest meeting all landmarks.
    fn brute(cost: &[f64], lms: &[Vec<u32>]) -> f64 {
        let n = cost.len();
        (0u32..1 << n)
            .filter(|m| lms.iter().all(|l| l.iter().any(|&a| m & (1 << a) != 0)))
            .map(|m| {
                (0..n)
                    .filter(|&a| m & (1 << a) != 0)
                    .map(|a| cost[a])
                    .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn reductions_keep_the_least_cost() {
        // A small generator of instances, deterministic.
        let mut x: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = |m: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % m
        };
        for _ in 0..2000 {
            let n = 2 + next(8) as usize;
            let cost: Vec<f64> = (0..n)
                .map(|_| [0.0, 0.5, 1.0, 1.0, 2.0][next(5) as usize])
                .collect();
            let lms: Vec<Vec<u32>> = (0..1 + next(7))
                .map(|_| {
                    let mut l: Vec<u32> = (0..1 + next(4)).map(|_| next(n as u64) as u32).collect();
                    l.sort();
                    l.dedup();
                    l
                })
                .collect();
            let start: Vec<u32> = (0..n as u32).collect();
            let (set, c, proven) = solve_until(&cost, &lms, start.clone(), 0.0, &mut || false);
            let best = brute(&cost, &lms);
            assert!(proven);
            assert!((c - best).abs() < 1e-9, "{cost:?} {lms:?}: {c} vs {best}");
            for l in &lms {
                assert!(l.iter().any(|a| set.contains(a)), "{lms:?}: {set:?}");
            }
            // Stopped after k questions, in the reduction or in the branch
            // and bound: still a hitting set, no dearer than the start, and
            // said to be unproven whenever the stop was obeyed.
            for k in 0..4 {
                let mut asked = 0;
                let mut stop = || {
                    asked += 1;
                    asked > k
                };
                let (set, c, proven) = solve_until(&cost, &lms, start.clone(), 0.0, &mut stop);
                for l in &lms {
                    assert!(l.iter().any(|a| set.contains(a)), "{lms:?}: {set:?}");
                }
                let total: f64 = set.iter().map(|&a| cost[a as usize]).sum();
                let start_cost: f64 = cost.iter().sum();
                assert!((c - total).abs() < 1e-9 && total <= start_cost + 1e-9);
                assert!(!proven || asked <= k, "k = {k}: proven after a stop");
                if proven {
                    assert!((c - best).abs() < 1e-9, "{cost:?} {lms:?}: {c} vs {best}");
                }
            }
        }
    }
}
