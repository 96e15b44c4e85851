//! Objects by identity. The identity keys ([`crate::model::object::ObjectKey`]'s
//! packed `[Sym]`) live one after another in a single arena, and the hash
//! table holds only object ids: no allocation per object, a small table, and
//! one memory access to compare a key. At a million units these lookups
//! are the largest part of reading a FOON (about a third in `perf`).

use crate::model::object::ObjId;
use crate::util::intern::Sym;
use hashbrown::HashTable;
use std::hash::BuildHasher;

#[derive(Clone, Debug, Default)]
pub struct ObjectIndex {
    table: HashTable<ObjId>,
    keys: Vec<Sym>,
    /// `keys[starts[i]..starts[i + 1]]` is the key of object `i`.
    starts: Vec<u32>,
    /// The last object seen with each low hash value (id + 1; 0 = none). A
    /// FOON mostly refers to objects of the last few units, whose keys are
    /// likely still in the cache; a hit spares a probe of the large table.
    recent: Vec<u32>,
}

const RECENT: usize = 1 << 12;

fn hash(key: &[Sym]) -> u64 {
    rustc_hash::FxBuildHasher.hash_one(key)
}

impl ObjectIndex {
    pub fn len(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    pub fn reserve(&mut self, objects: usize) {
        let (keys, starts) = (&self.keys, &self.starts);
        self.table
            .reserve(objects, |&id| hash(key_of(keys, starts, id)));
        self.keys.reserve(objects * 6);
        self.starts.reserve(objects + 1);
    }

    /// [`ObjectIndex::get`] that first tries, and then updates, the recent
    /// objects; for reading. Gives the key's hash when it is not found, for
    /// [`ObjectIndex::push_hashed`].
    pub fn get_recent(&mut self, key: &[Sym]) -> Result<ObjId, u64> {
        let h = hash(key);
        if self.recent.is_empty() {
            self.recent = vec![0; RECENT];
        }
        let slot = h as usize & (RECENT - 1);
        let r = self.recent[slot];
        if r != 0 && key_of(&self.keys, &self.starts, ObjId(r - 1)) == key {
            return Ok(ObjId(r - 1));
        }
        let (keys, starts) = (&self.keys, &self.starts);
        let found = self
            .table
            .find(h, |&id| key_of(keys, starts, id) == key)
            .copied();
        match found {
            Some(id) => {
                self.recent[slot] = id.0 + 1;
                Ok(id)
            }
            None => Err(h),
        }
    }

    pub fn get(&self, key: &[Sym]) -> Option<ObjId> {
        let (keys, starts) = (&self.keys, &self.starts);
        self.table
            .find(hash(key), |&id| key_of(keys, starts, id) == key)
            .copied()
    }

    /// Adds the next object (its id is the number of objects so far), whose
    /// key must not be in the index yet.
    pub fn push(&mut self, key: &[Sym]) -> ObjId {
        self.push_hashed(key, hash(key))
    }

    /// [`ObjectIndex::push`] of a key whose hash `h` is known.
    pub fn push_hashed(&mut self, key: &[Sym], h: u64) -> ObjId {
        if self.starts.is_empty() {
            self.starts.push(0);
        }
        let id = ObjId(self.len() as u32);
        self.keys.reserve(key.len());
        for &s in key {
            self.keys.push(s);
        }
        self.starts.push(self.keys.len() as u32);
        let (keys, starts) = (&self.keys, &self.starts);
        self.table
            .insert_unique(h, id, |&id| hash(key_of(keys, starts, id)));
        if !self.recent.is_empty() {
            self.recent[h as usize & (RECENT - 1)] = id.0 + 1;
        }
        id
    }
}

fn key_of<'a>(keys: &'a [Sym], starts: &[u32], id: ObjId) -> &'a [Sym] {
    &keys[starts[id.index()] as usize..starts[id.index() + 1] as usize]
}
