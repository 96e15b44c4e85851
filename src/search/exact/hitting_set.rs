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
pub fn solve(cost: &[f64], landmarks: &[Vec<u32>], start: Vec<u32>, floor: f64) -> (Vec<u32>, f64) {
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
    if s.best_cost > floor + EPS {
        s.branch(0.0, floor);
    }
    (s.best, s.best_cost)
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

    /// Returns true when the search may stop (the floor was met).
    fn branch(&mut self, spent: f64, floor: f64) -> bool {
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
                    return false;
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
            return self.best_cost <= floor + EPS;
        }
        open.sort_unstable();
        let bound = spent + self.packing_bound(&open).max(self.shared_bound(&open));
        if bound >= self.best_cost - EPS {
            return false;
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
        let mut done = Vec::new();
        let mut stop = false;
        for &a in &options {
            self.choose(a, true);
            stop = self.branch(spent + self.cost[a as usize], floor);
            self.choose(a, false);
            if stop {
                break;
            }
            self.excluded[a as usize] = true;
            done.push(a);
        }
        for a in done {
            self.excluded[a as usize] = false;
        }
        stop
    }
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
