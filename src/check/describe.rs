//! An object written out for a message, from its spec as a tree gives it:
//! `onion (chopped; contains {salt}; in [bowl])`, the words as written.

use crate::error::QUOTE_CHARS;
use crate::model::object::ObjectSpec;

/// [`describe`] cut to [`QUOTE_CHARS`] characters and `…`, made without
/// writing the whole: a fault message quotes an object of 12,500
/// ingredients once per ingredient, so a whole description in each would
/// make the report quadratic in the object.
pub fn brief(o: &ObjectSpec) -> String {
    let mut c = Clip {
        s: String::new(),
        left: QUOTE_CHARS,
        cut: false,
    };
    c.push(&o.label);
    let mut open = false;
    let mut part = |c: &mut Clip, first: &str| {
        c.push(if open { "; " } else { " (" });
        open = true;
        c.push(first);
    };
    if !o.states.is_empty() {
        part(&mut c, "");
        c.list(&o.states);
    }
    if !o.ingredients.is_empty() && !c.cut {
        part(&mut c, "contains {");
        c.list(&o.ingredients);
        c.push("}");
    }
    if let Some(k) = &o.container
        && !c.cut
    {
        part(&mut c, "in [");
        c.push(k);
        c.push("]");
    }
    if open {
        c.push(")");
    }
    if c.cut {
        c.s.push('…');
    }
    c.s
}

/// A string that takes at most `left` more characters, then is `cut`.
struct Clip {
    s: String,
    left: usize,
    cut: bool,
}

impl Clip {
    /// The words, `, ` between them, until cut.
    fn list(&mut self, words: &[String]) {
        for (i, s) in words.iter().enumerate() {
            if self.cut {
                break;
            }
            if i > 0 {
                self.push(", ");
            }
            self.push(s);
        }
    }

    fn push(&mut self, t: &str) {
        if self.cut {
            return;
        }
        match t.char_indices().nth(self.left) {
            None => {
                self.left -= t.chars().count();
                self.s.push_str(t);
            }
            Some((end, _)) => {
                self.s.push_str(&t[..end]);
                self.left = 0;
                self.cut = true;
            }
        }
    }
}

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
        assert_eq!(brief(&o), describe(&o));
    }

    #[test]
    fn a_brief_description_quotes_at_most_80_characters() {
        let o = ObjectSpec {
            label: "bowl".into(),
            states: vec!["mixed".into()],
            ingredients: (0..12_500).map(|i| format!("k{i}")).collect(),
            container: Some("table".into()),
        };
        let b = brief(&o);
        assert_eq!(b.chars().count(), QUOTE_CHARS + 1, "{b}");
        assert!(describe(&o).starts_with(b.trim_end_matches('…')), "{b}");
        assert!(b.ends_with('…'));
    }
}
