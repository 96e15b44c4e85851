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

use hashbrown::HashTable;

/// Block text kept at most, in bytes.
pub const TEXT_BUDGET: usize = 32 << 20;

/// Slots of the direct-mapped table of blocks met recently, at most and at
/// least; in between, one per 256 bytes of text, rounded up to a power of
/// two.
const RECENT_MAX: usize = 1 << 12;
const RECENT_MIN: usize = 1 << 10;

/// A block in the table: its id and where its text is.
#[derive(Copy, Clone, PartialEq)]
struct Entry {
    id: u32,
    start: u32,
    len: u32,
}

/// An empty slot of the recent blocks: no block is empty (it has at least
/// its `O`).
const EMPTY: Entry = Entry {
    id: 0,
    start: 0,
    len: 0,
};

pub(super) struct BlockTable {
    /// The entries themselves, so that a probe and the comparison that
    /// follows touch the table and the text only: at 200k units the table
    /// does not fit in the cache, and every indirection is a miss.
    table: HashTable<Entry>,
    text: Vec<u8>,
    /// Per low bits of a hash, the block last met with them: a FOON's
    /// blocks recur close together, and a hit here spares a probe of the
    /// larger table.
    recent: Vec<Entry>,
    /// The blocks added since the unit being read began (id and hash),
    /// which [`BlockTable::forget_unit`] takes out again.
    this_unit: Vec<(u32, u64)>,
}

impl Default for BlockTable {
    fn default() -> Self {
        BlockTable {
            table: HashTable::new(),
            text: Vec::new(),
            recent: vec![EMPTY; RECENT_MIN],
            this_unit: Vec::new(),
        }
    }
}

/// The hash a block is looked up by.
pub(super) use crate::util::intern::hash_bytes as hash;

fn text_of(text: &[u8], e: Entry) -> &[u8] {
    &text[e.start as usize..(e.start + e.len) as usize]
}

impl BlockTable {
    /// A table sized for the FOON text of `bytes` bytes: about one
    /// distinct block in 120 bytes in the real FOON, one in 130 in the
    /// generated ones, and their text 40 % and 35 % of the file (212,339
    /// bytes of `FOON.txt`'s 528,548). The text's room is half the file, so
    /// that it is not copied to grow; pages not written are not taken.
    pub fn for_text(bytes: u64) -> Self {
        let blocks = ((bytes / 100) as usize).min(TEXT_BUDGET / 32);
        let mut t = BlockTable::default();
        t.table.reserve(blocks, |_| 0);
        t.text
            .reserve(usize::try_from(bytes / 2).map_or(TEXT_BUDGET, |b| b.min(TEXT_BUDGET)));
        let slots = ((bytes / 256) as usize)
            .next_power_of_two()
            .clamp(RECENT_MIN, RECENT_MAX);
        t.recent = vec![EMPTY; slots];
        t
    }

    /// The id of the block `block` (with hash `h`), if it is in the table.
    #[inline]
    pub fn get(&mut self, block: &[u8], h: u64) -> Option<u32> {
        let slot = h as usize & (self.recent.len() - 1);
        let r = self.recent[slot];
        if r.len as usize == block.len() && text_of(&self.text, r) == block {
            return Some(r.id);
        }
        let text = &self.text;
        let found = *self.table.find(h, |&e| {
            e.len as usize == block.len() && text_of(text, e) == block
        })?;
        self.recent[slot] = found;
        Some(found.id)
    }

    /// Notes that the block `block` (hash `h`, not in the table) has id `id`.
    pub fn insert(&mut self, block: &[u8], h: u64, id: u32) {
        // A block is at most a few KiB and one line (`read::MAX_BLOCK`,
        // `read::MAX_LINE`): it fits in an emptied table.
        if self.text.len() + block.len() > TEXT_BUDGET {
            self.clear();
        }
        let e = Entry {
            id,
            start: self.text.len() as u32,
            len: block.len() as u32,
        };
        self.text.extend_from_slice(block);
        let text = &self.text;
        self.table.insert_unique(h, e, |&e| hash(text_of(text, e)));
        let slot = h as usize & (self.recent.len() - 1);
        self.recent[slot] = e;
        self.this_unit.push((id, h));
    }

    fn clear(&mut self) {
        self.table.clear();
        self.text.clear();
        self.recent.fill(EMPTY);
        self.this_unit.clear();
    }

    /// Marks the start of a unit: what [`BlockTable::forget_unit`] undoes.
    pub fn begin_unit(&mut self) {
        self.this_unit.clear();
    }

    /// Takes out the blocks added since [`BlockTable::begin_unit`]: their
    /// unit was left out, so their ids name nothing.
    pub fn forget_unit(&mut self) {
        while let Some((id, h)) = self.this_unit.pop() {
            if let Ok(found) = self.table.find_entry(h, |e| e.id == id) {
                let (e, _) = found.remove();
                self.text.truncate(e.start as usize);
            }
            let slot = h as usize & (self.recent.len() - 1);
            if self.recent[slot].id == id && self.recent[slot].len != 0 {
                self.recent[slot] = EMPTY;
            }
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
