//! `foon menu`: every dish the kitchen can make, and the ones it cannot.

use super::args::DataArgs;
use super::exit::Done;
use super::out::Out;
use clap::{Args, ValueEnum};
use foon::Dishes;
use foon::Error;
use foon::print::kitchen;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum Format {
    /// The dishes that can be made (units, probability), then those that cannot (additions).
    #[value(alias = "table")]
    Text,
    /// Every dish in full: the optimal tree's steps, or why not and the fewest additions.
    Report,
    /// One JSON object per dish and line.
    Json,
}

#[derive(Args)]
pub struct MenuArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Every finished dish of the FOON (made by some unit, required by none, not a container or utensil) instead of the goal list.
    #[arg(long)]
    all: bool,
    /// What to print: the table, every dish in full, or one JSON object per dish.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
}

pub fn run(a: MenuArgs, out: &mut Out) -> Result<Done, Error> {
    let data = super::exit::leak_until_exit(a.data.load()?);
    let p = &data.problem;
    let dishes = if a.all {
        Dishes::Finished
    } else {
        Dishes::Goals
    };
    let mut bar: Option<foon::print::term::Progress> = None;
    let menu = data.menu_watched(dishes, &mut |done, total, dish| {
        bar.get_or_insert_with(|| foon::print::term::Progress::new(total))
            .update(done, dish)
    });
    if let Some(b) = &mut bar {
        b.finish();
    }
    match a.json.or(Format::Json, a.format) {
        Format::Text => out.print(&kitchen::menu_table(p, &menu))?,
        Format::Report => out.print(&kitchen::menu_report(p, &menu))?,
        Format::Json => {
            for d in &menu.dishes {
                out.json_line(&kitchen::dish_json(p, d))?;
            }
        }
    }
    Ok(Done::Yes)
}
