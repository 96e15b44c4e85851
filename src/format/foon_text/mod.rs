//! FOON text, both dialects: the one-pass reader ([`mod@read`]) and the
//! writer ([`mod@write`]). The
//! reader's parts: the text a run of whole lines at a time (`chunks`), the
//! blocks and lines already read (`blocks`, `line_table`), and the step from
//! blocks to the graph's objects (`resolve`).

mod blocks;
mod chunks;
mod line_table;
pub mod links;
pub mod read;
mod resolve;
pub mod write;

pub use links::LINK_COMMENT;
pub use read::{
    Dialect, FileSummary, OnBadUnit, SOURCE_COMMENT, read_foon, read_foon_str, read_foon_with,
};
pub use write::*;
