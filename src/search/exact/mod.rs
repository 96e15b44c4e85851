//! Exact optimum: the executable tree of least cost under a [`cost`]
//! function, by implicit hitting sets ([`optimal`], [`hitting_set`]) over
//! the goal's delete-free task ([`relaxed`]).

pub mod cost;
mod hitting_set;
pub mod optimal;
