//! The agents' loads as a lower bound when two agents differ in speed (a
//! robot that takes twice a person's time for hand work): the least
//! makespan of the fractional assignment, each unit split between the two
//! agents as one likes, each agent busy from the time it is free.
//!
//! Every schedule gives each unit wholly to one agent, so its makespan is
//! at least each agent's free time plus the units it was given, and so at
//! least this fractional optimum. The optimum gives agent 0 the units in
//! increasing order of the ratio of agent 0's duration to agent 1's (an
//! exchange argument: a unit of lower ratio moved to agent 0 frees more of
//! agent 1 per second it costs) until the two loads meet, the unit where
//! they meet split. For agents alike it is the work spread over both,
//! after their free times.

use super::solve::CANNOT;
use std::cmp::Ordering;

/// The units in the order agent 0 takes them: first those only agent 0
/// can do, then by increasing ratio of agent 0's duration to agent 1's,
/// then those only agent 1 can do (and those no agent can do, last).
/// `dur[i * 2 + a]` is unit i's duration on agent a.
pub fn ratio_order(n: usize, dur: &[u64]) -> Vec<u32> {
    let mut order: Vec<u32> = (0..n as u32).collect();
    let key = |i: u32| {
        let (a, b) = (dur[i as usize * 2], dur[i as usize * 2 + 1]);
        match (a == CANNOT, b == CANNOT) {
            (false, true) => 0,
            (false, false) => 1,
            (true, false) => 2,
            (true, true) => 3,
        }
    };
    order.sort_by(|&i, &j| {
        key(i).cmp(&key(j)).then_with(|| {
            if key(i) != 1 {
                return Ordering::Equal;
            }
            let (ai, bi) = (dur[i as usize * 2] as u128, dur[i as usize * 2 + 1] as u128);
            let (aj, bj) = (dur[j as usize * 2] as u128, dur[j as usize * 2 + 1] as u128);
            (ai * bj).cmp(&(aj * bi))
        })
    });
    order
}

/// The least makespan of the fractional assignment of the units `left`
/// (in [`ratio_order`]) to two agents free at `free`, rounded up; `CANNOT`
/// when some unit no agent can do.
pub fn two_agents(free: [u64; 2], dur: &[u64], left: impl Iterator<Item = u32> + Clone) -> u64 {
    // Agent 0 starts with the units only it can do; agent 1 with the rest.
    let mut l = free[0] as u128;
    let mut r = free[1] as u128;
    for i in left.clone() {
        let (a, b) = (dur[i as usize * 2], dur[i as usize * 2 + 1]);
        match (a == CANNOT, b == CANNOT) {
            (false, true) => l += a as u128,
            (_, false) => r += b as u128,
            (true, true) => return CANNOT,
        }
    }
    for i in left {
        let (a, b) = (dur[i as usize * 2], dur[i as usize * 2 + 1]);
        if a == CANNOT || b == CANNOT {
            continue;
        }
        if l >= r {
            break;
        }
        let (a, b) = (a as u128, b as u128);
        if l + a <= r - b {
            l += a;
            r -= b;
            continue;
        }
        // The loads meet inside this unit: l + x a = r - x b.
        let meet = (l * b + r * a).div_ceil(a + b);
        return meet.min(u64::MAX as u128 - 1) as u64;
    }
    l.max(r).min(u64::MAX as u128 - 1) as u64
}

/// The weights `(w0, w1)` of the dual bounds of two agents' fractional
/// loads: for any weight `λ = w0 / (w0 + w1)`, every assignment of a set of
/// units ends at least `λ f0 + (1 - λ) f1 + Σ min(λ a, (1 - λ) b)` (a unit's
/// durations `a`, `b`; free times `f0`, `f1`), the mean of the two agents'
/// ends. The best `λ` is 0, 1 or one of the units' `b / (a + b)`, so
/// these are those, each once (reduced), at most 8 of the units' (`(1, 1)`
/// alone for agents alike).
pub fn dual_weights(dur: &[u64]) -> Vec<(u64, u64)> {
    let mut ws: Vec<(u64, u64)> = dur
        .chunks_exact(2)
        .filter(|d| d[0] != CANNOT && d[1] != CANNOT && d[0] + d[1] > 0)
        .map(|d| {
            let g = gcd(d[0], d[1]).max(1);
            (d[1] / g, d[0] / g)
        })
        .collect();
    ws.sort_unstable();
    ws.dedup();
    ws.truncate(8);
    // λ = 1 and λ = 0: one agent's end alone, where the other cannot do
    // the units.
    ws.extend([(1, 0), (0, 1)]);
    ws
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// A bound on the makespan from the units `units`, given as (time that
/// must follow its end, durations on the two agents) with that time
/// decreasing: for each prefix, whose units all leave at least the last
/// one's time `q` after their end, `q` plus the least end of the prefix on
/// two agents free at `free` — the least of either agent doing it alone
/// and, both used, the dual bound of each weight of `weights`.
pub fn two_agents_after(
    free: [u64; 2],
    weights: &[(u64, u64)],
    units: impl Iterator<Item = (u64, [u64; 2])> + Clone,
) -> u64 {
    let mut lb = 0u64;
    for &(w0, w1) in weights {
        let (w0, w1) = (w0 as u128, w1 as u128);
        let den = w0 + w1;
        let mut both = w0 * free[0] as u128 + w1 * free[1] as u128;
        let mut alone = [Some(free[0] as u128), Some(free[1] as u128)];
        for (q, d) in units.clone() {
            let part = |a: usize, w: u128| (d[a] != CANNOT).then(|| w * d[a] as u128);
            match (part(0, w0), part(1, w1)) {
                (Some(x), Some(y)) => both += x.min(y),
                (Some(x), None) | (None, Some(x)) => both += x,
                (None, None) => return CANNOT,
            }
            for (a, t) in alone.iter_mut().enumerate() {
                *t = t.and_then(|t| (d[a] != CANNOT).then(|| t + d[a] as u128));
            }
            let mut least = both.div_ceil(den);
            for t in alone.into_iter().flatten() {
                least = least.min(t);
            }
            let b = (least + q as u128).min(u64::MAX as u128 - 1) as u64;
            lb = lb.max(b);
        }
    }
    lb
}

/// The agents' loads between heads and tails: every set of units that
/// start no sooner than `r` and leave at least `q` after they end is done
/// inside `[r, makespan - q]`, so the makespan is at least `r` plus the
/// set's least load over the agents plus `q`. Asked of each set cut out by
/// a head and a time after (`after[i]`: what must follow unit i's end).
/// On two agents whose work comes late in the chains this beats the
/// heads, the tails and the whole load alone.
pub fn between_heads_and_tails(agents: usize, dur: &[u64], head: &[u64], after: &[u64]) -> u64 {
    let n = head.len();
    let mut by_after: Vec<usize> = (0..n).collect();
    by_after.sort_by_key(|&i| std::cmp::Reverse(after[i]));
    let mut rs: Vec<u64> = head.to_vec();
    rs.sort_unstable();
    rs.dedup();
    let weights = if agents == 2 {
        dual_weights(dur)
    } else {
        Vec::new()
    };
    let mut lb = 0u64;
    for &r in &rs {
        let inside = by_after.iter().copied().filter(|&i| head[i] >= r);
        let b = if agents == 2 {
            // Both agents free at r: the prefixes by time after.
            let units = inside.map(|i| (after[i], [dur[i * 2], dur[i * 2 + 1]]));
            two_agents_after([r, r], &weights, units)
        } else {
            // The fastest work over the agents, from r on.
            let mut work = 0u64;
            let mut most = 0u64;
            for i in inside {
                let fast = (0..agents)
                    .map(|a| dur[i * agents + a])
                    .min()
                    .unwrap_or(CANNOT);
                work = work.saturating_add(fast);
                let load = work.div_ceil(agents.max(1) as u64);
                most = most.max(r.saturating_add(load).saturating_add(after[i]));
            }
            most
        };
        lb = lb.max(b);
    }
    lb
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alike_agents_spread_the_work_and_a_slower_one_takes_less() {
        // Alike: 3 + 4 + 5 over two, from free times 0 and 2: ceil(14 / 2).
        let dur = [3, 3, 4, 4, 5, 5];
        let order = ratio_order(3, &dur);
        assert_eq!(two_agents([0, 2], &dur, order.iter().copied()), 7);
        // A person (agent 0) twice as fast at hand work as the robot:
        // four cuts of 30 s (60 s for the robot) are shared 8/3 to 4/3,
        // 80 s, not the 60 s of the person's work over two.
        let dur = [30, 60, 30, 60, 30, 60, 30, 60];
        let order = ratio_order(4, &dur);
        assert_eq!(two_agents([0, 0], &dur, order.iter().copied()), 80);
        // With the heat (600 s for both) it goes to the robot first.
        let dur = [30, 60, 600, 600, 30, 60];
        let order = ratio_order(3, &dur);
        assert_eq!(order[2], 1);
        assert_eq!(two_agents([0, 0], &dur, order.iter().copied()), 330);
        // Only agent 1 can do unit 0.
        let dur = [CANNOT, 10, 1, 1];
        let order = ratio_order(2, &dur);
        assert_eq!(two_agents([0, 0], &dur, order.iter().copied()), 10);
        let dur = [CANNOT, CANNOT];
        assert_eq!(two_agents([0, 0], &dur, [0u32].into_iter()), CANNOT);
    }

    #[test]
    fn the_dual_bounds_meet_the_fractional_loads() {
        // Against the greedy of `two_agents` (a different method), on
        // random units and free times: one set (every time after 0), the
        // least of sharing and either agent alone.
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = |n: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % n
        };
        for _ in 0..500 {
            let n = 1 + next(6) as usize;
            let dur: Vec<u64> = (0..2 * n)
                .map(|_| if next(7) == 0 { CANNOT } else { 1 + next(9) })
                .collect();
            if dur.chunks(2).any(|d| d[0] == CANNOT && d[1] == CANNOT) {
                continue;
            }
            let free = [next(10), next(10)];
            let order = ratio_order(n, &dur);
            let alone = |a: usize| -> Option<u64> {
                (0..n).try_fold(free[a], |t, i| {
                    (dur[i * 2 + a] != CANNOT).then(|| t + dur[i * 2 + a])
                })
            };
            let mut want = two_agents(free, &dur, order.iter().copied());
            for a in 0..2 {
                want = want.min(alone(a).unwrap_or(CANNOT));
            }
            let units = (0..n).map(|i| (0u64, [dur[i * 2], dur[i * 2 + 1]]));
            let got = two_agents_after(free, &dual_weights(&dur), units);
            assert_eq!(got, want, "{dur:?} {free:?}");
        }
    }

    #[test]
    fn the_work_after_a_head_is_spread_from_that_head() {
        // Unit 0 (2 s) is needed by units 1, 2 and 3 (2 s each), on two
        // arms: those three start at 2 at the soonest, and take 3 s of the
        // two arms' time at the least, so 5 s; the chain (4 s) and the
        // whole work over two (4 s) say less. (The optimum is 6 s.)
        let dur = [2, 2, 2, 2, 2, 2, 2, 2];
        let head = [0, 2, 2, 2];
        let after = [2, 0, 0, 0];
        assert_eq!(between_heads_and_tails(2, &dur, &head, &after), 5);
        // The same the other way round: three units needed by a last one.
        let head = [2, 0, 0, 0];
        let after = [0, 2, 2, 2];
        assert_eq!(between_heads_and_tails(2, &dur, &head, &after), 5);
        // Three agents alike: 2 + 6 / 3.
        let dur3 = [2; 12];
        let head = [0, 2, 2, 2];
        let after = [2, 0, 0, 0];
        assert_eq!(between_heads_and_tails(3, &dur3, &head, &after), 4);
    }
}
