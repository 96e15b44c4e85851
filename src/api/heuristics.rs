//! What a new search strategy needs: a score over candidate units and a
//! registry entry naming it, run with [`crate::retrieve_spec`]; the paper's
//! greedy search under any score; and the sound strategies' backtracking
//! AND/OR search under any order of candidates.

pub use crate::search::heuristics::{CandidateScore, FewestInputs, Rate};
pub use crate::search::paper::greedy::retrieve as greedy;
pub use crate::search::registry::{Family, Spec};
pub use crate::search::sound::andor::{CandidateOrder, Search as AndOrSearch};
