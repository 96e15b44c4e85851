//! An object written out for a message, from its spec as a tree gives it:
//! `onion (chopped; contains {salt}; in [bowl])`, the words as written.

use crate::model::object::ObjectSpec;

/// A one-line description of an object as written in a tree.
pub fn describe(o: &ObjectSpec) -> String {
    let mut parts = Vec::new();
    if !o.states.is_empty() {
        parts.push(o.states.join(", "));
    }
    if !o.ingredients.is_empty() {
        parts.push(format!("contains {{{}}}", o.ingredients.join(", ")));
    }
    if let Some(c) = &o.container {
        parts.push(format!("in [{c}]"));
    }
    if parts.is_empty() {
        o.label.clone()
    } else {
        format!("{} ({})", o.label, parts.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_like_the_foon_descriptions() {
        let o = ObjectSpec {
            label: "bowl".into(),
            ingredients: vec!["beet".into(), "oil".into()],
            ..Default::default()
        };
        assert_eq!(describe(&o), "bowl (contains {beet, oil})");
        let knife = ObjectSpec {
            label: "knife".into(),
            ..Default::default()
        };
        assert_eq!(describe(&knife), "knife");
    }
}
