//! Handing a retrieval problem to other tools: [`pddl`] writes one goal as a
//! classical planning task for an off-the-shelf planner, with identifiers
//! from [`names`].

pub mod names;
pub mod pddl;
