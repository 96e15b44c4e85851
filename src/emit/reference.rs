//! The note that a tree or a recipe was judged against the embedded
//! example FOON, which does not know what it names.

use crate::check::reference::Reference;
use crate::emit::readable;

/// The warning for standard error, when `r` is the embedded example and it
/// lacks some of the labels named; `None` otherwise. `what` names what was
/// judged ("the tree", "the trees", "the recipe").
pub fn warning(r: &Reference, what: &str) -> Option<String> {
    if !r.example || r.unknown.is_empty() {
        return None;
    }
    Some(format!(
        "note: {what} judged against {} (examples/kitchen/foon.txt, a few dishes), which has no object of {} of the {} labels named ({}); give --data DIR or --foon FILE to judge against another FOON",
        r.foon,
        r.unknown.len(),
        r.labels,
        readable::bounded(&r.unknown, readable::LIST_MAX, ", ")
    ))
}
