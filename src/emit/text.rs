//! The text answer of `foon search`: a summary and the numbered steps as `#`
//! comments, then the tree as FOON text, so the whole answer still reads
//! back as a FOON.

use crate::answer::Row;
use crate::emit::readable;
use crate::model::graph::UnitId;
use crate::model::problem::Problem;
use crate::model::tree::Verdict;
use crate::search::{Found, Mode};
use std::fmt::Write;

/// The bytes of an object's words: its label, states, ingredients and
/// container, each once, each as long as `measure` says (its length, or
/// its length escaped for XML).
pub fn object_words(
    p: &Problem,
    o: crate::model::object::ObjId,
    measure: impl Fn(&str) -> usize,
) -> u64 {
    let f = &p.foon;
    let o = f.object(o);
    let len = |s| measure(f.names.resolve(s)) as u64;
    len(o.label())
        + o.states().iter().map(|&s| len(s)).sum::<u64>()
        + o.ingredients().iter().map(|&s| len(s)).sum::<u64>()
        + o.container().map_or(0, len)
}

/// The units' FOON text, estimated from above: 48 bytes a unit and its
/// motion name, each object's words `times` with 32 bytes of lines and
/// marks.
fn unit_bytes(p: &Problem, units: &[UnitId], times: u64) -> u64 {
    let f = &p.foon;
    units
        .iter()
        .map(|&u| {
            48 + f.motion_name(u).len() as u64
                + f.inputs(u)
                    .iter()
                    .chain(f.outputs(u))
                    .map(|&o| times * object_words(p, o, str::len) + 32)
                    .sum::<u64>()
        })
        .sum()
}

/// The memory the text answer of `units` takes while it is made and
/// written, found before it is made: each object's words twice (the steps
/// and the FOON lines) with 32 bytes of lines and marks, 48 a unit, all of
/// it 2.5 times (the text, the steps listed first, a string's growth).
/// Measured on a chain of 100,000 units (objects of 9 characters): 8.2 MB
/// of text, 19 MB of peak growth; this gives 37 MB.
pub fn bytes_for(p: &Problem, units: &[UnitId]) -> u64 {
    unit_bytes(p, units, 2) / 2 * 5
}

/// The memory the units' FOON text alone takes while it is made (a file
/// of `experiment --out`): the text's lines, twice for a string's growth.
pub fn foon_bytes_for(p: &Problem, units: &[UnitId]) -> u64 {
    unit_bytes(p, units, 1) * 2
}

/// The text answer of `foon search`: the summary (goal, algorithm, units,
/// depth, cost, probability, verdict) and the numbered steps as `#` comments,
/// then the units in `order` as FOON text.
pub fn search_result(
    p: &Problem,
    row: &Row,
    mode: Mode,
    found: &Found,
    verdict: &Verdict,
    order: &[UnitId],
) -> String {
    let f = &p.foon;
    let mut out = String::new();
    let mode = crate::answer::effective_mode(row.algorithm, mode);
    let _ = writeln!(
        out,
        "# goal: {}",
        readable::printable(&f.describe(found.tree.goal))
    );
    let _ = writeln!(out, "# algorithm: {} ({mode})", row.algorithm);
    let _ = writeln!(out, "# units: {}", found.tree.units.len());
    let probability = found.tree.probability(p);
    figures(&mut out, found.depth, found.cost, probability);
    match verdict {
        Verdict::Executable { order } if order.is_empty() => {
            let _ = writeln!(
                out,
                "# executable: yes: the goal is already in the kitchen; nothing to do"
            );
        }
        _ => out.push_str(&verdict_line(p, verdict)),
    }
    if let Verdict::Executable { order } = verdict {
        out.push_str(&numbered(p, order, "#  ", |_| String::new()));
    }
    crate::format::foon_text::write_units(f, order, &mut out);
    out
}

/// The figures of a summary after its units: the depth (IDS), the proven
/// optimum (the exact searches) and the probability.
pub(crate) fn figures(out: &mut String, depth: Option<u32>, cost: Option<f64>, probability: f64) {
    if let Some(d) = depth {
        let _ = writeln!(out, "# depth: {d}");
    }
    if let Some(c) = cost {
        let _ = writeln!(
            out,
            "# optimal cost: {} (proven minimal)",
            readable::number(c)
        );
    }
    let _ = writeln!(out, "# probability: {}", readable::probability(probability));
}

/// Whether the tree runs, as the summary's last line: `yes` introduces the
/// steps, `no` says what blocks it.
pub(crate) fn verdict_line(p: &Problem, verdict: &Verdict) -> String {
    match verdict {
        Verdict::Executable { .. } => "# executable: yes; steps in execution order:\n".into(),
        Verdict::Blocked(b) => format!(
            "# executable: no: {}\n",
            crate::emit::why_not::blocked(p, b)
        ),
    }
}

/// The steps of `order`, one line each after `lead`: number, `tag` (the
/// performer, for human steps), motion, inputs and outputs (lists bounded,
/// labels escaped).
pub(crate) fn numbered(
    p: &Problem,
    order: &[UnitId],
    lead: &str,
    tag: impl Fn(UnitId) -> String,
) -> String {
    let list = |v: &[String]| {
        readable::printable(&readable::bounded(v, readable::LIST_MAX, ", ")).into_owned()
    };
    let mut out = String::new();
    for s in crate::emit::json::steps(p, order) {
        let _ = writeln!(
            out,
            "{lead}{:>3}. {}{}: {} -> {}",
            s.step,
            tag(UnitId(s.unit)),
            readable::printable(&s.motion),
            list(&s.inputs),
            list(&s.outputs)
        );
    }
    out
}

/// Every line of `text` as a `#` comment.
pub fn commented(text: &str) -> String {
    text.lines().map(|l| format!("# {l}\n")).collect()
}
