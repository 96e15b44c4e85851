//! How each occurrence of an object was written, when the identity merges
//! occurrences written differently. Under the course's rule `on [plate]`
//! and `in [plate]` are one object; the object keeps the first way it was
//! written, and an occurrence written another way gets a *variant*: the
//! object as that occurrence wrote it, so that a writer gives every line
//! back. Most FOONs have none (`FOON.txt` has none), and an occurrence
//! written plainly costs one look at a flag.

use crate::model::object::{Identity, ObjId, Object, ObjectDraft};
use crate::util::intern::Sym;
use rustc_hash::FxHashMap;

#[derive(Clone, Debug, Default)]
pub(crate) struct Forms {
    /// The finer key of each object first written other than plainly.
    first: FxHashMap<ObjId, Box<[Sym]>>,
    /// Variants by their finer key.
    index: FxHashMap<Box<[Sym]>, u32>,
    /// The variants, as written.
    pub variants: Vec<Object>,
    buf: Vec<Sym>,
}

impl Forms {
    /// Notes how a new object `id` was first written.
    pub fn new_object(&mut self, id: ObjId, draft: &ObjectDraft) {
        if !draft.is_plain() {
            draft.key_into(Identity::Fine, &mut self.buf);
            self.first.insert(id, self.buf.as_slice().into());
        }
    }

    /// The variant an occurrence of object `id` written as `draft` needs,
    /// if it is not written as the object first was.
    pub fn occurrence(&mut self, id: ObjId, draft: &ObjectDraft) -> Option<u32> {
        let plain = draft.is_plain();
        if plain && self.first.is_empty() {
            return None;
        }
        let first = self.first.get(&id);
        if plain && first.is_none() {
            return None;
        }
        draft.key_into(Identity::Fine, &mut self.buf);
        if first.is_some_and(|k| **k == *self.buf) {
            return None;
        }
        if let Some(&v) = self.index.get(self.buf.as_slice()) {
            return Some(v);
        }
        let v = self.variants.len() as u32;
        self.variants.push(draft.to_object());
        self.index.insert(self.buf.as_slice().into(), v);
        Some(v)
    }
}
