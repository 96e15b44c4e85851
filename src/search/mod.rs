//! Retrieval, by family: the paper's algorithms as it defines them
//! ([`mod@paper`]), their sound versions ([`sound`]) and the exact optimum
//! ([`exact`]), with the evaluators apart ([`heuristics`]) and one
//! [`registry`] that names every algorithm and says how it searches. Beneath
//! them all: [`reachability`] from the kitchen and the goal's delete-free
//! task ([`relaxed`]); "cannot be made" is explained by [`cannot_make`].

pub mod cannot_make;
pub mod exact;
pub mod heuristics;
pub mod meal;
pub mod paper;
pub mod reachability;
pub mod registry;
pub mod relaxed;
pub mod shop;
pub mod sound;

use crate::model::object::ObjId;
use crate::model::problem::Problem;
use crate::model::tree::TaskTree;
use registry::{Family, Objective, STANDARD, Spec};

/// The retrieval algorithms, by their command-line names.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Algorithm {
    /// Iterative deepening, first candidate in file order.
    Ids,
    /// Greedy best-first, heuristic 1: highest motion success rate.
    GbfsSuccess,
    /// Greedy best-first, heuristic 2: fewest input objects.
    GbfsInputs,
    /// The executable tree with the fewest distinct units, proven minimal.
    Optimal,
    /// The executable tree with the highest product of success rates.
    MaxSuccess,
    /// The executable tree of least total cost under the user's costs
    /// (`--costs`); with none given, every unit costs 1.
    MinCost,
}

impl Algorithm {
    /// The algorithm a retrieval runs when none is named, the same for the
    /// command, the page, `/api/search` and Python: the fewest units,
    /// proven; in the paper's mode, the paper's own first algorithm (IDS).
    pub fn default_for(paper: bool) -> Algorithm {
        if paper {
            Algorithm::Ids
        } else {
            Algorithm::Optimal
        }
    }

    /// The paper's three algorithms.
    pub const PAPER: [Algorithm; 3] = [
        Algorithm::Ids,
        Algorithm::GbfsSuccess,
        Algorithm::GbfsInputs,
    ];
    /// What `foon experiment` runs unless told otherwise.
    pub const DEFAULT: [Algorithm; 5] = [
        Algorithm::Ids,
        Algorithm::GbfsSuccess,
        Algorithm::GbfsInputs,
        Algorithm::Optimal,
        Algorithm::MaxSuccess,
    ];
    const ALL: [Algorithm; 6] = [
        Algorithm::Ids,
        Algorithm::GbfsSuccess,
        Algorithm::GbfsInputs,
        Algorithm::Optimal,
        Algorithm::MaxSuccess,
        Algorithm::MinCost,
    ];

    /// Its entry in the registry: name and family.
    pub fn spec(self) -> &'static Spec {
        &STANDARD[self as usize]
    }

    /// Its name, as on the command line.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// Every algorithm.
    pub fn all() -> &'static [Algorithm] {
        &Self::ALL
    }

    /// One of the paper's three, which paper mode runs as the paper does.
    pub fn is_paper(self) -> bool {
        self.spec().family.is_paper()
    }
}

impl std::str::FromStr for Algorithm {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Algorithm::all()
            .iter()
            .copied()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Algorithm::all().iter().map(|a| a.name()).collect();
                format!(
                    "unknown algorithm `{s}`: expected one of {}",
                    names.join(", ")
                )
            })
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Sound (the default) or the paper's reproduction.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum Mode {
    /// Every tree returned is executable, or the answer is "cannot be made".
    #[default]
    Sound,
    /// The paper's algorithms exactly as the paper defines them.
    Paper,
}

/// What a search found.
#[derive(Clone, Debug)]
pub struct Found {
    /// The goal and the units the search picked.
    pub tree: TaskTree,
    /// For IDS, the depth bound at which it stopped.
    pub depth: Option<u32>,
    /// For the exact searches, the optimal cost (units, -ln probability, or
    /// the user's cost).
    pub cost: Option<f64>,
    /// A sound search ran out of its backtracking budget and the strict
    /// search (lower levels only) answered instead.
    pub strict: bool,
}

/// The answer of a search.
#[derive(Clone, Debug)]
pub enum Retrieval {
    /// A tree: executable, except from one of the paper's algorithms in paper
    /// mode.
    Tree(Found),
    /// The goal cannot be made from the kitchen, and why.
    CannotMake(Box<cannot_make::CannotMake>),
}

/// Runs `algorithm` for `goal`. In sound mode, and for the exact searches in
/// either mode, a goal the kitchen cannot lead to is answered with the
/// reason; the paper's algorithms in paper mode always return their tree.
///
/// Under [`crate::interrupt::polling`], once Ctrl-C is pressed the answer
/// may be incomplete (a search stopped early): see [`try_retrieve`].
pub fn retrieve(
    p: &Problem,
    reach: &reachability::Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    mode: Mode,
    costs: Option<&exact::cost::MotionCosts>,
) -> Retrieval {
    retrieve_spec(p, reach, goal, algorithm.spec(), mode, costs)
}

/// [`retrieve`] for any algorithm of the registry's kind, built in or not.
pub fn retrieve_spec(
    p: &Problem,
    reach: &reachability::Reachability,
    goal: ObjId,
    spec: &Spec,
    mode: Mode,
    costs: Option<&exact::cost::MotionCosts>,
) -> Retrieval {
    if mode == Mode::Paper && spec.family.is_paper() {
        return Retrieval::Tree(paper_spec(p, goal, spec));
    }
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return Retrieval::CannotMake(Box::new(cannot_make::cannot_make(p, reach, goal)));
    }
    let reachable = "the goal can be made, so the search finds a tree";
    let sound = |(units, depth, strict)| Found {
        tree: TaskTree { goal, units },
        depth,
        cost: None,
        strict,
    };
    let found = match spec.family {
        Family::DepthFirst => {
            let (u, depth, strict) = sound::ids::retrieve(p, reach, goal).expect(reachable);
            sound((u, Some(depth), strict))
        }
        Family::Greedy(h) => {
            let (u, strict) = h.sound(p, reach, goal).expect(reachable);
            sound((u, None, strict))
        }
        Family::Exact(objective) => {
            let unit_cost: &dyn exact::cost::UnitCost = match (objective, costs) {
                (Objective::Probability, _) => &exact::cost::NegLogSuccess,
                (Objective::UserCost, Some(c)) => c,
                (Objective::Units, _) | (Objective::UserCost, None) => &exact::cost::UnitCount,
            };
            let o = exact::optimal::solve(p, reach, goal, unit_cost).expect(reachable);
            // The proven optimum in its own terms, without the tie-breaks.
            let cost = match (objective, costs) {
                // `0.0 -` so that a certain tree reports 0, not -0.
                (Objective::Probability, _) => 0.0 - o.tree.probability(p).ln(),
                (Objective::UserCost, Some(c)) => o.tree.units.iter().map(|&u| c.of(p, u)).sum(),
                (Objective::Units, _) | (Objective::UserCost, None) => o.tree.units.len() as f64,
            };
            Found {
                tree: o.tree,
                depth: None,
                cost: Some(cost),
                strict: false,
            }
        }
    };
    Retrieval::Tree(found)
}

/// [`retrieve`] for a caller that lets Ctrl-C stop a search, under
/// [`crate::interrupt::polling`]: the long searches end early once it is
/// pressed (within a fraction of a second), and their incomplete answer is
/// replaced by `Err(Error::Interrupted)`. Without a polling guard Ctrl-C
/// ends the process instead, and this is [`retrieve`].
pub fn try_retrieve(
    p: &Problem,
    reach: &reachability::Reachability,
    goal: ObjId,
    algorithm: Algorithm,
    mode: Mode,
    costs: Option<&exact::cost::MotionCosts>,
) -> Result<Retrieval, crate::Error> {
    let r = retrieve(p, reach, goal, algorithm, mode, costs);
    if crate::util::interrupt::requested() {
        return Err(crate::Error::Interrupted(format!(
            "{algorithm} was stopped before it answered"
        )));
    }
    Ok(r)
}

/// Runs one of the paper's algorithms as the paper defines it.
///
/// # Panics
///
/// For an algorithm that is not one of the paper's ([`Algorithm::is_paper`]);
/// [`retrieve`] runs every algorithm.
pub fn paper(p: &Problem, goal: ObjId, algorithm: Algorithm) -> Found {
    paper_spec(p, goal, algorithm.spec())
}

/// [`paper()`] for any algorithm of a paper family.
///
/// # Panics
///
/// For an exact algorithm, which the paper does not have.
pub fn paper_spec(p: &Problem, goal: ObjId, spec: &Spec) -> Found {
    let (tree, depth) = match spec.family {
        Family::DepthFirst => {
            let (tree, depth) = paper::ids::retrieve(p, goal);
            (tree, Some(depth))
        }
        Family::Greedy(h) => (h.paper(p, goal), None),
        Family::Exact(_) => panic!("{} is not one of the paper's algorithms", spec.name),
    };
    Found {
        tree,
        depth,
        cost: None,
        strict: false,
    }
}
