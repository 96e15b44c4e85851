//! Approximate retrieval: a task tree for a recipe the FOON does not hold.
//! The FOON's finished dishes most like the request are found
//! ([`dishes`]), each one's optimal executable tree is retrieved with the
//! exact search and adapted to the request ([`adapt`]): objects substituted
//! by the requested ingredients they resemble, sub-trees spliced in for
//! requested ingredients the dish lacks, the dish's extras dropped unless a
//! unit needs them. Every adapted tree is checked executable by the same
//! simulation as every other tree, from the kitchen in which the requested
//! ingredients stand where the objects they replace stood ([`engine`]).

pub mod adapt;
pub mod asked_peeled;
pub mod asked_state;
pub mod binder;
pub mod body;
pub mod broth_after_fry;
pub mod carried;
pub mod category;
pub mod celery_rib;
pub mod cold_egg;
pub mod cold_soup;
pub mod cooked_state;
pub mod cooking_water;
pub mod curd_cheese;
pub mod custard;
pub mod cut_first;
pub mod dishes;
pub mod donor_states;
pub mod engine;
pub mod fresh;
pub mod fry_first;
pub mod garnish;
pub mod grease;
pub mod heated;
pub mod idle_spread;
pub mod idle_steps;
pub mod in_pieces;
pub mod joining;
pub mod kept_contents;
pub mod kept_whole;
pub mod made_of_asked;
pub mod mash;
pub mod mix_base;
pub mod moved_join;
pub mod own_grain;
pub mod peel;
pub mod peel_first;
pub mod poured_sauce;
pub mod preserved;
pub mod ready_mix;
pub mod request;
pub mod rind_seeds;
pub mod salad_butter;
pub mod sauce_on_egg;
pub mod simmer;
pub mod soft_cheese;
pub mod soup_dairy;
pub mod soup_liquid;
pub mod soup_noodle;
pub mod spice_root;
pub mod spread;
pub mod squash_puree;
pub mod substitute;
pub mod sweet_powder;
pub mod tap;
pub mod told_apart;
pub mod topping;
pub mod used_in_cooking;
pub mod vanilla_bean;
pub mod wash_water;
pub mod water_alone;
pub mod wrapper;
pub mod zest;

pub use engine::{Answer, Approximation, Approximator};
pub use request::Request;
pub use substitute::StandIns;

/// The similarity above which one label may stand for another: chosen on
/// the hand-labelled sample of `docs/approximate.md` (recipe ingredient →
/// FOON label), where it keeps the nearest label's precision high while
/// still matching most ingredients the FOON has a counterpart for.
pub const THRESHOLD: f32 = 0.75;

/// The similarity above which a FOON dish counts as of the requested type
/// (its label or one of its ingredients against the type's word).
pub const TYPE_THRESHOLD: f32 = 0.7;

/// How many candidate dishes are adapted and reported.
pub const CANDIDATES: usize = 6;
