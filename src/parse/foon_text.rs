//! The FOON text format, read line by line in one pass.
//!
//! ```text
//! //                      separates units
//! # a comment
//! O<TAB>onion             an object (inputs before the M line, outputs after)
//! S<TAB>chopped           a state of the current object
//! S<TAB>in<TAB>[bowl]     its container ([...]) or ingredients ({a,b})
//! M<TAB>chop<TAB>0:05     the motion; what follows its name is kept verbatim
//! ```
//!
//! In the ID'd dialect (the FOON-111 subgraphs) every letter carries a number
//! (`O278`, `S41`, `M54`); a file is in one dialect or the other, and a line of
//! the other dialect is an error.

use crate::error::{Error, Result};
use crate::graph::{Foon, FoonBuilder, Origin, Slot};
use crate::intern::normalize;
use crate::object::ObjectDraft;
use std::io::BufRead;

#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// `O`, `S`, `M` as in the universal FOON.
    Plain,
    /// `O278`, `S41`, `M54` as in the FOON-111 subgraphs.
    Ided,
}

/// What one file contributed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FileSummary {
    pub dialect: Option<Dialect>,
    /// Units as written, duplicates included.
    pub units: usize,
}

/// Reads FOON text from `reader` into `builder`; `name` is the file name used
/// in errors and in each unit's [`Origin`].
pub fn read_foon<R: BufRead>(
    mut reader: R,
    name: &str,
    builder: &mut FoonBuilder,
) -> Result<FileSummary> {
    let source = builder.add_source(name);
    let mut st = State {
        name,
        source,
        dialect: None,
        dialect_line: 0,
        unit: UnitDraft::default(),
        summary: FileSummary::default(),
        line_no: 0,
    };
    // Lines are handled where they lie in the reader's buffer; only a line
    // cut by the end of the buffer is copied (into `carry`). The complete
    // lines of a buffer are checked to be UTF-8 in one go; only when that
    // fails is each line checked alone, to name the line at fault.
    let mut carry: Vec<u8> = Vec::new();
    loop {
        let chunk = reader.fill_buf().map_err(|e| Error::io(name, e))?;
        if chunk.is_empty() {
            if !carry.is_empty() {
                st.bytes_line(&carry, builder)?;
            }
            break;
        }
        let mut start = 0;
        if !carry.is_empty() {
            match memchr::memchr(b'\n', chunk) {
                Some(end) => {
                    carry.extend_from_slice(&chunk[..end]);
                    st.bytes_line(&carry, builder)?;
                    carry.clear();
                    start = end + 1;
                }
                None => {
                    // Still inside the carried line.
                    carry.extend_from_slice(chunk);
                    start = chunk.len();
                }
            }
        }
        let whole = memchr::memrchr(b'\n', &chunk[start..]).map_or(start, |i| start + i + 1);
        match std::str::from_utf8(&chunk[start..whole]) {
            Ok(text) => {
                let mut from = 0;
                for end in memchr::memchr_iter(b'\n', text.as_bytes()) {
                    st.str_line(&text[from..end], builder)?;
                    from = end + 1;
                }
            }
            Err(_) => {
                let mut from = start;
                for end in memchr::memchr_iter(b'\n', &chunk[start..whole]) {
                    st.bytes_line(&chunk[from..start + end], builder)?;
                    from = start + end + 1;
                }
            }
        }
        carry.extend_from_slice(&chunk[whole..]);
        let used = chunk.len();
        reader.consume(used);
    }
    let last = st.line_no;
    st.end_unit(last, builder)?;
    Ok(st.summary)
}

/// Reads a whole FOON from text held in memory.
pub fn read_foon_str(text: &str, name: &str) -> Result<Foon> {
    let mut b = FoonBuilder::default();
    read_foon(text.as_bytes(), name, &mut b)?;
    Ok(b.finish())
}

/// The unit being read. Its slots are reused from unit to unit (only the
/// first `n_in` / `n_out` are in use), which spares an allocation per object
/// line.
#[derive(Default)]
struct UnitDraft {
    inputs: Vec<Slot>,
    outputs: Vec<Slot>,
    n_in: usize,
    n_out: usize,
    motion: Option<(crate::intern::Sym, Option<Box<str>>, u32)>,
    first_line: usize,
}

impl UnitDraft {
    fn is_empty(&self) -> bool {
        self.n_in == 0 && self.n_out == 0 && self.motion.is_none()
    }

    fn push(&mut self, label: crate::intern::Sym, note: Option<crate::intern::Sym>) {
        let (slots, n) = if self.motion.is_some() {
            (&mut self.outputs, &mut self.n_out)
        } else {
            (&mut self.inputs, &mut self.n_in)
        };
        match slots.get_mut(*n) {
            Some(slot) => {
                slot.object.reset(label);
                slot.note = note;
            }
            None => slots.push(Slot {
                object: ObjectDraft::new(label),
                note,
            }),
        }
        *n += 1;
    }

    /// The object the next state line belongs to.
    fn current(&mut self) -> Option<&mut Slot> {
        if self.motion.is_some() {
            self.outputs[..self.n_out].last_mut()
        } else {
            self.inputs[..self.n_in].last_mut()
        }
    }
}

/// `(field, rest after the tab)`.
fn split_tab(s: &str) -> (&str, Option<&str>) {
    // A byte search (`\t` is ASCII, so the split is on a char boundary); a
    // plain loop beats memchr's set-up on fields this short.
    match s.bytes().position(|b| b == b'\t') {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    }
}

struct State<'a> {
    name: &'a str,
    source: u32,
    dialect: Option<Dialect>,
    dialect_line: usize,
    unit: UnitDraft,
    summary: FileSummary,
    /// Lines read so far.
    line_no: usize,
}

impl State<'_> {
    /// The next line, as bytes not yet known to be UTF-8.
    fn bytes_line(&mut self, bytes: &[u8], b: &mut FoonBuilder) -> Result<()> {
        match std::str::from_utf8(bytes) {
            Ok(line) => self.str_line(line, b),
            Err(_) => Err(self.err(self.line_no + 1, "line is not valid UTF-8 text")),
        }
    }

    /// The next line, without its `\n`.
    fn str_line(&mut self, line: &str, b: &mut FoonBuilder) -> Result<()> {
        self.line_no += 1;
        let line = line.strip_suffix('\r').unwrap_or(line);
        self.line(line, self.line_no, b)
    }

    fn err(&self, line: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.name, line, msg)
    }

    fn line(&mut self, line: &str, no: usize, b: &mut FoonBuilder) -> Result<()> {
        if line.starts_with("//") {
            return self.end_unit(no, b);
        }
        if line.starts_with('#') || crate::intern::trim(line).is_empty() {
            return Ok(());
        }
        let (tag, after) = split_tab(line);
        let kind = tag.chars().next().unwrap_or(' ');
        let digits = &tag[kind.len_utf8().min(tag.len())..];
        if !matches!(kind, 'O' | 'S' | 'M') || !digits.bytes().all(|c| c.is_ascii_digit()) {
            let shown: String = tag.chars().take(20).collect();
            return Err(self.err(
                no,
                format!("expected a line starting with O, S, M, // or #, found `{shown}`"),
            ));
        }
        self.check_dialect(
            if digits.is_empty() {
                Dialect::Plain
            } else {
                Dialect::Ided
            },
            no,
        )?;
        if self.unit.is_empty() {
            self.unit.first_line = no;
        }
        // `rest` is everything after the second field, tabs included.
        let (first, rest) = match after.map(split_tab) {
            Some((f, r)) => (Some(f), r),
            None => (None, None),
        };
        match kind {
            'O' => self.object(first, rest, no, b),
            'S' => self.state(first, rest, no, b),
            _ => self.motion(first, rest, no, b),
        }
    }

    fn check_dialect(&mut self, d: Dialect, no: usize) -> Result<()> {
        match self.dialect {
            None => {
                self.dialect = Some(d);
                self.dialect_line = no;
                self.summary.dialect = Some(d);
                Ok(())
            }
            Some(have) if have == d => Ok(()),
            Some(have) => Err(self.err(
                no,
                format!(
                    "line in the {} dialect, but this file is in the {} dialect (from line {})",
                    dialect_name(d),
                    dialect_name(have),
                    self.dialect_line
                ),
            )),
        }
    }

    fn object(
        &mut self,
        label: Option<&str>,
        rest: Option<&str>,
        no: usize,
        b: &mut FoonBuilder,
    ) -> Result<()> {
        let label = normalize(label.unwrap_or_default());
        if label.is_empty() {
            return Err(self.err(no, "object line without a label: expected O<TAB>label"));
        }
        let note = rest.map(|r| b.names.intern(r));
        let label = b.names.intern(&label);
        self.unit.push(label, note);
        Ok(())
    }

    fn state(
        &mut self,
        word: Option<&str>,
        rest: Option<&str>,
        no: usize,
        b: &mut FoonBuilder,
    ) -> Result<()> {
        let after_motion = self.unit.motion.is_some();
        let Some(slot) = self.unit.current() else {
            let msg = if after_motion {
                "state line after the motion line but before any output object line"
            } else {
                "state line before any object line"
            };
            return Err(Error::parse(self.name, no, msg));
        };
        let word = normalize(word.unwrap_or_default());
        let value = rest.map(|r| crate::intern::trim(split_tab(r).0));
        match value.filter(|v| !v.is_empty()) {
            None if word.is_empty() => Err(Error::parse(
                self.name,
                no,
                "state line without a state: expected S<TAB>state",
            )),
            None => {
                slot.object.add_state(b.names.intern(&word));
                Ok(())
            }
            Some(v) if v.starts_with('{') => {
                let Some(inner) = v.strip_prefix('{').and_then(|v| v.strip_suffix('}')) else {
                    return Err(Error::parse(
                        self.name,
                        no,
                        format!("expected `}}` closing the ingredient list `{v}`"),
                    ));
                };
                let mut from = 0;
                let commas = memchr::memchr_iter(b',', inner.as_bytes());
                for end in commas.chain([inner.len()]) {
                    let ing = &inner[from..end];
                    from = end + 1;
                    let ing = normalize(ing);
                    if !ing.is_empty() {
                        slot.object.add_ingredient(b.names.intern(&ing));
                    }
                }
                Ok(())
            }
            Some(v) if v.starts_with('[') => {
                let Some(inner) = v.strip_prefix('[').and_then(|v| v.strip_suffix(']')) else {
                    return Err(Error::parse(
                        self.name,
                        no,
                        format!("expected `]` closing the container `{v}`"),
                    ));
                };
                let c = normalize(inner);
                if c.is_empty() {
                    return Err(Error::parse(self.name, no, "empty container `[]`"));
                }
                slot.object.container = Some(b.names.intern(&c));
                Ok(())
            }
            Some(v) => Err(Error::parse(
                self.name,
                no,
                format!(
                    "expected {{ingredients}} or [container] after `{word}`, found `{}`",
                    v.chars().take(40).collect::<String>()
                ),
            )),
        }
    }

    fn motion(
        &mut self,
        name: Option<&str>,
        rest: Option<&str>,
        no: usize,
        b: &mut FoonBuilder,
    ) -> Result<()> {
        if let Some((_, _, first)) = self.unit.motion {
            return Err(self.err(
                no,
                format!("second motion line in one unit (the first is at line {first}): expected // before a new unit"),
            ));
        }
        let name = normalize(name.unwrap_or_default());
        if name.is_empty() {
            return Err(self.err(no, "motion line without a motion: expected M<TAB>motion"));
        }
        let note = rest.map(Box::from);
        self.unit.motion = Some((b.names.intern(&name), note, no as u32));
        Ok(())
    }

    fn end_unit(&mut self, no: usize, b: &mut FoonBuilder) -> Result<()> {
        if self.unit.is_empty() {
            return Ok(());
        }
        let u = &mut self.unit;
        let Some((motion, note, line)) = u.motion.take() else {
            let first = u.first_line;
            return Err(self.err(
                no,
                format!("the unit that starts at line {first} has no motion line (M)"),
            ));
        };
        let origin = Origin {
            source: self.source,
            line,
        };
        b.add_unit_slots(
            motion,
            note,
            origin,
            &u.inputs[..u.n_in],
            &u.outputs[..u.n_out],
        );
        u.n_in = 0;
        u.n_out = 0;
        self.summary.units += 1;
        if self
            .summary
            .units
            .is_multiple_of(crate::limits::CHECK_EVERY)
            && let Some(limit) = b.memory_limit
        {
            limit.check_resident(self.name, no)?;
        }
        Ok(())
    }
}

fn dialect_name(d: Dialect) -> &'static str {
    match d {
        Dialect::Plain => "plain (O, S, M)",
        Dialect::Ided => "ID'd (O12, S3, M4)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<Foon> {
        read_foon_str(text, "t.txt")
    }

    fn err(text: &str) -> String {
        read(text).unwrap_err().to_string()
    }

    const CHOP: &str = "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\t0:01\t0:03\nO\tonion\nS\tchopped\nS\tin\t[bowl]\nO\tknife\n//\n";

    #[test]
    fn reads_a_plain_unit() {
        let f = read(CHOP).unwrap();
        assert_eq!(f.units().len(), 1);
        let u = crate::graph::UnitId(0);
        assert_eq!(f.motion_name(u), "chop");
        assert_eq!(f.unit(u).note.as_deref(), Some("0:01\t0:03"));
        let names: Vec<String> = f.outputs(u).iter().map(|&o| f.describe(o)).collect();
        assert_eq!(names, ["onion (chopped; in [bowl])", "knife"]);
        assert_eq!(f.inputs(u)[1], f.outputs(u)[1], "same knife in and out");
    }

    #[test]
    fn crlf_comments_blank_lines_and_no_final_separator() {
        let text = "# made by hand\r\n//\r\nO\tOnion \r\nS\tWhole\r\n\r\nM\tchop\r\nO\tonion\r\nS\tchopped\r\n";
        let f = read(text).unwrap();
        assert_eq!(f.units().len(), 1);
        assert_eq!(
            f.describe(f.inputs(crate::graph::UnitId(0))[0]),
            "onion (whole)"
        );
    }

    #[test]
    fn reads_the_ided_dialect() {
        let text = "//\r\nO278\tmixing bowl\t1\r\nS41\tempty\r\nM54\tpour\tAssumed\tAssumed\r\nO278\tmixing bowl\t0\r\nS23\tcontains\t{heavy cream}\r\n//\r\n";
        let f = read(text).unwrap();
        let u = crate::graph::UnitId(0);
        assert_eq!(
            f.describe(f.outputs(u)[0]),
            "mixing bowl (contains {heavy cream})"
        );
        let notes: Vec<_> = f.io_notes(u).collect();
        assert_eq!(notes, [Some("1"), Some("0")]);
    }

    #[test]
    fn any_word_before_brackets_sets_container_or_ingredients() {
        let text = "O\tmixer\nM\tattach\nO\tmixer\nS\twith\t[Mixing Bowl]\nS\tholding\t{a, b ,}\n";
        let f = read(text).unwrap();
        assert_eq!(
            f.describe(f.outputs(crate::graph::UnitId(0))[0]),
            "mixer (contains {a, b}; in [mixing bowl])"
        );
    }

    #[test]
    fn bad_lines_are_located() {
        assert_eq!(
            err("//\nS\twhole\n"),
            "t.txt:2: state line before any object line"
        );
        assert_eq!(
            err("//\nO\tx\nX\ty\n"),
            "t.txt:3: expected a line starting with O, S, M, // or #, found `X`"
        );
        assert_eq!(
            err("O\tx\nM\tm\nS\ts\n"),
            "t.txt:3: state line after the motion line but before any output object line"
        );
        assert_eq!(
            err("O\tx\n//\n"),
            "t.txt:2: the unit that starts at line 1 has no motion line (M)"
        );
        assert!(err("O\tx\nM\ta\nM\tb\n").starts_with("t.txt:3: second motion line"));
        assert!(err("O\tx\nS\tin\t[bowl\n").starts_with("t.txt:2: expected `]`"));
        assert!(err("O\tx\nS\tof\t{a,b\n").starts_with("t.txt:2: expected `}`"));
        assert!(err("O\tx\nS\tof\tbowl\n").starts_with("t.txt:2: expected {ingredients}"));
        assert!(err("O\t \n").starts_with("t.txt:1: object line without a label"));
        assert!(err("O\tx\nS\t\n").starts_with("t.txt:2: state line without a state"));
        assert!(err("O\tx\nM\t\n").starts_with("t.txt:2: motion line without a motion"));
        assert!(err("O\tx\nM\tm\nO7\ty\n").starts_with("t.txt:3: line in the ID'd (O12, S3, M4) dialect, but this file is in the plain (O, S, M) dialect (from line 1)"));
    }

    proptest::proptest! {
        /// However the reader's buffer cuts the text (mid-line, mid-CRLF,
        /// mid-character), the result is the same as reading it whole,
        /// including the line of an error.
        #[test]
        fn buffer_boundaries_do_not_matter(cap in 1usize..48, bad in proptest::bool::ANY) {
            let mut text = format!("# é\r\n{CHOP}O\tcrème\r\nS\tfraîche\r\nM\twhisk\r\nO\tcrème\r\nS\twhipped\r\n").into_bytes();
            if bad {
                text.extend_from_slice(b"O\tx\xff\n");
            }
            let whole = {
                let mut b = FoonBuilder::default();
                read_foon(&text[..], "t.txt", &mut b).map(|s| (s, b.finish().units().len()))
            };
            let mut b = FoonBuilder::default();
            let cut = read_foon(std::io::BufReader::with_capacity(cap, &text[..]), "t.txt", &mut b)
                .map(|s| (s, b.finish().units().len()));
            match (whole, cut) {
                (Ok(w), Ok(c)) => proptest::prop_assert_eq!(w, c),
                (Err(w), Err(c)) => proptest::prop_assert_eq!(w.to_string(), c.to_string()),
                (w, c) => proptest::prop_assert!(false, "{w:?} vs {c:?}"),
            }
        }
    }

    #[test]
    fn invalid_utf8_is_an_error_not_a_panic() {
        let mut b = FoonBuilder::default();
        let e = read_foon(&b"O\tok\nO\t\xff\xfe\n"[..], "bin.txt", &mut b).unwrap_err();
        assert_eq!(e.to_string(), "bin.txt:2: line is not valid UTF-8 text");
    }

    #[test]
    fn duplicates_are_dropped_and_first_occurrence_wins() {
        let text = format!(
            "{CHOP}O\tonion\nS\twhole\nO\tknife\nM\tchop\tlater\nO\tknife\nO\tonion\nS\tin\t[bowl]\nS\tchopped\n//\n"
        );
        let f = read(&text).unwrap();
        assert_eq!(f.units().len(), 1);
        assert_eq!(f.units_read(), 2);
        assert_eq!(
            f.unit(crate::graph::UnitId(0)).note.as_deref(),
            Some("0:01\t0:03")
        );
        assert_eq!(f.duplicates().len(), 1);
        assert_eq!(f.duplicates()[0].0.line, 14);
    }

    #[test]
    fn object_ids_follow_first_appearance_inputs_before_outputs() {
        let text = "O\ta\nO\tb\nM\tm\nO\tc\n//\nO\tc\nO\td\nM\tm\nO\te\nO\ta\n";
        let f = read(text).unwrap();
        let labels: Vec<&str> = f
            .objects()
            .iter()
            .map(|o| f.names.resolve(o.label()))
            .collect();
        assert_eq!(labels, ["a", "b", "c", "d", "e"]);
    }
}
