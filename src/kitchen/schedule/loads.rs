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
}
