//! `foon stats`: what a FOON holds, counted and ranked.

use super::args::{ReadArgs, inputs, warn_skipped};
use super::exit::Done;
use super::out::Out;
use clap::Args;
use foon::Error;
use std::path::PathBuf;

#[derive(Args)]
pub struct StatsArgs {
    /// FOON files or directories (read as one FOON).
    #[arg(required = true, value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// How many entries in each ranking.
    #[arg(long, default_value = "10")]
    top: usize,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
    #[command(flatten)]
    read: ReadArgs,
}

pub fn run(a: StatsArgs, out: &mut Out) -> Result<Done, Error> {
    let (s, reads) = foon::stats(&inputs(&a.inputs), a.top, a.read.options())?;
    warn_skipped(&reads);
    if a.format.json() {
        out.json_pretty(&s)?;
    } else {
        out.print(&foon::print::authoring::stats(&s))?;
    }
    Ok(Done::Yes)
}
