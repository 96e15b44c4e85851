//! `foon experiment`: every goal with every algorithm.

use super::args::DataArgs;
use super::exit::Done;
use super::out::{Out, warn_line};
use super::search::{HowArgs, parse_algorithm};
use clap::{Args, ValueEnum};
use foon::interrupt;
use foon::{Algorithm, Error};
use foon::{print, print::json, print::table};
use std::path::PathBuf;

/// What `experiment` prints.
#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum TableFormat {
    /// An aligned table for people (colour on a terminal), then why not.
    #[value(alias = "table")]
    Text,
    /// One JSON object per goal and algorithm, a line each (the keys of `search --format json`, without the tree).
    Json,
}

#[derive(Args)]
pub struct ExperimentArgs {
    #[command(flatten)]
    data: DataArgs,
    /// Algorithms to run, comma-separated (also: min-cost, with --costs).
    #[arg(long, short, value_delimiter = ',', value_parser = parse_algorithm, default_value = "ids,gbfs-success,gbfs-inputs,optimal,max-success")]
    algorithms: Vec<Algorithm>,
    /// Reproduce the paper: its algorithms as it defines them, and its own
    /// figures beside ours.
    #[command(flatten)]
    how: HowArgs,
    /// Write each tree to DIR/output_<algorithm>_<goal>.txt.
    #[arg(short, long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// What to print: the aligned table, or one JSON object per line.
    #[arg(long, value_enum, default_value = "text")]
    format: TableFormat,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
    /// Write a picture of each tree to DIR/tree_<algorithm>_<goal>.svg.
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
    /// Write a web page of the results to DIR/index.html (pictures in DIR/trees/).
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

pub fn run(mut a: ExperimentArgs, out: &mut Out) -> Result<Done, Error> {
    let mode = a.how.mode(&a.algorithms)?;
    let paper = a.how.paper;
    // The paper's experiment runs the paper's goals: the data directory's
    // goal_nodes.json holds more than the seven it reports.
    if paper && let Some(foon::Input::Path(goals)) = a.data.inputs(None).paper_goals() {
        a.data.goals = Some(goals);
    }
    let data = super::exit::leak_until_exit(a.data.load_with_costs(a.how.costs.as_ref())?);
    let p = &data.problem;
    if paper {
        warn_line(&format!(
            "goals: {} from {}",
            print::readable::count(data.goals.len(), "goal"),
            a.data.inputs(None).goals_name()
        ));
    }
    // From here on Ctrl-C stops between goals; the goals done are printed
    // (and written), and nothing is half-written.
    let _polling = interrupt::polling();
    let mut progress = print::term::Progress::new(data.goals.len() * a.algorithms.len());
    let run = super::exit::leak_until_exit(data.experiment(
        &a.algorithms,
        mode,
        |done, goal| progress.update(done, goal),
        &interrupt::requested,
    )?);
    progress.finish();
    let rows = &run.rows;
    let wrote = |n: usize, dir: &std::path::Path| {
        warn_line(&format!(
            "wrote {} to {}",
            print::readable::count(n, "file"),
            dir.display()
        ));
    };
    let room = |what: &str, need: u64| data.check_memory(what, need);
    if let Some(dir) = &a.svg {
        let names = foon::write_experiment_pictures(p, rows, dir, &room)?;
        wrote(names.iter().flatten().count(), dir);
    }
    if let Some(dir) = &a.report {
        let heading = format!("foon experiment: {}", data.name);
        wrote(
            foon::write_experiment_report(p, rows, paper, &heading, dir, &room)?,
            dir,
        );
    }
    if let Some(dir) = &a.out {
        wrote(foon::write_trees(data, rows, dir)?.len(), dir);
    }
    if let TableFormat::Json = a.json.or(TableFormat::Json, a.format) {
        for r in rows {
            out.json_line(&json::row(p, r, mode, paper, false))?;
        }
    } else {
        let style = print::term::Style::detect();
        out.print(&table::experiment_styled(
            p,
            rows,
            &a.algorithms,
            paper,
            style,
        ))?;
    }
    // Ctrl-C while the files were written (each whole) still says so.
    if !run.complete || interrupt::requested() {
        let done = rows.len() / a.algorithms.len().max(1);
        return Err(Error::Interrupted(format!(
            "{done} of {} done; the output above has those",
            print::readable::count(data.goals.len(), "goal")
        )));
    }
    Ok(Done::Yes)
}
