//! Plans written by a classical planner for a task of
//! [`crate::format::pddl`]: one action per line in parentheses, as Fast
//! Downward writes `sas_plan` (`(fu-12-chop-onion )`), with `;` comments
//! (Fast Downward's last line is `; cost = N (unit cost)`). Two common
//! variants are read too: a step number in front (`0: (fu-12-chop-onion)`)
//! and a duration behind (`[1]`).
//!
//! The unit is the number after `fu-`; the rest of the name must be what the
//! export calls that unit, so a plan made from another FOON is refused
//! rather than read as the wrong units.

use crate::error::{Error, Result};
use crate::format::pddl::action_name;
use crate::model::graph::UnitId;
use crate::model::problem::Problem;

/// One action of a plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlanStep {
    /// Line of the plan file, from 1.
    pub line: usize,
    /// The unit the action names (the number after `fu-`).
    pub unit: UnitId,
}

/// Reads a plan against the FOON of `p`.
pub fn read_plan_str(text: &str, path: &str, p: &Problem) -> Result<Vec<PlanStep>> {
    let mut steps = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let err = |m: String| Error::parse(path, line, m);
        let body = raw.split(';').next().unwrap_or_default().trim();
        if body.is_empty() {
            continue;
        }
        let body = strip_duration(strip_step_number(body));
        let Some(inner) = body.strip_prefix('(').and_then(|b| b.strip_suffix(')')) else {
            return Err(err(format!(
                "expected an action in parentheses such as `(fu-12-chop-onion)`, found `{}`",
                crate::error::excerpt(raw.trim())
            )));
        };
        let mut words = inner.split_whitespace();
        let Some(name) = words.next() else {
            return Err(err("empty parentheses: expected an action name".into()));
        };
        let name = name.to_ascii_lowercase();
        // Messages quote the name cut short: a plan line may be any length.
        let shown = crate::error::excerpt(&name);
        let id = name
            .strip_prefix("fu-")
            .map(|r| r.split('-').next().unwrap_or_default())
            .and_then(|n| n.parse::<u32>().ok())
            .ok_or_else(|| {
                err(format!(
                    "`{shown}` is not an action of an exported FOON task: expected `fu-<unit id>-...`"
                ))
            })?;
        let n = p.foon.units().len();
        if id as usize >= n {
            return Err(err(format!(
                "`{shown}` names unit {id}, but this FOON has {n} units (0 to {}): was the plan made from another FOON?",
                n.saturating_sub(1)
            )));
        }
        let unit = UnitId(id);
        let expected = action_name(p, unit);
        if name != expected {
            return Err(err(format!(
                "`{shown}` names unit {id}, but unit {id} of this FOON is `{expected}` ({}, {}): was the plan made from another FOON?",
                p.foon.motion_name(unit),
                p.foon.locate(unit)
            )));
        }
        if words.next().is_some() {
            return Err(err(format!(
                "`{}` has arguments; the actions of an exported FOON task have none",
                crate::error::excerpt(inner.trim())
            )));
        }
        steps.push(PlanStep { line, unit });
    }
    Ok(steps)
}

/// `(a) [1]` or `(a) [1.000]` -> `(a)`.
fn strip_duration(s: &str) -> &str {
    match s.rfind('[') {
        Some(i) if s.ends_with(']') => s[..i].trim(),
        _ => s,
    }
}

/// `12: (a)` or `12.000: (a)` -> `(a)`.
fn strip_step_number(s: &str) -> &str {
    match s.split_once(':') {
        Some((n, rest))
            if !n.is_empty() && n.trim().chars().all(|c| c.is_ascii_digit() || c == '.') =>
        {
            rest.trim()
        }
        _ => s,
    }
}
