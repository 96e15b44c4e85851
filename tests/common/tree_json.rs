//! Reading a tree's JSON (the unit-list form `check --repair -o` writes)
//! on its own terms, for the repair tests.

use serde_json::Value;

/// An object's label, lower-cased.
pub fn label(o: &Value) -> String {
    o["label"].as_str().unwrap_or_default().to_lowercase()
}

/// The strings of an object's list `key` (states, ingredients), lower-cased.
pub fn strs(o: &Value, key: &str) -> Vec<String> {
    o[key].as_array().map_or_else(Vec::new, |a| {
        a.iter()
            .filter_map(|s| s.as_str().map(str::to_lowercase))
            .collect()
    })
}

/// A unit's objects of side `key` (`input_nodes`, `output_nodes`).
pub fn nodes<'a>(u: &'a Value, key: &str) -> Vec<&'a Value> {
    u[key].as_array().into_iter().flatten().collect()
}
