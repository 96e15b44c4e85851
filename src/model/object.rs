//! Object nodes: an object in a state.
//!
//! An object's identity is (label, set of states, set of ingredients,
//! container). Lists are kept in the order they were first written, for
//! display, while identity compares them as sets through [`ObjectKey`].

use crate::util::intern::{Interner, Sym};
use serde::{Deserialize, Serialize};

/// Dense id of an object node in a [`crate::Foon`].
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjId(pub u32);

impl ObjId {
    /// The id as an index into per-object tables.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An object as it is being read, before it gets an id.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ObjectDraft {
    /// The object's name; `None` only before one is given.
    pub label: Option<Sym>,
    /// States, each once, in the order written.
    pub states: Vec<Sym>,
    /// Ingredients, each once, in the order written.
    pub ingredients: Vec<Sym>,
    /// What the object is in, if anything.
    pub container: Option<Sym>,
}

impl ObjectDraft {
    /// A draft of an object with this label and nothing else.
    pub fn new(label: Sym) -> Self {
        ObjectDraft {
            label: Some(label),
            ..Default::default()
        }
    }

    /// Empties the draft for a new object, keeping its allocations.
    pub fn reset(&mut self, label: Sym) {
        self.label = Some(label);
        self.states.clear();
        self.ingredients.clear();
        self.container = None;
    }

    /// Adds a state, unless the draft already has it.
    pub fn add_state(&mut self, state: Sym) {
        if !self.states.contains(&state) {
            self.states.push(state);
        }
    }

    /// Adds an ingredient, unless the draft already has it.
    pub fn add_ingredient(&mut self, ingredient: Sym) {
        if !self.ingredients.contains(&ingredient) {
            self.ingredients.push(ingredient);
        }
    }

    /// The identity of this object: lists compared as sets.
    pub fn key(&self) -> ObjectKey {
        ObjectKey(pack(self, true))
    }

    /// The identity written into `buf` (cleared first), for looking an
    /// object up without allocating: an [`ObjectKey`] borrows as `[Sym]`.
    pub fn key_into(&self, buf: &mut Vec<Sym>) {
        pack_into(self, true, buf);
    }

    pub(crate) fn to_object(&self) -> Object {
        Object {
            packed: pack(self, false),
        }
    }
}

/// Packs an object as `[label, container, n_states, states.., ingredients..]`:
/// one allocation per object, which matters at a million units.
fn pack(d: &ObjectDraft, sorted: bool) -> Box<[Sym]> {
    let mut v = Vec::with_capacity(3 + d.states.len() + d.ingredients.len());
    pack_into(d, sorted, &mut v);
    v.into_boxed_slice()
}

fn pack_into(d: &ObjectDraft, sorted: bool, v: &mut Vec<Sym>) {
    v.clear();
    v.push(d.label.unwrap_or(Sym::NONE));
    v.push(d.container.unwrap_or(Sym::NONE));
    v.push(Sym(d.states.len() as u32));
    let s0 = v.len();
    v.extend_from_slice(&d.states);
    let i0 = v.len();
    v.extend_from_slice(&d.ingredients);
    if sorted {
        v[s0..i0].sort_unstable();
        v[i0..].sort_unstable();
    }
}

/// The identity of an object, hashable and comparable. It borrows as the
/// packed `[Sym]` it holds, which is what the object index stores.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ObjectKey(Box<[Sym]>);

// A derived `Hash` of a one-field struct hashes just the field, and a boxed
// slice hashes as the slice: so a key can be looked up by a plain slice.
impl std::borrow::Borrow<[Sym]> for ObjectKey {
    fn borrow(&self) -> &[Sym] {
        &self.0
    }
}

/// An object node of a FOON.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Object {
    packed: Box<[Sym]>,
}

impl Object {
    /// The object's name (`onion`).
    pub fn label(&self) -> Sym {
        self.packed[0]
    }

    /// What the object is in, if anything.
    pub fn container(&self) -> Option<Sym> {
        let c = self.packed[1];
        (c != Sym::NONE).then_some(c)
    }

    /// Its states, in the order first written.
    pub fn states(&self) -> &[Sym] {
        let n = self.packed[2].0 as usize;
        &self.packed[3..3 + n]
    }

    /// What it contains, in the order first written.
    pub fn ingredients(&self) -> &[Sym] {
        let n = self.packed[2].0 as usize;
        &self.packed[3 + n..]
    }

    /// A bare object (no state, ingredient or container) is a tool such as
    /// `knife`: when a unit lists it as an output it is handing it back, not
    /// making it, so it gets no candidate units.
    pub fn is_bare(&self) -> bool {
        self.packed.len() == 3 && self.packed[1] == Sym::NONE
    }

    /// Its identity: lists compared as sets.
    pub fn key(&self) -> ObjectKey {
        self.to_draft().key()
    }

    /// The object as a draft, lists in their written order.
    pub fn to_draft(&self) -> ObjectDraft {
        ObjectDraft {
            label: Some(self.label()),
            states: self.states().to_vec(),
            ingredients: self.ingredients().to_vec(),
            container: self.container(),
        }
    }

    /// The object in the JSON shape of `kitchen.json`.
    pub fn to_spec(&self, names: &Interner) -> ObjectSpec {
        let s = |v: &[Sym]| v.iter().map(|&x| names.resolve(x).to_string()).collect();
        ObjectSpec {
            label: names.resolve(self.label()).to_string(),
            states: s(self.states()),
            ingredients: s(self.ingredients()),
            container: self.container().map(|c| names.resolve(c).to_string()),
        }
    }

    /// A one-line human description: `onion (chopped; in bowl)`.
    pub fn describe(&self, names: &Interner) -> String {
        let mut parts = Vec::new();
        if !self.states().is_empty() {
            let s: Vec<&str> = self.states().iter().map(|&x| names.resolve(x)).collect();
            parts.push(s.join(", "));
        }
        if !self.ingredients().is_empty() {
            let s: Vec<&str> = self
                .ingredients()
                .iter()
                .map(|&x| names.resolve(x))
                .collect();
            parts.push(format!("contains {{{}}}", s.join(", ")));
        }
        if let Some(c) = self.container() {
            parts.push(format!("in [{}]", names.resolve(c)));
        }
        let label = names.resolve(self.label());
        if parts.is_empty() {
            label.to_string()
        } else {
            format!("{label} ({})", parts.join("; "))
        }
    }
}

/// An object as written in `kitchen.json` and goal files, and in JSON output.
/// `null` lists and a missing key both mean "none". Only a JSON object is
/// one: a list of values in field order (which serde would take) is refused.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct ObjectSpec {
    /// The object's name (compared lower-cased and trimmed).
    pub label: String,
    /// Its states; `null` or absent for none.
    #[serde(default, deserialize_with = "null_as_empty")]
    pub states: Vec<String>,
    /// What it contains; `null` or absent for none.
    #[serde(default, deserialize_with = "null_as_empty")]
    pub ingredients: Vec<String>,
    /// What it is in; `null` or absent for none.
    #[serde(default)]
    pub container: Option<String>,
}

impl<'de> Deserialize<'de> for ObjectSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Fields;
        impl<'de> serde::de::Visitor<'de> for Fields {
            type Value = ObjectSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(r#"an object {"label", "states", "ingredients", "container"}"#)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<ObjectSpec, A::Error> {
                ObjectSpec::deserialize(serde::de::value::MapAccessDeserializer::new(map))
            }
            // Refused here, at the `[` (serde_json then names the place
            // after it), without reading what the list holds.
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, _: A) -> Result<ObjectSpec, A::Error> {
                Err(serde::de::Error::invalid_type(
                    serde::de::Unexpected::Seq,
                    &self,
                ))
            }
        }
        d.deserialize_any(Fields)
    }
}

impl Serialize for ObjectSpec {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        ObjectSpec::serialize(self, s)
    }
}

fn null_as_empty<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<String>, D::Error> {
    Ok(Option::<Vec<String>>::deserialize(d)?.unwrap_or_default())
}

impl ObjectSpec {
    /// The identity of this object in terms of an existing symbol table, or
    /// `None` when one of its words never occurs there (so no object of that
    /// table can be equal to it). Nothing is added to the table.
    pub fn key_in(&self, names: &Interner) -> Option<ObjectKey> {
        Some(
            self.draft_with(|s| names.get(&crate::util::intern::normalize(s)))?
                .key(),
        )
    }

    /// The object as a draft in terms of an existing symbol table, or `None`
    /// when one of its words never occurs there.
    pub fn draft_in(&self, names: &Interner) -> Option<ObjectDraft> {
        self.draft_with(|s| names.get(&crate::util::intern::normalize(s)))
    }

    /// The object as a draft, interning its words.
    pub fn draft(&self, names: &mut Interner) -> ObjectDraft {
        self.draft_with(|s| Some(names.intern(&crate::util::intern::normalize(s))))
            .expect("interning never fails")
    }

    fn draft_with(&self, mut sym: impl FnMut(&str) -> Option<Sym>) -> Option<ObjectDraft> {
        let mut d = ObjectDraft::new(sym(&self.label)?);
        for s in &self.states {
            d.add_state(sym(s)?);
        }
        for s in &self.ingredients {
            d.add_ingredient(sym(s)?);
        }
        if let Some(c) = &self.container {
            d.container = Some(sym(c)?);
        }
        Some(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn draft(names: &mut Interner, label: &str, states: &[&str], ings: &[&str]) -> ObjectDraft {
        let mut d = ObjectDraft::new(names.intern(label));
        for s in states {
            d.add_state(names.intern(s));
        }
        for s in ings {
            d.add_ingredient(names.intern(s));
        }
        d
    }

    #[test]
    fn identity_ignores_list_order_but_display_keeps_it() {
        let mut n = Interner::default();
        let a = draft(&mut n, "bowl", &["full", "cold"], &["salt", "egg"]);
        let b = draft(&mut n, "bowl", &["cold", "full"], &["egg", "salt"]);
        assert_eq!(a.key(), b.key());
        let o = a.to_object();
        assert_eq!(o.describe(&n), "bowl (full, cold; contains {salt, egg})");
    }

    #[test]
    fn container_and_states_are_part_of_identity() {
        let mut n = Interner::default();
        let a = draft(&mut n, "onion", &["chopped"], &[]);
        let mut b = a.clone();
        b.container = Some(n.intern("bowl"));
        let c = draft(&mut n, "onion", &["whole"], &[]);
        assert_ne!(a.key(), b.key());
        assert_ne!(a.key(), c.key());
    }

    #[test]
    fn bare_objects_are_tools() {
        let mut n = Interner::default();
        assert!(draft(&mut n, "knife", &[], &[]).to_object().is_bare());
        assert!(
            !draft(&mut n, "knife", &["clean"], &[])
                .to_object()
                .is_bare()
        );
        let mut d = draft(&mut n, "salt", &[], &[]);
        d.container = Some(n.intern("cup"));
        assert!(!d.to_object().is_bare());
    }

    #[test]
    fn spec_lookup_does_not_grow_the_table() {
        let mut n = Interner::default();
        let spec = ObjectSpec {
            label: "Onion".into(),
            states: vec!["Whole".into()],
            ..Default::default()
        };
        assert_eq!(spec.key_in(&n), None);
        assert!(n.is_empty());
        let d = spec.draft(&mut n);
        assert_eq!(spec.key_in(&n), Some(d.key()));
    }
}
