//! The JSON form of a FOON (`docs/json-schema.md`), read into a
//! [`FoonBuilder`] exactly as the text reader would read the same units.
//!
//! Every string must be one the text format can carry too (no tab or line
//! break; no comma in an ingredient), so that any FOON read here can be
//! written as text without loss. Errors name the line of the offending unit.

use crate::error::{Error, Result};
use crate::format::foon_json::{FORMAT, FoonJson, ObjectJson, UnitJson, VERSION};
/// The most objects one unit of a JSON FOON may have: far beyond any real
/// unit; a JSON unit is held whole while it is read.
pub const MAX_UNIT_OBJECTS: usize = 1 << 16;
use crate::format::{FileSummary, OnBadUnit};
use crate::model::graph::{FoonBuilder, Origin, Slot};
use crate::model::object::ObjectDraft;
use crate::util::intern::normalize;
use serde_json::value::RawValue;

/// What a JSON FOON document is, for messages.
const DOCUMENT: &str = r#"{"format": "foon", "version": 1, "units": [...]}"#;

/// serde's names of the JSON FOON's parts (`struct UnitJson`) in the words
/// of the schema.
fn name_the_shapes(message: &str) -> String {
    message
        .replace(
            "struct FoonJson with 3 elements",
            &format!("a JSON FOON object {DOCUMENT}"),
        )
        .replace("struct FoonJson", &format!("a JSON FOON object {DOCUMENT}"))
        .replace(
            "struct UnitJson",
            r#"a unit {"motion", "inputs", "outputs"}"#,
        )
        .replace(
            "struct ObjectJson",
            r#"an object {"label", "states", "ingredients", "container"}"#,
        )
        .replace("struct SourceJson", r#"a source {"file", "line"}"#)
}

/// True when `text` looks like JSON rather than FOON text.
pub fn looks_like_json(text: &str) -> bool {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    matches!(text.trim_start().as_bytes().first(), Some(b'{' | b'['))
}

/// Reads a JSON FOON held in `text` into `builder`, as the text reader
/// would: a defective unit fails the read or, under [`OnBadUnit::Skip`], is
/// left out and noted in the summary (a document that is not a JSON FOON
/// always fails).
pub fn read_foon_json(
    text: &str,
    name: &str,
    builder: &mut FoonBuilder,
    on_bad: OnBadUnit,
) -> Result<FileSummary> {
    // A byte-order mark is an editor's, not the FOON's.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let json_err = |e: serde_json::Error, base: usize| {
        Error::Parse(crate::error::ParseError {
            path: name.to_string(),
            line: base + e.line() - 1,
            // A unit's text starts mid-line: on its first line the column
            // serde_json counts is not the file's.
            column: (base == 1 || e.line() > 1).then_some(e.column()),
            message: crate::error::excerpt_to(
                &name_the_shapes(&format!("{e}; expected a JSON FOON (docs/json-schema.md)"))
                    .replace(&format!(" at line {} column {}", e.line(), e.column()), ""),
                300,
            )
            .into_owned(),
            in_unit: false,
        })
    };
    // The lab's form (FOON_API's) is told apart here, so every reader of
    // JSON FOONs takes it.
    if crate::format::lab_json::looks_like_lab_json(text) {
        return crate::format::lab_json::read_lab_json(text, name, builder);
    }
    if text.trim_start().starts_with('[') {
        return Err(Error::Parse(crate::error::ParseError {
            path: name.to_string(),
            line: 1,
            column: Some(1),
            message: format!(
                "a JSON FOON is an object {DOCUMENT}, not a list (a kitchen or goal file is a list of objects)"
            ),
            in_unit: false,
        }));
    }
    let doc: FoonJson<&RawValue> = serde_json::from_str(text).map_err(|e| json_err(e, 1))?;
    if doc.format != FORMAT || doc.version != VERSION {
        return Err(Error::parse(
            name,
            1,
            format!(
                "expected \"format\": \"{FORMAT}\", \"version\": {VERSION}, found \"{}\", {}",
                doc.format, doc.version
            ),
        ));
    }
    let source = builder.add_source(name);
    let mut provenance = rustc_hash::FxHashMap::default();
    let (mut line, mut seen) = (1usize, 0usize);
    let mut summary = FileSummary::default();
    for raw in &doc.units {
        let offset = raw.get().as_ptr() as usize - text.as_ptr() as usize;
        line += text.as_bytes()[seen..offset]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        seen = offset;
        let added = unit_text(raw.get(), name, line)
            .and_then(|t| serde_json::from_str::<UnitJson>(t).map_err(|e| json_err(e, line)))
            .and_then(|u| add_unit(u, name, line, source, &mut provenance, builder));
        match added {
            Ok(()) => summary.units += 1,
            Err(Error::Parse(e)) if on_bad == OnBadUnit::Skip => summary.skipped.push(e),
            Err(Error::Parse(mut e)) => {
                e.in_unit = true;
                return Err(Error::Parse(e));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(summary)
}

/// The most JSON text one unit may take: room for far more objects than
/// [`MAX_UNIT_OBJECTS`] at their usual size, and a bound on the memory the
/// unit takes once parsed (several times its text).
pub const MAX_UNIT_JSON_BYTES: usize = 16 << 20;

/// A unit's JSON text, refused past [`MAX_UNIT_JSON_BYTES`] before parsing.
fn unit_text<'t>(text: &'t str, name: &str, line: usize) -> Result<&'t str> {
    if text.len() > MAX_UNIT_JSON_BYTES {
        return Err(Error::parse(
            name,
            line,
            format!(
                "the unit is more than {} MiB of JSON: is this a JSON FOON?",
                MAX_UNIT_JSON_BYTES >> 20
            ),
        ));
    }
    Ok(text)
}

fn add_unit(
    u: UnitJson,
    name: &str,
    line: usize,
    source: u32,
    provenance: &mut rustc_hash::FxHashMap<String, u32>,
    b: &mut FoonBuilder,
) -> Result<()> {
    let err = |msg: String| Error::parse(name, line, msg);
    if u.inputs.len() + u.outputs.len() > MAX_UNIT_OBJECTS {
        return Err(err(format!(
            "the unit has more than {MAX_UNIT_OBJECTS} objects: is this a JSON FOON?"
        )));
    }
    let word = |what: &str, s: &str| -> Result<String> {
        let n = normalize(s);
        if n.is_empty() {
            return Err(err(format!("empty {what}")));
        }
        carries(what, &n).map_err(err)?;
        Ok(n.into_owned())
    };
    let motion = word("motion", &u.motion)?;
    if let Some(n) = &u.note {
        carries_note(n).map_err(err)?;
    }
    let origin = match &u.source {
        Some(s) => {
            carries("source file", &s.file).map_err(err)?;
            let id = match provenance.get(&s.file) {
                Some(&id) => id,
                None => {
                    let id = b.add_source(&s.file);
                    provenance.insert(s.file.clone(), id);
                    id
                }
            };
            Origin {
                source: id,
                line: s.line,
            }
        }
        None => Origin {
            source,
            line: line as u32,
        },
    };
    let mut slots = |list: Vec<ObjectJson>| -> Result<Vec<Slot>> {
        let mut out = Vec::with_capacity(list.len());
        for o in list {
            let mut d = ObjectDraft::new(b.names.intern(&word("label", &o.label)?));
            for s in &o.states {
                d.add_state(b.names.intern(&word("state", s)?));
            }
            let ingredient = |names: &mut crate::util::intern::Interner,
                              s: &str|
             -> Result<crate::util::intern::Sym> {
                let s = word("ingredient", s)?;
                if s.contains(',') {
                    return Err(err(format!(
                        "ingredient `{s}` holds a comma, which FOON text cannot carry"
                    )));
                }
                Ok(names.intern(&s))
            };
            let mut plain = Vec::with_capacity(o.ingredients.len());
            for s in &o.ingredients {
                plain.push(ingredient(&mut b.names, s)?);
            }
            let container = match &o.container {
                Some(c) => Some(b.names.intern(&word("container", c)?)),
                None => None,
            };
            // The lines as written, when given, say what the object holds;
            // the plain fields must say the same.
            match &o.ingredient_lists {
                Some(lists) => {
                    for l in lists {
                        let items = l
                            .ingredients
                            .iter()
                            .map(|s| ingredient(&mut b.names, s))
                            .collect::<Result<Vec<_>>>()?;
                        let w = word("relation", &l.relation)?;
                        let w = (w != "contains").then(|| b.names.intern(&w));
                        d.add_list(w, &items);
                    }
                    let mut given = plain.clone();
                    given.sort_unstable();
                    given.dedup();
                    let mut lines = d.ingredients.clone();
                    lines.sort_unstable();
                    if given != lines {
                        return Err(err(format!(
                            "object `{}`: \"ingredients\" are not those of its \"ingredient_lists\"",
                            o.label
                        )));
                    }
                }
                None => {
                    for i in plain {
                        d.add_ingredient(i);
                    }
                }
            }
            match &o.containers {
                Some(places) => {
                    for p in places {
                        let w = word("relation", &p.relation)?;
                        let w = (w != "in").then(|| b.names.intern(&w));
                        let c = b.names.intern(&word("container", &p.container)?);
                        d.add_place(w, c);
                    }
                    if d.container != container {
                        return Err(err(format!(
                            "object `{}`: \"container\" is not the last of its \"containers\"",
                            o.label
                        )));
                    }
                }
                None => d.container = container,
            }
            let note = match &o.note {
                Some(n) => {
                    carries_note(n).map_err(err)?;
                    Some(b.names.intern(n))
                }
                None => None,
            };
            out.push(Slot { object: d, note });
        }
        Ok(out)
    };
    let inputs = slots(u.inputs)?;
    let outputs = slots(u.outputs)?;
    let motion = b.names.intern(&motion);
    b.add_unit(
        motion,
        u.note.map(String::into_boxed_str),
        origin,
        &inputs,
        &outputs,
    );
    Ok(())
}

/// A note is the rest of its line, so it may hold tabs, but no line break.
fn carries_note(s: &str) -> Result<(), String> {
    if s.contains(['\n', '\r']) {
        return Err(format!(
            "note `{}` holds a line break, which FOON text cannot carry",
            s.escape_debug()
        ));
    }
    Ok(())
}

/// Refuses what one field of a FOON text line cannot hold.
fn carries(what: &str, s: &str) -> Result<(), String> {
    if s.contains(['\t', '\n', '\r']) {
        return Err(format!(
            "{what} `{}` holds a tab or line break, which FOON text cannot carry",
            s.escape_debug()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_unit_of_too_much_text_is_refused_before_parsing() {
        let long = " ".repeat(MAX_UNIT_JSON_BYTES + 1);
        assert_eq!(
            unit_text(&long, "f.json", 7).unwrap_err().to_string(),
            "f.json:7: the unit is more than 16 MiB of JSON: is this a JSON FOON?"
        );
        assert!(unit_text("{}", "f.json", 7).is_ok());
    }
}
