//! FOON_API's JSON form of a FOON (the lab's Python code writes it with
//! `json.dump`): `{"functional_units": [{"input_nodes": [...],
//! "motion_node": {...}, "output_nodes": [...]}, ...]}`, read into a
//! [`FoonBuilder`] as the text reader would read the same units written as
//! FOON_API's text.
//!
//! * An object node has `object_label`, `object_states` (each a
//!   `state_label`, and a `relative_object` for `in [bowl]`) and
//!   `ingredients` (labels, or object nodes whose `object_label` is taken).
//!   As in FOON text, a state with a `relative_object` sets the container
//!   and is no state; a state whose label holds `contains` or `ingredients`
//!   marks the ingredient list and is no state either. `object_in_motion`
//!   becomes the note after the label (the ID'd dialect's `0`/`1`).
//! * The motion node's `motion_label` is the motion; `start_time`,
//!   `end_time` and, where present, `robot_type` and `weight_success` make
//!   the unit's note in FOON_API's tab form, `start<TAB>end<TAB>Robot<TAB>0.9`,
//!   which [`crate::model::rates::note_rates`] reads (the performer and its
//!   success rate) and the text writer writes back as FOON_API writes it.
//!   Ids (`object_id`, `state_id`, `motion_id`) and `has_portions` are not
//!   kept: identity is by name, as everywhere in foon.
//!
//! Errors name a line of the file: where the JSON parser found the fault,
//! or, for a name the text format cannot carry, where the unit starts.

use crate::error::{Error, Result};
use crate::format::{FileSummary, OnBadUnit};
use crate::model::graph::{FoonBuilder, Origin, Slot};
use crate::model::object::ObjectDraft;
use crate::util::intern::normalize;
use serde::Deserialize;
use serde_json::Value;
use serde_json::value::RawValue;

/// True when `text` is FOON_API's JSON: an object whose first key is
/// `"functional_units"`.
pub fn looks_like_foon_api(text: &str) -> bool {
    let t = text.trim_start();
    t.strip_prefix('{')
        .is_some_and(|rest| rest.trim_start().starts_with("\"functional_units\""))
}

#[derive(Deserialize)]
struct Doc<'a> {
    #[serde(borrow)]
    functional_units: Vec<&'a RawValue>,
}

#[derive(Deserialize)]
struct UnitNode {
    input_nodes: Vec<ObjectNode>,
    motion_node: MotionNode,
    output_nodes: Vec<ObjectNode>,
}

#[derive(Deserialize)]
struct MotionNode {
    motion_label: String,
    #[serde(default)]
    start_time: Option<Value>,
    #[serde(default)]
    end_time: Option<Value>,
    #[serde(default)]
    robot_type: Option<String>,
    #[serde(default)]
    weight_success: Option<Value>,
}

#[derive(Deserialize)]
struct ObjectNode {
    object_label: String,
    #[serde(default)]
    object_states: Vec<StateNode>,
    #[serde(default)]
    ingredients: Vec<Value>,
    #[serde(default)]
    object_in_motion: Option<Value>,
}

#[derive(Deserialize)]
struct StateNode {
    state_label: String,
    #[serde(default)]
    relative_object: Option<String>,
}

/// A JSON value as the text FOON_API would write for it: strings as they
/// are, numbers as Python prints them.
fn text_of(v: &Value) -> Option<String> {
    match v {
        Value::Null => None,
        Value::String(s) => Some(s.clone()),
        other => Some(other.to_string()),
    }
}

/// Reads FOON_API's JSON held in `text` into `builder`: a defective unit
/// fails the read or, under [`OnBadUnit::Skip`], is left out and noted.
pub fn read_foon_api_json(
    text: &str,
    name: &str,
    builder: &mut FoonBuilder,
    on_bad: OnBadUnit,
) -> Result<FileSummary> {
    let json_err = |e: serde_json::Error, line: usize| {
        Error::parse(
            name,
            line + e.line().saturating_sub(1),
            format!("{e}; expected FOON_API's JSON (docs/kitchen.md)")
                .replace(&format!(" at line {} column {}", e.line(), e.column()), ""),
        )
    };
    let doc: Doc = serde_json::from_str(text).map_err(|e| json_err(e, 1))?;
    let source = builder.add_source(name);
    let (mut line, mut seen) = (1usize, 0usize);
    let mut summary = FileSummary::default();
    for raw in &doc.functional_units {
        let offset = raw.get().as_ptr() as usize - text.as_ptr() as usize;
        line += text.as_bytes()[seen..offset]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        seen = offset;
        let added = serde_json::from_str::<UnitNode>(raw.get())
            .map_err(|e| json_err(e, line))
            .and_then(|u| add_unit(u, name, line, source, builder));
        match added {
            Ok(()) => summary.units += 1,
            Err(Error::Parse(e)) if on_bad == OnBadUnit::Skip => summary.skipped.push(e),
            Err(e) => return Err(e),
        }
    }
    Ok(summary)
}

fn add_unit(u: UnitNode, name: &str, line: usize, source: u32, b: &mut FoonBuilder) -> Result<()> {
    let err = |msg: String| Error::parse(name, line, msg);
    let word = |what: &str, s: &str| -> Result<String> {
        let n = normalize(s);
        if n.is_empty() {
            return Err(err(format!("empty {what}")));
        }
        if n.contains(['\t', '\n', '\r']) {
            return Err(err(format!(
                "{what} `{}` holds a tab or line break, which FOON text cannot carry",
                n.escape_debug()
            )));
        }
        Ok(n.into_owned())
    };
    let motion = word("motion", &u.motion_node.motion_label)?;
    let m = &u.motion_node;
    let mut note: Vec<String> = [&m.start_time, &m.end_time]
        .into_iter()
        .filter_map(|t| t.as_ref().and_then(text_of))
        .collect();
    if let (Some(who), Some(rate)) = (&m.robot_type, m.weight_success.as_ref().and_then(text_of)) {
        note.push(who.clone());
        note.push(rate);
    }
    if note.iter().any(|n| n.contains(['\t', '\n', '\r'])) {
        return Err(err("a time or performer holds a tab or line break".into()));
    }
    let note = (!note.is_empty()).then(|| note.join("\t").into_boxed_str());
    let mut slots = |list: Vec<ObjectNode>| -> Result<Vec<Slot>> {
        let mut out = Vec::with_capacity(list.len());
        for o in list {
            let mut d = ObjectDraft::new(b.names.intern(&word("label", &o.object_label)?));
            for s in &o.object_states {
                if let Some(c) = &s.relative_object {
                    d.container = Some(b.names.intern(&word("container", c)?));
                } else if s.state_label.contains("contains")
                    || s.state_label.contains("ingredients")
                {
                    // The marker of the ingredient list, not a state.
                } else {
                    d.add_state(b.names.intern(&word("state", &s.state_label)?));
                }
            }
            for i in &o.ingredients {
                let label = match i {
                    Value::String(s) => s.clone(),
                    Value::Object(m) => match m.get("object_label") {
                        Some(Value::String(s)) => s.clone(),
                        _ => return Err(err("an ingredient without an object_label".into())),
                    },
                    _ => {
                        return Err(err(
                            "an ingredient that is neither a label nor an object".into()
                        ));
                    }
                };
                let label = word("ingredient", &label)?;
                if label.contains(',') {
                    return Err(err(format!(
                        "ingredient `{label}` holds a comma, which FOON text cannot carry"
                    )));
                }
                d.add_ingredient(b.names.intern(&label));
            }
            let note = o
                .object_in_motion
                .as_ref()
                .and_then(text_of)
                .filter(|n| !n.contains(['\t', '\n', '\r']))
                .map(|n| b.names.intern(&n));
            out.push(Slot { object: d, note });
        }
        Ok(out)
    };
    let inputs = slots(u.input_nodes)?;
    let outputs = slots(u.output_nodes)?;
    let motion = b.names.intern(&motion);
    b.add_unit(
        motion,
        note,
        Origin {
            source,
            line: line as u32,
        },
        &inputs,
        &outputs,
    );
    Ok(())
}

/// Reads a JSON FOON in either form: FOON_API's ([`looks_like_foon_api`])
/// or foon's own ([`crate::format::read_foon_json`]).
pub fn read_any_json(
    text: &str,
    name: &str,
    builder: &mut FoonBuilder,
    on_bad: OnBadUnit,
) -> Result<FileSummary> {
    if looks_like_foon_api(text) {
        read_foon_api_json(text, name, builder, on_bad)
    } else {
        crate::format::read_foon_json(text, name, builder, on_bad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::rates::note_rates;

    const DOC: &str = r#"{
       "functional_units": [
              {
                     "input_nodes": [
                            {"object_id": 1, "object_label": "Onion", "object_states": [{"state_id": 2, "state_label": "whole"}],
                             "ingredients": [], "object_in_motion": "1", "has_portions": "False"},
                            {"object_id": 3, "object_label": "bowl", "object_states": [{"state_id": 4, "state_label": "contains"}],
                             "ingredients": ["salt"], "object_in_motion": "0", "has_portions": "False"}
                     ],
                     "motion_node": {"motion_id": 5, "motion_label": "chop", "start_time": "0:05", "end_time": "0:08",
                                     "robot_type": "Human", "weight_success": 1.0},
                     "output_nodes": [
                            {"object_id": 1, "object_label": "onion", "object_states": [{"state_id": 6, "state_label": "chopped"},
                             {"state_id": 7, "state_label": "in", "relative_object": "bowl"}],
                             "ingredients": [], "object_in_motion": "1"}
                     ]
              }
       ]
}"#;

    #[test]
    fn reads_objects_and_the_performer_on_the_motion() {
        assert!(looks_like_foon_api(DOC));
        assert!(!looks_like_foon_api(r#"{"format": "foon"}"#));
        let mut b = FoonBuilder::default();
        let s = read_foon_api_json(DOC, "api.json", &mut b, OnBadUnit::Fail).unwrap();
        assert_eq!(s.units, 1);
        let f = b.finish();
        let u = crate::UnitId(0);
        let ins: Vec<String> = f.inputs(u).iter().map(|&o| f.describe(o)).collect();
        assert_eq!(ins, ["onion (whole)", "bowl (contains {salt})"]);
        let outs: Vec<String> = f.outputs(u).iter().map(|&o| f.describe(o)).collect();
        assert_eq!(outs, ["onion (chopped; in [bowl])"]);
        let note = f.unit(u).note.as_deref().unwrap();
        assert_eq!(note, "0:05\t0:08\tHuman\t1.0");
        assert_eq!(note_rates(note).human, Some(1.0));
        assert_eq!(f.locate(u), "api.json:3");
        let mut text = String::new();
        crate::format::foon_text::write_units(&f, &[u], &mut text);
        assert!(text.contains("M\tchop\t0:05\t0:08\tHuman\t1.0\n"), "{text}");
    }

    #[test]
    fn a_bad_unit_names_its_line() {
        let bad = DOC.replace("\"motion_label\": \"chop\"", "\"motion_label\": \" \"");
        let mut b = FoonBuilder::default();
        let e = read_foon_api_json(&bad, "api.json", &mut b, OnBadUnit::Fail).unwrap_err();
        assert_eq!(e.to_string(), "api.json:3: empty motion");
        let missing = DOC.replace("\"motion_node\"", "\"motion\"");
        let e = read_foon_api_json(&missing, "api.json", &mut b, OnBadUnit::Fail).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("api.json:17: missing field `motion_node`"),
            "{e}"
        );
    }
}
