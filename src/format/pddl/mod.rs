//! PDDL: a goal [`mod@write`]ten as a classical planning task, with identifiers
//! from [`names`], and a planner's [`plan`] read back.

pub mod names;
pub mod plan;
pub mod write;

pub use write::*;
