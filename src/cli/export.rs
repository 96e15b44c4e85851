//! `foon export pddl`: a goal as a planning task.

use super::args::{DataArgs, GoalArgs};
use super::exit::Done;
use super::out::Out;
use clap::{Args, Subcommand};
use foon::Error;
use foon::formats::pddl::Form;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum ExportCommand {
    /// Write DIR/domain.pddl and DIR/problem.pddl: the units relevant to the goal as actions of cost 1.
    Pddl(PddlArgs),
    /// Print the goal's tree as a BehaviorTree.CPP v4 XML document: one FoonUnit action per unit, Sequence and Parallel by dependency.
    Bt(BtArgs),
}

#[derive(Args)]
pub struct BtArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: super::goals::GoalsArgs,
    /// The algorithm whose tree is exported [default: optimal].
    #[arg(long, short, value_parser = super::search::parse_algorithm)]
    algorithm: Option<foon::Algorithm>,
    /// Leave out the ports (unit, motion, inputs, outputs): only each action's name, for bindings that register actions without ports.
    #[arg(long)]
    no_ports: bool,
    /// What to print: the behavior tree is an XML document.
    #[arg(long, value_enum, default_value = "xml")]
    format: BtFormat,
    /// Write the document to FILE (whole or not at all) instead of standard output.
    #[arg(short, long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Copy, Clone, clap::ValueEnum)]
enum BtFormat {
    /// BehaviorTree.CPP v4's XML.
    Xml,
}

/// Prints the document; goals that cannot be made are a "no".
pub fn run_bt(a: BtArgs, out: &mut Out) -> Result<Done, Error> {
    let goals = a.goal.goals()?;
    let data = super::exit::leak_until_exit(a.data.load()?);
    let algorithm = a.algorithm.unwrap_or(foon::Algorithm::Optimal);
    match data.export_bt(&goals, algorithm, !a.no_ports)? {
        Some(xml) => {
            let BtFormat::Xml = a.format;
            match &a.out {
                Some(path) => foon::write_report(path, &xml)?,
                None => out.print(&xml)?,
            }
            Ok(Done::Yes)
        }
        None => {
            super::out::warn("the goals cannot be made: no tree to export");
            Ok(Done::No)
        }
    }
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
    let data = super::exit::leak_until_exit(a.data.load()?);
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
        foon::print::readable::count(w.actions, "action"),
        foon::print::readable::count(w.propositions, "proposition")
    ))?;
    if cannot_make {
        out.line(
            "note: the goal cannot be made from this kitchen; a complete planner proves this task unsolvable",
        )?;
    }
    Ok(Done::Yes)
}
