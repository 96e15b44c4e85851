//! The figures published in the paper (T. Lewis, "Extracting Task Trees Using
//! Knowledge Retrieval Search Algorithms in Functional Object-Oriented
//! Network", USF): number of functional units in each task tree. They are
//! printed beside our own figures for comparison (`--paper`) and are never
//! used to produce a result.

use crate::search::Algorithm;

/// (goal label, IDS, GBFS heuristic 1, GBFS heuristic 2).
const TABLE: [(&str, u32, u32, u32); 7] = [
    ("whipped cream", 10, 15, 15),
    ("greek salad", 28, 33, 31),
    ("macaroni", 7, 8, 7),
    ("sweet potato", 3, 3, 3),
    ("ice", 1, 1, 1),
    ("fried rice", 38, 35, 33),
    ("enchilada", 43, 15, 39),
];

/// The paper's figure for a goal and algorithm, where the paper has one.
pub fn units(goal_label: &str, algorithm: Algorithm) -> Option<u32> {
    let row = TABLE.iter().find(|r| r.0 == goal_label)?;
    match algorithm {
        Algorithm::Ids => Some(row.1),
        Algorithm::GbfsSuccess => Some(row.2),
        Algorithm::GbfsInputs => Some(row.3),
        _ => None,
    }
}
