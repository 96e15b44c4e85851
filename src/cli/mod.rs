//! The `foon` command: argument definitions (the only place that knows flag
//! names), one file per command, and one exit policy ([`exit`]). Every
//! command parses its arguments, calls the library, and prints through one
//! writer ([`out`]).

mod alloc;
mod approx;
mod args;
mod check;
mod compile_vectors;
mod consolidate;
mod convert;
mod draw;
mod exit;
mod experiment;
mod export;
mod flags_dump;
mod generate;
mod goals;
mod human;
mod json_flag;
mod lint;
mod meal;
mod menu;
mod merge;
mod out;
mod schedule;
mod search;
#[cfg(feature = "serve")]
mod serve;
mod shape;
mod shop;
mod stats;

pub use alloc::CommandAlloc;
use clap::{CommandFactory, Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "foon",
    version,
    about = "Task-tree retrieval in a functional object-oriented network"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Retrieve the task tree of one goal (or one tree for several: a meal) and print it.
    Search(search::SearchArgs),
    /// Run every goal with every algorithm and print the table.
    Experiment(experiment::ExperimentArgs),
    /// Merge subgraphs (files or directories, either dialect or JSON) into a universal FOON.
    Merge(merge::MergeArgs),
    /// Convert a FOON between the plain dialect, the ID'd dialect and JSON.
    Convert(convert::ConvertArgs),
    /// Count the units, objects, motions and states of a FOON and rank them.
    Stats(stats::StatsArgs),
    /// Report the defects of a FOON: self-requiring and duplicate units, unobtainable objects, similar labels, unknown motions.
    Lint(lint::LintArgs),
    /// Draw a small FOON, a range of its units, or the units around an object.
    Draw(draw::DrawArgs),
    /// Write a goal for other tools: a planning task (`export pddl`), a behavior tree (`export bt`).
    #[command(subcommand)]
    Export(export::ExportCommand),
    /// Check a planner's plan (sas_plan, --plan) or a task tree written elsewhere (--tree): read it, simulate it, report its faults.
    Check(check::CheckArgs),
    /// Merge candidate task trees for a recipe (or a folder of candidate sets) into the cheapest executable tree.
    Consolidate(consolidate::ConsolidateArgs),
    /// Write a synthetic universal FOON with the shape of the real one.
    Generate(generate::GenerateArgs),
    /// Print the shape of a FOON: the figures the generator imitates.
    Shape(shape::ShapeArgs),
    /// Every dish the kitchen can make (optimal tree, probability), and the ones it cannot (fewest additions).
    Menu(menu::MenuArgs),
    /// The fewest (or cheapest) objects to add to the kitchen so that every goal can be made, and the tree.
    Shop(shop::ShopArgs),
    /// Serve a local web page to pick a goal and a kitchen and see the tree (and the JSON API under /api/).
    #[cfg(feature = "serve")]
    Serve(serve::ServeArgs),
    /// Who does which unit, and when: the schedule over a few agents (robot and person, two arms) with the least makespan, exact, over every tree.
    Schedule(schedule::ScheduleArgs),
    /// A task tree for a recipe the FOON does not hold, adapted from its most similar dishes.
    Approx(approx::ApproxArgs),
    /// Write a word model (GloVe's text) as the table `approx --vectors` looks words up in without reading it whole.
    CompileVectors(compile_vectors::CompileVectorsArgs),
    /// Every command and its flags as JSON lines (for tests/cli_flags.rs).
    #[command(hide = true)]
    CliFlags,
}

/// Parses the command line, runs the command, and turns its result into
/// the exit status.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_or_help(&e),
    };
    if let Err(e) = foon::interrupt::install() {
        out::warn_line(&format!(
            "warning: {e}; Ctrl-C will end the process at once"
        ));
    }
    let mut o = out::Out::stdout();
    let result = run(cli.command, &mut o);
    let flushed = o.flush();
    exit::status(match (result, flushed) {
        (Ok(_), Err(e)) => Err(e),
        (result, _) => result,
    })
}

/// Prints clap's help, version or usage error, and its status; as every
/// other output, help that cannot be written (`--help > /dev/full`) is an
/// error (status 2), and into a closed pipe a quiet end (clap's own exit
/// dropped the failure and ended with 0).
fn usage_or_help(e: &clap::Error) -> ExitCode {
    // clap quotes an argument whole (`invalid value '…' for '--algorithm'`):
    // a long one is cut as every message cuts an input.
    let long: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .flat_map(|a| {
            let value = a.split_once('=').map(|(_, v)| v.to_string());
            std::iter::once(a).chain(value)
        })
        .filter(|a| a.chars().nth(foon::print::QUOTE_CHARS).is_some())
        .collect();
    if e.use_stderr() && !long.is_empty() {
        let mut text = e.render().to_string();
        for a in &long {
            text = text.replace(a.as_str(), &foon::print::excerpt(a));
        }
        out::warn_line(text.trim_end());
        return ExitCode::from(e.exit_code() as u8);
    }
    match e.print() {
        Ok(()) => ExitCode::from(e.exit_code() as u8),
        Err(w) if w.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(w) => {
            out::warn_line(&format!("error: {}: {w}", out::STDOUT));
            ExitCode::from(2)
        }
    }
}

fn run(command: Command, o: &mut out::Out) -> Result<exit::Done, foon::Error> {
    match command {
        Command::Search(a) => search::run(a, o),
        Command::Experiment(a) => experiment::run(a, o),
        Command::Merge(a) => merge::run(a, o),
        Command::Convert(a) => convert::run(a, o),
        Command::Stats(a) => stats::run(a, o),
        Command::Lint(a) => lint::run(a, o),
        Command::Draw(a) => draw::run(a, o),
        Command::Export(export::ExportCommand::Pddl(a)) => export::run(a, o),
        Command::Export(export::ExportCommand::Bt(a)) => export::run_bt(a, o),
        Command::Check(a) => check::run(a, o),
        Command::Consolidate(a) => consolidate::run(a, o),
        Command::Generate(a) => generate::run(a, o),
        Command::Shape(a) => shape::run(a, o),
        Command::Menu(a) => menu::run(a, o),
        Command::Shop(a) => shop::run(a, o),
        #[cfg(feature = "serve")]
        Command::Serve(a) => serve::run(a, o),
        Command::Approx(a) => approx::run(a, o),
        Command::CompileVectors(a) => compile_vectors::run(a, o),
        Command::CliFlags => flags_dump::run(&Cli::command(), o),
        Command::Schedule(a) => schedule::run(a, o),
    }
}
