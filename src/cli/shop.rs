//! `foon shop`: the fewest (or cheapest) objects to add to the kitchen so
//! that every goal can be made, and the tree that uses them.

use super::args::DataArgs;
use super::exit::Done;
use super::goals::GoalsArgs;
use super::out::Out;
use clap::{Args, ValueEnum};
use foon::Shopping;
use foon::print::kitchen;
use foon::{Error, Input};
use std::path::PathBuf;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum Format {
    /// What to buy and the tree's steps as `#` comments, then the tree as FOON text.
    Text,
    /// One JSON object.
    Json,
}

#[derive(Args)]
pub struct ShopArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goals: GoalsArgs,
    /// Prices or effort per object: WHAT<TAB>price per line, WHAT a label, an object as JSON, or * (every other object; 1 by default).
    #[arg(long, value_name = "FILE")]
    prices: Option<PathBuf>,
    /// What to print: the list and the tree as text, or one JSON object.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
}

/// No list that makes the goals possible is a "no".
pub fn run(a: ShopArgs, out: &mut Out) -> Result<Done, Error> {
    let data = super::exit::leak_until_exit(a.data.load()?);
    let prices = match &a.prices {
        Some(path) => foon::read_prices(&Input::from_arg(path.clone()))?,
        None => Default::default(),
    };
    let list = data.shop(&a.goals.goals()?, &prices)?;
    let p = &data.problem;
    match a.json.or(Format::Json, a.format) {
        Format::Text => out.print(&kitchen::shop_text(p, &list))?,
        Format::Json => out.json_pretty(&kitchen::shop_json(p, &list))?,
    }
    Ok(match list.shopping {
        Shopping::Buy(_) => Done::Yes,
        Shopping::Impossible | Shopping::TooLarge => Done::No,
    })
}
