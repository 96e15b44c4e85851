//! `foon export pddl`: a goal as a planning task.

use super::args::{DataArgs, GoalArgs};
use super::exit::Done;
use super::out::Out;
use clap::{Args, Subcommand};
use foon::Error;
use foon::format::pddl::Form;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum ExportCommand {
    /// Write DIR/domain.pddl and DIR/problem.pddl: the units relevant to the goal as actions of cost 1.
    Pddl(PddlArgs),
}

#[derive(Args)]
pub struct PddlArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalArgs,
    /// Directory to write domain.pddl and problem.pddl into (created if missing).
    #[arg(short, long, value_name = "DIR")]
    out: PathBuf,
    /// Also delete the inputs a unit changes (those not among its outputs).
    #[arg(long)]
    consume: bool,
    #[command(flatten)]
    format: super::json_flag::TextOrJsonArgs,
}

pub fn run(a: PddlArgs, out: &mut Out) -> Result<Done, Error> {
    let data = super::exit::kept_to_exit(a.data.load()?);
    let (goal, _) = a.goal.resolve(data)?;
    let form = if a.consume {
        Form::Consume
    } else {
        Form::DeleteFree
    };
    let w = data.export_pddl(goal, form, &a.out)?;
    let cannot_make = data.cannot_make(goal);
    if a.format.json() {
        let j = serde_json::json!({
            "domain": w.domain.display().to_string(),
            "problem": w.problem.display().to_string(),
            "form": form.name(),
            "actions": w.actions,
            "propositions": w.propositions,
            "cannot_make": cannot_make,
        });
        out.line(&j.to_string())?;
        return Ok(Done::Yes);
    }
    out.line(&format!(
        "wrote {} and {} ({} form): {}, {}",
        w.domain.display(),
        w.problem.display(),
        form.name(),
        foon::emit::human::count(w.actions, "action"),
        foon::emit::human::count(w.propositions, "proposition")
    ))?;
    if cannot_make {
        out.line(
            "note: the goal cannot be made from this kitchen; a complete planner proves this task unsolvable",
        )?;
    }
    Ok(Done::Yes)
}
