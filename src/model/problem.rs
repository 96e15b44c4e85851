//! A retrieval problem without its goal: a FOON, what the kitchen has, which
//! labels are utensils and how reliable each motion is. Everything the
//! searches ask per unit or per object is computed here once, as flat arrays.

use crate::model::graph::{Foon, UnitId};
use crate::model::lists::{SuccessRates, Utensils};
use crate::model::object::{ObjId, ObjectSpec};
use crate::model::rates::note_rates;
use crate::util::csr::Csr;
use crate::util::intern::Sym;
use rustc_hash::FxHashSet;

mod derive;
mod kitchen;
pub use kitchen::ObjectWords;

/// Success rate given to motions that `motion.txt` does not list: even odds,
/// so that an unlisted motion neither wins nor loses every comparison.
pub const UNKNOWN_MOTION_RATE: f64 = 0.5;

/// The retrieval problem without its goal: a FOON with what the kitchen has,
/// every unit's required inputs and every motion's success rate.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The FOON the searches run on.
    pub foon: Foon,
    in_kitchen: Vec<bool>,
    required: Csr<ObjId>,
    consumers: Csr<UnitId>,
    success: Vec<f64>,
    unknown_motions: Vec<String>,
    kitchen_not_in_foon: usize,
}

impl Problem {
    /// The memory [`Problem::new`] takes beyond the FOON, in bytes, at most:
    /// per required input an entry of two tables (4 + 4) and a pair while
    /// they are built (8), per unit its rate and offsets (16), per object
    /// two offsets and a flag (9), per symbol a rate and a flag (17); with a
    /// fifth more for the allocator.
    pub fn bytes_for(foon: &Foon) -> u64 {
        let ins: u64 = foon.unit_ids().map(|u| foon.inputs(u).len() as u64).sum();
        let (units, objects) = (foon.units().len() as u64, foon.objects().len() as u64);
        (16 * ins + 16 * units + 9 * objects + 17 * foon.names.len() as u64) * 6 / 5
    }

    /// The memory one search takes, in bytes, as measured on generated
    /// FOONs with a fifth more: per object and per unit a level, a mark or a
    /// counter (8 bytes), per required input a counter or a trail entry (4).
    /// At 1M units the five algorithms take 6 to 12 MB beyond the problem's
    /// 273 MB, against the 33 MB this says (docs/limits.md).
    pub fn search_bytes(&self) -> u64 {
        let (units, objects) = (
            self.foon.units().len() as u64,
            self.foon.objects().len() as u64,
        );
        let ins = self.required.len() as u64;
        (8 * (units + objects) + 4 * ins) * 6 / 5
    }

    /// Matches the kitchen entries to FOON objects, applies the utensil rule to
    /// every unit's inputs and looks up every motion's rate (a motion `motions`
    /// does not list gets [`UNKNOWN_MOTION_RATE`]).
    pub fn new(
        foon: Foon,
        kitchen: &[ObjectSpec],
        utensils: &Utensils,
        motions: &SuccessRates,
    ) -> Self {
        Problem::with_words(foon, &ObjectWords::of_specs(kitchen), utensils, motions)
    }

    /// [`Problem::new`] with the kitchen as words borrowed from its text
    /// (as the loader reads a kitchen in the plain form), so that a large kitchen is
    /// matched without a string per word.
    pub fn with_words(
        foon: Foon,
        kitchen: &ObjectWords,
        utensils: &Utensils,
        motions: &SuccessRates,
    ) -> Self {
        let (in_kitchen, kitchen_not_in_foon) = kitchen_flags(&foon, kitchen);
        let utensil: Vec<bool> = (0..foon.names.len())
            .map(|i| {
                utensils
                    .labels
                    .contains(foon.names.resolve(crate::util::intern::Sym(i as u32)))
            })
            .collect();
        let mut required = Csr::new();
        let mut scratch = Scratch {
            last_seen: vec![u32::MAX; foon.objects().len()],
            held: FxHashSet::default(),
        };
        for u in foon.unit_ids() {
            required_inputs(&foon, &utensil, u, &mut required, &mut scratch);
        }
        let consumers = consumers_of(&foon, &required);
        // Rates by motion symbol, looked up once per motion, not per unit.
        let mut rate_of: Vec<Option<f64>> = vec![None; foon.names.len()];
        let mut unknown_motions = Vec::new();
        let success = foon
            .units()
            .iter()
            .map(|u| {
                // A unit's own robot rate (FOON_API's motion line) comes first.
                if let Some(r) = u.note.as_deref().and_then(|n| note_rates(n).robot) {
                    return r;
                }
                *rate_of[u.motion.index()].get_or_insert_with(|| {
                    let name = foon.names.resolve(u.motion);
                    motions.rates.get(name).copied().unwrap_or_else(|| {
                        unknown_motions.push(name.to_string());
                        UNKNOWN_MOTION_RATE
                    })
                })
            })
            .collect();
        Problem {
            foon,
            in_kitchen,
            required,
            consumers,
            success,
            unknown_motions,
            kitchen_not_in_foon,
        }
    }

    /// The same problem with another kitchen: the units, required inputs
    /// and rates do not depend on it, so only the kitchen is matched anew.
    pub fn with_kitchen(&self, kitchen: &[ObjectSpec]) -> Problem {
        let (in_kitchen, kitchen_not_in_foon) =
            kitchen_flags(&self.foon, &ObjectWords::of_specs(kitchen));
        Problem {
            in_kitchen,
            kitchen_not_in_foon,
            ..self.clone()
        }
    }

    /// Whether the kitchen has object `o`.
    pub fn in_kitchen(&self, o: ObjId) -> bool {
        self.in_kitchen[o.index()]
    }

    /// The inputs that must be searched for: all inputs (each once) except a
    /// utensil that holds exactly one ingredient X when the unit also has X
    /// `in [that utensil]` as an input.
    pub fn required(&self, u: UnitId) -> &[ObjId] {
        self.required.row(u.index())
    }

    /// Units that require `o`.
    pub fn consumers(&self, o: ObjId) -> &[UnitId] {
        self.consumers.row(o.index())
    }

    /// Success rate of a unit's motion.
    pub fn success(&self, u: UnitId) -> f64 {
        self.success[u.index()]
    }

    /// Motions used by the FOON but missing from `motion.txt`, in order of
    /// first use; they get [`UNKNOWN_MOTION_RATE`].
    pub fn unknown_motions(&self) -> &[String] {
        &self.unknown_motions
    }

    /// Kitchen entries that match no FOON object (they cannot matter).
    pub fn kitchen_not_in_foon(&self) -> usize {
        self.kitchen_not_in_foon
    }
}

/// Which FOON objects the kitchen has, and how many of its entries match
/// none.
/// Per object, the units that require it.
fn consumers_of(foon: &Foon, required: &Csr<ObjId>) -> Csr<UnitId> {
    let mut pairs = Vec::with_capacity(required.len());
    for u in foon.unit_ids() {
        for &o in required.row(u.index()) {
            pairs.push((o.0, u));
        }
    }
    Csr::from_pairs(foon.objects().len(), &pairs)
}

fn kitchen_flags(foon: &Foon, kitchen: &ObjectWords) -> (Vec<bool>, usize) {
    let mut in_kitchen = vec![false; foon.objects().len()];
    let mut not_in_foon = 0;
    let mut matcher = kitchen::Matcher::new(foon);
    for entry in kitchen.entries() {
        match matcher.find(entry) {
            Some(id) => in_kitchen[id.index()] = true,
            None => not_in_foon += 1,
        }
    }
    (in_kitchen, not_in_foon)
}

/// What [`required_inputs`] reuses from one unit to the next, so that a
/// unit costs time linear in its inputs however many it has.
struct Scratch {
    /// The last unit that listed each object as an input (`u32::MAX`: none).
    last_seen: Vec<u32>,
    /// The (label, container) of a wide unit's inputs that are in something.
    held: FxHashSet<(Sym, Sym)>,
}

/// Units with more inputs than this look their inputs up in a table instead
/// of scanning them for each utensil (fewer is faster scanned).
const SCAN_INPUTS: usize = 16;

/// Appends the required inputs of `u` to `out` as its next row.
fn required_inputs(
    foon: &Foon,
    utensil: &[bool],
    u: UnitId,
    out: &mut Csr<ObjId>,
    s: &mut Scratch,
) {
    let inputs = foon.inputs(u);
    let mut held_built = false;
    for &a in inputs {
        // An input listed twice counts once; its second listing would be
        // judged as the first was.
        if std::mem::replace(&mut s.last_seen[a.index()], u.0) == u.0 {
            continue;
        }
        let obj = foon.object(a);
        let held_alongside = utensil[obj.label().index()] && obj.ingredients().len() == 1 && {
            let held = (obj.ingredients()[0], obj.label());
            if inputs.len() <= SCAN_INPUTS {
                inputs.iter().any(|&b| {
                    let other = foon.object(b);
                    (other.label(), other.container()) == (held.0, Some(held.1))
                })
            } else {
                if !held_built {
                    s.held.clear();
                    s.held.extend(inputs.iter().filter_map(|&b| {
                        let other = foon.object(b);
                        other.container().map(|c| (other.label(), c))
                    }));
                    held_built = true;
                }
                s.held.contains(&held)
            }
        };
        if !held_alongside {
            out.push(a);
        }
    }
    out.end_row();
}
