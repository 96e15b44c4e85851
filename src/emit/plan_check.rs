//! The answer of `foon check --plan`: the verdict, then the steps.

use crate::check::plan::PlanCheck;
use crate::emit::human;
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
    let _ = writeln!(out, "goal: {}", human::printable(&f.describe(c.tree.goal)));
    let _ = write!(
        out,
        "steps: {} ({}",
        steps.len(),
        human::count(c.tree.units.len(), "distinct unit")
    );
    if c.repeated > 0 {
        let _ = write!(
            out,
            "; {} counted once",
            human::count(c.repeated, "repeated step")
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
                human::printable(&f.describe(o.missing))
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
            human::printable(f.motion_name(s.unit)),
            human::printable(&f.locate(s.unit))
        );
    }
    out
}
