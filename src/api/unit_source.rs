//! One unit as it reads in a FOON file: its lines, and the file and line
//! its motion was written at, for a caller that shows a unit to a person
//! (a page's click on a motion, a notebook's look at a step).

use crate::error::{Error, Result};
use crate::load::Dataset;
use crate::model::graph::UnitId;

/// A unit's FOON text and where it was written.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct UnitSource {
    /// The unit's id in the FOON.
    pub unit: u32,
    /// The motion's name.
    pub motion: String,
    /// Where the unit was written: `file:line` of its motion line (a
    /// duplicate dropped on reading is the first one's place).
    pub at: String,
    /// The unit in the plain FOON dialect, between `//` separators; written
    /// from the graph, so at a lower `--level` it has what that level keeps.
    pub text: String,
}

impl Dataset {
    /// The FOON lines of unit `id`, with the file and line it was written
    /// at; an id the FOON does not have is an error.
    pub fn unit_source(&self, id: u32) -> Result<UnitSource> {
        let f = &self.problem.foon;
        if id as usize >= f.units().len() {
            return Err(Error::Usage(format!(
                "no unit {id}: the FOON has {} (ids from 0)",
                crate::emit::readable::count(f.units().len(), "unit")
            )));
        }
        let u = UnitId(id);
        let mut text = String::new();
        crate::format::foon_text::write_units(f, &[u], &mut text);
        Ok(UnitSource {
            unit: id,
            motion: f.motion_name(u).to_string(),
            at: f.locate(u),
            text,
        })
    }
}
