//! `Dataset.check_plan`: a planner's plan (Fast Downward's `sas_plan`) read
//! back and simulated by the library, as `foon check --plan`.

use crate::objects::{Object, Unit};
use foon::Verdict;
use pyo3::prelude::*;
use std::sync::Arc;

/// What `Dataset.check_plan` found. `executable` is true when the plan's
/// units make the goal and the plan's own order runs; `str()` is `foon check
/// --plan`'s answer.
#[pyclass(frozen, module = "foon")]
pub struct PlanCheck {
    data: Arc<foon::Dataset>,
    name: String,
    report: foon::PlanReport,
}

impl PlanCheck {
    pub fn new(data: &Arc<foon::Dataset>, name: String, report: foon::PlanReport) -> PlanCheck {
        PlanCheck {
            data: data.clone(),
            name,
            report,
        }
    }
}

#[pymethods]
impl PlanCheck {
    /// The tree runs, and in the plan's order.
    #[getter]
    fn executable(&self) -> bool {
        self.report.check.is_executable()
    }

    /// The plan's steps' units, in its order (a repeated step each time).
    #[getter]
    fn steps(&self) -> Vec<Unit> {
        let ids: Vec<_> = self.report.steps.iter().map(|s| s.unit).collect();
        Unit::of_ids(&self.data, &ids)
    }

    /// Steps that repeat an earlier step's unit.
    #[getter]
    fn repeated(&self) -> usize {
        self.report.check.repeated
    }

    /// An order in which the plan's distinct units run, or None when they
    /// cannot (then `str()` says what blocks them).
    #[getter]
    fn order(&self) -> Option<Vec<Unit>> {
        match &self.report.check.verdict {
            Verdict::Executable { order } => Some(Unit::of_ids(&self.data, order)),
            Verdict::Blocked(_) => None,
        }
    }

    /// The first step that cannot run where the plan puts it, as (index
    /// from 0, the required input it lacks), or None.
    #[getter]
    fn out_of_order(&self) -> Option<(usize, Object)> {
        self.report
            .check
            .out_of_order
            .as_ref()
            .map(|o| (o.step, Object::of_id(&self.data, o.missing)))
    }

    fn __str__(&self) -> String {
        foon::print::plan_check::check_result(
            &self.data.problem,
            &self.name,
            &self.report.steps,
            &self.report.check,
        )
    }

    fn __bool__(&self) -> bool {
        self.executable()
    }
}
