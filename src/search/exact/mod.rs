//! Exact optimum: the executable tree of least cost under a [`cost`]
//! function, by implicit hitting sets ([`optimal`]) over the goal's
//! delete-free task ([`crate::search::relaxed`]).

pub mod cost;
pub(crate) mod hitting_set;
pub mod human;
pub mod optimal;
pub(crate) mod reduce;
