//! The file formats foon reads and writes, for callers that hold a file's
//! text rather than a data directory: FOON text and JSON, kitchens and goal
//! lists, motion, utensil, cost and duration lists, and planning tasks.

pub use crate::format::unit_list::ListedUnit;
pub use crate::format::{
    Dialect, OnBadUnit, SuccessRates, Utensils, read_costs_str, read_durations_str, read_foon,
    read_foon_json, read_foon_str, read_foon_with, read_motions_str, read_objects,
    read_objects_str, read_utensils_str,
};
pub use crate::load::files::{passed_over, read_all};

/// FOON text: the course's form, in both dialects.
pub mod foon_text {
    pub use crate::format::foon_text::{write_foon, write_units};
}

/// The JSON form of a FOON.
pub mod foon_json {
    pub use crate::format::foon_json::write_foon;
}

/// The lab's JSON form (FOON_API's).
pub mod lab_json {
    pub use crate::format::lab_json::write_lab_json;
}

/// Planning tasks (PDDL) for a classical planner.
pub mod pddl {
    pub use crate::format::pddl::{Form, PddlTask, action_name};
}
