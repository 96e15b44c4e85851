//! FOON text, both dialects: the one-pass [`read`]er (and its two-thread
//! form, [`piped`], for large files) and the [`write`]r.

mod piped;
pub mod read;
pub mod write;

pub use read::{
    Dialect, FileSummary, OnBadUnit, SOURCE_COMMENT, parse_source_comment, read_foon,
    read_foon_piped, read_foon_str, read_foon_with,
};
pub use write::*;
