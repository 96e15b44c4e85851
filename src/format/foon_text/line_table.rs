//! What each distinct line of a file said, by its text. A FOON repeats its
//! lines a great deal (`FOON.txt`: 35,576 lines, 2,126 distinct; a
//! generated 200k-unit FOON: 2.3 million and 55 thousand), so each distinct
//! object or state line is checked and parsed once, and met again it costs
//! one hash and one comparison. The texts live end to end in one buffer,
//! so a new line costs no allocation of its own.

use hashbrown::HashTable;

/// Line text kept at most, in bytes: a bound on the memory for a generated
/// FOON of endless distinct lines (past it, new lines are parsed each time).
const TEXT_BUDGET: usize = 16 << 20;

/// Slots of the direct-mapped front of the table.
const RECENT: usize = 1 << 12;

pub(super) struct LineTable<V> {
    table: HashTable<u32>,
    /// Per low bits of a hash, the line last found with them (index + 1;
    /// 0 for none): a look at one slot, in front of the table.
    recent: Box<[u32]>,
    /// `text[ends[i - 1]..ends[i]]` is line `i`.
    text: Vec<u8>,
    ends: Vec<u32>,
    values: Vec<V>,
}

impl<V> Default for LineTable<V> {
    fn default() -> Self {
        LineTable {
            table: HashTable::new(),
            recent: vec![0; RECENT].into_boxed_slice(),
            text: Vec::new(),
            ends: Vec::new(),
            values: Vec::new(),
        }
    }
}

use crate::util::intern::hash_bytes as hash;

fn line_of<'a>(text: &'a [u8], ends: &[u32], i: u32) -> &'a [u8] {
    let i = i as usize;
    let start = if i == 0 { 0 } else { ends[i - 1] as usize };
    &text[start..ends[i] as usize]
}

impl<V> LineTable<V> {
    /// A table with room for `lines` lines.
    pub fn with_capacity(lines: usize) -> Self {
        let mut t = LineTable::default();
        t.table.reserve(lines, |_| 0);
        t.ends.reserve(lines);
        t.values.reserve(lines);
        t.text.reserve(lines * 16);
        t
    }

    /// What `line` said, if it was seen before.
    pub fn get(&mut self, line: &[u8]) -> Option<&V> {
        let h = hash(line);
        let slot = h as usize & (RECENT - 1);
        let r = self.recent[slot];
        if r != 0 && line_of(&self.text, &self.ends, r - 1) == line {
            return Some(&self.values[r as usize - 1]);
        }
        let (text, ends) = (&self.text, &self.ends);
        let i = *self.table.find(h, |&i| line_of(text, ends, i) == line)?;
        self.recent[slot] = i + 1;
        Some(&self.values[i as usize])
    }

    /// Notes what `line` (not in the table) says, while there is room.
    pub fn insert(&mut self, line: &[u8], value: V) {
        if self.text.len() + line.len() > TEXT_BUDGET {
            return;
        }
        let i = self.ends.len() as u32;
        self.text.extend_from_slice(line);
        self.ends.push(self.text.len() as u32);
        self.values.push(value);
        let (text, ends) = (&self.text, &self.ends);
        self.table
            .insert_unique(hash(line), i, |&i| hash(line_of(text, ends, i)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_found_by_their_whole_text() {
        let mut t = LineTable::default();
        t.insert(b"S\tchopped", 1);
        t.insert(b"O\tonion", 2);
        assert_eq!(t.get(b"S\tchopped"), Some(&1));
        assert_eq!(t.get(b"O\tonion"), Some(&2));
        assert_eq!(t.get(b"O\tonio"), None);
        assert_eq!(t.get(b""), None);
    }
}
