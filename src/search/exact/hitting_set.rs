//! Exact minimum-cost hitting sets, by branch and bound: every landmark (a set
//! of actions of which any plan uses at least one) must contain a chosen
//! action, at least total cost.

/// Tolerance for comparing sums of costs.
pub const EPS: f64 = 1e-9;

pub struct HittingSet<'a> {
    cost: &'a [f64],
    landmarks: &'a [Vec<u32>],
    /// Landmarks each action is in.
    in_landmarks: Vec<Vec<u32>>,
    best: Vec<u32>,
    best_cost: f64,
    chosen: Vec<bool>,
    excluded: Vec<bool>,
    /// How many chosen actions each landmark holds.
    hits: Vec<u32>,
}

/// The cheapest set of actions meeting every landmark, given a known
/// solution `start` (its cost bounds the search) and a lower bound `floor`
/// (the search stops as soon as it meets it).
#[cfg(test)]
pub fn solve(cost: &[f64], landmarks: &[Vec<u32>], start: Vec<u32>, floor: f64) -> (Vec<u32>, f64) {
    let (set, c, _) = solve_until(cost, landmarks, start, floor, &mut || false);
    (set, c)
}

/// [`solve`], asking `stop` before each node of the search; once it says
/// yes the search ends with the best set found so far, and the flag (true
/// when the search ran to the end, so that the set is a cheapest one) is
/// false.
pub fn solve_until(
    cost: &[f64],
    landmarks: &[Vec<u32>],
    start: Vec<u32>,
    floor: f64,
    stop: &mut dyn FnMut() -> bool,
) -> (Vec<u32>, f64, bool) {
    let mut in_landmarks = vec![Vec::new(); cost.len()];
    for (l, lm) in landmarks.iter().enumerate() {
        for &a in lm {
            in_landmarks[a as usize].push(l as u32);
        }
    }
    let best_cost = start.iter().map(|&a| cost[a as usize]).sum();
    let mut s = HittingSet {
        cost,
        landmarks,
        in_landmarks,
        best: start,
        best_cost,
        chosen: vec![false; cost.len()],
        excluded: vec![false; cost.len()],
        hits: vec![0; landmarks.len()],
    };
    let mut complete = true;
    if s.best_cost > floor + EPS {
        complete = s.search(floor, stop).is_some();
    }
    (s.best, s.best_cost, complete)
}

impl HittingSet<'_> {
    fn choose(&mut self, a: u32, on: bool) {
        self.chosen[a as usize] = on;
        for &l in &self.in_landmarks[a as usize] {
            if on {
                self.hits[l as usize] += 1;
            } else {
                self.hits[l as usize] -= 1;
            }
        }
    }

    /// Cheapest action of a landmark that is still allowed.
    fn cheapest(&self, l: usize) -> Option<f64> {
        self.landmarks[l]
            .iter()
            .filter(|&&a| !self.excluded[a as usize])
            .map(|&a| self.cost[a as usize])
            .min_by(f64::total_cmp)
    }

    /// Unhit landmarks that share no allowed action each need their own
    /// cheapest action.
    fn packing_bound(&self, open: &[(usize, usize)]) -> f64 {
        let mut used = vec![false; self.cost.len()];
        let mut bound = 0.0;
        for &(_, l) in open {
            let lm = &self.landmarks[l];
            if lm
                .iter()
                .any(|&a| used[a as usize] && !self.excluded[a as usize])
            {
                continue;
            }
            bound += self.cheapest(l).expect("allowed actions exist");
            for &a in lm {
                used[a as usize] = true;
            }
        }
        bound
    }

    /// Uniform cost partitioning: each action's cost is shared equally by
    /// the unhit landmarks it is in; each landmark needs at least its
    /// cheapest share.
    fn shared_bound(&self, open: &[(usize, usize)]) -> f64 {
        let mut count = vec![0u32; self.cost.len()];
        for &(_, l) in open {
            for &a in &self.landmarks[l] {
                count[a as usize] += 1;
            }
        }
        open.iter()
            .map(|&(_, l)| {
                self.landmarks[l]
                    .iter()
                    .filter(|&&a| !self.excluded[a as usize])
                    .map(|&a| self.cost[a as usize] / count[a as usize] as f64)
                    .min_by(f64::total_cmp)
                    .unwrap_or(0.0)
            })
            .sum()
    }

    /// One node of the branch and bound, `spent` being the cost of the
    /// actions chosen: `Leaf(stop)` when it has no children (`stop`: the
    /// floor was met and the whole search may end), else the actions to try
    /// in turn, in the order they are to be tried.
    fn node(&mut self, spent: f64, floor: f64) -> Node {
        // Lower bound: pack unhit landmarks that share no allowed action;
        // each needs its own cheapest action.
        let mut open: Vec<(usize, usize)> = Vec::new();
        for l in 0..self.landmarks.len() {
            if self.hits[l] == 0 {
                let allowed = self.landmarks[l]
                    .iter()
                    .filter(|&&a| !self.excluded[a as usize])
                    .count();
                if allowed == 0 {
                    return Node::Leaf(false);
                }
                open.push((allowed, l));
            }
        }
        if open.is_empty() {
            if spent < self.best_cost - EPS {
                self.best = (0..self.cost.len() as u32)
                    .filter(|&a| self.chosen[a as usize])
                    .collect();
                self.best_cost = spent;
            }
            return Node::Leaf(self.best_cost <= floor + EPS);
        }
        open.sort_unstable();
        let bound = spent + self.packing_bound(&open).max(self.shared_bound(&open));
        if bound >= self.best_cost - EPS {
            return Node::Leaf(false);
        }
        // Branch on the most constrained landmark; try its actions cheapest
        // first, then those that hit the most open landmarks. Later branches
        // exclude the actions tried before, so no set is visited twice.
        let l = open[0].1;
        let mut options: Vec<u32> = self.landmarks[l]
            .iter()
            .copied()
            .filter(|&a| !self.excluded[a as usize])
            .collect();
        let gain = |a: u32| {
            self.in_landmarks[a as usize]
                .iter()
                .filter(|&&m| self.hits[m as usize] == 0)
                .count()
        };
        options.sort_by(|&a, &b| {
            self.cost[a as usize]
                .total_cmp(&self.cost[b as usize])
                .then(gain(b).cmp(&gain(a)))
        });
        Node::Branch(options)
    }

    /// The branch and bound, depth first on an explicit stack (no
    /// recursion: the depth is the number of actions chosen, which a large
    /// task can make deep). Each node tries its options in turn: choose
    /// one, search below, unchoose it, and exclude it from the options that
    /// follow; a node done with its options allows them all again. Returns
    /// whether the floor was met, or `None` when `stop` ended the search.
    fn search(&mut self, floor: f64, stop: &mut dyn FnMut() -> bool) -> Option<bool> {
        let mut stack: Vec<Frame> = Vec::new();
        // The node to look at next, by the cost spent on reaching it.
        let mut enter = Some(0.0);
        // The answer of the node just finished, for the frame below it.
        let mut answer = false;
        loop {
            if let Some(spent) = enter.take() {
                if stop() {
                    return None;
                }
                match self.node(spent, floor) {
                    Node::Leaf(done) => answer = done,
                    Node::Branch(options) => {
                        stack.push(Frame {
                            spent,
                            options,
                            next: 0,
                        });
                    }
                }
            }
            let Some(top) = stack.last_mut() else {
                return Some(answer);
            };
            if top.next > 0 {
                // The option tried last has been searched below.
                let a = top.options[top.next - 1];
                self.choose(a, false);
                if answer {
                    for &b in &top.options[..top.next - 1] {
                        self.excluded[b as usize] = false;
                    }
                    stack.pop();
                    continue;
                }
                self.excluded[a as usize] = true;
            }
            if top.next < top.options.len() {
                let a = top.options[top.next];
                top.next += 1;
                self.choose(a, true);
                enter = Some(top.spent + self.cost[a as usize]);
            } else {
                for &b in &top.options {
                    self.excluded[b as usize] = false;
                }
                stack.pop();
                answer = false;
            }
        }
    }
}

enum Node {
    Leaf(bool),
    Branch(Vec<u32>),
}

/// A node of the search whose options are being tried: `options[..next]`
/// have been, the last of them is the one chosen now.
struct Frame {
    spent: f64,
    options: Vec<u32>,
    next: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_cheapest_cover() {
        // {0,1}, {1,2}, {2,3}: {1,2} costs 2, {0,2} 2, {1,3} 2; with action 1
        // cheap, {1, 2} or {1, 3}.
        let cost = [1.0, 0.5, 1.0, 1.0];
        let lms = vec![vec![0, 1], vec![1, 2], vec![2, 3]];
        let (set, c) = solve(&cost, &lms, vec![0, 1, 2, 3], 0.0);
        assert!((c - 1.5).abs() < 1e-12, "{c}");
        for lm in &lms {
            assert!(lm.iter().any(|a| set.contains(a)));
        }
    }

    #[test]
    fn stops_at_the_floor() {
        let cost = [1.0, 1.0];
        let (set, c) = solve(&cost, &[vec![0, 1]], vec![0, 1], 1.0);
        assert_eq!((set.len(), c), (1, 1.0));
    }
}

/// Moved from `tests/hostile_algo.rs` (its section 1), to reach the search
/// without exporting it.
#[cfg(test)]
mod against_every_subset {
    use super::solve;

    /// The cheapest cost of a set of actions meeting every landmark, by trying
    /// every subset: the oracle the branch and bound is judged by, sharing
    /// nothing with it (no bounds, no order of trial).
    fn brute_force_cheapest(cost: &[f64], landmarks: &[Vec<u32>]) -> f64 {
        let n = cost.len();
        assert!(n <= 16, "2^{n} subsets");
        (0u32..1 << n)
            .filter(|set| {
                landmarks
                    .iter()
                    .all(|l| l.iter().any(|&a| set & (1 << a) != 0))
            })
            .map(|set| {
                (0..n)
                    .filter(|&a| set & (1 << a) != 0)
                    .map(|a| cost[a])
                    .sum()
            })
            .min_by(f64::total_cmp)
            .expect("the set of every action meets every landmark")
    }

    // ---------------------------------------------------------------------------
    // 1. The hitting-set search recurses no more.

    /// `n` disjoint landmarks `{2i, 2i + 1}`, the dearer action first, so that
    /// the search goes `n` choices deep before it meets the floor.
    fn disjoint_pairs(n: usize) -> (Vec<f64>, Vec<Vec<u32>>) {
        let cost = (0..2 * n)
            .map(|a| if a % 2 == 0 { 2.0 } else { 1.0 })
            .collect();
        let landmarks = (0..n as u32).map(|i| vec![2 * i, 2 * i + 1]).collect();
        (cost, landmarks)
    }

    /// A search 3 000 choices deep, on a thread with a 256 KiB stack: the
    /// recursive search overflowed it at 500 already (a debug build), the
    /// explicit stack does not.
    #[test]
    fn a_hitting_set_search_3000_choices_deep_fits_a_small_stack() {
        let n = 3_000;
        let (cost, landmarks) = disjoint_pairs(n);
        let worst: Vec<u32> = (0..2 * n as u32).step_by(2).collect();
        let (set, c) = std::thread::Builder::new()
            .stack_size(256 << 10)
            .spawn(move || solve(&cost, &landmarks, worst, n as f64))
            .unwrap()
            .join()
            .expect("no stack overflow");
        assert_eq!(c, n as f64);
        assert_eq!(set, (1..2 * n as u32).step_by(2).collect::<Vec<_>>());
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(400))]
        /// On random instances (overlapping landmarks, equal costs, floors
        /// below and at the optimum) the search returns a set that meets every
        /// landmark, costs what it says, and costs what the cheapest of all
        /// subsets costs (costs are multiples of 0.25, so sums are exact).
        #[test]
        fn the_hitting_set_search_finds_what_trying_every_subset_finds(
            costs in proptest::collection::vec(0u8..4, 1..14),
            raw in proptest::collection::vec(proptest::collection::vec(0u8..14, 1..5), 1..12),
            floor_at_optimum in proptest::bool::ANY,
        ) {
            let cost: Vec<f64> = costs.iter().map(|&c| f64::from(c) * 0.5 + 0.25).collect();
            let n = cost.len() as u32;
            let mut landmarks: Vec<Vec<u32>> = raw
                .iter()
                .map(|l| {
                    let mut l: Vec<u32> = l.iter().map(|&a| u32::from(a) % n).collect();
                    l.dedup();
                    l
                })
                .collect();
            landmarks.sort();
            let cheapest = brute_force_cheapest(&cost, &landmarks);
            let floor = if floor_at_optimum { cheapest } else { 0.0 };
            let start: Vec<u32> = (0..n).collect();
            let (got, got_cost) = solve(&cost, &landmarks, start, floor);
            for l in &landmarks {
                proptest::prop_assert!(l.iter().any(|a| got.contains(a)), "{l:?} not met by {got:?}");
            }
            let sum: f64 = got.iter().map(|&a| cost[a as usize]).sum();
            proptest::prop_assert_eq!(sum, got_cost);
            proptest::prop_assert_eq!(got_cost, cheapest);
        }
    }
}
