//! What an answer holds while it is made, estimated from the tree before
//! the picture or the JSON is built, so that the memory budget covers the
//! answer too and a huge tree is refused instead of drawn.
//!
//! The memory grows with the items drawn or listed (the units and their
//! objects) and with the length of the objects' descriptions. The factors
//! below are upper bounds of what the server's peak grew by on chains of
//! 30,000 and 60,000 units (descriptions of 11 and 71 characters), with half
//! again as margin (docs/limits.md gives the figures).

use foon::Problem;
use foon::TaskTree;

/// How the answer is written.
#[derive(Copy, Clone, Debug)]
pub enum Shape {
    /// `foon search --format json`.
    Json,
    /// `foon search --format svg`: the layout and its text.
    Svg,
}

impl Shape {
    /// (bytes per item, bytes per character of a description).
    fn factors(self) -> (u64, u64) {
        match self {
            Shape::Json => (700, 7),
            Shape::Svg => (1900, 6),
        }
    }
}

/// About what `shape` of `tree` holds at its peak, in bytes.
pub fn tree_bytes(p: &Problem, tree: &TaskTree, shape: Shape) -> u64 {
    let f = &p.foon;
    let (per_item, per_char) = shape.factors();
    let mut items = 0u64;
    let mut chars = 0u64;
    for &u in &tree.units {
        items += 1;
        for &o in f.inputs(u).iter().chain(f.outputs(u)) {
            items += 1;
            chars += f.describe(o).len() as u64;
        }
    }
    items.saturating_mul(per_item) + chars.saturating_mul(per_char)
}
