//! The JSON form of a FOON (schema: `docs/json-schema.md`). It holds all
//! the model holds: every unit in order with its motion, the note after the
//! motion (times), where it was first written, and its input and output
//! objects with the note after each label (the ID'd dialect's flag). Objects
//! are written inline in each unit; their ids are their order of first
//! appearance, so reading the file back gives the same ids.

pub mod read;
pub use read::*;

use crate::model::graph::{Foon, UnitId};
use crate::model::object::Relation;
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
    /// Its `{…}` lines as written, when they are other than one `contains`
    /// line naming each ingredient once; `ingredients` is then their union.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ingredient_lists: Option<Vec<IngredientListJson>>,
    /// Its `[…]` lines as written, when they are other than one `in` line;
    /// `container` is then the last one's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub containers: Option<Vec<ContainerJson>>,
}

/// One `S<TAB>word<TAB>{a,b}` line of an object.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IngredientListJson {
    /// The relation word (`contains`, `covering`, `seasoned`).
    pub relation: String,
    /// The ingredients the line names, as written.
    #[serde(default)]
    pub ingredients: Vec<String>,
}

/// One `S<TAB>word<TAB>[c]` line of an object.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ContainerJson {
    /// The relation word (`in`, `on`, `from`).
    pub relation: String,
    /// The container.
    pub container: String,
}

/// The JSON of one unit.
pub fn unit(f: &Foon, u: UnitId) -> UnitJson {
    let unit = f.unit(u);
    let mut notes = f.io_notes(u);
    // Each occurrence as it was written (see `Foon::written_objects`).
    let mut written = f.written_objects(u);
    let mut object = |_: &crate::model::object::ObjId| {
        let o = written.next().expect("one per object");
        let spec = o.to_spec(&f.names);
        let (mut lists, mut places) = (Vec::new(), Vec::new());
        if !o.is_written_plainly() {
            for r in o.relations() {
                let relation = r.word(&f.names).to_string();
                match r {
                    Relation::Ingredients(_, items) => lists.push(IngredientListJson {
                        relation,
                        ingredients: items.iter().map(|&i| f.names.resolve(i).into()).collect(),
                    }),
                    Relation::Container(_, c) => places.push(ContainerJson {
                        relation,
                        container: f.names.resolve(c).into(),
                    }),
                }
            }
        }
        ObjectJson {
            label: spec.label,
            states: spec.states,
            ingredients: spec.ingredients,
            container: spec.container,
            note: notes.next().flatten().map(str::to_string),
            ingredient_lists: (!lists.is_empty()).then_some(lists),
            containers: (!places.is_empty()).then_some(places),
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

/// The whole FOON as pretty-printed JSON, one unit after another. Each unit
/// is made and written in turn, so the memory beyond the text is one unit's.
pub fn write_foon(f: &Foon, out: &mut String) {
    let mut bytes = std::mem::take(out).into_bytes();
    serde_json::to_writer_pretty(&mut bytes, &Document::of(f)).expect("writing to memory");
    bytes.push(b'\n');
    *out = String::from_utf8(bytes).expect("serde_json writes UTF-8");
}

/// The length in bytes of what [`write_foon`] writes, found by writing it
/// to a counter: the memory it takes is one unit's.
pub fn json_len(f: &Foon) -> usize {
    struct Count(usize);
    impl std::io::Write for Count {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0 += buf.len();
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let mut n = Count(0);
    serde_json::to_writer_pretty(&mut n, &Document::of(f)).expect("counting");
    n.0 + 1
}

/// A [`FoonJson`] whose units are made as they are written.
#[derive(Serialize)]
struct Document<'a> {
    format: &'static str,
    version: u32,
    units: Units<'a>,
}

impl<'a> Document<'a> {
    fn of(f: &'a Foon) -> Self {
        Document {
            format: FORMAT,
            version: VERSION,
            units: Units(f),
        }
    }
}

struct Units<'a>(&'a Foon);

impl Serialize for Units<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let f = self.0;
        let mut seq = s.serialize_seq(Some(f.units().len()))?;
        for u in f.unit_ids() {
            seq.serialize_element(&unit(f, u))?;
        }
        seq.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_unit_by_unit_as_the_whole_document_was() {
        let data = crate::Dataset::example();
        let f = &data.problem.foon;
        let whole = FoonJson {
            format: FORMAT.to_string(),
            version: VERSION,
            units: f.unit_ids().map(|u| unit(f, u)).collect(),
        };
        let mut out = String::new();
        write_foon(f, &mut out);
        assert_eq!(out, serde_json::to_string_pretty(&whole).unwrap() + "\n");
        assert_eq!(json_len(f), out.len());
    }
}
