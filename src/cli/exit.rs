//! The exit policy, in one place: 0 when the command did what was asked, 1
//! for an answer that is "no" (a goal that cannot be made, a plan that does
//! not run, findings under `--deny`), 2 for bad input or usage, 130 when
//! Ctrl-C stopped the run; a closed standard output (`| head -1`) is a 0,
//! a failed one (a full disk) a 2. Errors are printed here, with the flags that fix
//! them where the library's message cannot name them.

use super::out::{is_closed_stdout, warn_line};
use foon::Error;
use foon::{GoalError, TooMany};
use std::process::ExitCode;

/// What a command that ran to the end found.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Done {
    /// What was asked for.
    Yes,
    /// A "no": exit status 1.
    No,
}

/// The exit status of a command's result, printing the error if any.
pub fn status(result: Result<Done, Error>) -> ExitCode {
    match result {
        Ok(Done::Yes) => ExitCode::SUCCESS,
        Ok(Done::No) => ExitCode::from(1),
        // The reader of standard output has gone (`| head -1`): it has what
        // it wanted, so this is no error and nothing is said.
        Err(e) if is_closed_stdout(&e) => ExitCode::SUCCESS,
        Err(e @ Error::Interrupted(_)) => {
            warn_line(&e.to_string());
            ExitCode::from(foon::interrupt::EXIT_STATUS)
        }
        Err(e) => {
            warn_line(&format!("error: {}", message(&e)));
            ExitCode::from(2)
        }
    }
}

/// How a goal is named, for a goal that could not be found.
const GOAL_HINT: &str = "(--goal takes a label of the goal list or of a dish the FOON makes; --goal-json '{\"label\": …, \"states\": […]}' gives any object in full)";

/// The error's message, with the flag that answers it.
fn message(e: &Error) -> String {
    match e {
        Error::Goal(g @ GoalError::Ambiguous { .. }) => {
            foon::print::goal_error::text(g, Some("--goal-json"))
        }
        // A FOON without units has no goal to offer.
        Error::Goal(g @ GoalError::EmptyFoon { .. }) => g.to_string(),
        Error::Goal(g) => format!("{g}\n{GOAL_HINT}"),
        Error::TooBig {
            what: TooMany::UnitsToDraw,
            count,
            limit,
        } => format!(
            "{} to draw, more than --max-units {limit}: choose some with --unit-range or --around LABEL --radius N",
            foon::print::readable::count(*count, "unit")
        ),
        Error::TooBig {
            what: TooMany::FaultsToRepair,
            count,
            limit,
        } => format!(
            "{} in the tree, more than the {limit} that --repair takes (see docs/limits.md): check it without --repair, or repair it in parts",
            foon::print::readable::count(*count, "fault")
        ),
        Error::Parse(p) if p.in_unit => {
            format!("{p} (--skip-bad-units leaves such units out, with a warning each)")
        }
        _ => e.to_string(),
    }
}

/// `value`, kept until the process exits instead of freed when the command
/// returns: a loaded FOON is tens of thousands of allocations, and freeing
/// them one by one just before the process ends (which frees everything at
/// once) was a tenth of a short command's time. Only for a command's own
/// data, which lives until it ends anyway; never in `serve`.
pub fn leak_until_exit<T>(value: T) -> &'static T {
    Box::leak(Box::new(value))
}
