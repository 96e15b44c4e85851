//! The paper's algorithms exactly as it defines them: iterative deepening
//! ([`ids`]) and greedy best-first search ([`greedy`]) under a candidate
//! score. Their trees need not be executable.

pub mod greedy;
pub mod ids;
