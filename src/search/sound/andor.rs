//! Backtracking search over the AND/OR graph, shared by the sound strategies:
//! an object (OR) is made by one of its candidate units, tried in a given
//! order; a unit (AND) needs every required input. No object repeats on a
//! path, units that can never run are passed over, and an optional depth
//! bound (in units) is pruned exactly by each object's reachability level.
//! Objects already solved are reused, so the result is a set of units.
//!
//! An explicit stack (no recursion, whatever the depth of the FOON), and an
//! undo trail so that a failed branch leaves nothing behind.

use crate::model::graph::UnitId;
use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::search::reachability::{Reachability, UNREACHABLE};
use rustc_hash::{FxHashMap, FxHashSet};

/// Candidate units of an object in the order a strategy wants them tried.
pub trait CandidateOrder {
    /// Puts `candidates`, the candidate units of `object`, in the order they
    /// are to be tried.
    fn order(&self, p: &Problem, object: ObjId, candidates: &mut Vec<UnitId>);
}

/// How much work one search may do before it gives up backtracking.
pub const BUDGET: u64 = 200_000;

/// A solution: its units, from the goal down (breadth first, the order a
/// search picks them in), and the depth of the goal's tree.
pub struct Solution {
    pub units: Vec<UnitId>,
    pub depth: u32,
}

/// Solves `goal` within `bound` by backtracking and, should that run out of
/// budget, by the strict search, which succeeds wherever a tree within the
/// bound exists. The flag says whether the strict search answered.
///
/// Once Ctrl-C stops the search (under [`crate::interrupt::polling`]) the
/// answer is an empty solution, to be thrown away.
pub fn solve_or_strict<O: CandidateOrder>(
    p: &Problem,
    reach: &Reachability,
    order: &O,
    goal: ObjId,
    bound: u32,
) -> Option<(Solution, bool)> {
    let stopped = || {
        Some((
            Solution {
                units: Vec::new(),
                depth: 0,
            },
            true,
        ))
    };
    match Search::new(p, reach, order, false).solve(goal, bound) {
        Ok(found) => found.map(|s| (s, false)),
        Err(OutOfBudget) if crate::util::interrupt::requested() => stopped(),
        Err(OutOfBudget) => match Search::new(p, reach, order, true).solve(goal, bound) {
            Ok(found) => found.map(|s| (s, true)),
            // The strict search has no budget: only Ctrl-C stops it.
            Err(OutOfBudget) => stopped(),
        },
    }
}

/// The search did more work than [`BUDGET`] allows, or Ctrl-C stopped it.
#[derive(Debug)]
pub struct OutOfBudget;

enum Frame {
    /// Trying the candidates of `obj` in turn.
    Or {
        obj: ObjId,
        left: u32,
        candidates: Vec<UnitId>,
        next: usize,
        mark: usize,
    },
    /// Solving the required inputs of `unit` one after another.
    And {
        obj: ObjId,
        unit: UnitId,
        left: u32,
        next: usize,
    },
}

/// One backtracking search for one goal, candidates tried in `O`'s order,
/// either within the work budget or strict.
pub struct Search<'a, O: CandidateOrder> {
    p: &'a Problem,
    reach: &'a Reachability,
    order: &'a O,
    /// Only candidates whose inputs are all of a lower level than the
    /// object: along any path levels fall, so no choice can fail and the
    /// search never backtracks (the fallback when the budget runs out).
    strict: bool,
    chosen: FxHashMap<ObjId, (UnitId, u32)>,
    /// Each choice made, with the choice it replaced (an object solved
    /// again at a shallower depth), so that undoing restores it.
    trail: Vec<(ObjId, Option<(UnitId, u32)>)>,
    on_path: FxHashSet<ObjId>,
    work: u64,
    poll: crate::util::interrupt::Poll,
}

impl<'a, O: CandidateOrder> Search<'a, O> {
    /// A search on `p` trying candidates in `order`; a `strict` one takes only
    /// candidates whose inputs all have a lower reachability level, and has no
    /// budget.
    pub fn new(p: &'a Problem, reach: &'a Reachability, order: &'a O, strict: bool) -> Self {
        Search {
            p,
            reach,
            order,
            strict,
            chosen: FxHashMap::default(),
            trail: Vec::new(),
            on_path: FxHashSet::default(),
            work: 0,
            poll: crate::util::interrupt::Poll::new(),
        }
    }

    /// Solves `goal` within `bound` units of depth (`u32::MAX`: unbounded).
    /// `Err(OutOfBudget)` when the work budget ran out before an answer, or
    /// Ctrl-C stopped the search (under [`crate::interrupt::polling`]).
    pub fn solve(mut self, goal: ObjId, bound: u32) -> Result<Option<Solution>, OutOfBudget> {
        let ok = self.run(goal, bound)?;
        if !ok {
            return Ok(None);
        }
        let depth = self.depth_of(goal).expect("solved");
        // Keep only what the goal uses: failed branches were undone, but an
        // object solved and then not needed may remain.
        let mut units = Vec::new();
        let mut taken = FxHashSet::default();
        let mut queue = std::collections::VecDeque::from([goal]);
        while let Some(o) = queue.pop_front() {
            let Some(&(u, _)) = self.chosen.get(&o) else {
                continue;
            };
            if taken.insert(u) {
                units.push(u);
                queue.extend(self.p.required(u).iter().copied());
            }
        }
        Ok(Some(Solution { units, depth }))
    }

    /// Depth of the subtree that makes `o`: 0 in the kitchen, `None` while
    /// unsolved.
    fn depth_of(&self, o: ObjId) -> Option<u32> {
        if self.p.in_kitchen(o) {
            Some(0)
        } else {
            self.chosen.get(&o).map(|c| c.1)
        }
    }

    /// Whether `o` needs no new search: in the kitchen, or solved shallowly
    /// enough to be reused.
    fn settled(&self, o: ObjId, left: u32) -> bool {
        self.depth_of(o).is_some_and(|d| d <= left)
    }

    fn open(&mut self, obj: ObjId, left: u32) -> Frame {
        let mut candidates: Vec<UnitId> = self
            .p
            .foon
            .producers(obj)
            .iter()
            .copied()
            .filter(|&u| self.reach.unit_can_run(u))
            .collect();
        if self.strict {
            let lv = self.reach.object_level(obj);
            candidates.retain(|&u| {
                self.p
                    .required(u)
                    .iter()
                    .all(|&i| self.reach.object_level(i) < lv)
            });
        }
        self.order.order(self.p, obj, &mut candidates);
        self.on_path.insert(obj);
        Frame::Or {
            obj,
            left,
            candidates,
            next: 0,
            mark: self.trail.len(),
        }
    }

    fn run(&mut self, goal: ObjId, bound: u32) -> Result<bool, OutOfBudget> {
        if self.settled(goal, bound) {
            return Ok(true);
        }
        if !self.feasible(goal, bound) {
            return Ok(false);
        }
        let first = self.open(goal, bound);
        let mut stack = vec![first];
        // The answer of the frame that just finished, for the one below it.
        let mut answer: Option<bool> = None;
        while let Some(frame) = stack.last_mut() {
            self.work += 1;
            if (self.work > BUDGET && !self.strict) || self.poll.stop() {
                return Err(OutOfBudget);
            }
            match frame {
                Frame::Or {
                    obj,
                    left,
                    candidates,
                    next,
                    mark,
                } => {
                    let (obj, left, mark) = (*obj, *left, *mark);
                    if answer.take() == Some(true) {
                        // The And frame above recorded the choice.
                        self.on_path.remove(&obj);
                        stack.pop();
                        answer = Some(true);
                        continue;
                    }
                    // Whatever the last candidate's branch chose is gone
                    // before the next candidate is judged.
                    self.undo_to(mark);
                    // Try the next candidate that is not excluded outright.
                    let mut pick = None;
                    while *next < candidates.len() {
                        let u = candidates[*next];
                        *next += 1;
                        let inputs = self.p.required(u);
                        let cyclic = inputs.iter().any(|i| self.on_path.contains(i));
                        let too_deep = inputs
                            .iter()
                            .any(|&i| !self.settled(i, left - 1) && !self.feasible(i, left - 1));
                        if !cyclic && !too_deep {
                            pick = Some(u);
                            break;
                        }
                    }
                    match pick {
                        Some(unit) => stack.push(Frame::And {
                            obj,
                            unit,
                            left: left - 1,
                            next: 0,
                        }),
                        None => {
                            self.on_path.remove(&obj);
                            stack.pop();
                            answer = Some(false);
                        }
                    }
                }
                Frame::And {
                    obj,
                    unit,
                    left,
                    next,
                } => {
                    let (obj, unit, left) = (*obj, *unit, *left);
                    if answer.take() == Some(false) {
                        stack.pop();
                        answer = Some(false);
                        continue;
                    }
                    let inputs = self.p.required(unit);
                    while *next < inputs.len() && self.settled(inputs[*next], left) {
                        *next += 1;
                    }
                    if *next == inputs.len() {
                        let depth = 1 + inputs
                            .iter()
                            .map(|&i| self.depth_of(i).expect("settled"))
                            .max()
                            .unwrap_or(0);
                        let before = self.chosen.insert(obj, (unit, depth));
                        self.trail.push((obj, before));
                        stack.pop();
                        answer = Some(true);
                        continue;
                    }
                    let input = inputs[*next];
                    let frame = self.open(input, left);
                    stack.push(frame);
                }
            }
        }
        Ok(answer == Some(true))
    }

    /// Whether `o` can be made at all within `left` units of depth: its
    /// level is the least depth of any tree for it.
    fn feasible(&self, o: ObjId, left: u32) -> bool {
        let lv = self.reach.object_level(o);
        lv != UNREACHABLE && lv <= left
    }

    fn undo_to(&mut self, mark: usize) {
        while self.trail.len() > mark {
            let (o, before) = self.trail.pop().expect("non-empty");
            match before {
                Some(c) => self.chosen.insert(o, c),
                None => self.chosen.remove(&o),
            };
        }
    }
}
