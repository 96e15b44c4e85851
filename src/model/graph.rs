//! The FOON graph: object nodes and functional units with dense ids.
//!
//! Units are deduplicated as they are added (same motion, same input and
//! output objects: the first occurrence wins) and objects get ids in order of
//! first appearance, inputs before outputs, unit by unit. After
//! [`FoonBuilder::finish`] the graph also knows each object's candidate units
//! (its producers, in file order).

use crate::model::level::Level;
use crate::model::object::{Identity, ObjId, Object, ObjectDraft, ObjectKey, ObjectSpec};
use crate::model::object_forms::Forms;
use crate::model::object_index::ObjectIndex;
use crate::util::csr::Csr;
use crate::util::intern::{Interner, Sym};
use hashbrown::HashTable;
use std::hash::BuildHasher;

mod append;

/// Dense id of a functional unit, in order of first occurrence.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct UnitId(pub u32);

impl UnitId {
    /// The id as an index into per-unit tables.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Where a unit was read: file (index into [`Foon::sources`]) and line of its
/// motion.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub struct Origin {
    /// The file, as an index into [`Foon::sources`].
    pub source: u32,
    /// Line of the unit's motion in that file, from 1 (for a unit of a JSON
    /// FOON without a source, the line where the unit starts).
    pub line: u32,
}

/// A functional unit: a motion with its input and output objects.
#[derive(Clone, Debug)]
pub struct Unit {
    /// The motion's name.
    pub motion: Sym,
    /// What followed the motion's name on its line (times such as
    /// `0:05<TAB>0:08`, or `Assumed`), kept verbatim and never interpreted.
    pub note: Option<Box<str>>,
    /// Where the unit was first written (the place a `# source:` comment names,
    /// if one precedes it).
    pub origin: Origin,
    /// Whether the motion was written with a star (`pour*`): the lab's mark
    /// for a motion done on several objects at once. [`Unit::motion`] is then
    /// the base motion (`pour`), whose success rate the unit takes; the star
    /// is part of the unit's identity and is written back.
    pub starred: bool,
    io_start: u32,
    n_in: u32,
    n_out: u32,
}

/// A universal FOON (or any FOON): the graph the searches run on.
#[derive(Clone, Debug)]
pub struct Foon {
    /// The symbol table: every label, state and motion name of the graph, once.
    pub names: Interner,
    objects: Vec<Object>,
    units: Vec<Unit>,
    io: Vec<ObjId>,
    /// Per entry of `io`: the rest of that object's `O` line (the ID'd
    /// dialect's motion flag `0`/`1`), or `Sym::NONE`.
    io_notes: Vec<Sym>,
    sources: Vec<String>,
    object_index: ObjectIndex,
    producers: Csr<UnitId>,
    /// Per unit, the outputs it makes: those it is a candidate for.
    made: Csr<ObjId>,
    units_read: usize,
    duplicates: Vec<(Origin, UnitId)>,
    level: Level,
    links: Vec<(u32, Box<str>)>,
    identity: Identity,
    /// Objects as some occurrences wrote them, where that differs from the
    /// object's first writing (see `object_forms`).
    variants: Vec<Object>,
    /// `(index into io, variant)` for those occurrences, in io order.
    io_forms: Vec<(u32, u32)>,
}

impl Foon {
    /// Which objects are one object in this graph.
    pub fn identity(&self) -> Identity {
        self.identity
    }

    /// A unit's inputs then outputs as each occurrence wrote them (the
    /// relation words and `[…]` lines of that occurrence), aligned with
    /// `inputs(id)` followed by `outputs(id)`: what the writers write.
    pub fn written_objects(&self, id: UnitId) -> impl Iterator<Item = &Object> {
        let u = &self.units[id.index()];
        let r = u.io_start as usize..(u.io_start + u.n_in + u.n_out) as usize;
        let mut next = self
            .io_forms
            .partition_point(|&(i, _)| (i as usize) < r.start);
        r.map(move |i| match self.io_forms.get(next) {
            Some(&(at, v)) if at as usize == i => {
                next += 1;
                &self.variants[v as usize]
            }
            _ => &self.objects[self.io[i].index()],
        })
    }

    /// The video links read from `# Source:` comments, each with the file it
    /// belongs to (an index into [`Foon::sources`]), in the order read.
    pub fn links(&self) -> &[(u32, Box<str>)] {
        &self.links
    }

    /// The outputs a unit makes (each once): every output but the tools it
    /// hands back. This one rule decides candidates, reachability, the
    /// exact searches and the executability check alike.
    pub fn made(&self, id: UnitId) -> &[ObjId] {
        self.made.row(id.index())
    }

    /// The level of detail the graph was built at.
    pub fn level(&self) -> Level {
        self.level
    }

    /// Every object node, indexed by [`ObjId`].
    pub fn objects(&self) -> &[Object] {
        &self.objects
    }

    /// The object node of `id`.
    pub fn object(&self, id: ObjId) -> &Object {
        &self.objects[id.index()]
    }

    /// Every functional unit (duplicates dropped), indexed by [`UnitId`].
    pub fn units(&self) -> &[Unit] {
        &self.units
    }

    /// The functional unit of `id`.
    pub fn unit(&self, id: UnitId) -> &Unit {
        &self.units[id.index()]
    }

    /// Every unit's id, in order.
    pub fn unit_ids(&self) -> impl ExactSizeIterator<Item = UnitId> + use<> {
        (0..self.units.len() as u32).map(UnitId)
    }

    /// A unit's input objects, as written (before its motion).
    pub fn inputs(&self, id: UnitId) -> &[ObjId] {
        let u = &self.units[id.index()];
        &self.io[u.io_start as usize..(u.io_start + u.n_in) as usize]
    }

    /// A unit's output objects, as written (tools handed back included).
    pub fn outputs(&self, id: UnitId) -> &[ObjId] {
        let u = &self.units[id.index()];
        let s = (u.io_start + u.n_in) as usize;
        &self.io[s..s + u.n_out as usize]
    }

    /// The notes of a unit's inputs then outputs, aligned with
    /// `inputs(id)` followed by `outputs(id)`.
    pub fn io_notes(&self, id: UnitId) -> impl Iterator<Item = Option<&str>> {
        let u = &self.units[id.index()];
        let r = u.io_start as usize..(u.io_start + u.n_in + u.n_out) as usize;
        self.io_notes[r]
            .iter()
            .map(|&s| (s != Sym::NONE).then(|| self.names.resolve(s)))
    }

    /// Candidate units of an object: the units that list it as an output, in
    /// file order. Bare objects (tools) have none.
    pub fn producers(&self, id: ObjId) -> &[UnitId] {
        self.producers.row(id.index())
    }

    /// The object with this identity, if the FOON has it: `key` is a key
    /// under the FOON's rule (`ObjectDraft::key_with` of
    /// [`Foon::identity`]).
    pub fn find(&self, key: &ObjectKey) -> Option<ObjId> {
        self.find_packed(std::borrow::Borrow::borrow(key))
    }

    /// [`Foon::find`] of a key packed into a buffer of the caller's
    /// ([`ObjectDraft::key_into`]), so that a lookup allocates nothing.
    pub(crate) fn find_packed(&self, key: &[Sym]) -> Option<ObjId> {
        self.object_index.get(key)
    }

    /// The FOON object equal to `spec` seen at the graph's level of detail
    /// (so a full kitchen entry matches its label-only node at level 1), if
    /// any.
    pub fn find_spec(&self, spec: &ObjectSpec) -> Option<ObjId> {
        // What the level drops is left out before the words are looked up:
        // a state the FOON never uses must not hide a kitchen entry at
        // level 1.
        let trimmed;
        let spec = if self.level == Level::Full {
            spec
        } else {
            let mut t = ObjectSpec {
                label: spec.label.clone(),
                ..ObjectSpec::default()
            };
            if self.level == Level::States {
                t.states = spec.states.clone();
            }
            trimmed = t;
            &trimmed
        };
        let mut d = spec.draft_in(&self.names)?;
        self.level.apply(&mut d);
        self.find(&d.key_with(self.identity))
    }

    /// The name of a unit's motion (the base motion of a starred one:
    /// `pour` for `pour*`).
    pub fn motion_name(&self, id: UnitId) -> &str {
        self.names.resolve(self.unit(id).motion)
    }

    /// A unit's motion as written, star included (`pour*`).
    pub fn motion_written(&self, id: UnitId) -> std::borrow::Cow<'_, str> {
        let name = self.motion_name(id);
        if self.unit(id).starred {
            format!("{name}{STAR}").into()
        } else {
            name.into()
        }
    }

    /// A one-line description of an object: `onion (chopped; in [bowl])`.
    pub fn describe(&self, id: ObjId) -> String {
        self.object(id).describe(&self.names)
    }

    /// The files the units came from.
    pub fn sources(&self) -> &[String] {
        &self.sources
    }

    /// `file:line` of a unit, for messages.
    pub fn locate(&self, id: UnitId) -> String {
        let o = self.unit(id).origin;
        match self.sources.get(o.source as usize) {
            Some(s) => format!("{s}:{}", o.line),
            None => format!("line {}", o.line),
        }
    }

    /// Units as written, duplicates included.
    pub fn units_read(&self) -> usize {
        self.units_read
    }

    /// Units dropped as duplicates: where each was written, and the unit it
    /// repeats.
    pub fn duplicates(&self) -> &[(Origin, UnitId)] {
        &self.duplicates
    }
}

/// Adds units one at a time (from one file or many) and then indexes them.
#[derive(Default, Debug)]
pub struct FoonBuilder {
    /// The symbol table the added objects and units are interned in.
    pub names: Interner,
    objects: Vec<Object>,
    units: Vec<Unit>,
    io: Vec<ObjId>,
    io_notes: Vec<Sym>,
    sources: Vec<String>,
    object_index: ObjectIndex,
    /// Units by the hash of their identity ([`unit_key`]); equal hashes are
    /// told apart by recomputing the stored unit's key, so no key is kept
    /// (a million boxed keys cost time to build and more to free).
    unit_index: HashTable<(u64, UnitId)>,
    units_read: usize,
    duplicates: Vec<(Origin, UnitId)>,
    // Buffers reused from unit to unit: at a million units, allocating them
    // afresh each time is a large part of the reading time.
    scratch: Vec<u32>,
    scratch_other: Vec<u32>,
    /// Checked by the reader while it reads (see [`crate::util::limits`]).
    pub memory_limit: Option<crate::util::limits::MemoryLimit>,
    key_buf: Vec<Sym>,
    pack_buf: Vec<Sym>,
    ids_buf: Vec<ObjId>,
    notes_buf: Vec<Sym>,
    level: Level,
    links: Vec<(u32, Box<str>)>,
    identity: Identity,
    forms: Forms,
    /// Per object of the unit being added, its variant if it has one.
    forms_buf: Vec<(u32, u32)>,
    io_forms: Vec<(u32, u32)>,
    /// The size of the text being read, as [`FoonBuilder::reserve_for_text`]
    /// was told, for the reader's own tables.
    text_bytes: u64,
    /// Per unit, the outputs it makes (offsets into `made_items`, from 0);
    /// and each such (object, unit) pair, for the producers.
    made_offsets: Vec<u32>,
    made_items: Vec<ObjId>,
    made_pairs: Vec<(u32, UnitId)>,
}

/// A unit's object occurrences, interned: inputs then outputs.
pub(crate) struct Occurrences<'a> {
    /// Each occurrence's object.
    pub ids: &'a [ObjId],
    /// How many of them are inputs.
    pub n_inputs: usize,
    /// Each occurrence's note (the rest of its `O` line), or `Sym::NONE`.
    pub notes: &'a [Sym],
    /// `(occurrence, variant)` for the occurrences written otherwise than
    /// their object first was, in order.
    pub forms: &'a [(u32, u32)],
}

/// One object occurrence in a unit being added.
pub struct Slot {
    /// The object, as read.
    pub object: ObjectDraft,
    /// What followed its label on the `O` line (the ID'd dialect's flag), if
    /// anything.
    pub note: Option<Sym>,
}

impl FoonBuilder {
    /// A builder that keeps only what `level` keeps of every object.
    pub fn at_level(level: Level) -> Self {
        FoonBuilder {
            level,
            ..Default::default()
        }
    }

    /// A builder that keeps only what `level` keeps of every object and
    /// tells objects apart by `identity`.
    pub fn new(level: Level, identity: Identity) -> Self {
        FoonBuilder {
            level,
            identity,
            ..Default::default()
        }
    }

    /// The size of the text about to be read, if it was announced
    /// ([`FoonBuilder::reserve_for_text`]); 0 if not.
    pub(crate) fn text_bytes(&self) -> u64 {
        self.text_bytes
    }

    /// The level of detail objects are kept at.
    pub fn level(&self) -> Level {
        self.level
    }

    /// Which objects are one object.
    pub fn identity(&self) -> Identity {
        self.identity
    }

    /// Registers a source file name and returns its index, the
    /// `Origin::source` of units read from it.
    pub fn add_source(&mut self, name: &str) -> u32 {
        self.sources.push(name.to_string());
        (self.sources.len() - 1) as u32
    }

    /// Keeps a video link (a `# Source:` comment) of the file `source`; a
    /// link the file already has is not kept twice.
    pub fn add_link(&mut self, source: u32, link: &str) {
        if !self.links.iter().any(|(s, l)| *s == source && &**l == link) {
            self.links.push((source, link.into()));
        }
    }

    /// The id of an object, and the variant this occurrence needs if it is
    /// written otherwise than the object first was.
    pub(crate) fn intern_occurrence(&mut self, draft: &ObjectDraft) -> (ObjId, Option<u32>) {
        if self.level != Level::Full {
            let mut coarse = draft.clone();
            self.level.apply(&mut coarse);
            return self.intern_exact(&coarse);
        }
        self.intern_exact(draft)
    }

    fn intern_exact(&mut self, draft: &ObjectDraft) -> (ObjId, Option<u32>) {
        draft.key_into(self.identity, &mut self.key_buf);
        let h = match self.object_index.get_recent(&self.key_buf) {
            Ok(id) => {
                // Under the finer rule an object has one writing (up to order).
                let variant = match self.identity {
                    Identity::Course => self.forms.occurrence(id, draft),
                    Identity::Fine => None,
                };
                return (id, variant);
            }
            Err(h) => h,
        };
        self.objects.push(draft.to_object_with(&mut self.pack_buf));
        let id = self.object_index.push_hashed(&self.key_buf, h);
        if self.identity == Identity::Course {
            self.forms.new_object(id, draft);
        }
        (id, None)
    }

    /// Makes room for the FOON text of `bytes` bytes, judging by the real
    /// and generated FOONs (about 200 bytes a unit and 1.8 objects a unit),
    /// so that the tables do not grow step by step while a large file is
    /// read. A wrong guess costs only time or some memory.
    pub fn reserve_for_text(&mut self, bytes: u64) {
        self.text_bytes = bytes;
        let units = (bytes / 200).min(u32::MAX as u64) as usize;
        let objects = units / 5 * 9;
        self.objects.reserve(objects);
        self.object_index.reserve(objects);
        self.units.reserve(units);
        self.unit_index.reserve(units, |&(h, _)| h);
        self.io.reserve(units * 5);
        self.io_notes.reserve(units * 5);
        self.made_offsets.reserve(units + 1);
        self.made_items.reserve(units * 2);
        self.made_pairs.reserve(units * 2);
    }

    /// Adds a unit; returns its id and whether it was new (a duplicate returns
    /// the id of the unit it repeats and changes nothing else).
    pub fn add_unit(
        &mut self,
        motion: Sym,
        note: Option<Box<str>>,
        origin: Origin,
        inputs: &[Slot],
        outputs: &[Slot],
    ) -> (UnitId, bool) {
        let mut ids = std::mem::take(&mut self.ids_buf);
        let mut notes = std::mem::take(&mut self.notes_buf);
        let mut forms = std::mem::take(&mut self.forms_buf);
        ids.clear();
        notes.clear();
        forms.clear();
        for (k, s) in inputs.iter().chain(outputs).enumerate() {
            notes.push(s.note.unwrap_or(Sym::NONE));
            let (id, variant) = self.intern_occurrence(&s.object);
            ids.push(id);
            if let Some(v) = variant {
                forms.push((k as u32, v));
            }
        }
        let result = self.add_interned_unit(
            motion,
            note,
            origin,
            Occurrences {
                ids: &ids,
                n_inputs: inputs.len(),
                notes: &notes,
                forms: &forms,
            },
        );
        self.ids_buf = ids;
        self.notes_buf = notes;
        self.forms_buf = forms;
        result
    }

    /// [`FoonBuilder::add_unit`] for a unit whose objects are interned
    /// already ([`FoonBuilder::intern_occurrence`]): what a reader that
    /// recognises an object's text from before calls.
    pub(crate) fn add_interned_unit(
        &mut self,
        motion: Sym,
        note: Option<Box<str>>,
        origin: Origin,
        occ: Occurrences<'_>,
    ) -> (UnitId, bool) {
        self.units_read += 1;
        let (ids_in, ids_out) = occ.ids.split_at(occ.n_inputs);
        let key = unit_key(&mut self.scratch, motion, ids_in, ids_out);
        let hash = rustc_hash::FxBuildHasher.hash_one(key);
        let (units, io, other) = (&self.units, &self.io, &mut self.scratch_other);
        let found = self.unit_index.find(hash, |&(h, id)| {
            h == hash && {
                let u = &units[id.index()];
                let s = u.io_start as usize;
                let (i, o) = io[s..s + (u.n_in + u.n_out) as usize].split_at(u.n_in as usize);
                unit_key(other, u.motion, i, o) == key
            }
        });
        if let Some(&(_, first)) = found {
            self.duplicates.push((origin, first));
            return (first, false);
        }
        let id = UnitId(self.units.len() as u32);
        self.unit_index.insert_unique(hash, (hash, id), |&(h, _)| h);
        self.units.push(Unit {
            motion,
            note,
            origin,
            io_start: self.io.len() as u32,
            n_in: ids_in.len() as u32,
            n_out: ids_out.len() as u32,
            starred: false,
        });
        // What the unit makes, noted now rather than in `finish`: when two
        // threads read, this is the indexing thread's work, done while the
        // other reads.
        if self.made_offsets.is_empty() {
            self.made_offsets.push(0);
        }
        for (k, &o) in ids_out.iter().enumerate() {
            // The paper's rule: a bare output is a tool handed back. Below
            // level 3 every object may be bare, so there an output counts
            // as made unless the unit also takes it as an input.
            let made = if self.level == Level::Full {
                !self.objects[o.index()].is_bare()
            } else {
                !ids_in.contains(&o)
            };
            if made && !ids_out[..k].contains(&o) {
                self.made_pairs.push((o.0, id));
                self.made_items.push(o);
            }
        }
        self.made_offsets.push(self.made_items.len() as u32);
        let start = self.io.len() as u32;
        self.io_forms
            .extend(occ.forms.iter().map(|&(k, v)| (start + k, v)));
        self.io.extend_from_slice(occ.ids);
        self.io_notes.extend_from_slice(occ.notes);
        (id, true)
    }

    /// The memory [`FoonBuilder::finish`] takes beyond what the builder
    /// holds, in bytes, at most: a pair (8 bytes) and an entry of each of
    /// two tables (4 + 4) per output, the tables' offsets per unit and two
    /// arrays per object, with a fifth more for the allocator. An upper
    /// bound, kept simple: the made pairs and items, which the builder now
    /// collects as it reads, are counted as if `finish` made them.
    pub fn index_bytes(&self) -> u64 {
        let outs: u64 = self.units.iter().map(|u| u.n_out as u64).sum();
        let (units, objects) = (self.units.len() as u64, self.objects.len() as u64);
        (16 * outs + 4 * units + 8 * objects) * 6 / 5
    }

    /// Indexes what was added (each object's candidate units, each unit's made
    /// outputs) and returns the graph.
    pub fn finish(mut self) -> Foon {
        self.split_stars();
        let mut made_offsets = std::mem::take(&mut self.made_offsets);
        if made_offsets.is_empty() {
            made_offsets.push(0);
        }
        let (made_items, pairs) = (
            std::mem::take(&mut self.made_items),
            std::mem::take(&mut self.made_pairs),
        );
        let made = Csr::from_parts(made_offsets, made_items);
        let producers = Csr::from_pairs(self.objects.len(), &pairs);
        Foon {
            names: self.names,
            objects: self.objects,
            units: self.units,
            io: self.io,
            io_notes: self.io_notes,
            sources: self.sources,
            object_index: self.object_index,
            producers,
            made,
            units_read: self.units_read,
            duplicates: self.duplicates,
            level: self.level,
            links: self.links,
            identity: self.identity,
            variants: self.forms.variants,
            io_forms: self.io_forms,
        }
    }
}

/// The lab's mark after a motion's name (`pour*`) for a motion done on
/// several objects at once.
pub const STAR: char = '*';

impl FoonBuilder {
    /// Turns each starred motion (`pour*`) into its base motion and the
    /// unit's star mark. Done once the units are in; units were told apart
    /// by the motion as written, so `pour*` and `pour` units stay two units.
    fn split_stars(&mut self) {
        let mut base: rustc_hash::FxHashMap<Sym, Option<Sym>> = Default::default();
        for u in &mut self.units {
            let b = *base.entry(u.motion).or_insert_with(|| {
                let name = self.names.resolve(u.motion);
                let stem = name.strip_suffix(STAR)?.trim_end();
                (!stem.is_empty())
                    .then(|| stem.to_string())
                    .map(|stem| self.names.intern(&stem))
            });
            if let Some(b) = b {
                u.motion = b;
                u.starred = true;
            }
        }
    }
}

/// `[motion, n_inputs, sorted inputs.., sorted outputs..]`: a unit's identity
/// with its object lists compared as sets.
fn unit_key<'a>(buf: &'a mut Vec<u32>, motion: Sym, ins: &[ObjId], outs: &[ObjId]) -> &'a [u32] {
    buf.clear();
    buf.push(motion.0);
    buf.push(0);
    push_set(buf, ins);
    buf[1] = (buf.len() - 2) as u32;
    push_set(buf, outs);
    buf
}

fn push_set(buf: &mut Vec<u32>, list: &[ObjId]) {
    let start = buf.len();
    buf.reserve(list.len());
    for o in list {
        buf.push(o.0);
    }
    // Most units list their objects each once: sorted, no two alike.
    if buf[start..].windows(2).all(|w| w[0] < w[1]) {
        return;
    }
    buf[start..].sort_unstable();
    let mut w = start;
    for r in start..buf.len() {
        if w == start || buf[r] != buf[w - 1] {
            buf[w] = buf[r];
            w += 1;
        }
    }
    buf.truncate(w);
}
