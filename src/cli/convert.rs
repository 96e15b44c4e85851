//! `foon convert`: a FOON from one written form to another.

use super::args::{ReadArgs, warn_skipped};
use super::exit::Done;
use super::out::{Out, warn_line};
use clap::Args;
use foon::ConvertFormat;
use foon::{Error, Input};
use std::path::PathBuf;

#[derive(Args)]
pub struct ConvertArgs {
    /// The FOON to convert (plain, ID'd or JSON; told apart by content; - for standard input).
    #[arg(value_name = "INPUT")]
    input: PathBuf,
    /// Where to write (atomically); standard output without it.
    #[arg(short, long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Output format: plain, ided, json or lab-json (the lab's FOON_API form) [default: json for a .json FILE, else plain].
    #[arg(long, visible_alias = "format", value_name = "plain|ided|json|lab-json", value_parser = parse_format)]
    to: Option<ConvertFormat>,
    /// The same as --to json.
    #[arg(long, conflicts_with = "to")]
    json: bool,
    /// Leave out the `# source: FILE:LINE` comments in text output.
    #[arg(long)]
    no_sources: bool,
    #[command(flatten)]
    read: ReadArgs,
}

fn parse_format(s: &str) -> Result<ConvertFormat, String> {
    s.parse()
}

pub fn run(a: ConvertArgs, out: &mut Out) -> Result<Done, Error> {
    let json = a.json.then_some(ConvertFormat::Json);
    let format = json
        .or(a.to)
        .or_else(|| a.out.as_deref().map(ConvertFormat::for_path))
        .unwrap_or(ConvertFormat::Plain);
    let (text, reads) = foon::convert(
        &Input::from_arg(a.input.clone()),
        a.out.as_deref(),
        format,
        !a.no_sources,
        a.read.options(),
    )?;
    warn_skipped(&reads);
    match (text, &a.out) {
        (Some(text), _) => out.print(&text)?,
        (None, Some(path)) => warn_line(&format!("wrote {}", path.display())),
        (None, None) => {}
    }
    Ok(Done::Yes)
}
