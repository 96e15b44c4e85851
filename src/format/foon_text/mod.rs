//! FOON text, both dialects: the one-pass reader ([`mod@read`]) and the
//! writer ([`mod@write`]). The reader's parts: the text a run of whole
//! lines at a time (`chunks`), and the step from the objects read to the
//! graph's objects (`resolve`).

mod chunks;
pub mod links;
pub mod read;
mod resolve;
pub mod write;

pub use links::{LINK_COMMENT, parse_link_comment};
pub use read::{
    Dialect, FileSummary, OnBadUnit, SOURCE_COMMENT, parse_source_comment, read_foon,
    read_foon_str, read_foon_with,
};
pub use write::*;
