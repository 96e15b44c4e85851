//! A JSON list of objects in its plain form read straight into words
//! borrowed from the text: no string, list or map per entry, which is most
//! of what reading a large `kitchen.json` cost through serde.
//!
//! The plain form is what every kitchen and goal file holds: objects with the keys
//! `label` (a string), `states` and `ingredients` (`null` or lists of
//! strings) and `container` (`null` or a string), each key once, `label`
//! given, no escape in any string. Anything else, valid or not, is left to
//! [`super::read_objects_str`], which reads every form and words every
//! error; so this reader accepts only lists that one reads, and reads them
//! the same.

use crate::model::problem::ObjectWords;
use crate::util::intern::normalize;

/// The entries of `text` when it is a list of objects in the plain form,
/// else `None`.
pub(crate) fn plain_object_words(text: &str) -> Option<ObjectWords<'_>> {
    // A byte-order mark is an editor's, not the list's.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut s = Scan { text, at: 0 };
    let mut k = ObjectWords::default();
    s.ws();
    s.eat(b'[')?;
    s.ws();
    if s.peek() == Some(b']') {
        s.at += 1;
    } else {
        loop {
            s.object(&mut k)?;
            s.ws();
            match s.next()? {
                b',' => s.ws(),
                b']' => break,
                _ => return None,
            }
        }
    }
    s.ws();
    (s.at == text.len()).then_some(k)
}

/// Eight spaces, as the bytes of a `u64`.
const SPACES: u64 = u64::from_le_bytes([b' '; 8]);

/// The eight bytes from `at`, the first in the lowest, if there are eight.
fn eight(b: &[u8], at: usize) -> Option<u64> {
    let w = b.get(at..at.checked_add(8)?)?;
    Some(u64::from_le_bytes(w.try_into().expect("eight bytes")))
}

/// A high bit in each byte of `w` that may end a string (`"`, `\` or a
/// control character), exact up to the first such byte, which is all a
/// caller reads: the lowest set bit is the first of them.
fn stops(w: u64) -> u64 {
    const ONES: u64 = u64::from_le_bytes([1; 8]);
    const HIGHS: u64 = u64::from_le_bytes([0x80; 8]);
    let zero = |x: u64| x.wrapping_sub(ONES) & !x & HIGHS;
    let below_space = w.wrapping_sub(ONES * 0x20) & !w & HIGHS;
    zero(w ^ (ONES * u64::from(b'"'))) | zero(w ^ (ONES * u64::from(b'\\'))) | below_space
}

/// A place in the text.
struct Scan<'a> {
    text: &'a str,
    at: usize,
}

/// The keys of an object.
#[derive(Copy, Clone)]
enum Key {
    Label,
    States,
    Ingredients,
    Container,
}

/// Which keys an object has given.
#[derive(Default)]
struct Seen {
    label: Option<u32>,
    states: bool,
    ingredients: bool,
    container: bool,
}

impl<'a> Scan<'a> {
    fn peek(&self) -> Option<u8> {
        self.text.as_bytes().get(self.at).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let c = self.peek()?;
        self.at += 1;
        Some(c)
    }

    fn eat(&mut self, c: u8) -> Option<()> {
        (self.next()? == c).then_some(())
    }

    /// Skips JSON's white space. A kitchen file is mostly indentation, so
    /// spaces are counted eight at a time.
    fn ws(&mut self) {
        let b = self.text.as_bytes();
        let mut at = self.at;
        loop {
            match b.get(at) {
                Some(b' ') => {
                    at += 1;
                    while let Some(w) = eight(b, at) {
                        let spaces = ((w ^ SPACES).trailing_zeros() / 8) as usize;
                        at += spaces;
                        if spaces < 8 {
                            break;
                        }
                    }
                }
                Some(b'\n' | b'\r' | b'\t') => at += 1,
                _ => break,
            }
        }
        self.at = at;
    }

    /// One of the four keys, quoted as they are always written; any other
    /// key, or one written with an escape, is not the plain form.
    fn key(&mut self) -> Option<Key> {
        let rest = &self.text.as_bytes()[self.at..];
        let (quoted, key): (&[u8], Key) = match rest.get(1)? {
            b'l' => (b"\"label\"", Key::Label),
            b's' => (b"\"states\"", Key::States),
            b'i' => (b"\"ingredients\"", Key::Ingredients),
            b'c' => (b"\"container\"", Key::Container),
            _ => return None,
        };
        rest.starts_with(quoted).then(|| {
            self.at += quoted.len();
            key
        })
    }

    /// A string without escapes or control characters, borrowed.
    #[inline]
    fn string(&mut self) -> Option<&'a str> {
        self.eat(b'"')?;
        let b = self.text.as_bytes();
        let start = self.at;
        let mut at = start;
        // Eight bytes at a time while none of them ends the string.
        while let Some(w) = eight(b, at) {
            let stops = stops(w);
            if stops != 0 {
                at += (stops.trailing_zeros() / 8) as usize;
                break;
            }
            at += 8;
        }
        loop {
            match *b.get(at)? {
                b'"' => break,
                b'\\' | 0..0x20 => return None,
                _ => at += 1,
            }
        }
        // Quotes are ASCII, so both ends are character boundaries.
        let s = &self.text[start..at];
        self.at = at + 1;
        Some(s)
    }

    /// `null`, giving true, or nothing, giving false.
    fn null(&mut self) -> bool {
        let is = self.text.as_bytes()[self.at..].starts_with(b"null");
        if is {
            self.at += 4;
        }
        is
    }

    /// `null` or a list of strings, added to `k`.
    fn list(&mut self, k: &mut ObjectWords<'a>) -> Option<std::ops::Range<u32>> {
        let start = k.words(std::iter::empty());
        if self.null() {
            return Some(start);
        }
        self.eat(b'[')?;
        self.ws();
        if self.peek() == Some(b']') {
            self.at += 1;
            return Some(start);
        }
        loop {
            let w = self.string()?;
            k.word(w);
            self.ws();
            match self.next()? {
                b',' => self.ws(),
                b']' => break,
                _ => return None,
            }
        }
        Some(start.start..k.words(std::iter::empty()).end)
    }

    /// One object, added to `k`.
    fn object(&mut self, k: &mut ObjectWords<'a>) -> Option<()> {
        self.eat(b'{')?;
        self.ws();
        let mut seen = Seen::default();
        let (mut states, mut ingredients, mut container) = (0..0, 0..0, None);
        if self.peek() != Some(b'}') {
            loop {
                let key = self.key()?;
                self.ws();
                self.eat(b':')?;
                self.ws();
                match key {
                    Key::Label if seen.label.is_none() => {
                        let w = self.string()?;
                        // An empty label is an error, worded by the full reader.
                        if normalize(w).is_empty() {
                            return None;
                        }
                        seen.label = Some(k.word(w));
                    }
                    Key::States if !seen.states => {
                        seen.states = true;
                        states = self.list(k)?;
                    }
                    Key::Ingredients if !seen.ingredients => {
                        seen.ingredients = true;
                        ingredients = self.list(k)?;
                    }
                    Key::Container if !seen.container => {
                        seen.container = true;
                        if !self.null() {
                            let w = self.string()?;
                            container = Some(k.word(w));
                        }
                    }
                    _ => return None,
                }
                self.ws();
                match self.next()? {
                    b',' => self.ws(),
                    b'}' => break,
                    _ => return None,
                }
            }
        } else {
            self.at += 1;
        }
        k.push_entry(seen.label?, states, ingredients, container);
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::read_objects_str;

    /// Whatever this reader accepts, serde's reads to the same entries.
    fn agrees(text: &str) -> bool {
        let fast = plain_object_words(text);
        let full = read_objects_str(text, "k.json");
        match (&fast, &full) {
            (Some(f), Ok(specs)) => {
                assert_eq!(&f.to_specs(), specs, "{text}");
                let want = ObjectWords::of_specs(specs);
                let got: Vec<_> = f.entries().collect();
                assert_eq!(got, want.entries().collect::<Vec<_>>(), "{text}");
                true
            }
            (Some(_), Err(e)) => panic!("taken here, refused there ({e}): {text}"),
            (None, _) => false,
        }
    }

    #[test]
    fn plain_lists_are_read_as_serde_reads_them() {
        for t in [
            "[]",
            "\u{feff}[ ]\n",
            r#"[{"label":"a"}]"#,
            "[\r\n\t{ \"label\" : \"Onion \" , \"states\" : [ \"whole\" , \"raw\" ] } ]\n",
            r#"[{"container":"cup","ingredients":["b","c"],"states":null,"label":"ä x"}]"#,
            r#"[{"label":"a","states":[],"ingredients":null,"container":null},{"label":"b"}]"#,
        ] {
            assert!(agrees(t), "{t}");
        }
        assert!(agrees(crate::load::dataset::example::KITCHEN));
        assert!(agrees(crate::load::dataset::example::GOALS));
    }

    #[test]
    #[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
    fn the_shared_kitchen_and_goals_are_plain() {
        let dir = std::path::PathBuf::from(std::env::var_os("FOON_DATA").unwrap());
        for f in ["kitchen.json", "goal_nodes.json", "paper_goals.json"] {
            let text = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(agrees(&text), "{f}");
        }
    }

    #[test]
    fn the_first_byte_that_ends_a_string_is_found_in_eight() {
        let first = |b: &[u8; 8]| {
            let s = stops(u64::from_le_bytes(*b));
            (s != 0).then(|| (s.trailing_zeros() / 8) as usize)
        };
        // Against a byte at a time.
        let slow = |b: &[u8; 8]| b.iter().position(|&c| c == b'"' || c == b'\\' || c < 0x20);
        let mut cases: Vec<[u8; 8]> = vec![
            *b"abcdefgh",
            *b"ab\"defgh",
            *b"\\bcdefg\"",
            *b"\xc3\xa9\xe2\x82\xac\x1f\"x",
        ];
        for i in 0..8 {
            for c in [
                0u8, 0x01, 0x1f, 0x20, b'"', b'\\', 0x7f, 0x80, 0xa2, 0xff, b'!', b'#',
            ] {
                let mut w = *b"\xff\x80 azAZ~";
                w[i] = c;
                cases.push(w);
                let mut v = [c; 8];
                v[i] = b'a';
                cases.push(v);
            }
        }
        for c in &cases {
            assert_eq!(first(c), slow(c), "{c:?}");
        }
    }

    #[test]
    fn every_other_form_is_left_to_the_full_reader() {
        for t in [
            "",
            "[",
            "[]x",
            "[],",
            "{}",
            "[{}]",
            "[{},]",
            r#"[{"label":"a"},]"#,
            r#"[{"label":"a",}]"#,
            r#"[{"label":"a"} {"label":"b"}]"#,
            r#"[{"label":"a","label":"b"}]"#,
            r#"[{"label":"a","states":[],"states":[]}]"#,
            r#"[{"label":"a","colour":"red"}]"#,
            r#"[{"label":null}]"#,
            r#"[{"label":" "}]"#,
            r#"[{"label":3}]"#,
            r#"[{"label":"a","states":"x"}]"#,
            r#"[{"label":"a","states":["x",]}]"#,
            r#"[{"label":"a","states":[null]}]"#,
            r#"[{"label":"a","container":["x"]}]"#,
            r#"[{"label":"a","container":nul}]"#,
            r#"[{"label":"a\"b"}]"#,
            r#"[{"label":"a\u0062"}]"#,
            r#"[{"lab\u0065l":"a"}]"#,
            r#"[{"labels":"a"}]"#,
            r#"[{"label ":"a"}]"#,
            r#"[{"l":"a"}]"#,
            r#"[{"":"a"}]"#,
            r#"[{"label":"a","s":[]}]"#,
            r#"[{"label":"a","containers":null}]"#,
            r#"[{"label":"a","ingredient":null}]"#,
            r#"[{"label"#,
            r#"[{""#,
            "[{\"label\":\"a\tb\"}]",
            r#"[["a"]]"#,
            r#"[{"label":"a"}"#,
            r#"[{"label":"a""#,
        ] {
            assert!(!agrees(t), "{t}");
        }
    }
}
