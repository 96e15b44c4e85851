//! `foon search --human-steps M`: the tree and the steps handed to a
//! person that make every step most likely to succeed.

use super::args::DataArgs;
use super::exit::Done;
use super::out::Out;
use super::search::{Format, HowArgs, HumanArgs};
use foon::HumanOutcome;
use foon::print::kitchen;
use foon::{Algorithm, Error, Goal, Input};

/// Prints the best tree and assignment for M (and the curve with
/// `--human-sweep`); goals that cannot be made are a "no".
#[allow(clippy::too_many_arguments)]
pub fn run(
    data: &DataArgs,
    how: &HowArgs,
    algorithm: Option<Algorithm>,
    goals: &[Goal],
    m: usize,
    human: &HumanArgs,
    format: Format,
    out: &mut Out,
) -> Result<Done, Error> {
    if let Some(a) = algorithm.filter(|&a| a != Algorithm::MaxSuccess) {
        return Err(Error::Usage(format!(
            "--human-steps searches for the most likely tree (max-success), not {a}"
        )));
    }
    if how.paper {
        return Err(Error::Usage(
            "--human-steps is an exact search: it has no paper mode".into(),
        ));
    }
    let data = super::exit::leak_until_exit(data.load()?);
    let p = &data.problem;
    let human_rates = match &human.human_rates {
        Some(path) => Some(foon::read_human_rates(&Input::from_arg(path.clone()))?),
        None => None,
    };
    let rates = data.rates(human_rates.as_ref());
    let plan = data.human_steps(goals, &rates, m)?;
    let done = match plan.outcome {
        HumanOutcome::Sweep(_) => Done::Yes,
        HumanOutcome::CannotMake(_) => Done::No,
    };
    let curve = human.human_sweep;
    match format {
        Format::Json => out.json_pretty(&kitchen::human_json(p, &rates, &plan, curve))?,
        Format::Text => out.print(&kitchen::human_text(p, &rates, &plan, curve))?,
        Format::Foon => match plan.last() {
            Some((a, verdict)) => {
                let order = foon::print::display_units(&a.units, verdict);
                let mut text = String::new();
                foon::formats::foon_text::write_units(&p.foon, &order, &mut text);
                out.print(&text)?;
            }
            None => out.print(&kitchen::human_text(p, &rates, &plan, curve))?,
        },
        Format::Dot | Format::Svg => {
            return Err(Error::Usage(
                "--human-steps prints text, foon or json".into(),
            ));
        }
    }
    Ok(done)
}
