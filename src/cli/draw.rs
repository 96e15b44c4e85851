//! `foon draw`: a picture of a small FOON or of part of one.

use super::args::PictureDataArgs;
use super::exit::Done;
use super::out::Out;
use clap::{Args, ValueEnum};
use foon::{Error, Selection};
use foon::{print::picture::dot, print::picture::svg};

#[derive(Copy, Clone, Debug, ValueEnum)]
enum PictureFormat {
    /// An SVG picture, laid out by foon itself.
    Svg,
    /// A Graphviz DOT graph (Graphviz lays it out).
    Dot,
}

#[derive(Args)]
pub struct DrawArgs {
    #[command(flatten)]
    data: PictureDataArgs,
    /// Only units START-END (unit ids, inclusive), e.g. one recipe's units.
    #[arg(long, value_name = "START-END", conflicts_with = "around")]
    unit_range: Option<String>,
    /// Only the units within --radius steps of objects with this label.
    #[arg(long, value_name = "LABEL")]
    around: Option<String>,
    /// Steps from the --around object: 1 = units that use or make it.
    #[arg(long, default_value_t = 1, requires = "around")]
    radius: u32,
    /// Refuse to draw more units than this (a bigger picture is unreadable).
    #[arg(long, default_value_t = 150)]
    max_units: usize,
    /// What to print: an SVG picture laid out by foon, or a Graphviz DOT graph.
    #[arg(long, value_enum, default_value = "svg")]
    format: PictureFormat,
}

pub fn run(a: DrawArgs, out: &mut Out) -> Result<Done, Error> {
    let data = super::exit::leak_until_exit(a.data.data_args().load()?);
    let selection = match (&a.unit_range, &a.around) {
        (Some(r), _) => Selection::Range(r.clone()),
        (None, Some(label)) => Selection::Around {
            label: label.clone(),
            radius: a.radius,
        },
        (None, None) => Selection::All,
    };
    let pic = data.draw(&selection, a.max_units)?;
    match a.format {
        PictureFormat::Svg => out.print(&svg::picture(&pic))?,
        PictureFormat::Dot => out.print(&dot::picture(&pic))?,
    }
    Ok(Done::Yes)
}
