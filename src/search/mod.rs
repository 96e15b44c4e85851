//! Retrieval strategies. Each strategy is its own file; how a candidate unit
//! is scored lives apart in [`score`].

pub mod andor;
pub mod cost;
pub mod explain;
pub mod greedy;
pub mod hitting_set;
pub mod ids;
pub mod optimal;
pub mod reachability;
pub mod relaxed;
pub mod score;
pub mod sound_greedy;
pub mod sound_ids;

use crate::object::ObjId;
use crate::problem::Problem;
use crate::tree::TaskTree;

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

    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Ids => "ids",
            Algorithm::GbfsSuccess => "gbfs-success",
            Algorithm::GbfsInputs => "gbfs-inputs",
            Algorithm::Optimal => "optimal",
            Algorithm::MaxSuccess => "max-success",
            Algorithm::MinCost => "min-cost",
        }
    }

    pub fn all() -> &'static [Algorithm] {
        &Self::ALL
    }

    /// One of the paper's three, which `--paper` runs as the paper does.
    pub fn is_paper(self) -> bool {
        Self::PAPER.contains(&self)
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
    Tree(Found),
    CannotMake(Box<explain::CannotMake>),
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
    costs: Option<&cost::MotionCosts>,
) -> Retrieval {
    if mode == Mode::Paper && algorithm.is_paper() {
        return Retrieval::Tree(paper(p, goal, algorithm));
    }
    if !p.in_kitchen(goal) && !reach.can_make(goal) {
        return Retrieval::CannotMake(Box::new(explain::cannot_make(p, reach, goal)));
    }
    let units = |units| TaskTree { goal, units };
    let found = match algorithm {
        Algorithm::Ids => {
            let (u, depth, strict) = sound_ids::retrieve(p, reach, goal).expect("reachable");
            Found {
                tree: units(u),
                depth: Some(depth),
                cost: None,
                strict,
            }
        }
        Algorithm::GbfsSuccess | Algorithm::GbfsInputs => {
            let (u, strict) = match algorithm {
                Algorithm::GbfsSuccess => {
                    sound_greedy::retrieve(p, reach, goal, &score::SuccessRate)
                }
                _ => sound_greedy::retrieve(p, reach, goal, &score::FewestInputs),
            }
            .expect("reachable");
            Found {
                tree: units(u),
                depth: None,
                cost: None,
                strict,
            }
        }
        Algorithm::Optimal | Algorithm::MaxSuccess | Algorithm::MinCost => {
            let unit_cost: &dyn cost::UnitCost = match (algorithm, costs) {
                (Algorithm::MaxSuccess, _) => &cost::NegLogSuccess,
                (Algorithm::MinCost, Some(c)) => c,
                _ => &cost::UnitCount,
            };
            let o = optimal::solve(p, reach, goal, unit_cost).expect("reachable");
            // The proven optimum in its own terms, without the tie-breaks.
            let cost = match (algorithm, costs) {
                // `0.0 -` so that a certain tree reports 0, not -0.
                (Algorithm::MaxSuccess, _) => 0.0 - o.tree.probability(p).ln(),
                (Algorithm::MinCost, Some(c)) => o.tree.units.iter().map(|&u| c.of(p, u)).sum(),
                _ => o.tree.units.len() as f64,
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
    costs: Option<&cost::MotionCosts>,
) -> Result<Retrieval, crate::Error> {
    let r = retrieve(p, reach, goal, algorithm, mode, costs);
    if crate::interrupt::requested() {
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
    match algorithm {
        Algorithm::Ids => {
            let (tree, depth) = ids::retrieve(p, goal);
            Found {
                tree,
                depth: Some(depth),
                cost: None,
                strict: false,
            }
        }
        Algorithm::GbfsSuccess => Found {
            tree: greedy::retrieve(p, goal, &score::SuccessRate),
            depth: None,
            cost: None,
            strict: false,
        },
        Algorithm::GbfsInputs => Found {
            tree: greedy::retrieve(p, goal, &score::FewestInputs),
            depth: None,
            cost: None,
            strict: false,
        },
        _ => panic!("{algorithm} is not one of the paper's algorithms"),
    }
}
