//! A new greedy heuristic, added from outside the library: one type that
//! ranks candidate units, and one registry line that names it. It prefers
//! the candidate with the fewest output objects.
//!
//! `cargo run --example custom_heuristic` prints its tree for each goal of
//! the embedded example beside the paper's heuristic 2.

use foon::heuristics::CandidateScore;
use foon::{Dataset, Problem, UnitId};
use foon::{Mode, Reachability, Retrieval, retrieve_spec};
use foon::{heuristics::Family, heuristics::Spec};

/// Fewest outputs first.
struct FewestOutputs;

impl CandidateScore for FewestOutputs {
    type Key = usize;
    fn key(&self, p: &Problem, u: UnitId) -> usize {
        p.foon.outputs(u).len()
    }
}

/// The registry line.
const GBFS_OUTPUTS: Spec = Spec {
    name: "gbfs-outputs",
    family: Family::Greedy(&FewestOutputs),
};

fn main() -> Result<(), foon::Error> {
    let data = Dataset::example();
    let p = &data.problem;
    let reach = Reachability::compute(p);
    for goal in &data.goals {
        let (g, _) = data.goal(&foon::Goal::Object(goal.clone()))?;
        for spec in [&GBFS_OUTPUTS, foon::Algorithm::GbfsInputs.spec()] {
            let answer = match retrieve_spec(p, &reach, g, spec, Mode::Sound, None) {
                Retrieval::Tree(found) => {
                    let executable = found.tree.check(p).is_executable();
                    format!("{} units, executable: {executable}", found.tree.units.len())
                }
                Retrieval::CannotMake(_) => "cannot be made".to_string(),
            };
            println!("{:<14} {:<13} {answer}", goal.label, spec.name);
        }
    }
    Ok(())
}
