//! `foon shape`: the figures the generator imitates.

use super::args::ShapeDataArgs;
use super::exit::Done;
use super::out::Out;
use clap::Args;
use foon::Error;
use foon::print::table;

#[derive(Args)]
pub struct ShapeArgs {
    #[command(flatten)]
    data: ShapeDataArgs,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
}

pub fn run(a: ShapeArgs, out: &mut Out) -> Result<Done, Error> {
    // No motions are used: no warning about those the list lacks.
    let data = foon::Dataset::load(&a.data.data_args().inputs(None))?;
    super::args::warn_skipped(&data.reads);
    let s = data.shape()?;
    if a.format.json() {
        out.json_pretty(&s)?;
        return Ok(Done::Yes);
    }
    let mut rows = vec![vec!["figure".to_string(), "value".to_string()]];
    rows.extend(s.lines().into_iter().map(|(k, v)| vec![k.to_string(), v]));
    out.print(&table::aligned(&rows))?;
    Ok(Done::Yes)
}
