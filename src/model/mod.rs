//! What a FOON is: [`object`]s in a state, the [`graph`] of functional
//! units, the retrieval [`problem`] (a FOON with a kitchen, utensils and
//! motion rates), [`tree`]s and their executability, [`goal`] lookup and
//! unit [`select`]ion.

pub mod goal;
pub mod graph;
pub mod level;
pub mod lists;
pub mod object;
mod object_forms;
mod object_index;
pub mod prices;
pub mod problem;
pub mod rates;
pub mod select;
pub mod tree;
