//! The experiment table for people: goal × algorithm → units and whether the
//! tree is executable, with the paper's figure beside ours on request.

use crate::answer::{Outcome, Row};
use crate::emit::readable::printable;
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
    // With the paper's figures the cells are short, `35/33 ok`, so that
    // the table fits 100 columns; a line under it says how to read them.
    let cell = |r: &Row| match r.units() {
        Some(0) if r.executable() => format!("0 {} (in kitchen)", style.green("ok")),
        Some(n) => {
            let figure = match paper
                .then(|| crate::experiment::paper::units(&r.goal.label, r.algorithm))
                .flatten()
            {
                Some(theirs) => format!("{n}/{theirs}"),
                None => n.to_string(),
            };
            let verdict = match (r.executable(), paper) {
                (true, _) => style.green("ok"),
                (false, true) => style.red("no"),
                (false, false) => style.red("NOT EXECUTABLE"),
            };
            format!("{figure} {verdict}")
        }
        None if matches!(r.outcome, Outcome::CannotMake { .. }) => style.red("cannot be made"),
        None => "not in FOON".to_string(),
    };
    let mut table: Vec<Vec<String>> = vec![
        std::iter::once("goal".to_string())
            .chain(algorithms.iter().map(|a| a.name().to_string()))
            .collect(),
    ];
    for g in &goals {
        let mut line = vec![printable(g).into_owned()];
        for a in algorithms {
            let r = rows
                .iter()
                .find(|r| names.shown(&r.goal) == *g && r.algorithm == *a);
            line.push(r.map(cell).unwrap_or_default());
        }
        table.push(line);
    }
    let mut out = aligned(&table);
    if paper {
        let figures = rows
            .iter()
            .any(|r| crate::experiment::paper::units(&r.goal.label, r.algorithm).is_some());
        out.push_str(if figures {
            "(units: ours/the paper's; ok: executable; no: NOT EXECUTABLE, why below)\n"
        } else {
            "(ok: executable; no: NOT EXECUTABLE, why below)\n"
        });
    }
    // Each reason once: that a goal cannot be made, or is not in the FOON,
    // holds for every algorithm; a tree that cannot run is told with every
    // algorithm whose tree fails so.
    let mut notes: Vec<(&str, Vec<&str>, String)> = Vec::new();
    for r in rows {
        let Some(why) = crate::emit::why_not::why(p, r) else {
            continue;
        };
        let per_goal = !matches!(r.outcome, Outcome::Tree { .. });
        let goal = names.shown(&r.goal);
        match notes.iter_mut().find(|(g, _, w)| *g == goal && *w == why) {
            Some((_, algorithms, _)) => {
                if !per_goal {
                    algorithms.push(r.algorithm.name());
                }
            }
            None => notes.push((
                goal,
                if per_goal {
                    Vec::new()
                } else {
                    vec![r.algorithm.name()]
                },
                why,
            )),
        }
    }
    if !notes.is_empty() {
        out.push_str("\nwhy not:\n");
        for (goal, algorithms, why) in notes {
            let goal = printable(goal);
            let why = printable(&why);
            if algorithms.is_empty() {
                let _ = writeln!(out, "  {goal}: {why}");
            } else {
                let _ = writeln!(out, "  {goal} / {}: {why}", algorithms.join(", "));
            }
        }
    }
    out
}

/// [`aligned`], its last column cut (with `…`) so that no line is wider
/// than `max` columns, and `wide` columns (by index) cut to `wide_max`
/// first; true in the second place when a cell was cut.
pub fn aligned_within(
    rows: &[Vec<String>],
    max: usize,
    wide: &[usize],
    wide_max: usize,
) -> (String, bool) {
    let mut rows = rows.to_vec();
    let mut cut = false;
    for r in rows.iter_mut().skip(1) {
        for &c in wide {
            if let Some(s) = r.get_mut(c) {
                cut |= cut_to(s, wide_max);
            }
        }
    }
    let width = widths(&rows);
    let cols = width.len();
    if cols > 0 {
        let before: usize = width[..cols - 1].iter().map(|w| w + 2).sum();
        let room = max.saturating_sub(before).max(12);
        for r in rows.iter_mut().skip(1) {
            if let Some(s) = r.get_mut(cols - 1) {
                cut |= cut_to(s, room);
            }
        }
    }
    (aligned(&rows), cut)
}

/// A table's first row, its column names.
pub fn header(names: &[&str]) -> Vec<String> {
    names.iter().map(|n| n.to_string()).collect()
}

/// The widest cell of each column, colour codes taking no room.
fn widths(rows: &[Vec<String>]) -> Vec<usize> {
    let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
    (0..cols)
        .map(|c| {
            rows.iter()
                .filter_map(|r| r.get(c))
                .map(|s| visible_len(s))
                .max()
                .unwrap_or(0)
        })
        .collect()
}

/// Cuts `s` to `n` characters, the last of them `…`; true when it did.
fn cut_to(s: &mut String, n: usize) -> bool {
    if s.chars().count() <= n {
        return false;
    }
    let keep: String = s.chars().take(n.saturating_sub(1)).collect();
    *s = format!("{}…", keep.trim_end());
    true
}

/// Left-aligned columns separated by two spaces, a rule under the header.
/// Colour codes in cells take no room.
pub fn aligned(rows: &[Vec<String>]) -> String {
    let width = widths(rows);
    let cols = width.len();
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
