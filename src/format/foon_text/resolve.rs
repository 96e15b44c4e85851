//! From the reader's object blocks to the graph's objects. The reader gives
//! every distinct object block of a file an id ([`super::blocks`]) and sends
//! each unit as the ids of its blocks, with the contents of the blocks it
//! is the first to use. This side interns those (in the order they are
//! first used, which is the order of their first occurrences, so object ids
//! come out as the one-object-at-a-time reading gives them) and then adds
//! the unit by its objects' ids.

use crate::model::graph::{FoonBuilder, Occurrences, Origin, Slot};
use crate::model::object::ObjId;
use crate::util::intern::Sym;

/// A unit as the reader hands it on.
pub(crate) struct UnitRead<'a> {
    pub motion: Sym,
    pub note: Option<Box<str>>,
    pub origin: Origin,
    /// Its objects' block ids, inputs then outputs.
    pub blocks: &'a [u32],
    pub n_inputs: usize,
    /// The blocks first used by this unit, in the order of their ids (the
    /// ids that follow those of the earlier units).
    pub new: &'a [Slot],
}

/// What a block stands for.
#[derive(Copy, Clone)]
struct Resolved {
    object: ObjId,
    /// The variant its occurrences need ([`crate::model::object_forms`]),
    /// or [`NO_VARIANT`].
    variant: u32,
    /// The rest of its `O` line, or `Sym::NONE`.
    note: Sym,
}

const NO_VARIANT: u32 = u32::MAX;

/// The blocks of one file, resolved; reused buffers for the unit being added.
#[derive(Default)]
pub(crate) struct Resolver {
    blocks: Vec<Resolved>,
    ids: Vec<ObjId>,
    notes: Vec<Sym>,
    forms: Vec<(u32, u32)>,
}

impl Resolver {
    pub fn add_unit(&mut self, b: &mut FoonBuilder, u: UnitRead<'_>) {
        for s in u.new {
            let (object, variant) = b.intern_occurrence(&s.object);
            self.blocks.push(Resolved {
                object,
                variant: variant.unwrap_or(NO_VARIANT),
                note: s.note.unwrap_or(Sym::NONE),
            });
        }
        self.ids.clear();
        self.notes.clear();
        self.forms.clear();
        for (k, &block) in u.blocks.iter().enumerate() {
            let r = self.blocks[block as usize];
            self.ids.push(r.object);
            self.notes.push(r.note);
            if r.variant != NO_VARIANT {
                self.forms.push((k as u32, r.variant));
            }
        }
        b.add_interned_unit(
            u.motion,
            u.note,
            u.origin,
            Occurrences {
                ids: &self.ids,
                n_inputs: u.n_inputs,
                notes: &self.notes,
                forms: &self.forms,
            },
        );
    }
}
