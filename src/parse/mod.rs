//! Readers for every input: FOON text in both dialects, `kitchen.json` and
//! goal files, `motion.txt`, `utensils.txt`. Each reads in one pass and
//! reports defects as [`crate::Error::Parse`] with file and line.

mod foon_json;
mod foon_text;
mod json_inputs;
mod lists;
mod piped;
pub mod plan;

pub use foon_json::{looks_like_json, read_foon_json};
pub use foon_text::{
    Dialect, FileSummary, OnBadUnit, SOURCE_COMMENT, parse_source_comment, read_foon,
    read_foon_piped, read_foon_str, read_foon_with,
};
pub use json_inputs::{read_objects, read_objects_str};
pub use lists::{MAX_COST, Motions, Utensils, read_costs_str, read_motions_str, read_utensils_str};

use crate::error::{Error, Result};
use std::path::Path;

/// Reads a whole file as text, with the path in any error.
pub fn read_to_string(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io(&path.display().to_string(), e))
}
