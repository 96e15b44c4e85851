//! What a problem is built with besides the FOON: the motions' success
//! rates, the utensil labels, and a user's cost per motion. `format::lists`
//! reads them from their files.

use crate::model::graph::UnitId;
use crate::model::problem::Problem;
use rustc_hash::{FxHashMap, FxHashSet};

/// Success rate of each motion (heuristic 1 and `max-success`).
#[derive(Clone, Debug, Default)]
pub struct SuccessRates {
    /// Rate per normalised motion name, between 0 and 1.
    pub rates: FxHashMap<String, f64>,
}

/// Utensil labels, for the "same object twice" rule of required inputs.
#[derive(Clone, Debug, Default)]
pub struct Utensils {
    /// Normalised labels.
    pub labels: FxHashSet<String>,
}

/// A cost per motion name supplied by the user (for `min-cost`).
#[derive(Clone, Debug)]
pub struct MotionCosts {
    /// Cost per normalised motion name, at least 0.
    pub per_motion: FxHashMap<String, f64>,
    /// Cost of a motion the file does not list.
    pub default: f64,
}

impl MotionCosts {
    /// The user's cost of a unit.
    pub fn of(&self, p: &Problem, u: UnitId) -> f64 {
        let m = p.foon.motion_name(u);
        self.per_motion.get(m).copied().unwrap_or(self.default)
    }
}

/// How long each motion takes one agent, in whole milliseconds (the
/// schedules add and compare durations exactly).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionDurations {
    /// Milliseconds per normalised motion name, at least 1.
    pub per_motion: FxHashMap<String, u64>,
}

impl MotionDurations {
    /// The motion's duration, when the list gives one.
    pub fn get(&self, motion: &str) -> Option<u64> {
        self.per_motion.get(motion).copied()
    }
}
