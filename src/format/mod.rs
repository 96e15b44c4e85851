//! Every file format, its reading and its writing side by side: FOON text in
//! both dialects ([`foon_text`]), the JSON form of a FOON ([`foon_json`]) and
//! the lab's, FOON_API's ([`lab_json`]), `kitchen.json` and goal lists
//! ([`objects`]), `motion.txt`, `utensils.txt`, cost and duration lists ([`lists`]),
//! prices for the shopping list ([`prices`]), and PDDL with planners' plans
//! ([`pddl`]).
//! Each reader reports defects as [`crate::Error::Parse`] with file and line.

pub mod foon_json;
pub mod foon_text;
pub mod keys_once;
pub mod lab_json;
pub mod lists;
pub mod objects;
pub mod pddl;
pub mod prices;
pub mod unit_list;

pub use foon_json::{looks_like_json, read_foon_json};
pub use foon_text::{
    Dialect, FileSummary, OnBadUnit, SOURCE_COMMENT, read_foon, read_foon_str, read_foon_with,
};
pub use lists::{
    SuccessRates, Utensils, read_costs_str, read_durations_str, read_motions_str, read_utensils_str,
};
pub use objects::{read_objects, read_objects_str};
pub use prices::read_prices_str;

use crate::error::{Error, Result};
use std::path::Path;

/// Reads a whole small file as text (a kitchen, a goal list, ...), with the
/// path in any error: at most [`crate::limits::MAX_SMALL_BYTES`], binary
/// data refused at its line (see [`crate::limits`]).
pub fn read_to_string(path: &Path) -> Result<String> {
    read_small(path, "a file read whole", "text")
}

/// [`read_to_string`], naming what the file is and holds in its errors.
pub(crate) fn read_small(path: &Path, what: &str, expected: &str) -> Result<String> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|e| Error::io(&name, e))?;
    let bound = crate::util::bounded::Bound {
        max: crate::util::limits::MAX_SMALL_BYTES,
        what,
        expected,
        limit: None,
    };
    let size = file.metadata().map_or(0, |m| m.len());
    crate::util::bounded::read_bounded_sized(file, size, &name, &bound)
}
