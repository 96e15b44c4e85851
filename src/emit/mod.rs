//! Output, kept apart from search: FOON text, JSON, tables for people, and
//! pictures (a [`picture::Picture`] laid out by foon itself, written as
//! [`picture::svg`] or [`picture::dot`]), the experiment [`report`] and [`term`]inal niceties.
//! Every number, count, list and label a person reads is written by [`readable`].

pub mod authoring;
pub mod bt;
pub mod consolidation;
pub mod feedback;
pub mod goal_error;
pub mod json;
pub mod kitchen;
pub mod picture;
pub mod plan_check;
pub mod readable;
pub mod recipe_use;
pub mod reference;
pub mod repair_left;
pub mod report;
pub mod schedule;
pub mod table;
pub mod term;
pub mod text;
mod text_size;
pub mod tree_check;
pub mod why_not;

use crate::model::graph::UnitId;
use crate::model::tree::{TaskTree, Verdict};

/// The order in which a tree is shown: its execution order when it has one,
/// otherwise the reverse of the order its units were picked (as the course's
/// code writes its trees).
pub fn display_order(tree: &TaskTree, verdict: &Verdict) -> Vec<UnitId> {
    display_units(&tree.units, verdict)
}

/// [`display_order`] of a tree given by its units (a meal's, a shopping
/// list's, human steps'), listed goal first.
pub fn display_units(units: &[UnitId], verdict: &Verdict) -> Vec<UnitId> {
    match verdict {
        Verdict::Executable { order } => order.clone(),
        Verdict::Blocked(_) => units.iter().rev().copied().collect(),
    }
}
