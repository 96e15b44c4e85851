//! The experiment table for people: goal × algorithm → units and whether the
//! tree is executable, with the paper's figure beside ours on request.

use crate::answer::{Outcome, Row};
use crate::emit::term::{Style, visible_len};
use crate::model::problem::Problem;
use crate::search::Algorithm;
use std::fmt::Write;

/// The experiment table in plain text: a line per goal, a column per algorithm
/// (units and verdict, with `paper` the paper's figure too), then why each
/// failing goal or tree fails.
pub fn experiment(p: &Problem, rows: &[Row], algorithms: &[Algorithm], paper: bool) -> String {
    experiment_styled(p, rows, algorithms, paper, Style::PLAIN)
}

/// [`experiment`] with the verdicts in colour when `style` says so.
pub fn experiment_styled(
    p: &Problem,
    rows: &[Row],
    algorithms: &[Algorithm],
    paper: bool,
    style: Style,
) -> String {
    // A line per goal: goals sharing a label are told apart.
    let names = crate::answer::GoalNames::of_rows(rows);
    let mut goals: Vec<&str> = Vec::new();
    for r in rows {
        if !goals.contains(&names.shown(&r.goal)) {
            goals.push(names.shown(&r.goal));
        }
    }
    let cell = |r: &Row| {
        let mut s = match r.units() {
            Some(0) if r.executable() => format!("0 {} (in kitchen)", style.green("ok")),
            Some(n) => format!(
                "{n} {}",
                if r.executable() {
                    style.green("ok")
                } else {
                    style.red("NOT EXECUTABLE")
                }
            ),
            None if matches!(r.outcome, Outcome::CannotMake { .. }) => style.red("cannot be made"),
            None => "not in FOON".to_string(),
        };
        if paper {
            match crate::experiment::paper::units(&r.goal.label, r.algorithm) {
                Some(n) if Some(n as usize) == r.units() => s.push_str(" (paper: same)"),
                Some(n) => write!(s, " (paper: {n})").unwrap(),
                None => {}
            }
        }
        s
    };
    let mut table: Vec<Vec<String>> = vec![
        std::iter::once("goal".to_string())
            .chain(algorithms.iter().map(|a| a.name().to_string()))
            .collect(),
    ];
    for g in &goals {
        let mut line = vec![g.to_string()];
        for a in algorithms {
            let r = rows
                .iter()
                .find(|r| names.shown(&r.goal) == *g && r.algorithm == *a);
            line.push(r.map(cell).unwrap_or_default());
        }
        table.push(line);
    }
    let mut out = aligned(&table);
    let mut notes = String::new();
    let mut told: Vec<&str> = Vec::new();
    for r in rows {
        let Some(why) = crate::emit::why_not::why(p, r) else {
            continue;
        };
        // That a goal cannot be made, or is not in the FOON, holds for every
        // algorithm: say it once.
        let per_goal = !matches!(r.outcome, Outcome::Tree { .. });
        let goal = names.shown(&r.goal);
        if per_goal {
            if told.contains(&goal) {
                continue;
            }
            told.push(goal);
            let _ = writeln!(notes, "  {goal}: {why}");
        } else {
            let _ = writeln!(notes, "  {goal} / {}: {why}", r.algorithm);
        }
    }
    if !notes.is_empty() {
        out.push_str("\nwhy not:\n");
        out.push_str(&notes);
    }
    out
}

/// Left-aligned columns separated by two spaces, a rule under the header.
/// Colour codes in cells take no room.
pub fn aligned(rows: &[Vec<String>]) -> String {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    let width: Vec<usize> = (0..cols)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|s| visible_len(s))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for (i, r) in rows.iter().enumerate() {
        let mut line = String::new();
        for (c, s) in r.iter().enumerate() {
            let pad = width[c] - visible_len(s);
            line.push_str(s);
            if c + 1 < r.len() {
                line.push_str(&" ".repeat(pad + 2));
            }
        }
        out.push_str(line.trim_end());
        out.push('\n');
        if i == 0 {
            let total: usize = width.iter().sum::<usize>() + 2 * cols.saturating_sub(1);
            out.push_str(&"-".repeat(total));
            out.push('\n');
        }
    }
    out
}
