//! `foon compile-vectors`: a word model (GloVe's text, or the compact
//! form) written as the table `approx --vectors` looks words up in without
//! reading it whole.

use super::exit::Done;
use super::out::Out;
use clap::Args;
use foon::Error;
use std::path::PathBuf;

#[derive(Args)]
pub struct CompileVectorsArgs {
    /// The word model: GloVe's text form (as scripts/install-vectors.sh writes it) or the compact form.
    #[arg(value_name = "VECTORS")]
    input: PathBuf,
    /// Where to write the table (atomically).
    #[arg(short, long, value_name = "FILE", required = true)]
    out: PathBuf,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
}

pub fn run(a: CompileVectorsArgs, out: &mut Out) -> Result<Done, Error> {
    let c = foon::compile_vectors(&a.input, &a.out)?;
    if a.format.json() {
        out.json_line(&c)?;
    } else {
        out.line(&format!(
            "wrote {}: {} words of {} dimensions, {} bytes",
            c.out, c.words, c.dims, c.bytes
        ))?;
    }
    Ok(Done::Yes)
}
