//! A word model compiled into the table that `--vectors` looks words up in
//! without reading it whole ([`crate::similar::vector_table`]).

use crate::error::Result;
use crate::similar::WordVectors;
use crate::util::limits::MemoryLimit;
use std::path::Path;

/// What [`compile_vectors`] wrote.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct CompiledVectors {
    /// The table written.
    pub out: String,
    /// The words it holds (each once: a word repeated in the text is kept
    /// at its first line, as the text's reader keeps it).
    pub words: usize,
    /// The dimensions of each vector.
    pub dims: usize,
    /// The table's size.
    pub bytes: u64,
}

/// Reads the model `input` (GloVe's text or the compact form) within what
/// this machine has available and writes it to `out` as a table, whole or
/// not at all.
pub fn compile_vectors(input: &Path, out: &Path) -> Result<CompiledVectors> {
    compile_vectors_within(input, out, MemoryLimit::of_machine())
}

/// [`compile_vectors`] within `limit` (none: no memory check).
pub fn compile_vectors_within(
    input: &Path,
    out: &Path,
    limit: Option<MemoryLimit>,
) -> Result<CompiledVectors> {
    let model = WordVectors::load_within(input, limit)?;
    let shown = out.display().to_string();
    if let Some(l) = limit {
        // The table is made whole before it is written, beside the model.
        let need = model.len() as u64 * (model.dims() as u64 * 4 + 24);
        l.check_room(&format!("{shown}: compiling the word vectors"), need)?;
    }
    let bytes = model.to_table()?;
    crate::util::atomic_write::write_atomic(out, &bytes)?;
    Ok(CompiledVectors {
        out: shown,
        words: model.len(),
        dims: model.dims(),
        bytes: bytes.len() as u64,
    })
}
