//! The wording of a goal that cannot be looked up ([`GoalError`]): what
//! was asked, and what is close.

use crate::error::{GoalError, Sample, excerpt};
use crate::util::words;
use std::fmt;

impl fmt::Display for GoalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&text(self, None))
    }
}

/// The message of `e`; `full_flag` names the option that gives a goal in
/// full, for an ambiguous label (the command's `--goal-json`).
pub fn text(e: &GoalError, full_flag: Option<&str>) -> String {
    match e {
        GoalError::EmptyFoon {
            label,
            sources,
            close_goals,
        } => {
            let read = if sources.total == 0 {
                "nothing was read".to_string()
            } else {
                format!("read from {}", joined(sources, ", "))
            };
            let mut m = format!(
                "the goal `{}` is not in the FOON: the FOON has 0 units ({read})",
                excerpt(label)
            );
            add_goals(&mut m, close_goals);
            m
        }
        GoalError::NotFound {
            label,
            same_label,
            close_labels,
            close_goals,
        } => {
            let mut m = if same_label.total > 0 {
                format!(
                    "the goal `{}` is not in the FOON in that state; objects with that label:\n  {}",
                    excerpt(label),
                    joined(same_label, "\n  ")
                )
            } else {
                format!("the goal `{}` is not in the FOON", excerpt(label))
            };
            if !close_labels.is_empty() {
                m.push_str(&format!("\nclosest labels: {}", close_labels.join(", ")));
            }
            add_goals(&mut m, close_goals);
            m
        }
        GoalError::NotMade { label, close_goals } => {
            let mut m = format!("`{}` is in the FOON but no unit makes it", excerpt(label));
            add_goals(&mut m, close_goals);
            m
        }
        GoalError::Ambiguous { label, candidates } => {
            let flag = full_flag.map(|f| format!(" ({f})")).unwrap_or_default();
            let numbered = Sample {
                items: candidates
                    .items
                    .iter()
                    .enumerate()
                    .map(|(i, d)| format!("{label}#{}: {d}", i + 1))
                    .collect(),
                total: candidates.total,
            };
            format!(
                "`{}` names {} objects that units make, and it is not in the goal list; pick one as `{}#N` or give the goal in full{flag}. Some of them:\n  {}",
                excerpt(label),
                candidates.total,
                excerpt(label),
                joined(&numbered, "\n  ")
            )
        }
        GoalError::NoSuchNumber { label, n, made: 0 } => {
            format!("`{label}#{n}`: no unit makes an object labelled `{label}`")
        }
        GoalError::NoSuchNumber { label, n, made } => format!(
            "`{label}#{n}`: `{label}` names {} that units make; N counts them from 1 to {made}",
            words::count(*made, "object")
        ),
    }
}

/// The items of a sample, then `… and N more` for the rest.
fn joined(s: &Sample, sep: &str) -> String {
    let mut out = s.items.join(sep);
    if s.total > s.items.len() {
        if !s.items.is_empty() {
            out.push_str(sep);
        }
        out.push_str(&words::more(s.total - s.items.len()));
    }
    out
}

fn add_goals(m: &mut String, close_goals: &[String]) {
    if !close_goals.is_empty() {
        m.push_str(&format!(
            "\nclosest goals in the goal list: {}",
            close_goals.join(", ")
        ));
    }
}
