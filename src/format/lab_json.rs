//! The lab's JSON form of a FOON: what FOON_API's `FOON_to_JSON` writes and
//! its `_loadFOON_json` (and the FOON_view web viewer) reads. Schema and
//! provenance: `docs/json-schema.md`, "The lab's JSON form".
//!
//! ```json
//! {"functional_units": [{"input_nodes": [OBJECT..], "motion_node": MOTION,
//!   "output_nodes": [OBJECT..]}], "source": ["URL"..]}
//! ```
//!
//! An object is `{"object_id", "object_label", "object_states": [{"state_id",
//! "state_label", "relative_object"?}], "ingredients": [..],
//! "object_in_motion": "0"|"1", "has_portions": "True"|"False"}`, a motion
//! `{"motion_id", "motion_label", "start_time", "end_time", "robot_type"?,
//! "weight_success"?}`: the last two, where FOON_API's "new version of FOON
//! with robot/human difficulties" writes them, are the performer (`Robot` or
//! `Human`) and its success rate, kept at the end of the unit's note as
//! FOON_API's text puts them on the motion line (`0:05\t0:08\tHuman\t1.0`,
//! read by [`crate::model::rates::note_rates`]).

use crate::error::{Error, Result};
use crate::format::foon_text::FileSummary;
use crate::model::graph::{Foon, FoonBuilder, Origin, Slot};
use crate::model::object::{ObjId, ObjectDraft, Relation};
use crate::model::rates::note_fields;
use crate::util::intern::normalize;
use rustc_hash::FxHashMap;
use serde_json::{Value, json};

/// Whether `text` is the lab's JSON form: a JSON object whose units are
/// under `"functional_units"` (foon's own JSON has `"format": "foon"`).
pub fn looks_like_lab_json(text: &str) -> bool {
    let head = text.trim_start();
    head.starts_with('{') && text.contains("\"functional_units\"") && !text.contains("\"format\"")
}

fn text_of(v: &Value) -> Option<String> {
    match v {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        Value::Bool(b) => Some(b.to_string()),
        _ => None,
    }
}

/// The text under `key`, normalized as FOON text's words are.
fn word(v: &Value, key: &str) -> Option<String> {
    v.get(key)
        .and_then(text_of)
        .map(|s| normalize(&s).into_owned())
}

/// Reads the lab's JSON form into `builder`. A unit's place is its number in
/// `"functional_units"` (from 1): the form has no lines to point at. The
/// `"source"` links become the file's video links.
pub fn read_lab_json(text: &str, name: &str, builder: &mut FoonBuilder) -> Result<FileSummary> {
    let doc: Value = serde_json::from_str(text)
        .map_err(|e| Error::parse(name, e.line(), format!("{e}; expected the lab's JSON FOON")))?;
    let units = doc
        .get("functional_units")
        .and_then(Value::as_array)
        .ok_or_else(|| Error::parse(name, 1, "expected \"functional_units\": [...]"))?;
    let source = builder.add_source(name);
    let mut summary = FileSummary::default();
    for (k, u) in units.iter().enumerate() {
        let no = k + 1;
        let bad = |what: &str| Error::parse(name, 1, format!("functional unit {no}: {what}"));
        let motion = u
            .get("motion_node")
            .ok_or_else(|| bad("no \"motion_node\""))?;
        let label = word(motion, "motion_label")
            .filter(|s| !s.is_empty())
            .ok_or_else(|| bad("the motion has no \"motion_label\""))?;
        let mut fields: Vec<String> = ["start_time", "end_time"]
            .iter()
            .filter_map(|k| motion.get(*k).and_then(text_of))
            .collect();
        let performer = motion.get("robot_type").and_then(text_of);
        if let (Some(who), Some(rate)) = (performer, motion.get("weight_success").and_then(text_of))
        {
            fields.extend([who, rate]);
        }
        if fields.iter().any(|f| f.contains(['\t', '\n', '\r'])) {
            return Err(bad(
                "a time, performer or rate holds a tab or line break, which a motion line cannot carry",
            ));
        }
        let note = (!fields.is_empty()).then(|| fields.join("\t").into_boxed_str());
        let mut side = |key: &str| -> Result<Vec<Slot>> {
            let list = u
                .get(key)
                .and_then(Value::as_array)
                .ok_or_else(|| bad(&format!("no \"{key}\" list")))?;
            list.iter().map(|o| object(o, builder, &bad)).collect()
        };
        let inputs = side("input_nodes")?;
        let outputs = side("output_nodes")?;
        let motion = builder.names.intern(&label);
        builder.add_unit(
            motion,
            note,
            Origin {
                source,
                line: no as u32,
            },
            &inputs,
            &outputs,
        );
        summary.units += 1;
    }
    if let Some(links) = doc.get("source").and_then(Value::as_array) {
        for l in links.iter().filter_map(Value::as_str) {
            let l = l.trim();
            if !l.is_empty() {
                builder.add_link(source, l);
            }
        }
    }
    Ok(summary)
}

/// One object node: each state with a `relative_object` is a `[…]` line
/// with its word (the last gives the container, as in FOON text), a
/// `contains` state beside ingredients is the ingredient list's word, any
/// other state is a state.
fn object(o: &Value, b: &mut FoonBuilder, bad: &dyn Fn(&str) -> Error) -> Result<Slot> {
    let label = word(o, "object_label")
        .filter(|s| !s.is_empty())
        .ok_or_else(|| bad("an object has no \"object_label\""))?;
    let mut d = ObjectDraft::new(b.names.intern(&label));
    let ingredients: Vec<String> = o
        .get("ingredients")
        .and_then(Value::as_array)
        .map(|l| {
            l.iter()
                .filter_map(text_of)
                .map(|s| normalize(&s).into_owned())
                .collect()
        })
        .unwrap_or_default();
    for s in o
        .get("object_states")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        let state = word(s, "state_label");
        let relative = word(s, "relative_object").filter(|s| !s.is_empty());
        match (state, relative) {
            (w, Some(c)) => {
                let w = w.filter(|w| !w.is_empty() && w != "in");
                let w = w.map(|w| b.names.intern(&w));
                let c = b.names.intern(&c);
                d.add_place(w, c);
            }
            (Some(w), None) if w == "contains" && !ingredients.is_empty() => {}
            (Some(w), None) if !w.is_empty() => d.add_state(b.names.intern(&w)),
            _ => return Err(bad("a state has no \"state_label\"")),
        }
    }
    for i in ingredients.iter().filter(|i| !i.is_empty()) {
        d.add_ingredient(b.names.intern(i));
    }
    let note = o
        .get("object_in_motion")
        .and_then(text_of)
        .filter(|s| s != "None")
        .map(|s| b.names.intern(&s));
    Ok(Slot { object: d, note })
}

/// The whole FOON in the lab's JSON form, as FOON_API indents it (7
/// spaces). Object, state and motion ids are numbered afresh in order of
/// first use (foon does not keep the numbers a file was read with); each
/// `{…}` line is a state of its word (`contains`), each `[…]` line a state
/// of its word (`in`, `on`) with its `relative_object`, as each occurrence
/// wrote them; a starred motion keeps its star; the video links go under
/// `"source"`.
pub fn write_lab_json(f: &Foon, out: &mut String) {
    let mut ids: [FxHashMap<String, usize>; 3] = Default::default();
    let mut id = |kind: usize, word: &str| -> usize {
        let next = ids[kind].len();
        *ids[kind].entry(word.to_string()).or_insert(next)
    };
    let mut units = Vec::with_capacity(f.units().len());
    for u in f.unit_ids() {
        let mut notes = f.io_notes(u);
        let mut written = f.written_objects(u);
        let mut node = |_: ObjId, note: Option<&str>| {
            let obj = written.next().expect("one per object");
            let n = &f.names;
            let mut states: Vec<Value> = Vec::new();
            for &s in obj.states() {
                let w = n.resolve(s);
                states.push(json!({"state_id": id(1, w), "state_label": w}));
            }
            for r in obj.relations() {
                let w = r.word(n);
                match r {
                    Relation::Ingredients(..) => {
                        states.push(json!({"state_id": id(1, w), "state_label": w}));
                    }
                    Relation::Container(_, c) => {
                        states.push(json!({"state_id": id(1, w), "state_label": w,
                            "relative_object": n.resolve(c)}));
                    }
                }
            }
            let label = n.resolve(obj.label());
            json!({
                "object_id": id(0, label),
                "object_label": label,
                "object_states": states,
                "ingredients": obj.ingredients().iter().map(|&i| n.resolve(i)).collect::<Vec<_>>(),
                "object_in_motion": note.unwrap_or("0"),
                "has_portions": "False",
            })
        };
        let inputs: Vec<Value> = f
            .inputs(u)
            .iter()
            .map(|&o| node(o, notes.next().flatten()))
            .collect();
        let outputs: Vec<Value> = f
            .outputs(u)
            .iter()
            .map(|&o| node(o, notes.next().flatten()))
            .collect();
        let note = note_fields(f.unit(u).note.as_deref().unwrap_or(""));
        let mut times = note.times.iter();
        let start = times.next().unwrap_or(&"Assumed");
        let end = times.next().unwrap_or(&"Assumed");
        let motion = f.motion_written(u);
        let mut motion_node = json!({"motion_id": id(2, f.motion_name(u)), "motion_label": motion,
            "start_time": start, "end_time": end});
        // The form has room for one performer: the last pair, the one that
        // wins when read back.
        if let Some(&(who, _, rate)) = note.pairs.last() {
            motion_node["robot_type"] = json!(who);
            motion_node["weight_success"] = json!(rate);
        }
        units.push(json!({
            "input_nodes": inputs,
            "motion_node": motion_node,
            "output_nodes": outputs,
        }));
    }
    let mut doc = json!({ "functional_units": units });
    if !f.links().is_empty() {
        doc["source"] = f.links().iter().map(|(_, l)| l.to_string()).collect();
    }
    let mut buf = Vec::new();
    let fmt = serde_json::ser::PrettyFormatter::with_indent(b"       ");
    let mut ser = serde_json::Serializer::with_formatter(&mut buf, fmt);
    serde::Serialize::serialize(&doc, &mut ser).expect("serializable");
    out.push_str(&String::from_utf8(buf).expect("JSON is UTF-8"));
    out.push('\n');
}
