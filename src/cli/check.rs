//! `foon check --plan`: a planner's plan, read back and simulated.

use super::args::{DataArgs, GoalArgs};
use super::exit::Done;
use super::out::Out;
use clap::Args;
use foon::{Error, Input};
use std::path::PathBuf;

#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalArgs,
    /// The plan: one `(fu-<unit>-...)` action per line, `;` comments (Fast Downward's sas_plan).
    #[arg(long, value_name = "FILE")]
    plan: PathBuf,
}

/// A plan that does not run is a "no".
pub fn run(a: CheckArgs, out: &mut Out) -> Result<Done, Error> {
    let data = a.data.load()?;
    let (goal, _) = a.goal.resolve(&data)?;
    let plan = Input::from_arg(a.plan.clone());
    let r = data.check_plan(goal, &plan)?;
    out.print(&foon::emit::plan_check::check_result(
        &data.problem,
        &plan.name(),
        &r.steps,
        &r.check,
    ))?;
    Ok(if r.check.is_executable() {
        Done::Yes
    } else {
        Done::No
    })
}
