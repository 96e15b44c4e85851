//! Goals for the commands that take several (`search`, `shop`): `--goal`
//! or `--goal-json`, each repeatable; several goals are a meal, searched as
//! one tree for all of them.

use clap::Args;
use foon::{Error, Goal};

/// Which goals.
#[derive(Args)]
pub struct GoalsArgs {
    /// The goal: a label from the goal list, or of a finished dish in the
    /// FOON. Repeat it for a meal: one tree that makes every goal.
    #[arg(long, required_unless_present = "goal_json")]
    pub goal: Vec<String>,
    /// The goal as a JSON object {"label", "states", "ingredients", "container"}; repeatable.
    #[arg(long, value_name = "JSON", conflicts_with = "goal")]
    pub goal_json: Vec<String>,
}

impl GoalsArgs {
    /// The goals as the library takes them, in the order given.
    pub fn goals(&self) -> Result<Vec<Goal>, Error> {
        let mut out: Vec<Goal> = self.goal.iter().map(|l| Goal::Label(l.clone())).collect();
        for text in &self.goal_json {
            out.push(super::args::goal_json(text)?);
        }
        Ok(out)
    }
}
