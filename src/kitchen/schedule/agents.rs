//! Who works in the kitchen: each agent's kind (a robot or a person), how
//! long each motion takes it, which motions it can do and how reliably.

use crate::format::lists::read_durations_str;
use crate::model::graph::UnitId;
use crate::model::lists::{MotionDurations, SuccessRates};
use crate::model::problem::Problem;
use crate::model::rates::{Performer, Rates};

/// A person's default seconds per motion (an assumption: docs/schedule.md).
const PERSON_SECONDS: &str = include_str!("person-seconds.txt");
/// A robot's default seconds per motion (an assumption: docs/schedule.md).
const ROBOT_SECONDS: &str = include_str!("robot-seconds.txt");
/// A person's duration of a motion no list names, in milliseconds.
pub const PERSON_DEFAULT_MS: u64 = 30_000;
/// A robot's duration of a motion no list names, in milliseconds.
pub const ROBOT_DEFAULT_MS: u64 = 60_000;

/// The embedded default durations of an agent of this kind.
pub fn default_durations(kind: Performer) -> MotionDurations {
    let (text, name) = match kind {
        Performer::Human => (PERSON_SECONDS, "person-seconds.txt"),
        Performer::Robot => (ROBOT_SECONDS, "robot-seconds.txt"),
    };
    read_durations_str(text, name).expect("the embedded durations parse")
}

/// One agent.
#[derive(Clone, Debug)]
pub struct Agent {
    /// As the user named it (`robot`, `person`, `left-arm`, ...).
    pub name: String,
    /// A person or a robot: which default durations and which success
    /// rates (the robot's or a human's) it has.
    pub kind: Performer,
    /// Its seconds per motion, in milliseconds: the defaults of its kind
    /// overlaid by the lists given.
    pub durations: MotionDurations,
    /// The duration of a motion no list names.
    pub default_ms: u64,
    /// The motions it can do and its success rate of each, when given;
    /// `None`: every motion, at its kind's rates.
    pub motions: Option<SuccessRates>,
}

impl Agent {
    /// An agent of this name: a person when the name is `person`, `human`
    /// or starts with one of them followed by `-`/`_`/a digit (`person2`),
    /// else a robot; with its kind's default durations.
    pub fn named(name: &str) -> Agent {
        let n = name.trim().to_ascii_lowercase();
        let person = ["person", "human"].iter().any(|k| {
            n.strip_prefix(k).is_some_and(|rest| {
                rest.is_empty()
                    || rest.starts_with(['-', '_'])
                    || rest.starts_with(|c: char| c.is_ascii_digit())
            })
        });
        let kind = if person {
            Performer::Human
        } else {
            Performer::Robot
        };
        Agent {
            name: name.trim().to_string(),
            kind,
            durations: default_durations(kind),
            default_ms: match kind {
                Performer::Human => PERSON_DEFAULT_MS,
                Performer::Robot => ROBOT_DEFAULT_MS,
            },
            motions: None,
        }
    }

    /// Overlays `d`: its motions take its durations.
    pub fn overlay(&mut self, d: &MotionDurations) {
        for (m, ms) in &d.per_motion {
            self.durations.per_motion.insert(m.clone(), *ms);
        }
    }

    /// How long unit `u` takes this agent, in milliseconds; `None` when
    /// its motion is not among the motions it can do.
    pub fn duration(&self, p: &Problem, u: UnitId) -> Option<u64> {
        let m = p.foon.motion_name(u);
        if let Some(can) = &self.motions {
            can.rates.get(m)?;
        }
        Some(self.durations.get(m).unwrap_or(self.default_ms))
    }

    /// This agent's success rate of `u`: its own list's, else its kind's
    /// rate in `rates`.
    pub fn rate(&self, rates: &Rates, p: &Problem, u: UnitId) -> f64 {
        self.motions
            .as_ref()
            .and_then(|m| m.rates.get(p.foon.motion_name(u)).copied())
            .unwrap_or_else(|| rates.of_performer(u, self.kind))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_give_kinds_and_the_tables_parse() {
        for (n, k) in [
            ("person", Performer::Human),
            ("Human-2", Performer::Human),
            ("person2", Performer::Human),
            ("personal-robot", Performer::Robot),
            ("left-arm", Performer::Robot),
            ("robot", Performer::Robot),
        ] {
            assert_eq!(Agent::named(n).kind, k, "{n}");
        }
        let person = default_durations(Performer::Human);
        let robot = default_durations(Performer::Robot);
        assert_eq!(person.get("chop"), Some(30_000));
        assert_eq!(robot.get("chop"), Some(60_000));
        assert_eq!(robot.get("bake"), person.get("bake"));
        assert_eq!(
            person.per_motion.len(),
            robot.per_motion.len(),
            "the two tables list the same motions"
        );
    }
}
