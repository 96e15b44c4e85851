//! FOON text, in the plain dialect (`O`, `S`, `M`) or the ID'd one (`O12`,
//! `S3`, `M4`): `//` first, every unit followed by `//`. What is written reads
//! back through [`crate::format::read_foon`] to the same units.

use crate::format::{Dialect, SOURCE_COMMENT};
use crate::model::graph::{Foon, UnitId};
use crate::model::object::{Object, Relation};
use rustc_hash::FxHashMap;
use std::fmt::Write;

/// The units `units` of `f` in the plain dialect, without comments (a task
/// tree).
pub fn write_units(f: &Foon, units: &[UnitId], out: &mut String) {
    let mut w = Writer::new(f, Dialect::Plain, false);
    out.push_str("//\n");
    for &u in units {
        w.unit(u, out);
    }
}

/// A whole FOON in `dialect`. With `sources`, each unit is preceded by a
/// `# source: FILE:LINE` comment naming where it was first written, which the
/// reader turns back into the unit's origin. The video links of a file
/// ([`Foon::links`], `# Source:<TAB>URL`) come before the first unit from
/// that file (before its `# source:` comment), so the reader gives them back
/// to the same file; links of a file none of whose units is written come
/// last.
pub fn write_foon(f: &Foon, dialect: Dialect, sources: bool, out: &mut String) {
    let mut w = Writer::new(f, dialect, sources);
    let mut linked = vec![false; f.sources().len()];
    out.push_str("//\n");
    for u in f.unit_ids() {
        let s = f.unit(u).origin.source as usize;
        if let Some(done) = linked.get_mut(s)
            && !*done
        {
            *done = true;
            write_links(f, |x| x == s, out);
        }
        w.unit(u, out);
    }
    write_links(f, |x| !linked.get(x).copied().unwrap_or(false), out);
}

/// The `# Source:` comments of the files `which` picks, in the order read.
fn write_links(f: &Foon, which: impl Fn(usize) -> bool, out: &mut String) {
    for (s, link) in f.links() {
        if which(*s as usize) && !link.contains('\n') {
            let _ = writeln!(out, "{}\t{link}", crate::format::foon_text::LINK_COMMENT);
        }
    }
}

/// The length in bytes of what [`write_foon`] writes, found unit by unit
/// without holding the text.
pub fn foon_len(f: &Foon, dialect: Dialect, sources: bool) -> usize {
    let mut w = Writer::new(f, dialect, sources);
    let mut unit = String::new();
    let mut n = "//\n".len();
    for u in f.unit_ids() {
        unit.clear();
        w.unit(u, &mut unit);
        n += unit.len();
    }
    n
}

struct Writer<'a> {
    f: &'a Foon,
    sources: bool,
    /// In the ID'd dialect: the number of each label (`O`), state word (`S`)
    /// and motion (`M`), handed out in order of first use. The model does not
    /// keep the numbers a file was read with, so they are made afresh; the
    /// reader ignores them.
    ids: Option<[FxHashMap<&'a str, usize>; 3]>,
}

const O: usize = 0;
const S: usize = 1;
const M: usize = 2;

impl<'a> Writer<'a> {
    fn new(f: &'a Foon, dialect: Dialect, sources: bool) -> Self {
        let ids = (dialect == Dialect::Ided).then(Default::default);
        Writer { f, sources, ids }
    }

    /// `O`, `S` or `M`, followed by the number of `word` in the ID'd dialect.
    fn tag(&mut self, kind: usize, word: &'a str, out: &mut String) {
        out.push(['O', 'S', 'M'][kind]);
        if let Some(ids) = &mut self.ids {
            let next = ids[kind].len();
            let n = *ids[kind].entry(word).or_insert(next);
            let _ = write!(out, "{n}");
        }
    }

    fn unit(&mut self, u: UnitId, out: &mut String) {
        let f = self.f;
        let unit = f.unit(u);
        if self.sources
            && let Some(file) = f.sources().get(unit.origin.source as usize)
            && !file.contains('\n')
        {
            let _ = writeln!(out, "{SOURCE_COMMENT}{file}:{}", unit.origin.line);
        }
        let mut notes = f.io_notes(u);
        // Each occurrence as it was written: its own relation words and
        // `[…]` lines, even where the identity made it one with another.
        let mut written = f.written_objects(u);
        for _ in f.inputs(u) {
            let o = written.next().expect("one per input");
            self.object(o, notes.next().flatten(), out);
        }
        let motion = f.motion_name(u);
        self.tag(M, motion, out);
        out.push('\t');
        out.push_str(motion);
        if unit.starred {
            out.push(crate::model::graph::STAR);
        }
        if let Some(n) = &unit.note {
            out.push('\t');
            out.push_str(n);
        }
        out.push('\n');
        for o in written {
            self.object(o, notes.next().flatten(), out);
        }
        out.push_str("//\n");
    }

    fn object(&mut self, obj: &Object, note: Option<&str>, out: &mut String) {
        let f = self.f;
        let n = &f.names;
        let label = n.resolve(obj.label());
        self.tag(O, label, out);
        let _ = write!(out, "\t{label}");
        if let Some(note) = note {
            let _ = write!(out, "\t{note}");
        }
        out.push('\n');
        for &s in obj.states() {
            let state = n.resolve(s);
            self.tag(S, state, out);
            let _ = writeln!(out, "\t{state}");
        }
        for r in obj.relations() {
            let word = r.word(n);
            self.tag(S, word, out);
            match r {
                Relation::Ingredients(_, items) => {
                    let list: Vec<&str> = items.iter().map(|&s| n.resolve(s)).collect();
                    let _ = writeln!(out, "\t{word}\t{{{}}}", list.join(","));
                }
                Relation::Container(_, c) => {
                    let _ = writeln!(out, "\t{word}\t[{}]", n.resolve(c));
                }
            }
        }
    }
}
