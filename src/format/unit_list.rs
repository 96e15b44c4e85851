//! The list-of-units form of a task tree: what language models fine-tuned
//! on FOON write, and the lab's other tree generators too (Sakib & Sun,
//! "From cooking recipes to robot task trees"). A JSON list of units, each
//! `{"input_nodes": [OBJECT..], "motion_node": "MOTION", "output_nodes":
//! [OBJECT..]}`, an object as in `kitchen.json`; the units in the order a
//! robot runs them. The lab's transition lists beside them are read here
//! too; its cost list is read with the other motion lists
//! (`format::lists`).

use crate::error::Result;
use crate::format::objects::{entry_lines, json_error as located};
use crate::model::object::ObjectSpec;
use serde::{Deserialize, Serialize};

/// One unit as the list form writes it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListedUnit {
    /// What the motion takes.
    pub input_nodes: Vec<ObjectSpec>,
    /// The motion's name.
    pub motion_node: String,
    /// What the motion gives.
    pub output_nodes: Vec<ObjectSpec>,
}

/// Whether `text` is in the list form: a JSON list (a FOON's JSON forms are
/// JSON objects, FOON text starts with a letter, `/` or `#`).
pub fn looks_like_unit_list(text: &str) -> bool {
    text.strip_prefix('\u{feff}')
        .unwrap_or(text)
        .trim_start()
        .starts_with('[')
}

/// What a defect's message may be at most, in characters.
const MESSAGE_CHARS: usize = 300;

/// One unit as read, with the line it starts on and what was wrong with
/// its shape: keys the form does not have (dropped), values of the wrong
/// type (taken as empty), objects without a label (left out), missing
/// lists. Such units are still read: their defects are the checker's
/// faults of form, since a language model writes them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadUnit {
    /// The unit.
    pub unit: ListedUnit,
    /// The line it starts on.
    pub line: usize,
    /// What was wrong with its shape, for people.
    pub defects: Vec<String>,
}

/// A unit the value-by-value reading would find nothing wrong with.
fn well_formed(u: &ListedUnit) -> bool {
    let word = |s: &String| !s.trim().is_empty();
    u.input_nodes.iter().chain(&u.output_nodes).all(|o| {
        !crate::util::intern::normalize(&o.label).is_empty()
            && o.states.iter().all(word)
            && o.ingredients.iter().all(word)
            && o.container.as_ref().is_none_or(word)
    })
}

/// What a string list of an object is, read leniently.
fn strings(v: &serde_json::Value, what: &str, defects: &mut Vec<String>) -> Vec<String> {
    match v {
        serde_json::Value::Null => Vec::new(),
        serde_json::Value::Array(items) => items
            .iter()
            .filter_map(|x| match x.as_str() {
                Some(s) if !s.trim().is_empty() => Some(s.to_string()),
                _ => {
                    defects.push(format!("{what} holds {x}, not a word"));
                    None
                }
            })
            .collect(),
        other => {
            defects.push(format!("{what} is {other}, not a list of words"));
            Vec::new()
        }
    }
}

fn object(v: &serde_json::Value, defects: &mut Vec<String>) -> Option<ObjectSpec> {
    let Some(map) = v.as_object() else {
        defects.push(format!("an object is {v}, not {{\"label\", ...}}"));
        return None;
    };
    let label = match map.get("label").and_then(|l| l.as_str()) {
        Some(l) if !crate::util::intern::normalize(l).is_empty() => l.to_string(),
        _ => {
            defects.push("an object has no label".to_string());
            return None;
        }
    };
    let mut o = ObjectSpec {
        label,
        ..ObjectSpec::default()
    };
    for (key, value) in map {
        let what = format!("{}'s {key:?}", o.label);
        match key.as_str() {
            "label" => {}
            "states" => o.states = strings(value, &what, defects),
            "ingredients" => o.ingredients = strings(value, &what, defects),
            "container" => match value {
                serde_json::Value::Null => {}
                serde_json::Value::String(c) if !c.trim().is_empty() => {
                    o.container = Some(c.clone())
                }
                other => defects.push(format!("{what} is {other}, not a container's label")),
            },
            _ => defects.push(format!(
                "{} has a key {key:?} the form does not have (states, ingredients, container)",
                o.label
            )),
        }
    }
    Some(o)
}

/// The units of a tree in the list form, each with its line and the
/// defects of its shape; `name` is used in errors. Text that is not JSON, or
/// not a list of JSON objects, is refused with its place.
pub fn read_unit_list_str(text: &str, name: &str) -> Result<Vec<ReadUnit>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    // Most trees are well formed: read them as they are, and only the
    // others value by value (which finds every defect).
    // A key given twice is an error at its place: the reading value by
    // value below would keep the last one silently.
    let strict = match serde_json::from_str::<Vec<ListedUnit>>(text) {
        Err(e) if e.to_string().starts_with("duplicate field") => {
            return Err(located(e, name, "each key once in an object"));
        }
        Err(e) => {
            // The typed read stopped at its first error, before any key
            // given twice further on, and the lenient read below would keep
            // the last of two: look for one first (issue 27).
            if let Err(d) = serde_json::from_str::<crate::format::keys_once::KeysOnce>(text)
                && d.is_data()
            {
                return Err(located(d, name, "each key once in an object"));
            }
            Err(e)
        }
        other => other,
    };
    if let Ok(units) = strict
        && units.iter().all(well_formed)
    {
        let (lines, last) = entry_lines(text);
        return Ok(units
            .into_iter()
            .enumerate()
            .map(|(i, unit)| ReadUnit {
                unit,
                line: lines.get(i).copied().unwrap_or(last),
                defects: Vec::new(),
            })
            .collect());
    }
    let expected = r#"a list of units {"input_nodes": [objects], "motion_node": "motion", "output_nodes": [objects]}"#;
    let units: Vec<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_str(text).map_err(|e| located(e, name, expected))?;
    let mut out = Vec::with_capacity(units.len());
    let (lines, last) = entry_lines(text);
    for (i, u) in units.into_iter().enumerate() {
        let line = lines.get(i).copied().unwrap_or(last);
        let mut defects = Vec::new();
        let side = |key: &str, defects: &mut Vec<String>| -> Vec<ObjectSpec> {
            match u.get(key) {
                Some(serde_json::Value::Array(v)) => {
                    v.iter().filter_map(|o| object(o, defects)).collect()
                }
                Some(other) => {
                    defects.push(format!("{key:?} is {other}, not a list of objects"));
                    Vec::new()
                }
                None => {
                    defects.push(format!("no {key:?} list"));
                    Vec::new()
                }
            }
        };
        let input_nodes = side("input_nodes", &mut defects);
        let output_nodes = side("output_nodes", &mut defects);
        let motion_node = match u.get("motion_node") {
            Some(serde_json::Value::String(m)) => m.clone(),
            Some(other) => {
                defects.push(format!("\"motion_node\" is {other}, not a motion's name"));
                String::new()
            }
            None => String::new(),
        };
        for key in u.keys() {
            if !matches!(key.as_str(), "input_nodes" | "motion_node" | "output_nodes") {
                defects.push(format!("the unit has a key {key:?} the form does not have"));
            }
        }
        for d in &mut defects {
            *d = crate::error::excerpt_to(d, MESSAGE_CHARS).into_owned();
        }
        out.push(ReadUnit {
            unit: ListedUnit {
                input_nodes,
                motion_node,
                output_nodes,
            },
            line,
            defects,
        });
    }
    Ok(out)
}

/// The units in the list form, as the lab's files are laid out (four
/// spaces), ending with a newline.
pub fn write_unit_list(units: &[ListedUnit]) -> String {
    let mut buf = Vec::new();
    let fmt = serde_json::ser::PrettyFormatter::with_indent(b"    ");
    let mut ser = serde_json::Serializer::with_formatter(&mut buf, fmt);
    units
        .serialize(&mut ser)
        .expect("a list of units serialises");
    let mut s = String::from_utf8(buf).expect("serde_json writes UTF-8");
    s.push('\n');
    s
}

/// One of the lab's transition lists (`motion_transitions.json`,
/// `physical_state_transitions.json`, `location_transitions.json`): a JSON
/// list of sequences of words.
pub fn read_word_sequences_str(text: &str, name: &str) -> Result<Vec<Vec<String>>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    serde_json::from_str(text).map_err(|e| located(e, name, "a JSON list of lists of words"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = r#"[
  {"input_nodes": [{"label": "onion", "states": ["whole"], "ingredients": [], "container": null},
                   {"label": "knife", "states": [], "ingredients": [], "container": null}],
   "motion_node": "chop",
   "output_nodes": [{"label": "onion", "states": ["chopped"], "ingredients": [], "container": null}]},
  {"input_nodes": [{"label": "onion", "states": ["chopped"]}],
   "motion_node": "pour",
   "output_nodes": [{"label": "bowl", "ingredients": ["onion"]}]}
]"#;

    #[test]
    fn reads_units_with_their_lines_and_writes_them_back() {
        assert!(looks_like_unit_list(TWO));
        let units = read_unit_list_str(TWO, "t.json").unwrap();
        assert_eq!(units.len(), 2);
        assert_eq!((units[0].line, units[1].line), (2, 6));
        assert!(units.iter().all(|u| u.defects.is_empty()));
        assert_eq!(units[1].unit.output_nodes[0].ingredients, ["onion"]);
        let plain: Vec<ListedUnit> = units.into_iter().map(|u| u.unit).collect();
        let again = read_unit_list_str(&write_unit_list(&plain), "w.json").unwrap();
        assert_eq!(again.into_iter().map(|u| u.unit).collect::<Vec<_>>(), plain);
    }

    #[test]
    fn a_badly_shaped_unit_is_read_with_its_defects() {
        let t = "[{\"input_nodes\": [{\"label\": \"faucet\", \"water\": [\"water\"]}, {\"states\": []}],\n \"motion_node\": \"rinse\"}]";
        let u = &read_unit_list_str(t, "t.json").unwrap()[0];
        assert_eq!(u.unit.input_nodes.len(), 1);
        assert!(u.unit.output_nodes.is_empty());
        assert_eq!(u.defects.len(), 3, "{:?}", u.defects);
        assert!(u.defects[0].contains("\"water\""), "{:?}", u.defects);
    }

    #[test]
    fn text_that_is_no_list_of_units_is_refused_with_its_place() {
        let e = |t: &str| read_unit_list_str(t, "t.json").unwrap_err().to_string();
        assert!(e("[\n{\"motion_node\": 3,}]").starts_with("t.json:2:"));
        assert!(
            e("[1]").contains("expected a list of units"),
            "{}",
            e("[1]")
        );
    }

    #[test]
    fn word_sequences_read_and_refuse_other_shapes() {
        let v = read_word_sequences_str("[[\"pour\", \"mix\"], [\"stir\"]]", "m.json").unwrap();
        assert_eq!(v, [vec!["pour", "mix"], vec!["stir"]]);
        let e = read_word_sequences_str("[\n[1]]", "m.json").unwrap_err();
        assert!(e.to_string().starts_with("m.json:2:"), "{e}");
    }
}
