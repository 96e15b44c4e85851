//! The words for the recipe's ingredients a tree never uses (`check --tree
//! --recipe`): a block of text, a JSON list, and feedback lines.

use crate::approx::request::{Request, Wanted};
use serde::Serialize;

/// A requested ingredient, as JSON.
#[derive(Serialize)]
pub struct WantedJson {
    /// The ingredient.
    pub object: String,
    /// Its state as the recipe gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub state: Option<String>,
}

fn name(w: &Wanted) -> String {
    match &w.state {
        Some(s) => format!("{} ({s})", w.object),
        None => w.object.clone(),
    }
}

fn picked<'a>(r: &'a Request, unused: &'a [usize]) -> impl Iterator<Item = &'a Wanted> {
    unused.iter().filter_map(|&k| r.ingredients.get(k))
}

/// `recipe R: 1 requested ingredient the tree never uses` and one line each.
pub fn text(r: &Request, unused: &[usize]) -> String {
    let mut s = format!(
        "recipe {}: {} the tree never uses\n",
        r.id,
        crate::util::words::count(unused.len(), "requested ingredient"),
    );
    for w in picked(r, unused) {
        s.push_str(&format!("  - {}\n", name(w)));
    }
    s
}

/// The ingredients, as JSON.
pub fn json(r: &Request, unused: &[usize]) -> Vec<WantedJson> {
    picked(r, unused)
        .map(|w| WantedJson {
            object: w.object.clone(),
            state: w.state.clone(),
        })
        .collect()
}

/// One instruction per ingredient, for the model that wrote the tree.
pub fn instructions(r: &Request, unused: &[usize]) -> Vec<String> {
    picked(r, unused)
        .map(|w| {
            format!(
                "recipe: the recipe asks for {}, which no unit of the tree uses; add the units that prepare it and bring it into the dish",
                name(w)
            )
        })
        .collect()
}
