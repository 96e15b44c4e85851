//! `foon schedule` (and `search --schedule`): who does which unit, and
//! when, with the least makespan.

use super::args::DataArgs;
use super::exit::Done;
use super::goals::GoalsArgs;
use super::out::{Out, warn};
use super::search::HumanArgs;
use clap::{Args, ValueEnum};
use foon::emit::schedule as print;
use foon::kitchen::human::HumanOutcome;
use foon::kitchen::schedule::{
    Agent, DEFAULT_NODES, Request, ScheduleAnswer, ScheduleOutcome, TreeChoice,
};
use foon::{Algorithm, Dataset, Error, Goal, Input};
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

/// The most agents a schedule takes: a kitchen's robots and people are a
/// few, and the search's work per node grows with each one.
pub const MAX_AGENTS: usize = 8;

/// The largest `--max-nodes`: about ten minutes of search.
pub const MAX_NODES: u64 = 100_000_000;

/// At most 80 characters of what was typed, for messages.
fn short(s: &str) -> String {
    match s.char_indices().nth(80) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

impl AgentArgs {
    /// The agents as the library takes them.
    pub fn agents(&self) -> Result<Vec<Agent>, Error> {
        if self.max_nodes > MAX_NODES {
            return Err(Error::Usage(format!(
                "--max-nodes {}: at most {MAX_NODES}",
                self.max_nodes
            )));
        }
        if self.agents.split(',').count() > MAX_AGENTS {
            return Err(Error::Usage(format!(
                "--agents names {} agents: at most {MAX_AGENTS}",
                self.agents.split(',').count()
            )));
        }
        let mut agents: Vec<Agent> = Vec::new();
        for name in self.agents.split(',') {
            let name = name.trim();
            if name.is_empty() {
                return Err(Error::Usage(format!(
                    "--agents {:?}: expected names separated by commas",
                    short(&self.agents)
                )));
            }
            if agents.iter().any(|a| a.name == name) {
                return Err(Error::Usage(format!(
                    "--agents names {:?} twice",
                    short(name)
                )));
            }
            agents.push(Agent::named(name));
        }
        // Lists for every agent first, then each agent's own.
        let mut own = Vec::new();
        for d in &self.durations {
            match split_agent(d, &agents) {
                Some((k, file)) => own.push((k, file)),
                None => {
                    let list = foon::read_durations(&Input::from_arg(PathBuf::from(d)))?;
                    for a in &mut agents {
                        a.overlay(&list);
                    }
                }
            }
        }
        for (k, file) in own {
            let list = foon::read_durations(&Input::from_arg(PathBuf::from(file)))?;
            agents[k].overlay(&list);
        }
        for m in &self.agent_motions {
            let Some((k, file)) = split_agent(m, &agents) else {
                return Err(Error::Usage(format!(
                    "--agent-motions {m:?}: expected AGENT=FILE with AGENT one of --agents"
                )));
            };
            agents[k].motions = Some(foon::read_agent_motions(&Input::from_arg(PathBuf::from(
                file,
            )))?);
        }
        Ok(agents)
    }
}

/// `AGENT=FILE` with AGENT one of the agents: its index and the file.
fn split_agent<'a>(arg: &'a str, agents: &[Agent]) -> Option<(usize, &'a str)> {
    let (name, file) = arg.split_once('=')?;
    let k = agents.iter().position(|a| a.name == name.trim())?;
    Some((k, file))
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
        Some(alg) if a.human.human_steps.is_none() => Tree::Algorithm(alg),
        Some(_) => {
            return Err(Error::Usage(
                "--human-steps chooses the tree itself (the most likely); drop --algorithm".into(),
            ));
        }
        None => Tree::Best,
    };
    schedule(data, &goals, &a.agents, tree, &a.human, a.format, out)
}

/// Which tree a schedule is of.
pub enum Tree {
    /// The one with the shortest schedule.
    Best,
    /// The one this algorithm finds.
    Algorithm(Algorithm),
}

/// Schedules and prints; goals that cannot be made, or a tree no agent
/// can do, are a "no".
pub fn schedule(
    data: &'static Dataset,
    goals: &[Goal],
    agent_args: &AgentArgs,
    tree: Tree,
    human: &HumanArgs,
    format: Format,
    out: &mut Out,
) -> Result<Done, Error> {
    if human.human_sweep {
        return Err(Error::Usage(
            "a schedule is of one budget: --human-sweep does not apply".into(),
        ));
    }
    let agents = agent_args.agents()?;
    let human_rates = match &human.human_rates {
        Some(path) => Some(foon::read_human_rates(&Input::from_arg(path.clone()))?),
        None => None,
    };
    let rates = data.rates(human_rates.as_ref());
    let (tree, fixed) = match (human.human_steps, tree) {
        (Some(m), _) => {
            let plan = data.human_steps(goals, &rates, m)?;
            match plan.outcome {
                HumanOutcome::Sweep(_) => {
                    let (a, _) = plan.last().expect("a sweep has an answer");
                    (TreeChoice::Given(a.units.clone()), Some(a.human.clone()))
                }
                HumanOutcome::CannotMake(_) => (TreeChoice::Best, None),
            }
        }
        (None, Tree::Best) => (TreeChoice::Best, None),
        (None, Tree::Algorithm(alg)) => match data.tree_for(goals, alg)? {
            Some(units) => (TreeChoice::Given(units), None),
            None => (TreeChoice::Best, None),
        },
    };
    if fixed.as_ref().is_some_and(|h| !h.is_empty())
        && !agents
            .iter()
            .any(|a| a.kind == foon::model::rates::Performer::Human)
    {
        return Err(Error::Usage(
            "--human-steps hands units to a person: name one in --agents (e.g. robot,person)"
                .into(),
        ));
    }
    let req = Request {
        agents,
        tree,
        human: fixed,
        nodes: agent_args.max_nodes,
    };
    let answer = data.schedule(goals, &rates, &req)?;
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
    Ok(done)
}
