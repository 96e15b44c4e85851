//! Retrieval strategies. Each strategy is its own file; how a candidate unit
//! is scored lives apart in [`score`].

pub mod cost;
pub mod greedy;
pub mod hitting_set;
pub mod ids;
pub mod optimal;
pub mod reachability;
pub mod relaxed;
pub mod score;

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
}

impl Algorithm {
    pub const PAPER: [Algorithm; 3] = [
        Algorithm::Ids,
        Algorithm::GbfsSuccess,
        Algorithm::GbfsInputs,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Ids => "ids",
            Algorithm::GbfsSuccess => "gbfs-success",
            Algorithm::GbfsInputs => "gbfs-inputs",
        }
    }

    pub fn all() -> &'static [Algorithm] {
        &Self::PAPER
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

/// What a search found.
#[derive(Clone, Debug)]
pub struct Found {
    pub tree: TaskTree,
    /// For IDS, the depth bound at which it stopped.
    pub depth: Option<u32>,
}

/// Runs one of the paper's algorithms as the paper defines it.
pub fn paper(p: &Problem, goal: ObjId, algorithm: Algorithm) -> Found {
    match algorithm {
        Algorithm::Ids => {
            let (tree, depth) = ids::retrieve(p, goal);
            Found {
                tree,
                depth: Some(depth),
            }
        }
        Algorithm::GbfsSuccess => Found {
            tree: greedy::retrieve(p, goal, &score::SuccessRate),
            depth: None,
        },
        Algorithm::GbfsInputs => Found {
            tree: greedy::retrieve(p, goal, &score::FewestInputs),
            depth: None,
        },
    }
}
