//! Who performs a unit, and how reliably: a robot's success rate and a
//! human's, per unit. The robot's is the problem's rate (`motion.txt`, or
//! the unit's own, below); the human's is the unit's own, else the human
//! motion list's, else [`DEFAULT_HUMAN_RATE`].
//!
//! FOON_API (the lab's Python code) writes a unit's performer and its
//! success rate at the end of the unit's motion line, after the times:
//! `M<id>\tslice\t<0:05,0:08>\tRobot\t0.9` or `M\tslice\t0:05\t0:08\tHuman\t1.0`.
//! foon keeps what follows a motion's name as the unit's note, and reads
//! such a pair at its end ([`note_rates`]); `docs/kitchen.md` describes the
//! forms.

use crate::model::graph::UnitId;
use crate::model::lists::SuccessRates;
use crate::model::problem::Problem;

/// A human's success rate where nothing gives one: FOON_API hands a step to
/// a human at rate 1.0.
pub const DEFAULT_HUMAN_RATE: f64 = 1.0;

/// Who performs a unit.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Performer {
    /// The robot (the default).
    Robot,
    /// A person.
    Human,
}

impl Performer {
    /// `robot` or `human`.
    pub fn name(self) -> &'static str {
        match self {
            Performer::Robot => "robot",
            Performer::Human => "human",
        }
    }
}

/// The rates a unit's note gives, each where it gives one.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct NoteRates {
    /// The robot's success rate.
    pub robot: Option<f64>,
    /// A human's success rate.
    pub human: Option<f64>,
}

/// A unit's note split as FOON_API writes a motion line: the fields
/// before the performer-and-rate pairs (the times) and the pairs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NoteFields<'a> {
    /// The fields before the pairs, empty ones skipped.
    pub times: Vec<&'a str>,
    /// The pairs at the end, in the order written: the performer as
    /// written (`Robot`, `human`, ...), who it is, and the rate.
    pub pairs: Vec<(&'a str, Performer, f64)>,
}

/// The performer-and-rate pairs at the end of a unit's note (what followed
/// the motion's name on its line): fields split at tabs, empty ones
/// skipped, and then, from the end, `robot`/`human` (any case) followed by
/// a number in [0, 1], one pair or more (FOON_API writes one;
/// `…\tRobot\t0.8\tHuman\t1.0` is foon's extension).
/// Anything else, such as `0:05\t0:08` or `Assumed`, is a time.
pub fn note_fields(note: &str) -> NoteFields<'_> {
    let fields: Vec<&str> = note
        .split('\t')
        .map(str::trim)
        .filter(|f| !f.is_empty())
        .collect();
    let mut pairs = Vec::new();
    let mut end = fields.len();
    while end >= 2 {
        let who = match fields[end - 2].to_ascii_lowercase().as_str() {
            "robot" => Performer::Robot,
            "human" => Performer::Human,
            _ => break,
        };
        let Some(rate) = fields[end - 1]
            .parse::<f64>()
            .ok()
            .filter(|r| (0.0..=1.0).contains(r))
        else {
            break;
        };
        pairs.push((fields[end - 2], who, rate));
        end -= 2;
    }
    pairs.reverse();
    NoteFields {
        times: fields[..end].to_vec(),
        pairs,
    }
}

/// The rates a unit's note gives ([`note_fields`]); the last pair for a
/// performer wins.
pub fn note_rates(note: &str) -> NoteRates {
    let mut rates = NoteRates::default();
    for (_, who, rate) in note_fields(note).pairs {
        match who {
            Performer::Robot => rates.robot = Some(rate),
            Performer::Human => rates.human = Some(rate),
        }
    }
    rates
}

/// The robot's and a human's success rate of every unit of a problem.
#[derive(Clone, Debug)]
pub struct Rates {
    robot: Vec<f64>,
    human: Vec<f64>,
    /// Units whose human rate is [`DEFAULT_HUMAN_RATE`] for want of one.
    human_default: Vec<bool>,
}

impl Rates {
    /// The rates of `p`'s units: the robot's is `p.success(u)`; a human's
    /// is the unit's note's, else `human`'s rate for its motion, else
    /// [`DEFAULT_HUMAN_RATE`].
    pub fn of(p: &Problem, human: Option<&SuccessRates>) -> Rates {
        let f = &p.foon;
        let robot = f.unit_ids().map(|u| p.success(u)).collect();
        let given: Vec<Option<f64>> = f
            .unit_ids()
            .map(|u| {
                f.unit(u)
                    .note
                    .as_deref()
                    .and_then(|n| note_rates(n).human)
                    .or_else(|| human.and_then(|h| h.rates.get(f.motion_name(u)).copied()))
            })
            .collect();
        Rates {
            robot,
            human: given
                .iter()
                .map(|r| r.unwrap_or(DEFAULT_HUMAN_RATE))
                .collect(),
            human_default: given.iter().map(Option::is_none).collect(),
        }
    }

    /// Whether `u`'s human rate is the default, no rate being given for it.
    pub fn human_is_default(&self, u: UnitId) -> bool {
        self.human_default.get(u.index()).copied().unwrap_or(true)
    }

    /// The robot's success rate of unit `u`.
    pub fn robot(&self, u: UnitId) -> f64 {
        self.robot[u.index()]
    }

    /// A human's success rate of unit `u`.
    pub fn human(&self, u: UnitId) -> f64 {
        self.human[u.index()]
    }

    /// The rate of `u` performed by `who`.
    pub fn of_performer(&self, u: UnitId, who: Performer) -> f64 {
        match who {
            Performer::Robot => self.robot(u),
            Performer::Human => self.human(u),
        }
    }

    /// Rates for units past the end (a derived problem's synthetic unit),
    /// both `rate`.
    pub fn extended(&self, units: usize, rate: f64) -> Rates {
        let mut r = self.clone();
        r.robot.resize(units.max(r.robot.len()), rate);
        r.human.resize(units.max(r.human.len()), rate);
        r.human_default
            .resize(units.max(r.human_default.len()), false);
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_foon_api_pairs_at_the_end_of_the_motion_line() {
        let r = |s| note_rates(s);
        assert_eq!(r("<0:05,0:08>\tRobot\t0.9").robot, Some(0.9));
        assert_eq!(r("0:05\t0:08\tHuman\t1.0").human, Some(1.0));
        assert_eq!(r("<Assumed>\thuman\t0.75\t").human, Some(0.75));
        let both = r("<Assumed>\tRobot\t0.8\tHuman\t0.95");
        assert_eq!((both.robot, both.human), (Some(0.8), Some(0.95)));
        for none in [
            "0:05\t0:08",
            "Assumed\tAssumed",
            "",
            "Robot",
            "Robot\t1.5",
            "cook\t0.5",
        ] {
            assert_eq!(r(none), NoteRates::default(), "{none:?}");
        }
        let f = note_fields("0:05\t0:08\tRobot\t0.8\tHuman\t1");
        assert_eq!(f.times, ["0:05", "0:08"]);
        assert_eq!(
            f.pairs,
            [
                ("Robot", Performer::Robot, 0.8),
                ("Human", Performer::Human, 1.0)
            ]
        );
        assert_eq!(note_fields("Robot\t1.5").times, ["Robot", "1.5"]);
    }
}
