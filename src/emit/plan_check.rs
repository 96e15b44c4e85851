//! The answer of `foon check --plan`: the verdict, then the steps.

use crate::check::plan::PlanCheck;
use crate::emit::readable;
use crate::format::pddl::action_name;
use crate::format::pddl::plan::PlanStep;
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use std::fmt::Write;

/// The answer of `foon check --plan` for people: the plan, the goal and the
/// number of steps, the verdict, then each step with its unit.
pub fn check_result(p: &Problem, path: &str, steps: &[PlanStep], c: &PlanCheck) -> String {
    let f = &p.foon;
    let mut out = String::new();
    let _ = writeln!(out, "plan: {path}");
    let _ = writeln!(
        out,
        "goal: {}",
        readable::printable(&f.describe(c.tree.goal))
    );
    let _ = write!(
        out,
        "steps: {} ({}",
        steps.len(),
        readable::count(c.tree.units.len(), "distinct unit")
    );
    if c.repeated > 0 {
        let _ = write!(
            out,
            "; {} counted once",
            readable::count(c.repeated, "repeated step")
        );
    }
    let _ = writeln!(out, ")");
    match (&c.verdict, &c.out_of_order) {
        (Verdict::Executable { .. }, None) => {
            let _ = writeln!(out, "executable: yes, in the plan's order");
        }
        (Verdict::Executable { .. }, Some(o)) => {
            let s = &steps[o.step];
            let _ = writeln!(
                out,
                "executable: no, not in the plan's order: step {} (line {}, {}) needs {}, which neither the kitchen nor an earlier step has (the units can run in another order)",
                o.step + 1,
                s.line,
                action_name(p, s.unit),
                readable::printable(&f.describe(o.missing))
            );
        }
        (Verdict::Blocked(b), _) => {
            let _ = writeln!(
                out,
                "executable: no: {}",
                crate::emit::why_not::blocked(p, b)
            );
        }
    }
    for (k, s) in steps.iter().enumerate() {
        let _ = writeln!(
            out,
            "  {:>3}. {}  (line {}; unit {}: {}, {})",
            k + 1,
            action_name(p, s.unit),
            s.line,
            s.unit.0,
            readable::printable(f.motion_name(s.unit)),
            readable::printable(&f.locate(s.unit))
        );
    }
    out
}

/// The answer of `foon check --plan --format json`: the same facts as
/// [`check_result`], steps counted from 0 (`step`) with their file line.
pub fn check_json(p: &Problem, path: &str, steps: &[PlanStep], c: &PlanCheck) -> serde_json::Value {
    let f = &p.foon;
    let out_of_order = c.out_of_order.as_ref().map(|o| {
        serde_json::json!({
            "step": o.step,
            "line": steps[o.step].line,
            "missing": f.describe(o.missing),
        })
    });
    let why_not = match &c.verdict {
        Verdict::Blocked(b) => Some(crate::emit::why_not::blocked(p, b)),
        Verdict::Executable { .. } => None,
    };
    serde_json::json!({
        "plan": path,
        "goal": f.describe(c.tree.goal),
        "steps": steps.iter().map(|s| serde_json::json!({
            "line": s.line,
            "unit": s.unit.0,
            "action": action_name(p, s.unit),
            "motion": f.motion_name(s.unit),
        })).collect::<Vec<_>>(),
        "distinct_units": c.tree.units.len(),
        "repeated": c.repeated,
        "executable": matches!(c.verdict, Verdict::Executable { .. }),
        "in_plan_order": c.is_executable(),
        "out_of_order": out_of_order,
        "why_not": why_not,
    })
}
