//! The one loader: every command's inputs, resolved and read once. A FOON
//! comes from a file in any form, a directory of them, standard input or the
//! embedded example ([`files`]); the kitchen, goals, motions and utensils
//! beside it ([`dataset`]).

pub mod dataset;
pub mod files;
pub mod input;
pub mod tree;

pub use dataset::{Dataset, Fallback, File, Inputs};
pub use files::{FileRead, ReadOptions};
pub use input::Input;
pub use tree::{TreeFile, TreeForm, read_tree};
