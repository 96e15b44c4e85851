//! The exact one-machine bound of a container: its units run one after
//! another, each no sooner than its head and followed by its tail, and
//! none interrupted. Jackson's preemptive bound lets a unit be cut in two;
//! a container that holds nearly every unit of a tree (beef stroganoff's
//! pan) can leave a gap of many seconds between that bound and the best
//! schedule. Carlier's branch and bound (1982) closes it: Schrage's list
//! schedule (the free unit of longest tail first) is optimal unless a
//! unit `c` of shorter tail delays a critical block `J`; every better
//! schedule then puts `c` before all of `J` or after all of `J`, so the
//! two branches raise `c`'s tail or head and search again, each cut by
//! Jackson's bound and the block's own bound.
//!
//! With a node limit the answer is still a lower bound: the best list
//! schedule found, or the least bound of a branch left unexplored.

use super::solve::Jackson;

/// The nodes one bound may spend; past them the unexplored branches'
/// bounds are used.
const NODES: u32 = 32;

/// A lower bound on the latest end plus tail of every non-preemptive
/// schedule of `jobs` `(head, length, tail)` on one machine, at least
/// Jackson's preemptive bound; the optimum unless the node limit ran out.
pub fn bound(jobs: &[(u64, u64, u64)], scratch: &mut Scratch) -> u64 {
    if jobs.len() < 2 {
        return jobs.iter().map(|j| j.0 + j.1 + j.2).max().unwrap_or(0);
    }
    scratch.jobs.clear();
    scratch.jobs.extend_from_slice(jobs);
    let mut st = Carlier {
        ub: u64::MAX,
        open: u64::MAX,
        nodes: NODES,
        jackson: std::mem::take(&mut scratch.jackson),
        buf: Vec::new(),
        order: Vec::new(),
    };
    let mut js = std::mem::take(&mut scratch.jobs);
    st.node(&mut js);
    scratch.jobs = js;
    scratch.jackson = st.jackson;
    st.ub.min(st.open)
}

/// Buffers kept between calls.
#[derive(Debug, Default)]
pub struct Scratch {
    jobs: Vec<(u64, u64, u64)>,
    jackson: Jackson,
}

struct Carlier {
    /// The best list schedule's value.
    ub: u64,
    /// The least bound of a branch not explored (node limit).
    open: u64,
    nodes: u32,
    jackson: Jackson,
    buf: Vec<(u64, u64, u64)>,
    order: Vec<usize>,
}

impl Carlier {
    fn lower(&mut self, jobs: &[(u64, u64, u64)]) -> u64 {
        self.buf.clear();
        self.buf.extend_from_slice(jobs);
        self.jackson.bound(&mut self.buf)
    }

    fn node(&mut self, jobs: &mut [(u64, u64, u64)]) {
        let lb = self.lower(jobs);
        if lb >= self.ub {
            return;
        }
        if self.nodes == 0 {
            self.open = self.open.min(lb);
            return;
        }
        self.nodes -= 1;
        // Schrage: at each point, of the released jobs the longest tail.
        let n = jobs.len();
        self.order.clear();
        let mut start = vec![0u64; n];
        let mut done = vec![false; n];
        let mut t = 0u64;
        for _ in 0..n {
            let soonest = (0..n)
                .filter(|&j| !done[j])
                .map(|j| jobs[j].0)
                .min()
                .expect("a job left");
            t = t.max(soonest);
            let j = (0..n)
                .filter(|&j| !done[j] && jobs[j].0 <= t)
                .max_by_key(|&j| (jobs[j].2, std::cmp::Reverse(j)))
                .expect("a released job");
            done[j] = true;
            start[j] = t;
            t += jobs[j].1;
            self.order.push(j);
        }
        // The critical job b (the latest end plus tail, last such).
        let mut value = 0u64;
        let mut kb = 0;
        for (k, &j) in self.order.iter().enumerate() {
            let v = start[j] + jobs[j].1 + jobs[j].2;
            if v >= value {
                value = v;
                kb = k;
            }
        }
        self.ub = self.ub.min(value);
        if lb >= self.ub {
            return;
        }
        // The block before b without idle time, from a on.
        let mut ka = kb;
        while ka > 0 {
            let (prev, cur) = (self.order[ka - 1], self.order[ka]);
            if start[prev] + jobs[prev].1 < start[cur] {
                break;
            }
            ka -= 1;
        }
        let qb = jobs[self.order[kb]].2;
        // c: the last job of the block with a tail shorter than b's.
        let Some(kc) = (ka..kb).rev().find(|&k| jobs[self.order[k]].2 < qb) else {
            // Schrage's schedule is optimal here.
            return;
        };
        let c = self.order[kc];
        let block: Vec<usize> = self.order[kc + 1..=kb].to_vec();
        let r_min = block.iter().map(|&j| jobs[j].0).min().unwrap_or(0);
        let q_min = block.iter().map(|&j| jobs[j].2).min().unwrap_or(0);
        let p_sum: u64 = block.iter().map(|&j| jobs[j].1).sum();
        let saved = jobs[c];
        // c after the block.
        jobs[c].0 = saved.0.max(r_min + p_sum);
        let after = jobs[c].0.max(r_min + p_sum) + saved.1 + q_min.min(saved.2);
        if after.max(r_min + p_sum + q_min) < self.ub {
            self.node(jobs);
        }
        jobs[c] = saved;
        // c before the block.
        jobs[c].2 = saved.2.max(p_sum + q_min);
        let before = r_min.min(saved.0) + saved.1 + p_sum + q_min;
        if before < self.ub {
            self.node(jobs);
        }
        jobs[c] = saved;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The best non-preemptive order by trying every order.
    fn brute(jobs: &[(u64, u64, u64)]) -> u64 {
        fn go(jobs: &[(u64, u64, u64)], used: &mut Vec<bool>, t: u64, worst: u64, best: &mut u64) {
            if used.iter().all(|&u| u) {
                *best = (*best).min(worst);
                return;
            }
            for j in 0..jobs.len() {
                if !used[j] {
                    used[j] = true;
                    let s = t.max(jobs[j].0);
                    let w = worst.max(s + jobs[j].1 + jobs[j].2);
                    go(jobs, used, s + jobs[j].1, w, best);
                    used[j] = false;
                }
            }
        }
        let mut best = u64::MAX;
        go(jobs, &mut vec![false; jobs.len()], 0, 0, &mut best);
        best
    }

    #[test]
    fn carlier_finds_the_best_order_of_small_sets_and_beats_preemption() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = |m: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % m
        };
        let mut stronger = 0;
        let mut scratch = Scratch::default();
        for _ in 0..300 {
            let n = 2 + next(5) as usize;
            let jobs: Vec<(u64, u64, u64)> =
                (0..n).map(|_| (next(10), 1 + next(6), next(10))).collect();
            let exact = brute(&jobs);
            let got = bound(&jobs, &mut scratch);
            assert_eq!(got, exact, "{jobs:?}");
            let pre = Jackson::default().bound(&mut jobs.clone());
            assert!(pre <= got);
            if pre < got {
                stronger += 1;
            }
        }
        assert!(
            stronger > 10,
            "only {stronger} sets gained on Jackson's bound"
        );
    }
}
