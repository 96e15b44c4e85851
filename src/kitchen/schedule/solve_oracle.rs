//! The exact schedule search against a brute force on small instances
//! (moved from `tests/schedule.rs`, to reach the solver without exporting
//! it).

use super::solve::{Budget, CANNOT, Instance, jackson};
use super::{loads, one_machine};

/// A tiny random generator (xorshift), so the instances are the same on
/// every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// The least makespan by brute force, apart from the solver's method:
/// every agent for every unit, every start time on the whole-number grid
/// up to the sum of the durations, each combination checked against the
/// three rules (inputs first, one unit at a time per agent and per
/// container).
fn brute_force(inst: &Instance) -> Option<u64> {
    let n = inst.n;
    let horizon: u64 = (0..n)
        .map(|i| {
            (0..inst.agents)
                .map(|a| inst.dur[i * inst.agents + a])
                .filter(|&d| d != CANNOT)
                .max()
                .unwrap_or(0)
        })
        .sum();
    let mut best: Option<u64> = None;
    let combos = (inst.agents as u64).pow(n as u32);
    for code in 0..combos {
        let mut agent = vec![0usize; n];
        let mut c = code;
        for a in agent.iter_mut() {
            *a = (c % inst.agents as u64) as usize;
            c /= inst.agents as u64;
        }
        let d: Vec<u64> = (0..n)
            .map(|i| inst.dur[i * inst.agents + agent[i]])
            .collect();
        if d.contains(&CANNOT) {
            continue;
        }
        let mut start = vec![0u64; n];
        loop {
            let ok = (0..n).all(|i| {
                inst.preds[i]
                    .iter()
                    .all(|&p| start[p as usize] + d[p as usize] <= start[i])
                    && (0..n).filter(|&j| j != i).all(|j| {
                        let apart = start[i] + d[i] <= start[j] || start[j] + d[j] <= start[i];
                        let shares = agent[i] == agent[j]
                            || inst.uses[i].iter().any(|c| inst.uses[j].contains(c));
                        !shares || apart
                    })
            });
            if ok {
                let m = (0..n).map(|i| start[i] + d[i]).max().unwrap_or(0);
                best = Some(best.map_or(m, |b| b.min(m)));
            }
            // Next start vector.
            let mut k = 0;
            while k < n {
                start[k] += 1;
                if start[k] <= horizon {
                    break;
                }
                start[k] = 0;
                k += 1;
            }
            if k == n {
                break;
            }
        }
    }
    best
}

fn random_instance(r: &mut Rng) -> Instance {
    let n = 2 + r.below(3) as usize;
    let agents = 2;
    let mut dur = Vec::new();
    for _ in 0..n {
        for _ in 0..agents {
            dur.push(if r.below(6) == 0 {
                CANNOT
            } else {
                1 + r.below(3)
            });
        }
    }
    let preds = (0..n)
        .map(|i| (0..i as u32).filter(|_| r.below(3) == 0).collect())
        .collect();
    let containers = 2;
    let uses = (0..n)
        .map(|_| (0..containers as u32).filter(|_| r.below(3) == 0).collect())
        .collect();
    Instance {
        n,
        agents,
        dur,
        preds,
        uses,
        containers,
    }
}

#[test]
fn the_exact_schedule_matches_a_brute_force_on_small_instances() {
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let mut compared = 0;
    for _ in 0..40 {
        let inst = random_instance(&mut r);
        let brute = brute_force(&inst);
        let (found, complete) = inst.solve(None, &mut Budget::new(1_000_000));
        assert!(complete);
        assert_eq!(found.as_ref().map(|s| s.makespan), brute, "{inst:?}");
        if let Some(s) = found {
            compared += 1;
            assert!(inst.lower_bound().unwrap() <= s.makespan);
            // Heads and tails hold in the optimal schedule (as in any).
            let (head, tail) = inst.heads_tails().unwrap();
            for i in 0..inst.n {
                assert!(s.start[i] >= head[i], "head of {i}: {inst:?}");
                assert!(s.start[i] + tail[i] <= s.makespan, "tail of {i}: {inst:?}");
            }
        }
    }
    assert!(compared > 20, "only {compared} instances had a schedule");
}

#[test]
fn each_bound_stays_at_or_below_the_brute_force_optimum() {
    // The instances of the test above, every other one with one agent
    // slower at every unit (a robot beside a person), where the load
    // bound differs from the work over two.
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let mut checked = 0;
    for k in 0..40 {
        let mut inst = random_instance(&mut r);
        if k % 2 == 1 {
            for i in 0..inst.n {
                let d = inst.dur[i * 2];
                if d != CANNOT {
                    inst.dur[i * 2 + 1] = d + 1;
                }
            }
        }
        let Some(best) = brute_force(&inst) else {
            continue;
        };
        checked += 1;
        let (head, tail) = inst.heads_tails().unwrap();
        // The two agents' loads.
        let order = loads::ratio_order(inst.n, &inst.dur);
        let load = loads::two_agents([0, 0], &inst.dur, order.into_iter());
        assert!(load <= best, "load bound {load} > {best}: {inst:?}");
        // The loads between heads and tails.
        let fast = inst.fastest();
        let after: Vec<u64> = tail.iter().zip(&fast).map(|(t, f)| t - f).collect();
        let windows = loads::between_heads_and_tails(2, &inst.dur, &head, &after);
        assert!(windows <= best, "window bound {windows} > {best}: {inst:?}");
        // Each container alone, with and without preemption.
        for c in 0..inst.containers as u32 {
            let jobs: Vec<(u64, u64, u64)> = (0..inst.n)
                .filter(|&i| inst.uses[i].contains(&c))
                .map(|i| (head[i], fast[i], tail[i] - fast[i]))
                .collect();
            if jobs.is_empty() {
                continue;
            }
            let exact = one_machine::bound(&jobs, &mut one_machine::Scratch::default());
            let pre = jackson(&mut jobs.clone());
            assert!(
                pre <= exact && exact <= best,
                "container {c}: {pre} {exact} {best}: {inst:?}"
            );
        }
        let lower = inst.lower_bound().unwrap();
        assert!(lower <= best, "lower bound {lower} > {best}: {inst:?}");
        // The search, whose every node is cut by these bounds (the load
        // bound after the agents' free times), still finds the optimum.
        let (found, complete) = inst.solve(None, &mut Budget::new(1_000_000));
        assert!(complete);
        assert_eq!(found.map(|s| s.makespan), Some(best), "{inst:?}");
    }
    assert!(checked > 20, "only {checked} instances had a schedule");
}

/// The instance of the units `keep` (indices of `inst`, in order) alone,
/// with the orders among them.
fn sub_instance(inst: &Instance, keep: &[usize]) -> Instance {
    let at = |i: u32| keep.iter().position(|&k| k == i as usize).map(|k| k as u32);
    Instance {
        n: keep.len(),
        agents: inst.agents,
        dur: keep
            .iter()
            .flat_map(|&i| inst.dur[i * inst.agents..(i + 1) * inst.agents].to_vec())
            .collect(),
        preds: keep
            .iter()
            .map(|&i| inst.preds[i].iter().filter_map(|&q| at(q)).collect())
            .collect(),
        uses: keep.iter().map(|&i| inst.uses[i].clone()).collect(),
        containers: inst.containers,
    }
}

#[test]
fn a_partial_trees_heads_hold_in_every_schedule_of_the_whole() {
    // The walk over trees bounds a partial tree by the heads of its own
    // instance: the units chosen so far, closed under "needed by" (a maker
    // is chosen only for what a chosen unit needs). Each such set's heads
    // must hold in the whole instance's optimal schedule, and its head
    // plus duration stay at or below the brute-force optimum.
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let mut checked = 0;
    for _ in 0..40 {
        let inst = random_instance(&mut r);
        let Some(best) = brute_force(&inst) else {
            continue;
        };
        let (found, _) = inst.solve(None, &mut Budget::new(1_000_000));
        let s = found.expect("a schedule");
        let fast = inst.fastest();
        for set in 1u32..(1 << inst.n) {
            let keep: Vec<usize> = (0..inst.n).filter(|&i| set & (1 << i) != 0).collect();
            // Closed under successors: every unit needing a kept one kept.
            let closed = (0..inst.n).all(|j| {
                keep.contains(&j) || !inst.preds[j].iter().any(|&q| keep.contains(&(q as usize)))
            });
            if !closed {
                continue;
            }
            let head = sub_instance(&inst, &keep).heads().expect("heads");
            for (k, &i) in keep.iter().enumerate() {
                assert!(head[k] <= s.start[i], "head of {i} in {keep:?}: {inst:?}");
                assert!(head[k] + fast[i] <= best, "{keep:?}: {inst:?}");
            }
            checked += 1;
        }
    }
    assert!(checked > 60, "only {checked} partial trees");
}
