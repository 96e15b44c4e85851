//! `foon merge`: subgraphs into one universal FOON.

use super::args::{ReadArgs, inputs, warn_skipped};
use super::exit::Done;
use super::out::{Out, warn_raw};
use clap::Args;
use foon::Error;
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Args)]
pub struct MergeArgs {
    /// Subgraph files, or directories whose .txt and .json files are read in name order.
    #[arg(required = true, value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// The universal FOON to write (plain dialect; replaced atomically).
    #[arg(short, long, value_name = "FILE")]
    out: PathBuf,
    #[command(flatten)]
    read: ReadArgs,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
}

/// Inputs this large get a progress indication (on a terminal only).
const PROGRESS_FILES: usize = 100;
const PROGRESS_BYTES: u64 = 16 << 20;

pub fn run(a: MergeArgs, out: &mut Out) -> Result<Done, Error> {
    super::out::warn_passed_over(&a.inputs, 1);
    let show = std::io::stderr().is_terminal();
    let mut shown = false;
    let merged = foon::merge_into(&inputs(&a.inputs), &a.out, a.read.options(), |p| {
        if show && (p.files >= PROGRESS_FILES || p.bytes >= PROGRESS_BYTES) {
            warn_raw(&format!("\r{}", foon::print::authoring::progress(&p)));
            shown = true;
        }
    });
    if shown {
        warn_raw("\n");
    }
    let (summary, reads) = merged?;
    warn_skipped(&reads);
    if a.format.json() {
        out.json_line(&summary)?;
    } else {
        out.print(&foon::print::authoring::merge_summary(
            &summary,
            &a.out.display().to_string(),
        ))?;
    }
    Ok(Done::Yes)
}
