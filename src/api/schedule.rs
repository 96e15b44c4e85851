//! Schedules at the front door: [`Dataset::schedule`], the tree a search
//! gives to schedule ([`Dataset::tree_for`]), and the lists agents are
//! described with.

use super::Goal;
use crate::error::Result;
use crate::kitchen::human::HumanOutcome;
use crate::kitchen::meal::MealOutcome;
use crate::kitchen::schedule::{Agent, Request, ScheduleAnswer, TreeChoice};
use crate::load::Dataset;
use crate::model::graph::UnitId;
use crate::model::lists::{MotionDurations, SuccessRates};
use crate::model::rates::{Performer, Rates};
use crate::search::{Algorithm, Mode};

impl Dataset {
    /// The schedule of `goals` (one, or a meal) that `req` asks for: the
    /// least makespan over its agents, of the tree given or of every tree.
    pub fn schedule(&self, goals: &[Goal], rates: &Rates, req: &Request) -> Result<ScheduleAnswer> {
        let goals = self.goals_of(goals)?;
        if req.agents.is_empty() {
            return Err(crate::Error::Usage(
                "a schedule needs at least one agent".into(),
            ));
        }
        self.check_memory(
            "a schedule",
            crate::kitchen::schedule::memory_bytes(&self.problem),
        )?;
        crate::kitchen::schedule::run(&self.problem, &goals, rates, req).map_err(|_| {
            crate::Error::Usage(format!(
                "the tree to schedule has more than {} units: a schedule takes at most {} \
                 (schedule a part of it: a goal nearer the kitchen)",
                crate::kitchen::schedule::MAX_UNITS,
                crate::kitchen::schedule::MAX_UNITS
            ))
        })
    }

    /// The units of the tree `algorithm` finds for `goals` (sound mode; a
    /// meal's one tree for several), or `None` when they cannot be made.
    pub fn tree_for(&self, goals: &[Goal], algorithm: Algorithm) -> Result<Option<Vec<UnitId>>> {
        let row = self.meal(goals, algorithm, Mode::Sound)?;
        Ok(match row.outcome {
            MealOutcome::Tree { found, .. } => Some(found.units),
            MealOutcome::CannotMake(_) => None,
        })
    }
}

/// Reads a duration list (`motion<TAB>seconds` per line).
pub fn read_durations(input: &crate::Input) -> Result<MotionDurations> {
    let text = input.read_small(crate::load::input::Small::Durations, None)?;
    crate::format::read_durations_str(&text, &input.name())
}

/// Reads an agent's motions and success rates (`motion<TAB>rate` per
/// line, the form of `motion.txt`): the motions it can do.
pub fn read_agent_motions(input: &crate::Input) -> Result<SuccessRates> {
    let text = input.read_small(crate::load::input::Small::AgentMotions, None)?;
    crate::format::read_motions_str(&text, &input.name())
}

/// The rates of `data`'s units, for schedules: the robot's, and a person's
/// from `human` (see [`Dataset::rates`]).
pub fn schedule_rates(data: &Dataset, human: Option<&SuccessRates>) -> Rates {
    data.rates(human)
}

impl Dataset {
    /// The tree `algorithm` finds for `goals` as a BehaviorTree.CPP v4
    /// document (see `crate::emit::bt`); `None` when they cannot be made.
    pub fn export_bt(
        &self,
        goals: &[Goal],
        algorithm: Algorithm,
        ports: bool,
    ) -> Result<Option<String>> {
        let ids: Vec<_> = self.goals_of(goals)?.into_iter().map(|(g, _)| g).collect();
        let Some(units) = self.tree_for(goals, algorithm)? else {
            return Ok(None);
        };
        let p = &self.problem;
        let Some((order, preds)) = crate::kitchen::schedule::dependencies(p, &ids, &units) else {
            return Ok(None);
        };
        let title = ids
            .iter()
            .map(|&g| p.foon.object(g).label())
            .map(|s| p.foon.names.resolve(s).to_string())
            .collect::<Vec<_>>()
            .join(" + ");
        // The XML is made whole before it is written: about the text
        // answer's size a unit (a chain of 20,000 units: 2.1 MB of XML,
        // 4.3 MB of peak growth; 7.5 MB estimated), refused first when it
        // would not fit (issue 27).
        self.check_memory(
            "writing the behavior tree",
            crate::emit::text::bytes_for(p, &order),
        )?;
        Ok(Some(crate::emit::bt::xml(p, &title, &order, &preds, ports)))
    }
}

/// The most agents a schedule takes: a kitchen's robots and people are a
/// few, and the search's work per node grows with each one.
pub const MAX_AGENTS: usize = 8;

/// The longest agent name, in characters: a name is a label in a table
/// and a chart, and a column padded to a huge one would be output no limit
/// foresaw.
pub const MAX_AGENT_NAME: usize = 64;

/// The largest node budget of a schedule: about ten minutes of search.
pub const MAX_NODES: u64 = 100_000_000;

/// Which tree a schedule is of.
#[derive(Clone, Debug)]
pub enum ScheduleTree {
    /// The one with the shortest schedule, among every tree.
    Best,
    /// The one this algorithm finds.
    Algorithm(Algorithm),
    /// The `--human-steps M` answer: its tree, its person's units on a
    /// person and the others on a robot.
    HumanSteps(usize),
}

/// A schedule as the CLI, Python and the page ask for it: agents by name,
/// their lists as inputs still to read.
#[derive(Clone, Debug)]
pub struct ScheduleAsk {
    /// The agents, comma-separated (`robot,person`, `left-arm,right-arm`).
    pub agents: String,
    /// Duration lists: for every agent (`None`) or for the agent named.
    pub durations: Vec<(Option<String>, crate::Input)>,
    /// Each agent's motions and rates, limiting it to them.
    pub agent_motions: Vec<(String, crate::Input)>,
    /// A person's success rates (as `--human-rates`).
    pub human_rates: Option<crate::Input>,
    /// Which tree.
    pub tree: ScheduleTree,
    /// The search nodes it may spend.
    pub nodes: u64,
}

/// At most 80 characters of what was typed, for messages.
fn short(s: &str) -> String {
    match s.char_indices().nth(80) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

fn usage(m: String) -> crate::Error {
    crate::Error::Usage(m)
}

impl ScheduleAsk {
    /// The agents, with their lists read (lists for every agent first,
    /// then each agent's own).
    pub fn roster(&self) -> Result<Vec<Agent>> {
        if self.nodes > MAX_NODES {
            return Err(usage(format!(
                "--max-nodes {}: at most {MAX_NODES}",
                self.nodes
            )));
        }
        let count = self.agents.split(',').count();
        if count > MAX_AGENTS {
            return Err(usage(format!(
                "--agents names {count} agents: at most {MAX_AGENTS}"
            )));
        }
        let mut agents: Vec<Agent> = Vec::new();
        for name in self.agents.split(',') {
            let name = name.trim();
            if name.is_empty() {
                return Err(usage(format!(
                    "--agents {:?}: expected names separated by commas",
                    short(&self.agents)
                )));
            }
            let chars = name.chars().count();
            if chars > MAX_AGENT_NAME {
                return Err(usage(format!(
                    "--agents {:?}: a name of {chars} characters; at most {MAX_AGENT_NAME}",
                    short(name)
                )));
            }
            if agents.iter().any(|a| a.name == name) {
                return Err(usage(format!("--agents names {:?} twice", short(name))));
            }
            agents.push(Agent::named(name));
        }
        let index =
            |agents: &[Agent], name: &str| agents.iter().position(|a| a.name == name.trim());
        let mut own = Vec::new();
        // Two lists for one agent (or two for every agent) would leave
        // which time wins to the order of the flags: refused, naming both.
        let mut given: Vec<(Option<usize>, String)> = Vec::new();
        for (who, input) in &self.durations {
            let target = match who {
                None => None,
                Some(n) => match index(&agents, n) {
                    Some(k) => Some(k),
                    None => {
                        return Err(usage(format!(
                            "--durations {}=…: {:?} is not one of --agents",
                            short(n),
                            short(n)
                        )));
                    }
                },
            };
            if let Some((_, first)) = given.iter().find(|(g, _)| *g == target) {
                let whom = match target {
                    Some(k) => format!("agent {:?}", short(&agents[k].name)),
                    None => "every agent".to_string(),
                };
                return Err(usage(format!(
                    "--durations: two lists for {whom}, {first} and {}; give one",
                    input.name()
                )));
            }
            given.push((target, input.name()));
            let list = read_durations(input)?;
            match target {
                None => agents.iter_mut().for_each(|a| a.overlay(&list)),
                Some(k) => own.push((k, list)),
            }
        }
        for (k, list) in own {
            agents[k].overlay(&list);
        }
        for (who, input) in &self.agent_motions {
            let Some(k) = index(&agents, who) else {
                return Err(usage(format!(
                    "--agent-motions {}=…: expected AGENT=FILE with AGENT one of --agents",
                    short(who)
                )));
            };
            if agents[k].motions.is_some() {
                return Err(usage(format!(
                    "--agent-motions: two lists for agent {:?}; give one",
                    short(&agents[k].name)
                )));
            }
            agents[k].motions = Some(read_agent_motions(input)?);
        }
        Ok(agents)
    }
}

impl Dataset {
    /// The schedule `ask` describes: its agents read, its tree found (the
    /// human-steps answer's with its assignment), then scheduled.
    pub fn schedule_ask(&self, goals: &[Goal], ask: &ScheduleAsk) -> Result<ScheduleAnswer> {
        let agents = ask.roster()?;
        let human_rates = ask
            .human_rates
            .as_ref()
            .map(super::read_human_rates)
            .transpose()?;
        let rates = self.rates(human_rates.as_ref());
        let (tree, fixed) = match ask.tree {
            ScheduleTree::HumanSteps(m) => {
                let plan = self.human_steps(goals, &rates, m)?;
                match plan.outcome {
                    HumanOutcome::Sweep(_) => {
                        let (a, _) = plan.last().expect("a sweep has an answer");
                        (TreeChoice::Given(a.units.clone()), Some(a.human.clone()))
                    }
                    HumanOutcome::CannotMake(_) => (TreeChoice::Best, None),
                }
            }
            ScheduleTree::Best => (TreeChoice::Best, None),
            ScheduleTree::Algorithm(alg) => match self.tree_for(goals, alg)? {
                Some(units) => (TreeChoice::Given(units), None),
                None => (TreeChoice::Best, None),
            },
        };
        if fixed.as_ref().is_some_and(|h| !h.is_empty())
            && !agents.iter().any(|a| a.kind == Performer::Human)
        {
            return Err(usage(
                "--human-steps hands units to a person: name one in --agents (e.g. robot,person)"
                    .into(),
            ));
        }
        let req = Request {
            agents,
            tree,
            human: fixed,
            nodes: ask.nodes,
        };
        self.schedule(goals, &rates, &req)
    }
}
