//! The sound versions of the paper's algorithms: every tree they return can
//! be executed. Both are backtracking searches over the AND/OR graph
//! (the AND/OR search engine) that differ in the order they try candidates: file order with
//! a growing depth bound ([`mod@ids`]), or a heuristic's order ([`mod@greedy`]).

pub(crate) mod andor;
pub mod greedy;
pub mod ids;
