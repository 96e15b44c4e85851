//! `foon lint`: the defects of a FOON.

use super::args::{ReadArgs, inputs, warn_skipped};
use super::exit::Done;
use super::out::{Out, warn_line};
use clap::Args;
use foon::{Error, Input, Inputs};
use std::path::PathBuf;

#[derive(Args)]
pub struct LintArgs {
    /// FOON files or directories (read as one FOON) [default: FOON.txt in --data].
    #[arg(value_name = "FILES-OR-DIRS")]
    inputs: Vec<PathBuf>,
    /// Directory holding FOON.txt, kitchen.json, motion.txt, utensils.txt.
    #[arg(long, value_name = "DIR")]
    data: Option<PathBuf>,
    /// The kitchen (enables the unobtainable-object check).
    #[arg(long, value_name = "FILE")]
    kitchen: Option<PathBuf>,
    /// Motion success rates (enables the unknown-motion check).
    #[arg(long, value_name = "FILE")]
    motions: Option<PathBuf>,
    /// Utensil labels (for the utensil rule of required inputs).
    #[arg(long, value_name = "FILE")]
    utensils: Option<PathBuf>,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
    /// Findings are an error: exit with status 1 when there are any.
    #[arg(long)]
    deny: bool,
    /// List every finding in the text (it lists at most 20 of each kind; --json has them all).
    #[arg(long)]
    all: bool,
    #[command(flatten)]
    read: ReadArgs,
}

/// Findings under `--deny` are a "no".
pub fn run(a: LintArgs, out: &mut Out) -> Result<Done, Error> {
    let one = |p: &Option<PathBuf>| p.clone().map(Input::from_arg);
    let report = foon::lint(&Inputs {
        dir: a.data.clone(),
        foon: inputs(&a.inputs),
        kitchen: one(&a.kitchen),
        motions: one(&a.motions),
        utensils: one(&a.utensils),
        read: a.read.options(),
        ..Inputs::default()
    })?;
    warn_skipped(&report.reads);
    for note in &report.notes {
        warn_line(&format!("note: {note}"));
    }
    if a.format.json() {
        out.json_pretty(&foon::print::authoring::lint_json(&report.findings))?;
    } else {
        out.print(&foon::print::authoring::lint(&report.findings, a.all))?;
    }
    Ok(if a.deny && !report.findings.is_empty() {
        Done::No
    } else {
        Done::Yes
    })
}
