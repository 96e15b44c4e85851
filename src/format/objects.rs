//! `kitchen.json` and goal files: a JSON list of objects, each
//! `{"label", "states", "ingredients", "container"}`.

use crate::error::{Error, ParseError, Result};
use crate::model::object::ObjectSpec;
use std::path::Path;

/// The most characters of a message from the JSON parser (which quotes
/// the strings it rejects in full).
const MESSAGE_CHARS: usize = 300;

/// Parses a JSON list of objects; `name` is used in errors.
pub fn read_objects_str(text: &str, name: &str) -> Result<Vec<ObjectSpec>> {
    // A byte-order mark is an editor's, not the list's.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let list: Vec<ObjectSpec> = serde_json::from_str(text).map_err(|e| {
        json_error(
            e,
            name,
            r#"a list of objects {"label", "states", "ingredients", "container"}"#,
        )
    })?;
    for (i, spec) in list.iter().enumerate() {
        if crate::util::intern::normalize(&spec.label).is_empty() {
            return Err(Error::parse(
                name,
                line_of_entry(text, i),
                format!("object {} has an empty label", i + 1),
            ));
        }
    }
    Ok(list)
}

/// A JSON reader's error as a located parse error: the place up front, and
/// for a value of the wrong shape what was `expected`.
pub(crate) fn json_error(e: serde_json::Error, name: &str, expected: &str) -> Error {
    let what = match e.classify() {
        serde_json::error::Category::Data => format!("{e:#}; expected {expected}"),
        _ => format!("{e:#}"),
    };
    // serde_json appends " at line L column C"; we give those up front.
    let what = match what.find(" at line ") {
        Some(i) => format!("{}{}", &what[..i], strip_position(&what[i..])),
        None => what,
    };
    Error::Parse(ParseError {
        path: name.to_string(),
        line: e.line().max(1),
        column: Some(e.column().max(1)),
        message: crate::error::excerpt_to(&what, MESSAGE_CHARS).into_owned(),
        in_unit: false,
    })
}

/// Reads a JSON list of objects from a file.
pub fn read_objects(path: &Path) -> Result<Vec<ObjectSpec>> {
    let text = super::read_small(path, "a list of objects", "a JSON list of objects")?;
    read_objects_str(&text, &path.display().to_string())
}

/// Drops serde_json's " at line L column C", keeping what follows it.
fn strip_position(s: &str) -> &str {
    let s = s.trim_start_matches(" at line ");
    let s = s.trim_start_matches(|c: char| c.is_ascii_digit());
    let s = s.trim_start_matches(" column ");
    s.trim_start_matches(|c: char| c.is_ascii_digit())
}

/// The line on which the `i`-th top-level entry of a JSON list starts (the
/// last line when there is no such entry), used only for messages.
pub(crate) fn line_of_entry(text: &str, i: usize) -> usize {
    let (lines, last) = entry_lines(text);
    lines.get(i).copied().unwrap_or(last)
}

/// The line on which each top-level `{` entry of a JSON list starts, found
/// by one scan that tracks nesting and strings, and the number of lines.
pub(crate) fn entry_lines(text: &str) -> (Vec<usize>, usize) {
    let (mut depth, mut in_str, mut esc, mut line) = (0i32, false, false, 1);
    let mut starts = Vec::new();
    for c in text.chars() {
        if c == '\n' {
            line += 1;
        }
        if in_str {
            match (esc, c) {
                (true, _) => esc = false,
                (false, '\\') => esc = true,
                (false, '"') => in_str = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_str = true,
            '{' | '[' => {
                if depth == 1 && c == '{' {
                    starts.push(line);
                }
                depth += 1;
            }
            '}' | ']' => depth -= 1,
            _ => {}
        }
    }
    (starts, line)
}
