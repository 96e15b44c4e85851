//! The JSON form of a FOON (schema: `docs/json-schema.md`). It holds all
//! the model holds: every unit in order with its motion, the note after the
//! motion (times), where it was first written, and its input and output
//! objects with the note after each label (the ID'd dialect's flag). Objects
//! are written inline in each unit; their ids are their order of first
//! appearance, so reading the file back gives the same ids.

pub mod read;
pub use read::*;

use crate::model::graph::{Foon, UnitId};
use serde::{Deserialize, Serialize};

/// The value of `"format"`, so a reader can tell a FOON from other JSON.
pub const FORMAT: &str = "foon";
/// The schema version this crate writes and reads.
pub const VERSION: u32 = 1;

/// A JSON FOON document, its top-level object. Units are [`UnitJson`] when
/// written; the reader first takes each unit as raw JSON, so that an error can
/// name the line where the unit starts.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FoonJson<U> {
    /// Must be [`FORMAT`]: tells a FOON from other JSON.
    pub format: String,
    /// Must be [`VERSION`]: the schema the document follows.
    pub version: u32,
    /// The functional units, in file order.
    pub units: Vec<U>,
}

/// One functional unit of a JSON FOON.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UnitJson {
    /// The motion's name.
    pub motion: String,
    /// What followed the motion's name on its `M` line (times such as
    /// `0:05<TAB>0:08`, or `Assumed`), kept verbatim; absent when nothing did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// Where the unit was first written; when absent, the unit's place is the
    /// line of this JSON file where it starts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<SourceJson>,
    /// The objects before the motion.
    pub inputs: Vec<ObjectJson>,
    /// The objects after the motion.
    pub outputs: Vec<ObjectJson>,
}

/// The place where a unit was first written.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SourceJson {
    /// The file, as it was named when read.
    pub file: String,
    /// Line of the unit's motion in that file, from 1.
    pub line: u32,
}

/// An object of a unit in a JSON FOON, written inline.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectJson {
    /// The object's name.
    pub label: String,
    /// Its states, in the order written; none when absent.
    #[serde(default)]
    pub states: Vec<String>,
    /// What it contains; none when absent.
    #[serde(default)]
    pub ingredients: Vec<String>,
    /// What it is in; `null` or absent for none.
    #[serde(default)]
    pub container: Option<String>,
    /// What followed the label on its `O` line (the ID'd dialect's `0`/`1`
    /// flag); absent when nothing did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// The JSON of one unit.
pub fn unit(f: &Foon, u: UnitId) -> UnitJson {
    let unit = f.unit(u);
    let mut notes = f.io_notes(u);
    let mut object = |o: &crate::model::object::ObjId| {
        let spec = f.object(*o).to_spec(&f.names);
        ObjectJson {
            label: spec.label,
            states: spec.states,
            ingredients: spec.ingredients,
            container: spec.container,
            note: notes.next().flatten().map(str::to_string),
        }
    };
    let inputs = f.inputs(u).iter().map(&mut object).collect();
    let outputs = f.outputs(u).iter().map(&mut object).collect();
    UnitJson {
        motion: f.motion_written(u).into_owned(),
        note: unit.note.as_deref().map(str::to_string),
        source: f
            .sources()
            .get(unit.origin.source as usize)
            .map(|file| SourceJson {
                file: file.clone(),
                line: unit.origin.line,
            }),
        inputs,
        outputs,
    }
}

/// The whole FOON as pretty-printed JSON, one unit after another.
pub fn write_foon(f: &Foon, out: &mut String) {
    let doc = FoonJson {
        format: FORMAT.to_string(),
        version: VERSION,
        units: f.unit_ids().map(|u| unit(f, u)).collect(),
    };
    out.push_str(&serde_json::to_string_pretty(&doc).expect("serializable"));
    out.push('\n');
}
