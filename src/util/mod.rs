//! The lowest layer: compact tables ([`csr`]), interned strings
//! ([`intern`]), whole-or-nothing file writes ([`atomic_write`]), bounded
//! reads ([`bounded`]), sets of dense ids as bits ([`marks`]), memory limits ([`limits`]), Ctrl-C ([`interrupt`])
//! and the words of messages ([`words`]: plurals, bounded lists). Nothing here knows what a
//! FOON is.

pub mod atomic_write;
pub mod bounded;
pub mod csr;
pub mod intern;
pub mod interrupt;
pub mod limits;
pub mod marks;
pub mod scc;
pub mod words;
