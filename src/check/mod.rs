//! Checking what others wrote: a planner's [`plan`] read back as a task tree
//! and simulated from the kitchen.

pub mod plan;
