//! Object nodes: an object in a state.
//!
//! An object's identity is (label, set of states, set of ingredients,
//! container) under the course's rule ([`Identity::Course`], the default);
//! the lab's finer rule ([`Identity::Fine`]) adds the relation word of each
//! `{…}` and `[…]` line (`covering {sandwich}` is not `contains
//! {sandwich}`) and every `[…]` line, not only the last. Lists are kept in
//! the order they were first written, for display, while identity compares
//! them as sets through [`ObjectKey`]. Whatever the identity, an object
//! keeps how its `{…}` and `[…]` lines were written, so writers give them
//! back.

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

/// Which objects are one object.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq, Hash)]
pub enum Identity {
    /// The course's rule: label, set of states, set of ingredients and the
    /// container (the last `[…]` line); the words before `{…}` and `[…]`
    /// play no part. The paper's figures are made under it.
    #[default]
    Course,
    /// The lab's rule (FOON_API's): also the relation word of every `{…}`
    /// line and the set of every `[…]` line with its word (`on [plate]` is
    /// not `in [plate]`).
    Fine,
}

impl Identity {
    /// The name on the command line and in the docs.
    pub fn name(self) -> &'static str {
        match self {
            Identity::Course => "course",
            Identity::Fine => "fine",
        }
    }
}

impl std::str::FromStr for Identity {
    type Err = String;

    fn from_str(s: &str) -> Result<Identity, String> {
        match s.trim() {
            "course" => Ok(Identity::Course),
            "fine" => Ok(Identity::Fine),
            _ => Err(format!(
                "`{s}` is not an identity: expected course (label, states, ingredients, last container) or fine (also the relation words and every [...] line)"
            )),
        }
    }
}

impl std::fmt::Display for Identity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Marks, in a packed object or key, where the written relations begin:
/// no symbol of a real table reaches it.
const RELATIONS: Sym = Sym(u32::MAX - 1);

/// Past this many entries, a draft's list is told its repeats by a set
/// ([`Repeats`]) rather than by a scan: scanning made an object of 200,000
/// state lines take seconds to read, each line scanning all those before it.
const SCAN_MAX: usize = 32;

/// The long lists of a draft being read, as sets, so that adding to them
/// stays constant time ([`ObjectDraft::add_state_tracked`] and its kin);
/// empty while the lists are short. Belongs to one draft at a time: cleared
/// for the next.
#[derive(Default)]
pub(crate) struct Repeats {
    states: rustc_hash::FxHashSet<Sym>,
    ingredients: rustc_hash::FxHashSet<Sym>,
    places: rustc_hash::FxHashSet<(Option<Sym>, Sym)>,
}

impl Repeats {
    /// Forgets the draft it described.
    pub fn clear(&mut self) {
        if !self.states.is_empty() {
            self.states.clear();
        }
        if !self.ingredients.is_empty() {
            self.ingredients.clear();
        }
        if !self.places.is_empty() {
            self.places.clear();
        }
    }
}

/// Pushes `x` unless `list` has it: by a scan while the list is short, else
/// through `seen`, filled from the list the first time it is needed.
fn push_once<T: Copy + Eq + std::hash::Hash>(
    list: &mut Vec<T>,
    seen: &mut rustc_hash::FxHashSet<T>,
    x: T,
) {
    if list.len() < SCAN_MAX {
        if !list.contains(&x) {
            list.push(x);
        }
        return;
    }
    if seen.is_empty() {
        seen.extend(list.iter().copied());
    }
    if seen.insert(x) {
        list.push(x);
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
    /// What the object is in, if anything (the last `[…]` line).
    pub container: Option<Sym>,
    /// Each `{…}` line as written: its relation word (`None` for
    /// `contains`) and how many entries of [`ObjectDraft::list_items`] it
    /// wrote. Empty when the ingredients came from elsewhere (a JSON object),
    /// which is written as one `contains` line.
    pub lists: Vec<(Option<Sym>, u32)>,
    /// The ingredients of the `{…}` lines, line after line, as written.
    pub list_items: Vec<Sym>,
    /// Every `[…]` line: its relation word (`None` for `in`) and container,
    /// each pair once, in the order written. Empty when the container came
    /// from elsewhere, which is written as an `in` line.
    pub places: Vec<(Option<Sym>, Sym)>,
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
        self.clear_contents();
    }

    /// Adds a `{…}` line: its word (`None` for `contains`) and ingredients.
    pub fn add_list(&mut self, word: Option<Sym>, items: &[Sym]) {
        self.lists.push((word, items.len() as u32));
        self.list_items.extend_from_slice(items);
        for &i in items {
            self.add_ingredient(i);
        }
    }

    /// Adds a `[…]` line: its word (`None` for `in`) and container, which
    /// becomes the container (a later line replaces an earlier one).
    pub fn add_place(&mut self, word: Option<Sym>, container: Sym) {
        if !self.places.contains(&(word, container)) {
            self.places.push((word, container));
        }
        self.container = Some(container);
    }

    /// Drops the ingredients and the container with the lines that wrote
    /// them (what levels 1 and 2 leave out).
    pub fn clear_contents(&mut self) {
        self.ingredients.clear();
        self.container = None;
        self.lists.clear();
        self.list_items.clear();
        self.places.clear();
    }

    /// Whether the finer identity sees nothing the course's does not: the
    /// `{…}` lines all say `contains` (or there are none) and there is at
    /// most one `[…]` line, saying `in`.
    pub fn is_plain(&self) -> bool {
        let lists = self.lists.is_empty()
            || (!self.ingredients.is_empty() && self.lists.iter().all(|l| l.0.is_none()));
        lists && self.places.len() <= 1 && self.places.iter().all(|p| p.0.is_none())
    }

    /// Whether the lines are written as the writers write an object that has
    /// no record of them: one `contains` line with every ingredient once, one
    /// `in` line. Only other objects carry their lines.
    fn is_written_plainly(&self) -> bool {
        let lists = self.lists.is_empty()
            || (self.lists.len() == 1
                && self.lists[0].0.is_none()
                && !self.ingredients.is_empty()
                && self.list_items == self.ingredients);
        lists && self.places.len() <= 1 && self.places.iter().all(|p| p.0.is_none())
    }

    /// [`ObjectDraft::add_state`], fast on long lists: `r` holds this
    /// draft's lists as sets (and nothing of another draft's).
    pub(crate) fn add_state_tracked(&mut self, state: Sym, r: &mut Repeats) {
        push_once(&mut self.states, &mut r.states, state);
    }

    /// [`ObjectDraft::add_place`], fast on long lists (see
    /// [`ObjectDraft::add_state_tracked`]).
    pub(crate) fn add_place_tracked(&mut self, word: Option<Sym>, container: Sym, r: &mut Repeats) {
        push_once(&mut self.places, &mut r.places, (word, container));
        self.container = Some(container);
    }

    /// [`ObjectDraft::add_list`], fast on long lists (see
    /// [`ObjectDraft::add_state_tracked`]).
    pub(crate) fn add_list_tracked(&mut self, word: Option<Sym>, items: &[Sym], r: &mut Repeats) {
        self.lists.push((word, items.len() as u32));
        self.list_items.extend_from_slice(items);
        for &i in items {
            push_once(&mut self.ingredients, &mut r.ingredients, i);
        }
    }

    /// Adds a state, unless the draft already has it.
    pub fn add_state(&mut self, state: Sym) {
        if !self.states.contains(&state) {
            self.states.push(state);
        }
    }

    /// Adds each of `states` once, `None` at the first `None`. Like
    /// [`Self::add_ingredients`], a set tells repeats on long lists
    /// ([`Self::add_state`] per state was quadratic in an object's states).
    pub fn add_states(&mut self, states: impl Iterator<Item = Option<Sym>>) -> Option<()> {
        let mut seen = rustc_hash::FxHashSet::default();
        for s in states {
            push_once(&mut self.states, &mut seen, s?);
        }
        Some(())
    }

    /// Adds each of `ingredients` once, `None` at the first `None`. Repeats
    /// are told by a scan up to 32 and by a set past that ([`Self::add_ingredient`]
    /// scans, which for thousands of ingredients was quadratic).
    pub fn add_ingredients(
        &mut self,
        ingredients: impl ExactSizeIterator<Item = Option<Sym>>,
    ) -> Option<()> {
        if ingredients.len() + self.ingredients.len() <= 32 {
            for i in ingredients {
                self.add_ingredient(i?);
            }
            return Some(());
        }
        let mut seen: rustc_hash::FxHashSet<Sym> = self.ingredients.iter().copied().collect();
        for i in ingredients {
            let i = i?;
            if seen.insert(i) {
                self.ingredients.push(i);
            }
        }
        Some(())
    }

    /// Adds an ingredient, unless the draft already has it.
    pub fn add_ingredient(&mut self, ingredient: Sym) {
        if !self.ingredients.contains(&ingredient) {
            self.ingredients.push(ingredient);
        }
    }

    /// The identity of this object under the course's rule: lists compared
    /// as sets.
    pub fn key(&self) -> ObjectKey {
        self.key_with(Identity::Course)
    }

    /// The identity of this object under `identity`.
    pub fn key_with(&self, identity: Identity) -> ObjectKey {
        let mut v = Vec::new();
        self.key_into(identity, &mut v);
        ObjectKey(v.into_boxed_slice())
    }

    /// The identity under `identity` written into `buf` (cleared first), for
    /// looking an object up without allocating: an [`ObjectKey`] borrows as
    /// `[Sym]`. A plain object ([`ObjectDraft::is_plain`]) has the same key
    /// under both rules.
    pub fn key_into(&self, identity: Identity, buf: &mut Vec<Sym>) {
        pack_into(self, true, buf);
        if identity == Identity::Fine && !self.is_plain() {
            self.push_fine(buf);
        }
    }

    /// What the finer identity adds: the set of the `{…}` lines' words and
    /// the set of the `[…]` lines (word, container).
    fn push_fine(&self, v: &mut Vec<Sym>) {
        let word = |w: Option<Sym>| w.unwrap_or(Sym::NONE);
        let mut words: Vec<Sym> = self.lists.iter().map(|l| word(l.0)).collect();
        if words.is_empty() && !self.ingredients.is_empty() {
            words.push(Sym::NONE);
        }
        words.sort_unstable();
        words.dedup();
        v.push(RELATIONS);
        v.push(Sym(words.len() as u32));
        v.extend(words);
        let mut places: Vec<(Sym, Sym)> = self.places.iter().map(|p| (word(p.0), p.1)).collect();
        if places.is_empty()
            && let Some(c) = self.container
        {
            places.push((Sym::NONE, c));
        }
        places.sort_unstable();
        for (w, c) in places {
            v.push(w);
            v.push(c);
        }
    }

    pub(crate) fn to_object(&self) -> Object {
        self.to_object_with(&mut Vec::new())
    }

    /// [`ObjectDraft::to_object`], packing in `v` (whose allocation is
    /// kept for the next).
    pub(crate) fn to_object_with(&self, v: &mut Vec<Sym>) -> Object {
        let plainly = self.is_written_plainly();
        let written = if plainly {
            0
        } else {
            2 + 2 * self.lists.len() + self.list_items.len() + 2 * self.places.len()
        };
        v.reserve(3 + self.states.len() + self.ingredients.len() + written);
        pack_into(self, false, v);
        if !plainly {
            // [RELATIONS, n_lists, (word, n, items..)*, (word, container)*]
            let word = |w: Option<Sym>| w.unwrap_or(Sym::NONE);
            v.push(RELATIONS);
            v.push(Sym(self.lists.len() as u32));
            let mut at = 0;
            for &(w, n) in &self.lists {
                v.push(word(w));
                v.push(Sym(n));
                v.extend_from_slice(&self.list_items[at..at + n as usize]);
                at += n as usize;
            }
            for &(w, c) in &self.places {
                v.push(word(w));
                v.push(c);
            }
        }
        Object {
            packed: Packed::new(v),
        }
    }
}

/// Packs an object as `[label, container, n_states, states.., ingredients..]`:
/// one allocation per object, which matters at a million units.
fn pack_into(d: &ObjectDraft, sorted: bool, v: &mut Vec<Sym>) {
    v.clear();
    v.reserve(3 + d.states.len() + d.ingredients.len());
    v.push(d.label.unwrap_or(Sym::NONE));
    v.push(d.container.unwrap_or(Sym::NONE));
    v.push(Sym(d.states.len() as u32));
    let s0 = v.len();
    // A few symbols each: pushed one by one, they cost less than a call to
    // copy them.
    for &s in &d.states {
        v.push(s);
    }
    let i0 = v.len();
    for &s in &d.ingredients {
        v.push(s);
    }
    if sorted {
        v[s0..i0].sort_unstable();
        v[i0..].sort_unstable();
    }
}

/// One `{…}` or `[…]` line of an object as written.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Relation<'a> {
    /// `S<TAB>word<TAB>{a,b}`: the word (`None` for `contains`) and the
    /// ingredients named.
    Ingredients(Option<Sym>, &'a [Sym]),
    /// `S<TAB>word<TAB>[c]`: the word (`None` for `in`) and the container.
    Container(Option<Sym>, Sym),
}

impl Relation<'_> {
    /// The word, the default one when none was written.
    pub fn word<'n>(&self, names: &'n Interner) -> &'n str {
        match *self {
            Relation::Ingredients(w, _) => w.map_or("contains", |w| names.resolve(w)),
            Relation::Container(w, _) => w.map_or("in", |w| names.resolve(w)),
        }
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
    packed: Packed,
}

/// The symbols of a packed object: most objects (a label, a state or two,
/// a container) fit in the object itself, which spares an allocation per
/// object when a FOON is read (and one free when it is dropped).
#[derive(Clone, Debug)]
enum Packed {
    Inline(u8, [Sym; INLINE]),
    Heap(Box<[Sym]>),
}

const INLINE: usize = 7;

impl Packed {
    fn new(syms: &[Sym]) -> Packed {
        if syms.len() <= INLINE {
            let mut inline = [Sym(0); INLINE];
            inline[..syms.len()].copy_from_slice(syms);
            Packed::Inline(syms.len() as u8, inline)
        } else {
            Packed::Heap(syms.into())
        }
    }
}

impl std::ops::Deref for Packed {
    type Target = [Sym];

    fn deref(&self) -> &[Sym] {
        match self {
            Packed::Inline(n, syms) => &syms[..*n as usize],
            Packed::Heap(syms) => syms,
        }
    }
}

impl PartialEq for Packed {
    fn eq(&self, other: &Packed) -> bool {
        **self == **other
    }
}

impl Eq for Packed {}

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
        let rest = &self.packed[3 + n..];
        match rest.iter().position(|&s| s == RELATIONS) {
            Some(end) => &rest[..end],
            None => rest,
        }
    }

    /// Whether its `{…}` and `[…]` lines are the usual ones (one `contains`
    /// line naming each ingredient once, one `in` line), which is then all
    /// [`Object::relations`] says.
    pub fn is_written_plainly(&self) -> bool {
        self.written().is_none()
    }

    /// The written relations, when the object carries them.
    fn written(&self) -> Option<&[Sym]> {
        let at = self.packed.iter().position(|&s| s == RELATIONS)?;
        Some(&self.packed[at + 1..])
    }

    /// Its `{…}` lines then its `[…]` lines, as written: one `contains`
    /// line and one `in` line when nothing else was written.
    pub fn relations(&self) -> Vec<Relation<'_>> {
        let word = |s: Sym| (s != Sym::NONE).then_some(s);
        let Some(w) = self.written() else {
            let mut out = Vec::with_capacity(2);
            if !self.ingredients().is_empty() {
                out.push(Relation::Ingredients(None, self.ingredients()));
            }
            if let Some(c) = self.container() {
                out.push(Relation::Container(None, c));
            }
            return out;
        };
        let mut out = Vec::new();
        let mut at = 1;
        for _ in 0..w[0].0 {
            let n = w[at + 1].0 as usize;
            out.push(Relation::Ingredients(word(w[at]), &w[at + 2..at + 2 + n]));
            at += 2 + n;
        }
        for pair in w[at..].chunks_exact(2) {
            out.push(Relation::Container(word(pair[0]), pair[1]));
        }
        out
    }

    /// A bare object (no state, ingredient or container) is a tool such as
    /// `knife`: when a unit lists it as an output it is handing it back, not
    /// making it, so it gets no candidate units. Relation words alone (an
    /// empty `seasoned {}`) do not make it more than a tool.
    pub fn is_bare(&self) -> bool {
        self.packed[1] == Sym::NONE
            && self.packed[2].0 == 0
            && self.packed.get(3).is_none_or(|&s| s == RELATIONS)
    }

    /// Its identity under the course's rule: lists compared as sets.
    pub fn key(&self) -> ObjectKey {
        self.to_draft().key()
    }

    /// The object as a draft, lists in their written order, with the lines
    /// it carries.
    pub fn to_draft(&self) -> ObjectDraft {
        let mut d = ObjectDraft {
            label: Some(self.label()),
            states: self.states().to_vec(),
            ingredients: self.ingredients().to_vec(),
            container: self.container(),
            ..Default::default()
        };
        if self.written().is_some() {
            for r in self.relations() {
                match r {
                    Relation::Ingredients(w, items) => {
                        d.lists.push((w, items.len() as u32));
                        d.list_items.extend_from_slice(items);
                    }
                    Relation::Container(w, c) => d.places.push((w, c)),
                }
            }
        }
        d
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
    /// The object as a draft in terms of an existing symbol table, or `None`
    /// when one of its words never occurs there (so no object of that table
    /// can be equal to it). Nothing is added to the table.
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
        d.add_states(self.states.iter().map(|s| sym(s)))?;
        d.add_ingredients(self.ingredients.iter().map(|s| sym(s)))?;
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
        assert!(spec.draft_in(&n).is_none());
        assert!(n.is_empty());
        let d = spec.draft(&mut n);
        assert_eq!(spec.draft_in(&n).map(|s| s.key()), Some(d.key()));
    }
}
