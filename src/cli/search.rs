//! `foon search`: the task tree of one goal, of a meal (several goals,
//! one tree), or with human steps.

use super::args::DataArgs;
use super::exit::Done;
use super::goals::GoalsArgs;
use super::out::{Out, warn};
use clap::{Args, ValueEnum};
use foon::Mode;
use foon::Outcome;
use foon::{Algorithm, Error};
use foon::{print, print::json};
use std::path::PathBuf;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum Format {
    /// A summary as `#` comments, then the tree as FOON text.
    Text,
    /// One JSON object: the keys of an `experiment --json` line plus "tree".
    Json,
    /// The tree as FOON text only.
    Foon,
    /// The tree as a Graphviz DOT graph (paper's colours; Graphviz lays it out).
    Dot,
    /// The tree as an SVG picture, laid out by foon itself.
    Svg,
}

impl Format {
    /// `pic` as this format writes a picture: DOT, else SVG.
    pub fn picture(self, pic: &print::picture::Picture) -> String {
        match self {
            Format::Dot => print::picture::dot::picture(pic),
            _ => print::picture::svg::picture(pic),
        }
    }
}

#[derive(Args)]
pub struct SearchArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalsArgs,
    /// ids, gbfs-success, gbfs-inputs, optimal, max-success or min-cost [default: optimal; with --paper, ids; with --human-steps, max-success].
    #[arg(long, short, value_parser = parse_algorithm)]
    algorithm: Option<Algorithm>,
    /// What to print: the tree as text, FOON text, JSON, a DOT graph or an SVG picture.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
    #[command(flatten)]
    how: HowArgs,
    /// When the goal cannot be made: kitchen objects that could stand in for the blocking ones, and the tree with them, checked.
    #[arg(long)]
    substitute: bool,
    #[command(flatten)]
    human: HumanArgs,
    /// Print the tree's schedule over --agents instead (text, json or svg; with --human-steps, the chosen assignment's): see `foon schedule`.
    #[arg(long)]
    schedule: bool,
    #[command(flatten)]
    agents: super::schedule::AgentArgs,
}

/// Robot and human.
#[derive(Args, Clone, Debug)]
pub struct HumanArgs {
    /// Hand at most M units to a person: the tree and the assignment that make every step most likely to succeed, exact over trees and assignments.
    #[arg(long, value_name = "M")]
    pub human_steps: Option<usize>,
    /// With --human-steps: the best tree for every budget from 0 to M, and the curve of probability against M.
    #[arg(long, requires = "human_steps")]
    pub human_sweep: bool,
    /// A person's success rates: motion<TAB>rate per line (otherwise a unit's own rate on its motion line, else 1).
    #[arg(long, value_name = "FILE", requires = "human_steps")]
    pub human_rates: Option<PathBuf>,
}

/// How the searches run.
#[derive(Args, Clone, Debug)]
pub struct HowArgs {
    /// Run the paper's algorithms exactly as the paper defines them (trees
    /// may not be executable) instead of the sound versions.
    #[arg(long)]
    pub paper: bool,
    /// Per-motion costs for min-cost: motion<TAB>cost per line, or a JSON object of motion → cost as the lab's motion_cost.json (unlisted motions cost 1).
    #[arg(long, value_name = "FILE")]
    pub costs: Option<PathBuf>,
}

impl HowArgs {
    /// The mode, once min-cost is known to have its costs.
    pub fn mode(&self, algorithms: &[Algorithm]) -> Result<Mode, Error> {
        if self.costs.is_none() && algorithms.contains(&Algorithm::MinCost) {
            return Err(Error::Usage(
                "min-cost needs --costs FILE (motion<TAB>cost per line)".into(),
            ));
        }
        Ok(if self.paper { Mode::Paper } else { Mode::Sound })
    }
}

pub fn parse_algorithm(s: &str) -> Result<Algorithm, String> {
    s.parse()
}

/// Prints the tree of one goal, of a meal, or with human steps; goals that
/// cannot be made are a "no".
pub fn run(mut a: SearchArgs, out: &mut Out) -> Result<Done, Error> {
    a.format = a.json.or(Format::Json, a.format);
    let goals = a.goal.goals()?;
    // Stand-ins are looked for in one goal's "cannot be made"; a meal or a
    // human-step search would take the flag and silently do nothing with it.
    if a.substitute && (goals.len() > 1 || a.human.human_steps.is_some()) {
        return Err(Error::Usage(
            "--substitute takes one goal and no --human-steps".into(),
        ));
    }
    if a.schedule {
        let format = match a.format {
            Format::Text => super::schedule::Format::Text,
            Format::Json => super::schedule::Format::Json,
            Format::Svg => super::schedule::Format::Svg,
            Format::Foon | Format::Dot => {
                return Err(Error::Usage("--schedule prints text, json or svg".into()));
            }
        };
        let data = super::exit::leak_until_exit(a.data.load()?);
        let tree = foon::ScheduleTree::Algorithm(
            a.algorithm.unwrap_or(Algorithm::default_for(a.how.paper)),
        );
        return super::schedule::schedule(data, &goals, &a.agents, tree, &a.human, format, out);
    }
    if let Some(m) = a.human.human_steps {
        return super::human::run(
            &a.data,
            &a.how,
            a.algorithm,
            &goals,
            m,
            &a.human,
            a.format,
            out,
        );
    }
    let algorithm = a.algorithm.unwrap_or(Algorithm::default_for(a.how.paper));
    if goals.len() > 1 {
        return super::meal::run(&a.data, &a.how, algorithm, &goals, a.format, out);
    }
    let mode = a.how.mode(&[algorithm])?;
    let data = super::exit::leak_until_exit(a.data.load_with_costs(a.how.costs.as_ref())?);
    let p = &data.problem;
    let row = data.search(&goals[0], algorithm, mode)?;
    let done = match row.outcome {
        Outcome::CannotMake { .. } => Done::No,
        _ => Done::Yes,
    };
    if let Format::Json = a.format
        && !a.substitute
    {
        out.json_pretty(&json::streamed_row(p, &row, mode))?;
        return Ok(done);
    }
    if let Format::Json = a.format {
        let j = serde_json::to_value(json::row(p, &row, mode, false, true)).expect("serializable");
        let j = super::approx::with_stand_ins(a.substitute, &a.data, data, &row, j)?;
        out.json_pretty(&j)?;
        return Ok(done);
    }
    let (goal, found, verdict) = match &row.outcome {
        Outcome::Tree {
            goal,
            found,
            verdict,
            ..
        } => (*goal, found, verdict),
        Outcome::CannotMake { why, .. } => {
            let report = print::why_not::report(p, why);
            match a.format {
                Format::Text | Format::Foon => {
                    out.print(&print::text::commented(&report))?;
                    if a.substitute {
                        out.print(&foon::stand_ins_text(&super::approx::stand_ins(
                            &a.data, data, why,
                        )?))?;
                    }
                }
                // A picture that says why, not an empty file; the reason on
                // standard error too, for whoever is at the terminal.
                Format::Svg | Format::Dot | Format::Json => {
                    let pic = print::picture::cannot_make(p, why);
                    out.print(&a.format.picture(&pic))?;
                    warn(&report);
                }
            }
            return Ok(done);
        }
        Outcome::NotInFoon(e) => return Err(Error::Goal(e.clone())),
    };
    let order = print::display_order(&found.tree, verdict);
    // The text is made whole before it is written: refused first when it
    // would not fit, as the pictures are (issue 27).
    if let (Format::Text | Format::Foon, Some(l)) = (a.format, data.memory_limit) {
        l.check_room(
            &format!("{}: writing the tree as text", data.name),
            print::text::bytes_for(p, &found.tree.units),
        )?;
    }
    let text = match a.format {
        Format::Text => print::text::search_result(p, &row, mode, found, verdict, &order),
        Format::Foon => {
            let mut text = String::new();
            foon::formats::foon_text::write_units(&p.foon, &order, &mut text);
            text
        }
        Format::Dot | Format::Svg | Format::Json => {
            // The picture is laid out whole before it is written: refused
            // first when it would not fit (a 1M-unit chain took 3.3 GB).
            if let Some(l) = data.memory_limit {
                l.check_room(
                    &format!("{}: drawing the tree", data.name),
                    print::picture::bytes_for(p, &found.tree.units),
                )?;
            }
            a.format.picture(&print::picture::of_tree(
                p,
                goal,
                algorithm,
                &found.tree,
                verdict,
            ))
        }
    };
    out.print(&text)?;
    Ok(done)
}
