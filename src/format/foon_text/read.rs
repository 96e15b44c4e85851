//! The FOON text format, read in one pass, by object blocks and lines.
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
//! A comment `# source: FILE:LINE` just before a unit (as `foon merge` writes
//! them) says where the unit was first written: the unit's [`Origin`] is then
//! FILE:LINE rather than its place in this file, so provenance survives a
//! merge and a conversion. Errors always name the file being read.
//!
//! In the ID'd dialect (the FOON-111 subgraphs) every letter carries a number
//! (`O278`, `S41`, `M54`); a file is in one dialect or the other, and a line of
//! the other dialect is an error.
//!
//! How it is read fast: a FOON says the same things over and over, so the
//! reader remembers what it has read by its text. An object's `O` line and
//! the `S` lines under it, a *block*, met again is recognised whole
//! (`blocks.rs`) and handed on as the id it got the first time; the
//! lines of a new block, and the motion lines, are looked up whole in a
//! table of the lines read so far (`line_table.rs`), and only a line
//! never seen is parsed. A unit goes to the builder as its blocks' ids with
//! the drafts of its new blocks (`resolve.rs`). A line that could make
//! a block mean more than its text (a comment or a blank line among its
//! state lines) sends the block down the line-by-line path, which is what
//! every line once went through, and still checks and reports everything.

use super::blocks::{self, BlockTable};
use super::chunks::Chunks;
use super::line_table::LineTable;
use super::resolve::{Resolver, UnitRead};
use crate::error::{Error, Result};
use crate::model::graph::{Foon, FoonBuilder, Origin, Slot};
use crate::model::object::{ObjectDraft, Repeats};
use crate::util::intern::{Sym, normalize};
use std::io::Read;

/// Which of the two FOON text dialects a file is written in.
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
    /// The dialect of the file's first `O`, `S` or `M` line; `None` when it has
    /// no such line (and for JSON).
    pub dialect: Option<Dialect>,
    /// Units as written, duplicates included.
    pub units: usize,
    /// Defective units left out under [`OnBadUnit::Skip`], with the error
    /// each would have raised.
    pub skipped: Vec<crate::error::ParseError>,
}

/// What to do with a defective unit (a broken line, a unit without a motion).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum OnBadUnit {
    /// Stop with the error: the default, for every command.
    #[default]
    Fail,
    /// Leave the unit out, note the error in `FileSummary::skipped`, and go
    /// on after its closing `//`. A file in two dialects still fails, since
    /// then the file, not a unit, is wrong.
    Skip,
}

/// Reads FOON text from `reader` into `builder`; `name` is the file name used
/// in errors and in each unit's `Origin`.
pub fn read_foon<R: Read>(reader: R, name: &str, builder: &mut FoonBuilder) -> Result<FileSummary> {
    read_foon_with(reader, name, builder, OnBadUnit::Fail)
}

/// [`read_foon`], choosing what a defective unit does.
pub fn read_foon_with<R: Read>(
    reader: R,
    name: &str,
    builder: &mut FoonBuilder,
    on_bad: OnBadUnit,
) -> Result<FileSummary> {
    let target = &mut Direct {
        builder,
        resolver: Resolver::default(),
    };
    let source = target.add_source(name);
    let mut st = State {
        name,
        source,
        on_bad,
        no: 0,
        skipping: false,
        dialect: None,
        dialect_line: 0,
        unit: UnitDraft::default(),
        next_block: 0,
        blocks: BlockTable::for_text(target.text_bytes()),
        block_lines: Vec::new(),
        summary: FileSummary::default(),
        lines: LineTable::with_capacity((target.text_bytes() / 200).min(1 << 16) as usize),
        motion_names: Default::default(),
        list_buf: Vec::new(),
        provenance: None,
        provenance_sources: Default::default(),
        fatal: false,
        links: Vec::new(),
        repeats: Default::default(),
    };
    let mut chunks = Chunks::new(reader, name);
    // Text since the last look at the memory in use: see `limits::CHECK_BYTES`.
    let mut unchecked = 0usize;
    while let Some(chunk) = chunks.next()? {
        let lines_before = st.no;
        let taken = match std::str::from_utf8(chunk.bytes) {
            Ok(text) => st.text(text, chunk.last, target)?,
            // Rare: find the bad lines one by one.
            Err(_) => st.lines_checked(chunk.bytes, target)?,
        };
        chunks.take(taken, st.no - lines_before);
        unchecked += taken;
        if unchecked >= crate::util::limits::CHECK_BYTES {
            unchecked = 0;
            if let Some(limit) = target.memory_limit() {
                limit.check_resident(name, st.no)?;
            }
        }
    }
    if let Err(e) = st.end_unit(st.no, target) {
        st.recover(e)?;
    }
    // Links after the last unit belong to this file.
    for link in st.links.drain(..) {
        target.add_link(st.source, &link);
    }
    Ok(st.summary)
}

/// An `O` or `S` line read for the first time, its tag split off.
#[derive(Clone, Copy)]
struct Tagged<'a> {
    line: &'a str,
    /// The text after the tag and its tab.
    after_tag: &'a str,
    /// The line's number in its file.
    no: usize,
}

/// Where the reader puts what it reads: the builder, through the file's blocks.
struct Direct<'a> {
    builder: &'a mut FoonBuilder,
    resolver: Resolver,
}

impl Direct<'_> {
    fn text_bytes(&self) -> u64 {
        self.builder.text_bytes()
    }
    fn names(&mut self) -> &mut crate::util::intern::Interner {
        &mut self.builder.names
    }
    fn add_source(&mut self, name: &str) -> u32 {
        self.builder.add_source(name)
    }
    fn add_unit(&mut self, unit: UnitRead<'_>) {
        self.resolver.add_unit(self.builder, unit);
    }
    fn memory_limit(&self) -> Option<crate::util::limits::MemoryLimit> {
        self.builder.memory_limit
    }
    fn add_link(&mut self, source: u32, link: &str) {
        self.builder.add_link(source, link);
    }
}

fn too_long(name: &str, line: usize) -> Error {
    Error::parse(
        name,
        line,
        format!("line longer than {MAX_LINE} bytes: is this a FOON text file?"),
    )
}

/// A line that is not UTF-8 text.
struct NotUtf8;

/// The longest line accepted: far beyond any real FOON line, and a bound on
/// the memory one line can take.
pub const MAX_LINE: usize = 1 << 20;

/// The longest object block looked up whole; a longer one is read line by
/// line. Far beyond a real object (a few lines of a few dozen bytes), and
/// a bound on the text a run of lines leaves for the next.
const MAX_BLOCK: usize = 1 << 12;

/// Reads a whole FOON from text held in memory.
pub fn read_foon_str(text: &str, name: &str) -> Result<Foon> {
    let mut b = FoonBuilder::default();
    read_foon(text.as_bytes(), name, &mut b)?;
    Ok(b.finish())
}

/// The unit being read: its objects as block ids, and the drafts of the
/// blocks it is the first to use. The drafts are reused from unit to unit,
/// so reading allocates only for what is new.
#[derive(Default)]
struct UnitDraft {
    /// Block id of each object occurrence, inputs then outputs.
    blocks: Vec<u32>,
    /// Drafts of the new blocks (the first `n_new` are in use), whose ids
    /// are `first_new` on.
    new: Vec<Slot>,
    n_new: usize,
    first_new: u32,
    /// Whether state lines may still go to the last object: it was read
    /// line by line and is on the current side.
    open: bool,
    /// Number of inputs, once the motion line has been read.
    n_inputs: Option<usize>,
    motion: Option<(crate::util::intern::Sym, Option<Box<str>>, u32)>,
    first_line: usize,
    /// New objects begun so far in the file: the one being read is the
    /// `started`-th, which is how [`StateLine::apply`] knows its sets are
    /// another object's.
    started: u64,
}

impl UnitDraft {
    fn is_empty(&self) -> bool {
        self.blocks.is_empty() && self.motion.is_none()
    }

    /// Starts a new block (its id is `id`) with this label and note.
    fn push_new(
        &mut self,
        id: u32,
        label: crate::util::intern::Sym,
        note: Option<crate::util::intern::Sym>,
    ) {
        if self.n_new == self.new.len() {
            self.new.push(Slot {
                object: ObjectDraft::default(),
                note: None,
            });
        }
        let slot = &mut self.new[self.n_new];
        slot.object.reset(label);
        self.started += 1;
        slot.note = note;
        self.n_new += 1;
        self.blocks.push(id);
        self.open = true;
    }

    /// Adds an occurrence of a block read before.
    fn push_known(&mut self, id: u32) {
        self.blocks.push(id);
        self.open = false;
    }

    /// The object that a state line belongs to: the last object of the
    /// current side (inputs before the motion, outputs after it).
    fn current(&mut self) -> Option<&mut ObjectDraft> {
        self.open.then(|| &mut self.new[self.n_new - 1].object)
    }

    /// Empties the draft for the unit whose first new block is `next_block`.
    fn clear(&mut self, next_block: u32) {
        self.blocks.clear();
        self.n_new = 0;
        self.first_new = next_block;
        self.open = false;
        self.n_inputs = None;
        self.motion = None;
    }
}

struct State<'a> {
    name: &'a str,
    source: u32,
    on_bad: OnBadUnit,
    /// Number of the last line read.
    no: usize,
    /// Whether lines are being passed over, to the end of a defective unit.
    skipping: bool,
    dialect: Option<Dialect>,
    dialect_line: usize,
    unit: UnitDraft,
    /// The id the next new block gets.
    next_block: u32,
    blocks: BlockTable,
    /// Line ends of the object block being looked at.
    block_lines: Vec<usize>,
    summary: FileSummary,
    /// What each object and state line read so far says.
    lines: LineTable<LineMeaning>,
    /// Motion names as written, normalised and interned.
    motion_names: rustc_hash::FxHashMap<Box<str>, Sym>,
    /// The ingredients of the `{…}` line being parsed.
    list_buf: Vec<Sym>,
    /// The origin named by a `# source:` comment, for the next unit.
    provenance: Option<Origin>,
    provenance_sources: rustc_hash::FxHashMap<String, u32>,
    /// Set by an error that is the file's fault, not one unit's.
    fatal: bool,
    /// `# Source:` links read since the last unit: they go to the file the
    /// next unit comes from (its provenance, or this file).
    links: Vec<String>,
    /// The long lists of the object being read, as sets (see
    /// [`StateLine::apply`]).
    repeats: (u64, Repeats),
}

/// The comment that carries a unit's first place: `# source: FILE:LINE`.
pub const SOURCE_COMMENT: &str = "# source: ";

/// FILE and LINE of a `# source: FILE:LINE` comment.
pub fn parse_source_comment(line: &str) -> Option<(&str, u32)> {
    let rest = line.strip_prefix(SOURCE_COMMENT)?;
    let (file, no) = rest.trim_end().rsplit_once(':')?;
    let no: u32 = no.parse().ok()?;
    (!file.is_empty()).then_some((file, no))
}

impl State<'_> {
    /// Reads the whole lines of `text` (all of it when `last`, and then its
    /// last line may lack a newline), but for an object block cut off at
    /// the end, which is left for the next run; returns the bytes taken.
    fn text(&mut self, text: &str, last: bool, t: &mut Direct<'_>) -> Result<usize> {
        let bytes = text.as_bytes();
        let mut ends = memchr::memchr_iter(b'\n', bytes);
        let mut pos = 0;
        while pos < bytes.len() {
            let end = ends.next().unwrap_or(bytes.len());
            if bytes[pos] != b'O' || self.skipping {
                self.no += 1;
                self.feed(Ok(&text[pos..end]), t)?;
                pos = end + 1;
                continue;
            }
            // An object block: its `O` line and the `S` lines under it.
            self.block_lines.clear();
            self.block_lines.push(end);
            let mut next = end + 1;
            // A block longer than `MAX_BLOCK` is read line by line, its
            // `O` line alone too.
            let whole = end - pos <= MAX_BLOCK
                && loop {
                    if next >= bytes.len() {
                        if !last {
                            // The block may go on in the text still to come.
                            return Ok(pos);
                        }
                        break true;
                    }
                    if bytes[next] != b'S' {
                        // Anything but these between state lines (a comment,
                        // a blank line) may be followed by more of them: such
                        // a block is read line by line.
                        break matches!(bytes[next], b'O' | b'M')
                            || bytes[next..].starts_with(b"//");
                    }
                    let e = ends.next().unwrap_or(bytes.len());
                    self.block_lines.push(e);
                    next = e + 1;
                    if e - pos > MAX_BLOCK {
                        break false;
                    }
                };
            self.block(text, pos, whole, t)?;
            pos = self.block_lines.last().expect("the O line") + 1;
        }
        Ok(bytes.len())
    }

    /// The object block of `text` from `pos` to the last of
    /// `self.block_lines`, `whole` when nothing after it can add to it: its
    /// id if it was read before, else its lines read one by one and, if
    /// they make an object, the block remembered.
    fn block(&mut self, text: &str, pos: usize, whole: bool, t: &mut Direct<'_>) -> Result<()> {
        let block = &text.as_bytes()[pos..*self.block_lines.last().expect("the O line")];
        let h = if whole { blocks::hash(block) } else { 0 };
        if whole && let Some(id) = self.blocks.get(block, h) {
            if self.unit.is_empty() {
                self.unit.first_line = self.no + 1;
            }
            let room = self.room_for_an_object(self.no + 1, t);
            self.no += self.block_lines.len();
            match room {
                Ok(()) => self.unit.push_known(id),
                Err(e) => {
                    self.recover(e)?;
                    self.skipping = true;
                }
            }
            return Ok(());
        }
        let id = self.next_block;
        let mut start = pos;
        for k in 0..self.block_lines.len() {
            let end = self.block_lines[k];
            self.no += 1;
            let raw = &text[start..end];
            start = end + 1;
            // A line seen before passed the length and dialect checks when
            // it was first read: `known_line` skips them (a block's lines
            // are `O` and `S` lines, and most were seen before).
            if !self.skipping {
                let line = raw.strip_suffix('\r').unwrap_or(raw);
                if let Some(step) = self.known_line(line, self.no, t) {
                    if let Err(e) = step {
                        self.recover(e)?;
                        self.skipping = true;
                    }
                    continue;
                }
            }
            self.feed(Ok(raw), t)?;
        }
        let read_whole = !self.skipping && self.unit.open && self.unit.blocks.last() == Some(&id);
        if whole && read_whole {
            self.blocks.insert(block, h, id);
        }
        Ok(())
    }

    /// Reads lines that may not be UTF-8, one by one; returns the bytes taken
    /// (all of them).
    fn lines_checked(&mut self, bytes: &[u8], t: &mut Direct<'_>) -> Result<usize> {
        for line in bytes
            .strip_suffix(b"\n")
            .unwrap_or(bytes)
            .split(|&c| c == b'\n')
        {
            self.no += 1;
            // Too long comes first, whatever the bytes (docs/decisions.md).
            if line.len() > MAX_LINE {
                return Err(too_long(self.name, self.no));
            }
            self.feed(std::str::from_utf8(line).map_err(|_| NotUtf8), t)?;
        }
        Ok(bytes.len())
    }

    /// Reads line `self.no`, or passes it over to the end of a defective
    /// unit.
    fn feed(&mut self, line: std::result::Result<&str, NotUtf8>, t: &mut Direct<'_>) -> Result<()> {
        let no = self.no;
        if let Ok(l) = line
            && l.len() > MAX_LINE
        {
            return Err(too_long(self.name, no));
        }
        let line = line.map(|l| l.strip_suffix('\r').unwrap_or(l));
        // A byte-order mark is an editor's, not the FOON's.
        let line = if no == 1 {
            line.map(|l| l.strip_prefix('\u{feff}').unwrap_or(l))
        } else {
            line
        };
        let separator = line.as_ref().is_ok_and(|l| l.starts_with("//"));
        if self.skipping {
            self.skipping = !separator;
            return Ok(());
        }
        let step = match line {
            Ok(line) => self.line(line, no, t),
            Err(NotUtf8) => Err(Error::parse(self.name, no, "line is not valid UTF-8 text")),
        };
        if let Err(e) = step {
            self.recover(e)?;
            // A unit that failed on its closing `//` is already over.
            self.skipping = !separator;
        }
        Ok(())
    }

    /// Under [`OnBadUnit::Skip`], drops the unit being read and keeps the
    /// error; otherwise (or for a file-level error) returns it.
    fn recover(&mut self, e: Error) -> Result<()> {
        match e {
            Error::Parse(pe) if self.on_bad == OnBadUnit::Skip && !self.fatal => {
                self.summary.skipped.push(pe);
                // The unit's new blocks name nothing now.
                self.blocks.forget_unit();
                self.next_block = self.unit.first_new;
                self.start_unit();
                self.provenance = None;
                Ok(())
            }
            Error::Parse(mut pe) if !self.fatal => {
                pe.in_unit = true;
                Err(Error::Parse(pe))
            }
            e => Err(e),
        }
    }

    fn start_unit(&mut self) {
        self.unit.clear(self.next_block);
        self.blocks.begin_unit();
    }

    fn err(&self, line: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.name, line, msg)
    }

    fn line(&mut self, line: &str, no: usize, b: &mut Direct<'_>) -> Result<()> {
        if matches!(line.as_bytes().first(), Some(b'O' | b'S' | b'M'))
            && let Some(step) = self.known_line(line, no, b)
        {
            return step;
        }
        if line.starts_with("//") {
            return self.end_unit(no, b);
        }
        if line.starts_with('#') {
            if let Some(link) = super::links::parse_link_comment(line) {
                self.links.push(link.to_string());
                return Ok(());
            }
            if self.unit.is_empty()
                && let Some((file, line)) = parse_source_comment(line)
            {
                let source = match self.provenance_sources.get(file) {
                    Some(&s) => s,
                    None => {
                        let s = b.add_source(file);
                        self.provenance_sources.insert(file.to_string(), s);
                        s
                    }
                };
                self.provenance = Some(Origin { source, line });
            }
            return Ok(());
        }
        // Only a line that does not start with a letter of the format can be
        // blank: the common lines skip the (Unicode) trim.
        if !matches!(line.as_bytes().first(), Some(b'O' | b'S' | b'M')) && line.trim().is_empty() {
            return Ok(());
        }
        let (tag, after_tag) = split_first(line);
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
        let after_tag = after_tag.unwrap_or_default();
        match kind {
            'O' => self.object(
                Tagged {
                    line,
                    after_tag,
                    no,
                },
                b,
            ),
            'S' => self.state(
                Tagged {
                    line,
                    after_tag,
                    no,
                },
                b,
            ),
            _ => {
                let (name, rest) = split_first(after_tag);
                self.motion(line, name, rest, no, b)
            }
        }
    }

    /// An object or state line seen before in this file, which passed every
    /// check then (its dialect is the file's): what it says, done. `None`
    /// for a line not seen before, or a state line with no object to go to
    /// (the full checks say how it is misplaced).
    fn known_line(&mut self, line: &str, no: usize, b: &mut Direct<'_>) -> Option<Result<()>> {
        match self.lines.get(line.as_bytes())? {
            &LineMeaning::Object(label, note) => {
                if self.unit.is_empty() {
                    self.unit.first_line = no;
                }
                Some(self.push_object(label, note, no, b))
            }
            LineMeaning::State(parsed) => {
                parsed.apply(&mut self.unit, &mut self.repeats)?;
                Some(Ok(()))
            }
            LineMeaning::Motion(motion, note) => {
                if self.unit.motion.is_some() {
                    return None;
                }
                if self.unit.is_empty() {
                    self.unit.first_line = no;
                }
                self.unit.motion = Some((*motion, note.clone(), no as u32));
                self.unit.n_inputs = Some(self.unit.blocks.len());
                self.unit.open = false;
                Some(Ok(()))
            }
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
            Some(have) => Err({
                self.fatal = true;
                self.err(
                    no,
                    format!(
                        "line in the {} dialect, but this file is in the {} dialect (from line {})",
                        dialect_name(d),
                        dialect_name(have),
                        self.dialect_line
                    ),
                )
            }),
        }
    }

    fn object(&mut self, tagged: Tagged<'_>, b: &mut Direct<'_>) -> Result<()> {
        let (label, rest) = split_first(tagged.after_tag);
        let label = normalize(label);
        if label.is_empty() {
            return Err(self.err(
                tagged.no,
                "object line without a label: expected O<TAB>label",
            ));
        }
        let (label, note) = (b.names().intern(&label), rest.map(|r| b.names().intern(r)));
        self.lines
            .insert(tagged.line.as_bytes(), LineMeaning::Object(label, note));
        self.push_object(label, note, tagged.no, b)
    }

    fn push_object(
        &mut self,
        label: Sym,
        note: Option<Sym>,
        no: usize,
        b: &mut Direct<'_>,
    ) -> Result<()> {
        self.room_for_an_object(no, b)?;
        // Each block read line by line takes an id: a file of four billion
        // is refused rather than have its ids wrap onto other objects.
        let Some(next) = self.next_block.checked_add(1) else {
            self.fatal = true;
            return Err(self.err(
                no,
                "more than 4294967295 object lines read one by one: is this a FOON text file?",
            ));
        };
        self.unit.push_new(self.next_block, label, note);
        self.next_block = next;
        Ok(())
    }

    /// Refuses an object more in a unit that has too many, and looks at the
    /// memory now and then in a wide one.
    #[inline]
    fn room_for_an_object(&self, no: usize, b: &Direct<'_>) -> Result<()> {
        let used = self.unit.blocks.len();
        // One test for the common case, a unit of a few objects.
        if used < OBJECTS_BETWEEN_CHECKS {
            return Ok(());
        }
        if used >= MAX_UNIT_OBJECTS {
            return Err(self.err(
                no,
                format!(
                    "the unit that starts at line {} has more than {MAX_UNIT_OBJECTS} objects: is this a FOON text file?",
                    self.unit.first_line
                ),
            ));
        }
        // A unit being read holds far more per byte than the text (each
        // object's draft): a wide one is watched by its objects too, so a
        // limit holds within a few MiB even for one endless unit.
        if used.is_multiple_of(OBJECTS_BETWEEN_CHECKS)
            && let Some(limit) = b.memory_limit()
        {
            limit.check_resident(self.name, no)?;
        }
        Ok(())
    }

    fn state(&mut self, tagged: Tagged<'_>, b: &mut Direct<'_>) -> Result<()> {
        if self.unit.current().is_none() {
            let msg = if self.unit.motion.is_some() {
                "state line after the motion line but before any output object line"
            } else {
                "state line before any object line"
            };
            return Err(self.err(tagged.no, msg));
        }
        let parsed = self.parse_state(tagged.after_tag, tagged.no, b)?;
        parsed
            .apply(&mut self.unit, &mut self.repeats)
            .expect("checked above");
        self.lines
            .insert(tagged.line.as_bytes(), LineMeaning::State(parsed));
        Ok(())
    }

    fn parse_state(&mut self, after_tag: &str, no: usize, b: &mut Direct<'_>) -> Result<StateLine> {
        let (word, rest) = split_first(after_tag);
        let word = normalize(word);
        match rest
            .and_then(|r| r.split('\t').next())
            .map(|v| v.trim())
            .filter(|v| !v.is_empty())
        {
            None if word.is_empty() => {
                Err(self.err(no, "state line without a state: expected S<TAB>state"))
            }
            None => Ok(StateLine::State(b.names().intern(&word))),
            Some(v) if v.starts_with('{') => {
                let Some(inner) = v.strip_prefix('{').and_then(|v| v.strip_suffix('}')) else {
                    return Err(self.err(
                        no,
                        format!(
                            "expected `}}` closing the ingredient list `{}`",
                            crate::error::excerpt(v)
                        ),
                    ));
                };
                let list = &mut self.list_buf;
                list.clear();
                let mut start = 0;
                loop {
                    // Items are short: a plain scan beats a vector search.
                    let end = inner.as_bytes()[start..]
                        .iter()
                        .position(|&c| c == b',')
                        .map_or(inner.len(), |i| start + i);
                    let item = normalize(&inner[start..end]);
                    if !item.is_empty() {
                        list.push(b.names().intern(&item));
                    }
                    if end == inner.len() {
                        break;
                    }
                    start = end + 1;
                }
                let list: Box<[Sym]> = list.as_slice().into();
                let word = (word != "contains").then(|| b.names().intern(&word));
                Ok(StateLine::Ingredients(word, list))
            }
            Some(v) if v.starts_with('[') => {
                let Some(inner) = v.strip_prefix('[').and_then(|v| v.strip_suffix(']')) else {
                    return Err(self.err(
                        no,
                        format!(
                            "expected `]` closing the container `{}`",
                            crate::error::excerpt(v)
                        ),
                    ));
                };
                let c = normalize(inner);
                if c.is_empty() {
                    // `[]` names no container, as `{}` names no ingredient
                    // (one FOON-111 subgraph writes `S81<TAB>on<TAB>[]`).
                    return Ok(StateLine::Nothing);
                }
                let word = (word != "in").then(|| b.names().intern(&word));
                Ok(StateLine::Container(word, b.names().intern(&c)))
            }
            Some(v) => Err(self.err(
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
        line: &str,
        name: &str,
        rest: Option<&str>,
        no: usize,
        b: &mut Direct<'_>,
    ) -> Result<()> {
        if let Some((_, _, first)) = self.unit.motion {
            return Err(self.err(
                no,
                format!("second motion line in one unit (the first is at line {first}): expected // before a new unit"),
            ));
        }
        // A FOON has a few hundred motion names on as many thousand lines.
        let motion = match self.motion_names.get(name) {
            Some(&m) => m,
            None => {
                let normal = normalize(name);
                if normal.is_empty() {
                    return Err(self.err(no, "motion line without a motion: expected M<TAB>motion"));
                }
                let m = b.names().intern(&normal);
                // Bounded in count and in bytes (a real name is a word).
                if self.motion_names.len() < LINE_CACHE && name.len() <= MOTION_NAME_KEPT {
                    self.motion_names.insert(name.into(), m);
                }
                m
            }
        };
        let note: Option<Box<str>> = rest.map(|r| r.into());
        self.lines
            .insert(line.as_bytes(), LineMeaning::Motion(motion, note.clone()));
        self.unit.motion = Some((motion, note, no as u32));
        self.unit.n_inputs = Some(self.unit.blocks.len());
        self.unit.open = false;
        Ok(())
    }

    fn end_unit(&mut self, no: usize, b: &mut Direct<'_>) -> Result<()> {
        if self.unit.is_empty() {
            return Ok(());
        }
        let Some((motion, note, line)) = self.unit.motion.take() else {
            return Err(self.err(
                no,
                format!(
                    "the unit that starts at line {} has no motion line (M)",
                    self.unit.first_line
                ),
            ));
        };
        let origin = self.provenance.take().unwrap_or(Origin {
            source: self.source,
            line,
        });
        for link in self.links.drain(..) {
            b.add_link(origin.source, &link);
        }
        let u = &self.unit;
        b.add_unit(UnitRead {
            motion,
            note,
            origin,
            blocks: &u.blocks,
            n_inputs: u.n_inputs.unwrap_or(u.blocks.len()),
            new: &u.new[..u.n_new],
        });
        self.start_unit();
        self.summary.units += 1;
        if self
            .summary
            .units
            .is_multiple_of(crate::util::limits::CHECK_EVERY)
            && let Some(limit) = b.memory_limit()
        {
            limit.check_resident(self.name, no)?;
        }
        Ok(())
    }
}

/// Splits at the first tab: `(before, after)`.
fn split_first(text: &str) -> (&str, Option<&str>) {
    // Fields are short: a plain scan beats setting up a vector search.
    match text.bytes().position(|b| b == b'\t') {
        Some(i) => (&text[..i], Some(&text[i + 1..])),
        None => (text, None),
    }
}

/// What an object, state or motion line says.
enum LineMeaning {
    /// An `O` line: the label, and the rest of the line.
    Object(Sym, Option<Sym>),
    State(StateLine),
    /// An `M` line: the motion, and the rest of the line.
    Motion(Sym, Option<Box<str>>),
}

/// What a state line says, once parsed. Lines repeat a great deal in a FOON
/// (a few thousand distinct lines in the 35,000 of the universal FOON), so
/// each distinct line is parsed once and then looked up.
///
/// The relation word of a `{…}` or `[…]` line is `None` when it is the
/// usual one (`contains`, `in`).
enum StateLine {
    State(Sym),
    Container(Option<Sym>, Sym),
    Ingredients(Option<Sym>, Box<[Sym]>),
    /// `[]`: names no container.
    Nothing,
}

impl StateLine {
    /// Adds the line to the object being read, the last of `unit`'s;
    /// `None` when there is none. `repeats` holds the long lists of the
    /// object it was last used on (by [`UnitDraft::started`]).
    fn apply(&self, unit: &mut UnitDraft, repeats: &mut (u64, Repeats)) -> Option<()> {
        if repeats.0 != unit.started {
            repeats.1.clear();
            repeats.0 = unit.started;
        }
        let (object, r) = (unit.current()?, &mut repeats.1);
        match self {
            StateLine::State(s) => object.add_state_tracked(*s, r),
            StateLine::Container(w, c) => object.add_place_tracked(*w, *c, r),
            StateLine::Ingredients(w, list) => object.add_list_tracked(*w, list, r),
            StateLine::Nothing => {}
        }
        Some(())
    }
}

/// How many distinct motion names are remembered by their text (the other
/// lines are bounded by the line table's budget): enough for any real FOON,
/// and a bound on memory for a generated one.
const LINE_CACHE: usize = 1 << 20;

/// The longest motion name remembered by its text.
const MOTION_NAME_KEPT: usize = 64;

/// The most objects one unit of FOON text may have: far beyond any real
/// unit (a few dozen), above the wide units the searches are tested on (3M
/// inputs), and a bound on the unit being read besides the look at the
/// memory every [`crate::limits::CHECK_BYTES`] of text.
pub const MAX_UNIT_OBJECTS: usize = 1 << 22;

/// Objects of one unit between two looks at the memory in use.
const OBJECTS_BETWEEN_CHECKS: usize = 1 << 14;

fn dialect_name(d: Dialect) -> &'static str {
    match d {
        Dialect::Plain => "plain (O, S, M)",
        Dialect::Ided => "ID'd (O12, S3, M4)",
    }
}
