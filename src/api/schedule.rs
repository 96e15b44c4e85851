//! Schedules at the front door: [`Dataset::schedule`], the tree a search
//! gives to schedule ([`Dataset::tree_for`]), and the lists agents are
//! described with.

use super::Goal;
use crate::error::Result;
use crate::kitchen::meal::MealOutcome;
use crate::kitchen::schedule::{Request, ScheduleAnswer};
use crate::load::Dataset;
use crate::model::graph::UnitId;
use crate::model::lists::{MotionDurations, SuccessRates};
use crate::model::rates::Rates;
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
        Ok(crate::kitchen::schedule::run(
            &self.problem,
            &goals,
            rates,
            req,
        ))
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
    /// document (see [`crate::emit::bt`]); `None` when they cannot be made.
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
