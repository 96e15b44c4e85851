//! Authoring a FOON: merging single-recipe subgraphs into a universal FOON,
//! converting between its three written forms, counting what it holds and
//! finding the defects a researcher should fix. Each command reads with
//! [`inputs`], so all of them take files or directories in any form and at
//! any level of detail.

pub mod convert;
pub mod inputs;
pub mod lint;
pub mod merge;
pub mod stats;
