//! Levels of detail (the FOON lab's hierarchy). Level 3 is the full object;
//! level 2 keeps label and states; level 1 keeps the label only. A level is a
//! transform applied to every object as the graph is built, so units that
//! become equal at a coarser level are merged by the ordinary dedupe, and
//! every command that builds a graph can offer it.

use crate::model::object::ObjectDraft;

/// A level of detail: how much of each object the graph keeps.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Level {
    /// Label only.
    Label = 1,
    /// Label and states: ingredients and container are dropped.
    States = 2,
    /// The full object: label, states, ingredients, container.
    #[default]
    Full = 3,
}

impl Level {
    /// The level's number: 1, 2 or 3.
    pub fn number(self) -> u8 {
        self as u8
    }

    /// The level numbered `n`, if `n` is 1, 2 or 3.
    pub fn from_number(n: u8) -> Option<Level> {
        match n {
            1 => Some(Level::Label),
            2 => Some(Level::States),
            3 => Some(Level::Full),
            _ => None,
        }
    }

    /// Drops what this level does not keep.
    pub fn apply(self, d: &mut ObjectDraft) {
        if self <= Level::States {
            d.clear_contents();
        }
        if self == Level::Label {
            d.states.clear();
        }
    }
}

impl std::str::FromStr for Level {
    type Err = String;

    fn from_str(s: &str) -> Result<Level, String> {
        s.trim()
            .parse::<u8>()
            .ok()
            .and_then(Level::from_number)
            .ok_or_else(|| {
                format!("`{s}` is not a level of detail: expected 1 (label), 2 (label and states) or 3 (full)")
            })
    }
}

impl std::fmt::Display for Level {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.number())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::util::intern::Interner;

    #[test]
    fn each_level_keeps_what_it_names() {
        let mut n = Interner::default();
        let mut d = ObjectDraft::new(n.intern("pan"));
        d.add_state(n.intern("hot"));
        d.add_ingredient(n.intern("oil"));
        d.container = Some(n.intern("stove"));
        let mut full = d.clone();
        Level::Full.apply(&mut full);
        assert_eq!(full, d);
        let mut two = d.clone();
        Level::States.apply(&mut two);
        assert_eq!(
            (two.states.len(), two.ingredients.len(), two.container),
            (1, 0, None)
        );
        let mut one = d.clone();
        Level::Label.apply(&mut one);
        assert_eq!(one, ObjectDraft::new(n.intern("pan")));
    }

    #[test]
    fn levels_parse_from_their_numbers_only() {
        assert_eq!("2".parse::<Level>(), Ok(Level::States));
        assert!("4".parse::<Level>().unwrap_err().contains("expected 1"));
        assert!("full".parse::<Level>().is_err());
    }
}
