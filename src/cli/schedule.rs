//! `foon schedule` (and `search --schedule`): who does which unit, and
//! when, with the least makespan.

use super::args::DataArgs;
use super::exit::Done;
use super::goals::GoalsArgs;
use super::out::{Out, warn};
use super::search::HumanArgs;
use clap::{Args, ValueEnum};
use foon::print::schedule as print;
use foon::{Algorithm, Dataset, Error, Goal, Input, ScheduleAsk, ScheduleTree};
use foon::{DEFAULT_NODES, ScheduleAnswer, ScheduleOutcome};
use std::path::PathBuf;

#[derive(Copy, Clone, Debug, ValueEnum)]
pub enum Format {
    /// `#` lines (makespan, bound, agents), then the table: start, end, agent, unit.
    Text,
    /// One JSON object with the schedule.
    Json,
    /// A timeline (Gantt chart) as an SVG picture.
    Svg,
}

/// The agents and what bounds the search: shared by `schedule` and
/// `search --schedule`.
#[derive(Args, Clone, Debug)]
pub struct AgentArgs {
    /// The agents, comma-separated: `person`/`human` (and `person2`, …) are people, any other name a robot (`robot,person`, `left-arm,right-arm`).
    #[arg(long, value_name = "A,B,...", default_value = "robot,person")]
    pub agents: String,
    /// Seconds per motion (motion<TAB>seconds per line) for every agent, or `AGENT=FILE` for one; repeatable (unlisted motions: the embedded defaults, docs/schedule.md).
    #[arg(long, value_name = "[AGENT=]FILE")]
    pub durations: Vec<String>,
    /// `AGENT=FILE`: the only motions that agent can do, with its success rates (motion<TAB>rate, the form of motion.txt); repeatable.
    #[arg(long, value_name = "AGENT=FILE")]
    pub agent_motions: Vec<String>,
    /// The most search nodes the schedule may spend (trees and orders together); past it, the best schedule found, marked not proven.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_NODES)]
    pub max_nodes: u64,
}

impl AgentArgs {
    /// The schedule these flags ask for, of `tree`.
    pub fn ask(&self, tree: ScheduleTree, human_rates: Option<&PathBuf>) -> ScheduleAsk {
        let names: Vec<&str> = self.agents.split(',').map(str::trim).collect();
        // `AGENT=FILE` when AGENT is one of the agents, else a file's name.
        let own = |arg: &str| -> Option<(String, PathBuf)> {
            let (name, file) = arg.split_once('=')?;
            names
                .contains(&name.trim())
                .then(|| (name.trim().to_string(), PathBuf::from(file)))
        };
        ScheduleAsk {
            agents: self.agents.clone(),
            durations: self
                .durations
                .iter()
                .map(|d| match own(d) {
                    Some((n, f)) => (Some(n), Input::from_arg(f)),
                    None => (None, Input::from_arg(PathBuf::from(d))),
                })
                .collect(),
            agent_motions: self
                .agent_motions
                .iter()
                .map(|m| match own(m) {
                    Some((n, f)) => (n, Input::from_arg(f)),
                    // No agent of that name: the library refuses it by name.
                    None => {
                        let (name, file) = m.split_once('=').unwrap_or((m, m));
                        (
                            name.trim().to_string(),
                            Input::from_arg(PathBuf::from(file)),
                        )
                    }
                })
                .collect(),
            human_rates: human_rates.map(|p| Input::from_arg(p.clone())),
            tree,
            nodes: self.max_nodes,
        }
    }
}

#[derive(Args)]
pub struct ScheduleArgs {
    #[command(flatten)]
    data: DataArgs,
    #[command(flatten)]
    goal: GoalsArgs,
    #[command(flatten)]
    agents: AgentArgs,
    /// Schedule only the tree this algorithm finds (ids, optimal, …) instead of choosing, among every tree, the one with the shortest schedule.
    #[arg(long, short, value_parser = super::search::parse_algorithm)]
    algorithm: Option<Algorithm>,
    #[command(flatten)]
    human: HumanArgs,
    /// What to print.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    #[command(flatten)]
    json: super::json_flag::JsonFlag,
}

pub fn run(mut a: ScheduleArgs, out: &mut Out) -> Result<Done, Error> {
    a.format = a.json.or(Format::Json, a.format);
    let goals = a.goal.goals()?;
    let data = super::exit::leak_until_exit(a.data.load()?);
    let tree = match a.algorithm {
        Some(alg) if a.human.human_steps.is_none() => ScheduleTree::Algorithm(alg),
        Some(_) => {
            return Err(Error::Usage(
                "--human-steps chooses the tree itself (the most likely); drop --algorithm".into(),
            ));
        }
        None => ScheduleTree::Best,
    };
    schedule(data, &goals, &a.agents, tree, &a.human, a.format, out)
}

/// Schedules and prints; goals that cannot be made, or a tree no agent
/// can do, are a "no".
pub fn schedule(
    data: &'static Dataset,
    goals: &[Goal],
    agent_args: &AgentArgs,
    tree: ScheduleTree,
    human: &HumanArgs,
    format: Format,
    out: &mut Out,
) -> Result<Done, Error> {
    if human.human_sweep {
        return Err(Error::Usage(
            "a schedule is of one budget: --human-sweep does not apply".into(),
        ));
    }
    let tree = match human.human_steps {
        Some(m) => ScheduleTree::HumanSteps(m),
        None => tree,
    };
    let answer = data.schedule_ask(goals, &agent_args.ask(tree, human.human_rates.as_ref()))?;
    print_answer(data, &answer, format, out)
}

fn print_answer(
    data: &Dataset,
    answer: &ScheduleAnswer,
    format: Format,
    out: &mut Out,
) -> Result<Done, Error> {
    let p = &data.problem;
    let done = match answer.outcome {
        ScheduleOutcome::Scheduled(_) => Done::Yes,
        _ => Done::No,
    };
    match format {
        Format::Text => out.print(&print::text(p, answer))?,
        Format::Json => {
            out.line(&serde_json::to_string_pretty(&print::json(p, answer)).expect("serializable"))?
        }
        Format::Svg => match print::svg(p, answer) {
            Some(svg) => out.print(&svg)?,
            None => warn(&print::text(p, answer)),
        },
    }
    // The answer is printed (the best found, if any), and the status says
    // that Ctrl-C, not the budget, cut it short.
    if answer.interrupted {
        return Err(Error::Interrupted(
            "the schedule search was stopped before it ended".into(),
        ));
    }
    Ok(done)
}
