//! Conversions between Python values and the library's: serde values to
//! Python through the `json` module (so a dict is exactly the CLI's JSON),
//! Python values to the library's typed inputs, and paths or in-memory
//! lists to the library's `Input`s (read by the library's own readers,
//! whose messages name the argument and the line).

use foon::{Algorithm, Input};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use std::path::PathBuf;

/// A serde value as the Python value `json.loads` makes of it.
pub fn json_value<'py, T: serde::Serialize>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).expect("the library's values serialize");
    py.import("json")?.call_method1("loads", (text,))
}

/// A Python value (dicts, lists, strings, numbers) read as `T` by the
/// library's own deserializer; the error says what `what` should be.
pub fn from_json<T: serde::de::DeserializeOwned>(
    value: &Bound<'_, PyAny>,
    what: &str,
) -> Result<T, String> {
    let py = value.py();
    let text: String = py
        .import("json")
        .and_then(|j| j.call_method1("dumps", (value,)))
        .and_then(|t| t.extract())
        .map_err(|e| format!("{what}: cannot be written as JSON: {e}"))?;
    // Through a `Value`, so that the message has no place in a text the
    // caller never wrote.
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{what}: {e}"))?;
    serde_json::from_value(v).map_err(|e| format!("{what}: {e}"))
}

/// A path argument: `str` or `os.PathLike`.
pub fn path_of(value: &Bound<'_, PyAny>) -> PyResult<PathBuf> {
    value.extract::<PathBuf>().map_err(|_| {
        crate::errors::usage(format!(
            "expected a path (str or os.PathLike), got {}",
            value
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })
}

/// A file argument: a path (`"-"` for standard input).
pub fn file_input(value: &Bound<'_, PyAny>) -> PyResult<Input> {
    Ok(Input::from_arg(path_of(value)?))
}

/// One or several FOON paths (files or directories of subgraphs).
pub fn foon_inputs(value: &Bound<'_, PyAny>) -> PyResult<Vec<Input>> {
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        value.try_iter()?.map(|v| file_input(&v?)).collect()
    } else {
        Ok(vec![file_input(value)?])
    }
}

/// A list of objects (a kitchen or goal list): a path to a JSON file, or
/// the objects themselves (dicts or `foon.Object`s), which the library then
/// reads as the JSON text it would read from a file named `<name argument>`,
/// written one entry a line: line N of a message is the list's N-th entry.
pub fn objects_input(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Input> {
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let mut lines = Vec::new();
        for v in value.try_iter()? {
            let v = v?;
            let item = match v.cast::<crate::objects::Object>() {
                Ok(o) => serde_json::to_value(o.get().spec()).expect("serializable"),
                Err(_) => from_json::<serde_json::Value>(&v, &format!("{name}="))
                    .map_err(crate::errors::usage)?,
            };
            lines.push(serde_json::to_string(&item).expect("serializable"));
        }
        let text = format!("[{}]\n", lines.join(",\n"));
        return Ok(Input::text(format!("<{name} argument>"), text));
    }
    file_input(value)
}

/// A list of lines (utensils), or a path.
pub fn lines_input(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Input> {
    if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let lines: Vec<String> = value.extract()?;
        return Ok(Input::text(
            format!("<{name} argument>"),
            lines.join("\n") + "\n",
        ));
    }
    file_input(value)
}

/// A mapping `name -> number` (motion rates, costs) as `name<TAB>number`
/// lines, or a path.
pub fn table_input(value: &Bound<'_, PyAny>, name: &str) -> PyResult<Input> {
    if let Ok(d) = value.cast::<PyDict>() {
        let mut text = String::new();
        for (k, v) in d.iter() {
            let k: String = k.extract()?;
            let v: f64 = v.extract()?;
            text += &format!("{k}\t{v}\n");
        }
        return Ok(Input::text(format!("<{name} argument>"), text));
    }
    file_input(value)
}

/// An algorithm by its command-line name.
pub fn algorithm(name: &str) -> PyResult<Algorithm> {
    name.parse().map_err(crate::errors::usage)
}

/// A goal: a label, a dict like a `kitchen.json` entry, or a `foon.Object`.
pub fn goal(value: &Bound<'_, PyAny>) -> PyResult<foon::Goal> {
    if let Ok(s) = value.cast::<PyString>() {
        return Ok(foon::Goal::Label(s.extract::<String>()?));
    }
    Ok(foon::Goal::Object(crate::objects::spec_of(value)?))
}
