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

#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FoonJson<U> {
    pub format: String,
    pub version: u32,
    pub units: Vec<U>,
}

#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UnitJson {
    pub motion: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<SourceJson>,
    pub inputs: Vec<ObjectJson>,
    pub outputs: Vec<ObjectJson>,
}

#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SourceJson {
    pub file: String,
    pub line: u32,
}

#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectJson {
    pub label: String,
    #[serde(default)]
    pub states: Vec<String>,
    #[serde(default)]
    pub ingredients: Vec<String>,
    #[serde(default)]
    pub container: Option<String>,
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
        motion: f.motion_name(u).to_string(),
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
