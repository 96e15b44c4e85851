//! From the objects the reader drafts to the graph's objects: each is
//! interned by its identity (in the order of first occurrence, so object ids
//! follow first appearance), and then the unit is added by its objects' ids.

use crate::model::graph::{FoonBuilder, Occurrences, Origin, Slot};
use crate::model::object::ObjId;
use crate::util::intern::Sym;

/// A unit as the reader hands it on.
pub(crate) struct UnitRead<'a> {
    pub motion: Sym,
    pub note: Option<Box<str>>,
    pub origin: Origin,
    pub n_inputs: usize,
    /// Its objects, inputs then outputs.
    pub objects: &'a [Slot],
}

/// Reused buffers for the unit being added.
#[derive(Default)]
pub(crate) struct Resolver {
    ids: Vec<ObjId>,
    notes: Vec<Sym>,
    forms: Vec<(u32, u32)>,
}

impl Resolver {
    pub fn add_unit(&mut self, b: &mut FoonBuilder, u: UnitRead<'_>) {
        self.ids.clear();
        self.notes.clear();
        self.forms.clear();
        for (k, s) in u.objects.iter().enumerate() {
            let (object, variant) = b.intern_occurrence(&s.object);
            self.ids.push(object);
            self.notes.push(s.note.unwrap_or(Sym::NONE));
            if let Some(v) = variant {
                self.forms.push((k as u32, v));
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
