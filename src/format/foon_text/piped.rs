//! The FOON reader on two threads. This thread reads, checks and parses
//! lines, recognises the object blocks read before and interns the words
//! of new ones; the other indexes the units it is sent, in order, in
//! batches (the new blocks' objects by identity, units by identity,
//! dedupe).
//! Neither waits on the other for long, and the graph is exactly the one
//! the one-thread reader builds.

use super::read::{FileSummary, OnBadUnit, Target, read_into};
use super::resolve::{Resolver, UnitRead};
use crate::error::Result;
use crate::model::graph::{FoonBuilder, Origin, Slot};
use crate::model::object::ObjectDraft;
use crate::util::intern::{Interner, Sym};
use std::io::Read;
use std::sync::mpsc;

/// Units per batch: large enough that sending costs nothing, small enough
/// that the indexer starts at once.
const BATCH: usize = 4096;

/// Symbols per batch at most (1 MB): units of many objects fill a batch
/// before [`BATCH`] units do, so that the batches in flight stay small
/// whatever the units (4 096 units of 1 000 objects each would be 80 MB).
const BATCH_SYMS: usize = 1 << 18;

/// Units read but not yet indexed, flat: per unit its header, its
/// objects' block ids in `blocks`, and per new block `[note, label,
/// container, n_states, states.., n_ingredients, ingredients.., n_lists,
/// (word, n, items..).., n_places, (word, container)..]` in `syms`
/// (`Sym::NONE` for none).
struct Batch {
    units: Vec<Header>,
    blocks: Vec<u32>,
    syms: Vec<Sym>,
}

impl Batch {
    /// An empty batch with room for a typical one (4.4 blocks a unit in a
    /// generated FOON, and room for 10 symbols a unit for the new ones), so
    /// that it is not grown step by step, copying, while the indexer still
    /// holds the earlier ones.
    fn with_room() -> Batch {
        Batch {
            units: Vec::with_capacity(BATCH),
            blocks: Vec::with_capacity(BATCH * 5),
            syms: Vec::with_capacity(BATCH * 10),
        }
    }
}

/// A unit's motion, note, origin, and numbers of inputs, of objects and of
/// new blocks.
type Header = (Sym, Option<Box<str>>, Origin, u32, u32, u32);

struct Piped<'a> {
    names: &'a mut Interner,
    /// Sources named while reading; the builder gets them afterwards, at
    /// the indices handed out here.
    sources: Vec<String>,
    first_source: u32,
    /// Links read, added to the builder with the sources.
    links: Vec<(u32, String)>,
    batch: Batch,
    send: mpsc::SyncSender<Batch>,
    spare: mpsc::Receiver<Batch>,
    memory_limit: Option<crate::util::limits::MemoryLimit>,
    text_bytes: u64,
}

impl Piped<'_> {
    fn flush(&mut self) {
        if self.batch.units.is_empty() {
            return;
        }
        let next = self.spare.try_recv().unwrap_or_else(|_| Batch::with_room());
        let full = std::mem::replace(&mut self.batch, next);
        // The indexer only stops when this side hangs up.
        let _ = self.send.send(full);
    }
}

impl Target for Piped<'_> {
    fn text_bytes(&self) -> u64 {
        self.text_bytes
    }
    fn names(&mut self) -> &mut Interner {
        self.names
    }

    fn add_source(&mut self, name: &str) -> u32 {
        self.sources.push(name.to_string());
        self.first_source + self.sources.len() as u32 - 1
    }

    fn add_unit(&mut self, u: UnitRead<'_>) {
        let b = &mut self.batch;
        b.units.push((
            u.motion,
            u.note,
            u.origin,
            u.n_inputs as u32,
            u.blocks.len() as u32,
            u.new.len() as u32,
        ));
        b.blocks.extend_from_slice(u.blocks);
        for s in u.new {
            let o = &s.object;
            let syms = &mut b.syms;
            syms.reserve(
                8 + o.states.len()
                    + o.ingredients.len()
                    + 2 * o.lists.len()
                    + o.list_items.len()
                    + 2 * o.places.len(),
            );
            syms.push(s.note.unwrap_or(Sym::NONE));
            syms.push(o.label.unwrap_or(Sym::NONE));
            syms.push(o.container.unwrap_or(Sym::NONE));
            push_list(syms, &o.states);
            push_list(syms, &o.ingredients);
            let word = |w: Option<Sym>| w.unwrap_or(Sym::NONE);
            syms.push(Sym(o.lists.len() as u32));
            let mut at = 0;
            for &(w, n) in &o.lists {
                syms.push(word(w));
                push_list(syms, &o.list_items[at..at + n as usize]);
                at += n as usize;
            }
            syms.push(Sym(o.places.len() as u32));
            for &(w, c) in &o.places {
                syms.push(word(w));
                syms.push(c);
            }
        }
        if b.units.len() >= BATCH || b.syms.len() + b.blocks.len() >= BATCH_SYMS {
            self.flush();
        }
    }

    fn memory_limit(&self) -> Option<crate::util::limits::MemoryLimit> {
        self.memory_limit
    }

    fn add_link(&mut self, source: u32, link: &str) {
        self.links.push((source, link.to_string()));
    }
}

/// Appends `list` with its length first. The lists are a few symbols long:
/// pushed one by one, they cost less than a call to copy them.
fn push_list(syms: &mut Vec<Sym>, list: &[Sym]) {
    syms.push(Sym(list.len() as u32));
    for &s in list {
        syms.push(s);
    }
}

/// Indexes a batch's units into the builder, reusing `slots`.
fn index(
    builder: &mut FoonBuilder,
    resolver: &mut Resolver,
    batch: &mut Batch,
    slots: &mut Vec<Slot>,
) {
    let mut at = 0;
    let mut block_at = 0;
    let syms = &batch.syms;
    for (motion, note, origin, n_in, n_blocks, n_new) in batch.units.drain(..) {
        let n = n_new as usize;
        while slots.len() < n {
            slots.push(Slot {
                object: ObjectDraft::default(),
                note: None,
            });
        }
        for slot in slots.iter_mut().take(n) {
            let none = |s: Sym| (s != Sym::NONE).then_some(s);
            slot.note = none(syms[at]);
            let o = &mut slot.object;
            o.label = none(syms[at + 1]);
            o.container = none(syms[at + 2]);
            let ns = syms[at + 3].0 as usize;
            o.states.clear();
            o.states.extend_from_slice(&syms[at + 4..at + 4 + ns]);
            let ni = syms[at + 4 + ns].0 as usize;
            let i0 = at + 5 + ns;
            o.ingredients.clear();
            o.ingredients.extend_from_slice(&syms[i0..i0 + ni]);
            at = i0 + ni;
            o.lists.clear();
            o.list_items.clear();
            let n_lists = syms[at].0;
            at += 1;
            for _ in 0..n_lists {
                let n = syms[at + 1].0;
                o.lists.push((none(syms[at]), n));
                o.list_items
                    .extend_from_slice(&syms[at + 2..at + 2 + n as usize]);
                at += 2 + n as usize;
            }
            o.places.clear();
            let n_places = syms[at].0 as usize;
            at += 1;
            for pair in syms[at..at + 2 * n_places].chunks_exact(2) {
                o.places.push((none(pair[0]), pair[1]));
            }
            at += 2 * n_places;
        }
        let blocks = &batch.blocks[block_at..block_at + n_blocks as usize];
        block_at += n_blocks as usize;
        resolver.add_unit(
            builder,
            UnitRead {
                motion,
                note,
                origin,
                blocks,
                n_inputs: n_in as usize,
                new: &slots[..n],
            },
        );
    }
    batch.syms.clear();
    batch.blocks.clear();
}

pub(super) fn read<R: Read>(
    reader: R,
    name: &str,
    builder: &mut FoonBuilder,
    on_bad: OnBadUnit,
) -> Result<FileSummary> {
    let mut names = std::mem::take(&mut builder.names);
    let first_source = builder.source_count();
    let memory_limit = builder.memory_limit;
    let text_bytes = builder.text_bytes();
    let (send, receive) = mpsc::sync_channel::<Batch>(4);
    let (give_back, spare) = mpsc::channel::<Batch>();
    let (result, sources) = std::thread::scope(|scope| {
        let indexer = scope.spawn(|| {
            let mut slots = Vec::new();
            let mut resolver = Resolver::default();
            for mut batch in receive {
                index(builder, &mut resolver, &mut batch, &mut slots);
                let _ = give_back.send(batch);
            }
        });
        let mut piped = Piped {
            names: &mut names,
            sources: Vec::new(),
            first_source,
            links: Vec::new(),
            batch: Batch::with_room(),
            send,
            spare,
            memory_limit,
            text_bytes,
        };
        let result = read_into(reader, name, &mut piped, on_bad);
        piped.flush();
        let Piped {
            sources,
            links,
            send,
            ..
        } = piped;
        drop(send);
        indexer.join().expect("the indexer does not panic");
        (result, (sources, links))
    });
    let (sources, links) = sources;
    builder.names = names;
    for s in sources {
        builder.add_source(&s);
    }
    for (s, link) in links {
        builder.add_link(s, &link);
    }
    result
}
