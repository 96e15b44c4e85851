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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_example_lacking_labels_is_named() {
        let mut r = Reference {
            foon: "the embedded example".into(),
            example: true,
            labels: 3,
            unknown: vec!["beet".into(), "vinegar".into()],
        };
        assert_eq!(
            warning(&r, "the tree").unwrap(),
            "note: the tree judged against the embedded example (examples/kitchen/foon.txt, a few dishes), which has no object of 2 of the 3 labels named (beet, vinegar); give --data DIR or --foon FILE to judge against another FOON"
        );
        r.example = false;
        assert_eq!(warning(&r, "the tree"), None);
        r.example = true;
        r.unknown.clear();
        assert_eq!(warning(&r, "the tree"), None);
    }
}
