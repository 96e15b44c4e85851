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

/// What one unit weighs when units are counted: 2^32. Costs are whole
/// numbers, held exactly by an `f64` (sums stay below 2^53 up to 2^21
/// units), so that the searches compare them exactly, with no tolerance.
const UNIT: f64 = (1u64 << 32) as f64;

/// The most the tie-break of one unit adds: 2^12, so that the tie-breaks of
/// up to 2^20 units add up to less than one [`UNIT`] and counts stay
/// exactly minimal.
const TIE_STEPS: f64 = (1u64 << 12) as f64;

/// The largest `-ln(rate)` (rate 1e-12, see [`neg_log`]).
const NEG_LOG_MAX: f64 = 27.631_021_115_928_547;

/// Minimise the number of distinct units; among trees of equal size, prefer
/// the more reliable one. A unit costs `UNIT` (2^32) plus its `-ln(rate)` in
/// whole steps of `NEG_LOG_MAX / TIE_STEPS` (about 0.0067: rates closer
/// than 0.7 % apart weigh the same), so two trees of equal size compare by
/// the sums of their rounded logarithms, exactly (docs/decisions.md).
pub struct UnitCount;

impl UnitCost for UnitCount {
    fn cost(&self, p: &Problem, u: UnitId) -> f64 {
        UNIT + (neg_log(p.success(u)) / NEG_LOG_MAX * TIE_STEPS).round()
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

/// Every unit free: where only a relaxed task's purchases count.
pub struct Free;

impl UnitCost for Free {
    fn cost(&self, _: &Problem, _: UnitId) -> f64 {
        0.0
    }
}

/// `-ln(rate)`, with rate 0 treated as 1e-12 so that every cost is finite.
fn neg_log(rate: f64) -> f64 {
    -rate.max(1e-12).ln()
}
