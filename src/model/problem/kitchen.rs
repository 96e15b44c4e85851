//! A list of objects (the kitchen, the goals) as words: each entry's label,
//! states, ingredients and container borrowed from the [`ObjectSpec`]s read,
//! in one table; and the kitchen's
//! entries matched to the FOON's objects without an allocation per entry.

use crate::model::graph::Foon;
use crate::model::level::Level;
use crate::model::object::{ObjId, ObjectDraft, ObjectSpec};
use crate::util::intern::normalize;
use std::ops::Range;

/// Objects whose words are borrowed, all in one list.
#[derive(Clone, Debug, Default)]
pub struct ObjectWords<'a> {
    words: Vec<&'a str>,
    entries: Vec<Entry>,
}

/// Where one entry's words are in [`ObjectWords::words`].
#[derive(Clone, Debug, Default)]
struct Entry {
    label: u32,
    states: Range<u32>,
    ingredients: Range<u32>,
    container: Option<u32>,
}

/// One object of the list, its words borrowed.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct EntryWords<'k, 'a> {
    /// The label as written.
    pub label: &'a str,
    /// The states as written.
    pub states: &'k [&'a str],
    /// The ingredients as written.
    pub ingredients: &'k [&'a str],
    /// The container as written.
    pub container: Option<&'a str>,
}

impl<'a> ObjectWords<'a> {
    /// The words of `specs`, borrowed from them.
    pub fn of_specs(specs: &'a [ObjectSpec]) -> ObjectWords<'a> {
        let mut k = ObjectWords::default();
        for s in specs {
            let label = k.word(&s.label);
            let states = k.words(s.states.iter().map(String::as_str));
            let ingredients = k.words(s.ingredients.iter().map(String::as_str));
            let container = s.container.as_deref().map(|c| k.word(c));
            k.entries.push(Entry {
                label,
                states,
                ingredients,
                container,
            });
        }
        k
    }

    /// Adds a word, giving where it is.
    fn word(&mut self, w: &'a str) -> u32 {
        self.words.push(w);
        self.words.len() as u32 - 1
    }

    /// Adds words, giving where they are.
    fn words(&mut self, ws: impl Iterator<Item = &'a str>) -> Range<u32> {
        let start = self.words.len() as u32;
        self.words.extend(ws);
        start..self.words.len() as u32
    }

    /// How many entries there are.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entries, in order.
    pub fn entries(&self) -> impl ExactSizeIterator<Item = EntryWords<'_, 'a>> {
        let range = |r: &Range<u32>| &self.words[r.start as usize..r.end as usize];
        self.entries.iter().map(move |e| EntryWords {
            label: self.words[e.label as usize],
            states: range(&e.states),
            ingredients: range(&e.ingredients),
            container: e.container.map(|c| self.words[c as usize]),
        })
    }
}

/// Finds kitchen entries in a FOON, reusing one draft for them all.
pub(crate) struct Matcher<'f> {
    foon: &'f Foon,
    draft: ObjectDraft,
    key: Vec<crate::util::intern::Sym>,
}

impl<'f> Matcher<'f> {
    pub(crate) fn new(foon: &'f Foon) -> Self {
        Matcher {
            foon,
            draft: ObjectDraft::default(),
            key: Vec::new(),
        }
    }

    /// The FOON object equal to the entry seen at the graph's level of
    /// detail, as [`Foon::find_spec`] finds it: what the level drops is left
    /// out before the words are looked up, so a state the FOON never uses
    /// does not hide an entry at level 1.
    pub(crate) fn find(&mut self, e: EntryWords<'_, '_>) -> Option<ObjId> {
        let names = &self.foon.names;
        let sym = |s: &str| names.get(&normalize(s));
        let level = self.foon.level();
        let d = &mut self.draft;
        d.reset(sym(e.label)?);
        if level >= Level::States {
            d.add_states(e.states.iter().map(|s| sym(s)))?;
        }
        if level == Level::Full {
            d.add_ingredients(e.ingredients.iter().map(|s| sym(s)))?;
            if let Some(c) = e.container {
                d.container = Some(sym(c)?);
            }
        }
        level.apply(d);
        d.key_into(self.foon.identity(), &mut self.key);
        self.foon.find_packed(&self.key)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::{read_foon, read_objects_str};
    use crate::model::graph::FoonBuilder;

    const FOON: &str = "O\tbowl\nS\tclean\nS\tdry\nO\tsalt\nS\tin\t[cup]\nM\tpour\nO\tbowl\nS\tcontains\t{salt,pepper}\n";

    const KITCHEN: &str = r#"[{"label":"Bowl","states":["dry","clean"]},
        {"label":"salt","container":"bowl"},
        {"label":"salt","container":"cup"},
        {"label":"salt","states":["unheard of"],"container":"cup"},
        {"label":"bowl","ingredients":["pepper","salt","salt"]},
        {"label":" bowl","states":["clean","clean","DRY"]},
        {"label":"nothing"}]"#;

    fn found(level: Level) -> Vec<Option<u32>> {
        let mut b = FoonBuilder::at_level(level);
        read_foon(FOON.as_bytes(), "f.txt", &mut b).unwrap();
        let foon = b.finish();
        let specs = read_objects_str(KITCHEN, "k.json").unwrap();
        let words = ObjectWords::of_specs(&specs);
        assert_eq!(words.len(), specs.len());
        let mut m = Matcher::new(&foon);
        let ids: Vec<Option<ObjId>> = words.entries().map(|e| m.find(e)).collect();
        // What `find_spec` says of the specs themselves.
        let direct: Vec<Option<ObjId>> = specs.iter().map(|s| foon.find_spec(s)).collect();
        assert_eq!(ids, direct, "{level:?}");
        ids.into_iter().map(|o| o.map(|o| o.0)).collect()
    }

    #[test]
    fn entries_match_whole_objects_at_the_foons_level() {
        // Objects: 0 bowl (clean, dry), 1 salt in [cup], 2 bowl {salt, pepper}.
        let full = found(Level::Full);
        assert_eq!(full, [Some(0), None, Some(1), None, Some(2), Some(0), None]);
        // Label and states: salt's container is dropped, and an unknown
        // state now hides it; the bowl with contents is the bare bowl.
        let states = found(Level::States);
        assert_eq!(states[1], states[2]);
        assert!(states[2].is_some() && states[3].is_none() && states[6].is_none());
        // Label only: one bowl, one salt, whatever the words beside.
        let label = found(Level::Label);
        assert_eq!(label[0], label[4]);
        assert_eq!(label[0], label[5]);
        assert_eq!(label[1], label[3]);
        assert!(label[1].is_some() && label[6].is_none());
    }
}
