//! `foon search --goal A --goal B …`: one tree for a meal.

use super::args::DataArgs;
use super::exit::Done;
use super::out::{Out, warn};
use super::search::{Format, HowArgs};
use foon::MealOutcome;
use foon::{Algorithm, Error, Goal};
use foon::{print, print::kitchen};

/// Prints the meal's tree; a meal with a goal that cannot be made is a
/// "no".
pub fn run(
    data: &DataArgs,
    how: &HowArgs,
    algorithm: Algorithm,
    goals: &[Goal],
    format: Format,
    out: &mut Out,
) -> Result<Done, Error> {
    let mode = how.mode(&[algorithm])?;
    let data = super::exit::leak_until_exit(data.load_with_costs(how.costs.as_ref())?);
    let p = &data.problem;
    let row = data.meal(goals, algorithm, mode)?;
    let done = match row.outcome {
        MealOutcome::Tree { .. } => Done::Yes,
        MealOutcome::CannotMake(_) => Done::No,
    };
    match (format, &row.outcome) {
        (Format::Json, _) => out.json_pretty(&kitchen::meal_json(p, &row))?,
        (Format::Text, _) => out.print(&kitchen::meal_text(p, &row))?,
        (_, MealOutcome::CannotMake(c)) => {
            let report = kitchen::meal_cannot_make(p, c);
            match format {
                Format::Foon => out.print(&print::text::commented(&report))?,
                _ => warn(&report),
            }
        }
        (Format::Foon, MealOutcome::Tree { found, verdict }) => {
            let mut text = String::new();
            foon::formats::foon_text::write_units(
                &p.foon,
                &print::display_units(&found.units, verdict),
                &mut text,
            );
            out.print(&text)?;
        }
        (Format::Dot | Format::Svg, MealOutcome::Tree { found, verdict }) => {
            let heading = format!(
                "meal: {}: {algorithm}, {} units",
                row.goals
                    .iter()
                    .map(|g| g.label.as_str())
                    .collect::<Vec<_>>()
                    .join(" + "),
                found.units.len()
            );
            let pic =
                print::picture::of_units(p, &print::display_units(&found.units, verdict), heading);
            out.print(&format.picture(&pic))?;
        }
    }
    Ok(done)
}
