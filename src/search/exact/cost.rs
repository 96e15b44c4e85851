//! What a tree costs: the thing the exact searches minimise. Each unit has a
//! non-negative cost and a tree costs the sum over its distinct units.

use crate::model::graph::UnitId;
use crate::model::problem::Problem;

pub use crate::model::lists::MotionCosts;

/// A non-negative cost per unit: the exact searches minimise its sum over a
/// tree's distinct units.
pub trait UnitCost {
    /// What unit `u` costs.
    fn cost(&self, p: &Problem, u: UnitId) -> f64;
}

/// Tie-break weight for counting units: small enough that the tie-breaks of
/// even a hundred thousand units add up to less than one unit, so counts
/// stay exactly minimal.
const TIE: f64 = 1e-7;

/// Minimise the number of distinct units; among trees of equal size, prefer
/// the more reliable one.
pub struct UnitCount;

impl UnitCost for UnitCount {
    fn cost(&self, p: &Problem, u: UnitId) -> f64 {
        // -ln(rate) is at most about 27.6 (rate 1e-12).
        1.0 + TIE * neg_log(p.success(u)) / 30.0
    }
}

/// Maximise the product of the motions' success rates, i.e. minimise the sum
/// of their negative logarithms. No tie-break: it could outweigh a real
/// difference in probability.
pub struct NegLogSuccess;

impl UnitCost for NegLogSuccess {
    fn cost(&self, p: &Problem, u: UnitId) -> f64 {
        neg_log(p.success(u))
    }
}

/// The user's costs exactly: any tie-break could outweigh small costs.
impl UnitCost for MotionCosts {
    fn cost(&self, p: &Problem, u: UnitId) -> f64 {
        self.of(p, u)
    }
}

/// `-ln(rate)`, with rate 0 treated as 1e-12 so that every cost is finite.
fn neg_log(rate: f64) -> f64 {
    -rate.max(1e-12).ln()
}
