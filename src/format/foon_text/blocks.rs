//! Object blocks already read, by their text. An object is written as a
//! block of lines, its `O` line and the `S` lines under it, and a FOON
//! writes the same few blocks over and over (`FOON.txt`: 11,625 blocks,
//! 4,361 distinct; a generated 200k-unit FOON: 870,288 and 259,108). A
//! block's meaning is a function of its bytes alone, so a block met again
//! is recognised by one hash of its bytes and one comparison, and its lines
//! are not read again: the reader hands on the id it gave the block the
//! first time.
//!
//! The table is a cache, not a record: its text is bounded by
//! [`TEXT_BUDGET`], and when that is full the table starts again empty
//! (FOONs refer mostly to the blocks of the last few units, so a young
//! table serves as well as a full one). Block ids are never reused, so a
//! block met after the table was emptied simply gets a new id that stands
//! for the same object.

use crate::util::short_eq::short_eq;
use hashbrown::HashTable;
use std::hash::BuildHasher;

/// Block text kept at most, in bytes.
pub const TEXT_BUDGET: usize = 32 << 20;

/// Slots of the direct-mapped table of blocks met recently.
const RECENT: usize = 1 << 12;

#[derive(Copy, Clone)]
struct Entry {
    id: u32,
    start: u32,
    len: u32,
}

pub(super) struct BlockTable {
    table: HashTable<u32>,
    entries: Vec<Entry>,
    text: Vec<u8>,
    /// Per low bits of a hash, the entry last met with them (index + 1; 0
    /// for none): a FOON's blocks recur close together, and a hit here
    /// spares a probe of the larger table.
    recent: Box<[u32; RECENT]>,
    /// The entries added since the unit being read began, which
    /// [`BlockTable::forget_unit`] takes out again.
    unit_mark: usize,
}

impl Default for BlockTable {
    fn default() -> Self {
        BlockTable {
            table: HashTable::new(),
            entries: Vec::new(),
            text: Vec::new(),
            recent: Box::new([0; RECENT]),
            unit_mark: 0,
        }
    }
}

pub(super) fn hash(block: &[u8]) -> u64 {
    rustc_hash::FxBuildHasher.hash_one(block)
}

impl BlockTable {
    /// A table sized for the FOON text of `bytes` bytes: about one
    /// distinct block in 120 bytes in the real FOON, one in 130 in the
    /// generated ones.
    pub fn for_text(bytes: u64) -> Self {
        let blocks = ((bytes / 100) as usize).min(TEXT_BUDGET / 32);
        let mut t = BlockTable::default();
        t.table.reserve(blocks, |_| 0);
        t.entries.reserve(blocks);
        t.text.reserve(blocks * 40);
        t
    }

    fn text_of(&self, e: Entry) -> &[u8] {
        &self.text[e.start as usize..(e.start + e.len) as usize]
    }

    /// The id of the block `block` (with hash `h`), if it is in the table.
    pub fn get(&mut self, block: &[u8], h: u64) -> Option<u32> {
        let slot = h as usize & (RECENT - 1);
        let r = self.recent[slot];
        if r != 0 {
            let e = self.entries[r as usize - 1];
            if short_eq(self.text_of(e), block) {
                return Some(e.id);
            }
        }
        let (entries, text) = (&self.entries, &self.text);
        let found = *self.table.find(h, |&i| {
            let e = entries[i as usize];
            short_eq(&text[e.start as usize..(e.start + e.len) as usize], block)
        })?;
        self.recent[slot] = found + 1;
        Some(self.entries[found as usize].id)
    }

    /// Notes that the block `block` (hash `h`, not in the table) has id `id`.
    pub fn insert(&mut self, block: &[u8], h: u64, id: u32) {
        if self.text.len() + block.len() > TEXT_BUDGET || block.len() > TEXT_BUDGET / 4 {
            self.clear();
            if block.len() > TEXT_BUDGET / 4 {
                return;
            }
        }
        let i = self.entries.len() as u32;
        self.entries.push(Entry {
            id,
            start: self.text.len() as u32,
            len: block.len() as u32,
        });
        self.text.extend_from_slice(block);
        let (entries, text) = (&self.entries, &self.text);
        self.table.insert_unique(h, i, |&i| {
            let e = entries[i as usize];
            hash(&text[e.start as usize..(e.start + e.len) as usize])
        });
        self.recent[h as usize & (RECENT - 1)] = i + 1;
    }

    fn clear(&mut self) {
        self.table.clear();
        self.entries.clear();
        self.text.clear();
        self.recent.fill(0);
        self.unit_mark = 0;
    }

    /// Marks the start of a unit: what [`BlockTable::forget_unit`] undoes.
    pub fn begin_unit(&mut self) {
        self.unit_mark = self.entries.len();
    }

    /// Takes out the blocks added since [`BlockTable::begin_unit`]: their
    /// unit was left out, so their ids name nothing.
    pub fn forget_unit(&mut self) {
        while self.entries.len() > self.unit_mark {
            let i = self.entries.len() - 1;
            let e = self.entries[i];
            let h = hash(self.text_of(e));
            if let Ok(found) = self.table.find_entry(h, |&j| j as usize == i) {
                found.remove();
            }
            if self.recent[h as usize & (RECENT - 1)] as usize == i + 1 {
                self.recent[h as usize & (RECENT - 1)] = 0;
            }
            self.entries.pop();
            self.text.truncate(e.start as usize);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_found_by_their_text_and_forgotten_with_their_unit() {
        let mut t = BlockTable::default();
        let (a, b) = (&b"O\tonion\nS\tchopped"[..], &b"O\tknife"[..]);
        t.begin_unit();
        t.insert(a, hash(a), 0);
        assert_eq!(t.get(a, hash(a)), Some(0));
        t.begin_unit();
        t.insert(b, hash(b), 1);
        assert_eq!(t.get(b, hash(b)), Some(1));
        t.forget_unit();
        assert_eq!(t.get(b, hash(b)), None);
        assert_eq!(t.get(a, hash(a)), Some(0));
        assert_eq!(t.get(b"O\tonion", hash(b"O\tonion")), None);
    }

    #[test]
    fn a_full_table_starts_again() {
        let mut t = BlockTable::default();
        let big = vec![b'x'; TEXT_BUDGET / 5];
        for id in 0..6u32 {
            let mut block = big.clone();
            block[0] = id as u8;
            t.insert(&block, hash(&block), id);
        }
        assert!(t.text.len() <= TEXT_BUDGET);
        let mut last = big.clone();
        last[0] = 5;
        assert_eq!(t.get(&last, hash(&last)), Some(5));
        let mut first = big;
        first[0] = 0;
        assert_eq!(t.get(&first, hash(&first)), None);
    }
}
