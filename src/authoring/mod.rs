//! Authoring a FOON: merging single-recipe subgraphs into a universal FOON,
//! converting between its three written forms, counting what it holds and
//! finding the defects a researcher should fix. Each command reads with
//! the one loader ([`crate::load::files`]), so all of them take files or directories in any form and at
//! any level of detail.

pub mod convert;
pub mod lint;
pub mod merge;
pub mod stats;
