//! Interned strings: every label, state and motion name is stored once and
//! referred to by a 4-byte [`Sym`], so object identity is a comparison of
//! small integers rather than of strings.

use hashbrown::HashTable;
use std::hash::BuildHasher;

/// A handle to an interned string. Handles are dense and handed out in order
/// of first appearance, so they also index per-string side tables.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(pub(crate) u32);

impl Sym {
    /// Marks an absent value (an object with no container) without an `Option`
    /// in the packed object layout.
    pub(crate) const NONE: Sym = Sym(u32::MAX);

    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The table of interned strings.
#[derive(Default, Clone, Debug)]
pub struct Interner {
    /// The handles, by the hash of their string; the strings themselves are
    /// only in `text`, so a new string costs no allocation of its own.
    table: HashTable<Sym>,
    /// Every string once, end to end; `ends[i]` is where string `i` ends.
    text: String,
    /// Offsets in `usize`: a text past 4 GiB must not wrap.
    ends: Vec<usize>,
}

/// The hash of text that the interner and the FOON reader's tables of
/// blocks and lines share: FxHash, fast on short keys.
pub(crate) fn hash_bytes(bytes: &[u8]) -> u64 {
    rustc_hash::FxBuildHasher.hash_one(bytes)
}

fn hash(s: &str) -> u64 {
    hash_bytes(s.as_bytes())
}

fn text_of<'a>(text: &'a str, ends: &[usize], sym: Sym) -> &'a str {
    let i = sym.index();
    let start = if i == 0 { 0 } else { ends[i - 1] };
    &text[start..ends[i]]
}

impl Interner {
    /// Returns the handle of `s`, adding it if it is new.
    pub fn intern(&mut self, s: &str) -> Sym {
        let h = hash(s);
        let (text, ends) = (&self.text, &self.ends);
        if let Some(&sym) = self.table.find(h, |&k| text_of(text, ends, k) == s) {
            return sym;
        }
        let sym = Sym(self.ends.len() as u32);
        self.text.push_str(s);
        self.ends.push(self.text.len());
        let (text, ends) = (&self.text, &self.ends);
        self.table
            .insert_unique(h, sym, |&k| hash(text_of(text, ends, k)));
        sym
    }

    /// The handle of `s` if it was ever interned. Lookups of user input use
    /// this so that asking for an unknown object does not grow the table.
    pub fn get(&self, s: &str) -> Option<Sym> {
        let (text, ends) = (&self.text, &self.ends);
        self.table
            .find(hash(s), |&k| text_of(text, ends, k) == s)
            .copied()
    }

    pub fn resolve(&self, sym: Sym) -> &str {
        text_of(&self.text, &self.ends, sym)
    }

    pub fn len(&self) -> usize {
        self.ends.len()
    }

    pub fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }
}

/// Lower-cases and trims a label, state or motion name, as the rules ask
/// (`retrieval.md`: "Labels and states are lower-cased and trailing white
/// space is dropped"). Leading white space is dropped too: no FOON writes it
/// on purpose, and keeping it would split one object into two.
pub fn normalize(s: &str) -> std::borrow::Cow<'_, str> {
    let b = s.as_bytes();
    // Fast path, nearly every word of a FOON: plain lower-case ASCII with no
    // white space at either end.
    let clean = b.first().is_none_or(|c| !c.is_ascii_whitespace())
        && b.last().is_none_or(|c| !c.is_ascii_whitespace())
        && b.iter().all(|&c| c < 0x80 && !c.is_ascii_uppercase());
    if clean {
        return std::borrow::Cow::Borrowed(s);
    }
    if s.is_ascii() {
        // What `trim` and `to_lowercase` do to ASCII text, without
        // decoding characters: the white space of `char::is_whitespace`
        // below 0x80 is TAB to CR and the space.
        let space = |c: &u8| matches!(c, b'\t'..=b'\r' | b' ');
        let b = s.as_bytes();
        let from = b.iter().position(|c| !space(c)).unwrap_or(b.len());
        let to = b.iter().rposition(|c| !space(c)).map_or(from, |i| i + 1);
        let t = &s[from..to];
        return if t.bytes().any(|c| c.is_ascii_uppercase()) {
            std::borrow::Cow::Owned(t.to_ascii_lowercase())
        } else {
            std::borrow::Cow::Borrowed(t)
        };
    }
    let t = s.trim();
    if t.chars().any(char::is_uppercase) {
        std::borrow::Cow::Owned(t.to_lowercase())
    } else {
        std::borrow::Cow::Borrowed(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interning_is_stable_and_dense() {
        let mut i = Interner::default();
        let a = i.intern("onion");
        let b = i.intern("bowl");
        assert_eq!(i.intern("onion"), a);
        assert_eq!((a.index(), b.index()), (0, 1));
        assert_eq!(i.resolve(b), "bowl");
        assert_eq!(i.get("knife"), None);
    }

    #[test]
    fn normalize_lowercases_and_trims() {
        assert_eq!(normalize("  Greek Salad \t"), "greek salad");
        assert_eq!(normalize("onion"), "onion");
        assert_eq!(normalize("ÉCLAIR"), "éclair");
        // The ASCII path trims as `str::trim` does, vertical tab included.
        for s in [" salt", "\x0bSalt\x0c", "\r\n Pepper\t", "a b ", "\x1fx"] {
            let slow = s.trim().to_lowercase();
            assert_eq!(normalize(s), slow, "{s:?}");
        }
        let palette = [
            ' ', '\t', '\x0b', '\x0c', '\r', '\n', '\x1c', 'a', 'Z', '-', 'é', '\u{a0}',
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for len in 0..12 {
            for _ in 0..200 {
                let s: String = (0..len)
                    .map(|_| {
                        seed ^= seed << 13;
                        seed ^= seed >> 7;
                        seed ^= seed << 17;
                        palette[(seed % palette.len() as u64) as usize]
                    })
                    .collect();
                // What normalising did before its ASCII path: a string
                // with no ASCII white space at its ends (as
                // `u8::is_ascii_whitespace` sees it) and no upper-case
                // ASCII passes as it is; any other is trimmed and
                // lower-cased as Unicode text.
                let b = s.as_bytes();
                let as_is = b.first().is_none_or(|c| !c.is_ascii_whitespace())
                    && b.last().is_none_or(|c| !c.is_ascii_whitespace())
                    && b.iter().all(|&c| c < 0x80 && !c.is_ascii_uppercase());
                let want = if as_is {
                    s.clone()
                } else {
                    s.trim().to_lowercase()
                };
                assert_eq!(normalize(&s), want, "{s:?}");
            }
        }
    }
}
