//! Robot and human: the executable tree, and the assignment of at most M of
//! its units to a person, that together give the highest probability that
//! every step succeeds — exactly, over every tree and every assignment.
//!
//! A unit costs `r = −ln(robot rate)` done by the robot and `h = −ln(human
//! rate)` done by a person; a tree with its assignment costs the sum, and
//! the least sum is the highest product of rates. For a fixed tree the
//! best assignment hands the person the M units that gain most (`r − h`,
//! where positive); over trees, the search is [`super::optimal`]'s implicit
//! hitting sets with a budget: landmarks (sets of units of which every tree
//! holds one) are found the same way, and the hitting set is a cheapest one
//! in which each chosen unit is done by the robot or, at most M times, by a
//! person ([`budgeted_hitting_set`], branch and bound). Such a set's cost
//! is a lower bound on every tree with at most M human steps; once its units
//! make the goal, their best assignment is optimal.
//!
//! The landmarks do not depend on M, so a sweep over M = 0, 1, … keeps them
//! from one M to the next, and the answer for M − 1 starts the search for M.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::rates::Rates;
use crate::search::exact::cost::UnitCost;
use crate::search::exact::hitting_set::EPS;
use crate::search::exact::optimal::{extract, grow_landmark};
use crate::search::exact::reduce::sorted;
use crate::search::heuristics::h_add::additive_plan;
use crate::search::heuristics::landmarks::forced_units;
use crate::search::reachability::Reachability;
use crate::search::relaxed::{Closure, RelaxedTask};

/// A tree and who performs each of its units.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// The tree's units, as a search lists them (checking the tree gives
    /// their execution order).
    pub units: Vec<UnitId>,
    /// The units given to a person: at most the budget, each one whose
    /// human rate is higher than the robot's.
    pub human: Vec<UnitId>,
    /// The product of the rates: the robot's for the robot's units, the
    /// human's for the person's.
    pub probability: f64,
}

/// `-ln(rate)`, with rate 0 treated as 1e-12 (as the exact searches do).
fn neg_log(rate: f64) -> f64 {
    -rate.max(1e-12).ln()
}

/// The best tree for `goal` (a goal in the kitchen needs no unit) for every
/// budget of human steps from 0 to `max_human`, in order (index M is the
/// answer for M), but no further than the budget past which nothing can
/// change: no tree has more units than the relaxed task it is drawn from,
/// so a person can be handed no more than that many, and every larger
/// budget has the last answer. (So a budget of a billion costs what the
/// task's size does, not a billion answers.) `None` when the goal cannot be
/// made.
pub fn sweep(
    p: &Problem,
    reach: &Reachability,
    goal: ObjId,
    rates: &Rates,
    max_human: usize,
) -> Option<Vec<Assignment>> {
    if p.in_kitchen(goal) {
        let none = Assignment {
            units: Vec::new(),
            human: Vec::new(),
            probability: 1.0,
        };
        // No unit at all: the answer for 0 is the answer for every budget.
        return Some(vec![none]);
    }
    if !reach.can_make(goal) {
        return None;
    }
    struct Cheaper<'a>(&'a Rates);
    impl UnitCost for Cheaper<'_> {
        fn cost(&self, _: &Problem, u: UnitId) -> f64 {
            neg_log(self.0.robot(u)).min(neg_log(self.0.human(u)))
        }
    }
    let task = RelaxedTask::build(p, goal, |u| reach.unit_can_run(u), &Cheaper(rates))?;
    let r: Vec<f64> = task
        .units
        .iter()
        .map(|&u| neg_log(rates.robot(u)))
        .collect();
    let h: Vec<f64> = task
        .units
        .iter()
        .map(|&u| neg_log(rates.human(u)))
        .collect();
    let mut s = Solver::new(&task, r, h);
    let last_budget = max_human.min(task.units.len());
    let mut out: Vec<Assignment> = Vec::with_capacity(last_budget + 1);
    let mut previous: Option<Plan> = None;
    for m in 0..=last_budget {
        let plan = s.solve(m, previous.take());
        let units: Vec<UnitId> = plan
            .actions
            .iter()
            .rev()
            .map(|&a| task.units[a as usize])
            .collect();
        let human: Vec<UnitId> = plan
            .actions
            .iter()
            .zip(&plan.human)
            .filter(|&(_, &hu)| hu)
            .map(|(&a, _)| task.units[a as usize])
            .collect();
        let probability = units
            .iter()
            .map(|&u| {
                if human.contains(&u) {
                    rates.human(u)
                } else {
                    rates.robot(u)
                }
            })
            .product();
        out.push(Assignment {
            units,
            human,
            probability,
        });
        previous = Some(plan);
    }
    Some(out)
}

/// A plan of the task: its actions in an order in which each fires after
/// what it needs, who does each, and the cost.
#[derive(Clone, Debug)]
struct Plan {
    actions: Vec<u32>,
    human: Vec<bool>,
    cost: f64,
}

struct Solver<'a> {
    task: &'a RelaxedTask,
    r: Vec<f64>,
    h: Vec<f64>,
    /// Whether a person does the action better than the robot.
    useful: Vec<bool>,
    landmarks: Vec<Vec<u32>>,
    /// Actions, dearest (by the cheaper performer) first: the order in
    /// which a set is grown to find a landmark.
    by_cost: Vec<u32>,
}

impl<'a> Solver<'a> {
    fn new(task: &'a RelaxedTask, r: Vec<f64>, h: Vec<f64>) -> Self {
        let useful: Vec<bool> = r.iter().zip(&h).map(|(r, h)| h < r).collect();
        let landmarks = forced_units(task).into_iter().map(|a| vec![a]).collect();
        let cheaper = |a: u32| r[a as usize].min(h[a as usize]);
        let mut by_cost: Vec<u32> = (0..task.n_actions() as u32).collect();
        by_cost.sort_by(|&a, &b| cheaper(b).total_cmp(&cheaper(a)).then(b.cmp(&a)));
        Solver {
            task,
            r,
            h,
            useful,
            landmarks,
            by_cost,
        }
    }

    /// The best assignment of at most `m` human steps to the actions of a
    /// plan: the `m` that gain most.
    fn assign(&self, actions: Vec<u32>, m: usize) -> Plan {
        let mut gain: Vec<(f64, usize)> = actions
            .iter()
            .enumerate()
            .filter(|&(_, &a)| self.useful[a as usize])
            .map(|(i, &a)| (self.r[a as usize] - self.h[a as usize], i))
            .collect();
        gain.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)));
        let mut human = vec![false; actions.len()];
        for &(_, i) in gain.iter().take(m) {
            human[i] = true;
        }
        let cost = actions
            .iter()
            .zip(&human)
            .map(|(&a, &hu)| {
                if hu {
                    self.h[a as usize]
                } else {
                    self.r[a as usize]
                }
            })
            .sum();
        Plan {
            actions,
            human,
            cost,
        }
    }

    fn solve(&mut self, m: usize, previous: Option<Plan>) -> Plan {
        let task = self.task;
        let mut best = self.assign(additive_plan(task), m);
        if let Some(prev) = previous {
            // At most m − 1 human steps: a plan for m too, at least as good
            // once re-assigned.
            let prev = self.assign(prev.actions, m);
            if prev.cost < best.cost {
                best = prev;
            }
        }
        // Greedy start: a cheapest option of each landmark.
        let mut hitting: Vec<(u32, bool)> = Vec::new();
        for l in 0..self.landmarks.len() {
            self.greedy_hit(l, m, &mut hitting);
        }
        let mut lower = 0.0;
        loop {
            if lower >= best.cost - EPS {
                return best;
            }
            let mut closure = Closure::new(task);
            for &(a, _) in &hitting {
                closure.allow(a, false);
            }
            if closure.goal_reached() {
                let plan = self.assign(extract(task, &closure), m);
                if plan.cost < best.cost {
                    best = plan;
                }
                let start: Vec<(u32, bool)> = best
                    .actions
                    .iter()
                    .copied()
                    .zip(best.human.iter().copied())
                    .collect();
                let (set, c) = budgeted_hitting_set(
                    &self.r,
                    &self.h,
                    &self.useful,
                    &self.landmarks,
                    m,
                    start,
                    lower,
                );
                hitting = set;
                lower = c;
                continue;
            }
            let landmark =
                grow_landmark(&mut closure, &self.by_cost, &mut |_| false).expect("never stopped");
            assert!(
                !landmark.is_empty(),
                "a landmark is never empty when the goal is reachable"
            );
            self.landmarks.push(landmark);
            self.greedy_hit(self.landmarks.len() - 1, m, &mut hitting);
        }
    }

    /// Adds to `hitting`, unless it already hits landmark `l`, the cheapest
    /// option of `l` (a person's where the budget allows and it is cheaper).
    fn greedy_hit(&self, l: usize, m: usize, hitting: &mut Vec<(u32, bool)>) {
        let lm = &self.landmarks[l];
        if hitting.iter().any(|(a, _)| lm.contains(a)) {
            return;
        }
        let humans = hitting.iter().filter(|(_, hu)| *hu).count();
        let option = |a: u32| {
            let a = a as usize;
            if humans < m && self.useful[a] {
                (self.h[a], true)
            } else {
                (self.r[a], false)
            }
        };
        let &a = lm
            .iter()
            .min_by(|&&a, &&b| option(a).0.total_cmp(&option(b).0))
            .expect("landmarks are not empty");
        hitting.push((a, option(a).1));
    }
}

/// A cheapest set of (action, by a person?) options that meets every
/// landmark, with at most `m` options by a person, each of them `useful`:
/// option `(a, false)` costs `r[a]`, `(a, true)` costs `h[a]`. `start` is a
/// known solution (its cost bounds the search) and `floor` a lower bound
/// (the search stops when it meets it). Branch and bound, depth first on an
/// explicit stack, in the manner of the unbudgeted
/// `hitting_set` of the exact search.
pub fn budgeted_hitting_set(
    r: &[f64],
    h: &[f64],
    useful: &[bool],
    landmarks: &[Vec<u32>],
    m: usize,
    start: Vec<(u32, bool)>,
    floor: f64,
) -> (Vec<(u32, bool)>, f64) {
    let n = r.len();
    // Reductions that keep the least cost: a landmark that holds another
    // is met whenever the other is; an action whose landmarks are all an
    // other's, which costs no more by the robot and no more by a person, is
    // never needed.
    let mut lms = crate::search::exact::reduce::without_supersets(sorted(landmarks), n);
    let excluded = dominated(r, h, useful, &lms);
    for l in &mut lms {
        l.retain(|&a| !excluded[a as usize]);
    }
    let landmarks = &lms[..];
    // The known solution, mended where it used an excluded action.
    let mut start = start;
    start.retain(|&(a, _)| !excluded[a as usize]);
    let humans = start.iter().filter(|o| o.1).count();
    for l in landmarks {
        if !l.iter().any(|&a| start.iter().any(|o| o.0 == a)) {
            let &a = l
                .iter()
                .min_by(|&&a, &&b| r[a as usize].total_cmp(&r[b as usize]))
                .expect("a reduced landmark is never empty");
            start.push((a, false));
        }
    }
    debug_assert!(humans <= m);
    let mut in_landmarks = vec![Vec::new(); n];
    for (l, lm) in landmarks.iter().enumerate() {
        for &a in lm {
            in_landmarks[a as usize].push(l as u32);
        }
    }
    let cost_of = |o: (u32, bool)| {
        if o.1 {
            h[o.0 as usize]
        } else {
            r[o.0 as usize]
        }
    };
    let best_cost = start.iter().map(|&o| cost_of(o)).sum();
    let mut b = Budgeted {
        r,
        h,
        useful,
        landmarks,
        in_landmarks,
        m,
        best: start,
        best_cost,
        chosen: vec![None; n],
        excluded: vec![[false; 2]; n],
        hits: vec![0; landmarks.len()],
        humans: 0,
    };
    if b.best_cost > floor + EPS {
        b.search(floor);
    }
    (b.best, b.best_cost)
}

/// Per action, whether another action is in all its landmarks and costs no
/// more either way (by the robot, and by a person where a person may do
/// it); of two equal ones the one of lower id stays.
fn dominated(r: &[f64], h: &[f64], useful: &[bool], lms: &[Vec<u32>]) -> Vec<bool> {
    let n = r.len();
    let mut inl: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (i, l) in lms.iter().enumerate() {
        for &a in l {
            inl[a as usize].push(i as u32);
        }
    }
    let human = |a: usize| if useful[a] { h[a] } else { f64::INFINITY };
    let mut excluded = vec![false; n];
    for a in 0..n {
        let Some(&smallest) = inl[a].iter().min_by_key(|&&l| lms[l as usize].len()) else {
            continue;
        };
        excluded[a] = lms[smallest as usize].iter().any(|&b| {
            let b = b as usize;
            let no_dearer = r[b] <= r[a] && human(b) <= human(a);
            let equal = r[b] == r[a] && human(b) == human(a);
            b != a
                && !excluded[b]
                && no_dearer
                && (!equal || inl[b].len() > inl[a].len() || b < a)
                && inl[a].iter().all(|l| inl[b].binary_search(l).is_ok())
        });
    }
    excluded
}

struct Budgeted<'a> {
    r: &'a [f64],
    h: &'a [f64],
    useful: &'a [bool],
    landmarks: &'a [Vec<u32>],
    in_landmarks: Vec<Vec<u32>>,
    m: usize,
    best: Vec<(u32, bool)>,
    best_cost: f64,
    /// Per action, whether it is chosen and by whom (true: a person).
    chosen: Vec<Option<bool>>,
    /// Per action, whether its robot (0) or human (1) option is excluded.
    excluded: Vec<[bool; 2]>,
    hits: Vec<u32>,
    humans: usize,
}

enum Node {
    Leaf(bool),
    Branch(Vec<(u32, bool)>),
}

struct Frame {
    spent: f64,
    options: Vec<(u32, bool)>,
    next: usize,
}

impl Budgeted<'_> {
    fn cost(&self, o: (u32, bool)) -> f64 {
        if o.1 {
            self.h[o.0 as usize]
        } else {
            self.r[o.0 as usize]
        }
    }

    /// Whether option `o` may be chosen now.
    fn allowed(&self, o: (u32, bool)) -> bool {
        let a = o.0 as usize;
        !self.excluded[a][o.1 as usize] && (!o.1 || (self.useful[a] && self.humans < self.m))
    }

    fn options(&self, l: usize) -> impl Iterator<Item = (u32, bool)> + '_ {
        self.landmarks[l]
            .iter()
            .flat_map(|&a| [(a, false), (a, true)])
            .filter(|&o| self.allowed(o))
    }

    fn choose(&mut self, o: (u32, bool), on: bool) {
        let a = o.0 as usize;
        self.chosen[a] = on.then_some(o.1);
        if o.1 {
            if on {
                self.humans += 1;
            } else {
                self.humans -= 1;
            }
        }
        for &l in &self.in_landmarks[a] {
            if on {
                self.hits[l as usize] += 1;
            } else {
                self.hits[l as usize] -= 1;
            }
        }
    }

    /// A lower bound on what the open landmarks still cost: those that
    /// share no allowed action each need an action of their own, at the
    /// robot's cost, or a person's for at most the budget left of them
    /// (those that gain most); and, ignoring the budget, each action's
    /// cheaper cost shared equally among the open landmarks it is in.
    fn bound(&self, open: &[(usize, usize)]) -> f64 {
        let left = self.m - self.humans;
        let mut used = vec![false; self.r.len()];
        let mut robot_total = 0.0;
        let mut gains: Vec<f64> = Vec::new();
        for &(_, l) in open {
            let lm = &self.landmarks[l];
            if lm.iter().any(|&a| used[a as usize]) {
                continue;
            }
            let mut rmin = f64::INFINITY;
            let mut hmin = f64::INFINITY;
            for o in self.options(l) {
                if o.1 {
                    hmin = hmin.min(self.cost(o));
                } else {
                    rmin = rmin.min(self.cost(o));
                }
            }
            for &a in lm {
                used[a as usize] = true;
            }
            if rmin.is_finite() {
                robot_total += rmin;
                if hmin < rmin {
                    gains.push(rmin - hmin);
                }
            } else {
                // Only a person's option is left: it takes budget.
                robot_total += hmin;
                gains.push(f64::INFINITY);
            }
        }
        gains.sort_by(|a, b| b.total_cmp(a));
        let forced = gains.iter().filter(|g| g.is_infinite()).count();
        if forced > left {
            return f64::INFINITY;
        }
        let packing = robot_total
            - gains
                .iter()
                .take(left)
                .filter(|g| g.is_finite())
                .sum::<f64>();
        let mut count = vec![0u32; self.r.len()];
        for &(_, l) in open {
            for &a in &self.landmarks[l] {
                count[a as usize] += 1;
            }
        }
        let shared: f64 = open
            .iter()
            .map(|&(_, l)| {
                self.options(l)
                    .map(|o| self.cost(o) / count[o.0 as usize] as f64)
                    .min_by(f64::total_cmp)
                    .unwrap_or(0.0)
            })
            .sum();
        packing.max(shared)
    }

    fn node(&mut self, spent: f64, floor: f64) -> Node {
        let mut open: Vec<(usize, usize)> = Vec::new();
        for l in 0..self.landmarks.len() {
            if self.hits[l] == 0 {
                let n = self.options(l).count();
                if n == 0 {
                    return Node::Leaf(false);
                }
                open.push((n, l));
            }
        }
        if open.is_empty() {
            if spent < self.best_cost - EPS {
                self.best = (0..self.r.len() as u32)
                    .filter_map(|a| self.chosen[a as usize].map(|hu| (a, hu)))
                    .collect();
                self.best_cost = spent;
            }
            return Node::Leaf(self.best_cost <= floor + EPS);
        }
        open.sort_unstable();
        if spent + self.bound(&open) >= self.best_cost - EPS {
            return Node::Leaf(false);
        }
        let l = open[0].1;
        let mut options: Vec<(u32, bool)> = self.options(l).collect();
        let gain = |a: u32| {
            self.in_landmarks[a as usize]
                .iter()
                .filter(|&&k| self.hits[k as usize] == 0)
                .count()
        };
        options.sort_by(|&x, &y| {
            self.cost(x)
                .total_cmp(&self.cost(y))
                .then(gain(y.0).cmp(&gain(x.0)))
        });
        Node::Branch(options)
    }

    fn exclude(&mut self, o: (u32, bool), on: bool) {
        self.excluded[o.0 as usize][o.1 as usize] = on;
    }

    /// The branch and bound; returns whether the floor was met.
    fn search(&mut self, floor: f64) -> bool {
        let mut stack: Vec<Frame> = Vec::new();
        let mut enter = Some(0.0);
        let mut answer = false;
        loop {
            if let Some(spent) = enter.take() {
                match self.node(spent, floor) {
                    Node::Leaf(done) => answer = done,
                    Node::Branch(options) => stack.push(Frame {
                        spent,
                        options,
                        next: 0,
                    }),
                }
            }
            let Some(top) = stack.last_mut() else {
                return answer;
            };
            if top.next > 0 {
                let o = top.options[top.next - 1];
                self.choose(o, false);
                if answer {
                    let tried: Vec<(u32, bool)> = top.options[..top.next - 1].to_vec();
                    for b in tried {
                        self.exclude(b, false);
                    }
                    stack.pop();
                    continue;
                }
                self.exclude(o, true);
            }
            let top = stack.last_mut().expect("a frame is on the stack");
            if top.next < top.options.len() {
                let o = top.options[top.next];
                top.next += 1;
                let spent = top.spent + self.cost(o);
                self.choose(o, true);
                enter = Some(spent);
            } else {
                let options = std::mem::take(&mut top.options);
                for b in options {
                    self.exclude(b, false);
                }
                stack.pop();
                answer = false;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_goes_where_it_gains_most() {
        // Landmarks {0, 1} and {2}: robot costs 1, 3, 2; a person costs
        // 0.5 on action 1 and 0 on action 2.
        let r = [1.0, 3.0, 2.0];
        let h = [1.0, 0.5, 0.0];
        let useful = [false, true, true];
        let lms = vec![vec![0, 1], vec![2]];
        let start = vec![(0, false), (2, false)];
        let (set, c) = budgeted_hitting_set(&r, &h, &useful, &lms, 0, start.clone(), 0.0);
        assert_eq!((c, set.len()), (3.0, 2));
        let (set, c) = budgeted_hitting_set(&r, &h, &useful, &lms, 1, start.clone(), 0.0);
        assert_eq!(c, 1.0);
        assert!(set.contains(&(2, true)) && set.contains(&(0, false)));
        let (_, c) = budgeted_hitting_set(&r, &h, &useful, &lms, 2, start, 0.0);
        assert_eq!(c, 0.5);
    }
}
