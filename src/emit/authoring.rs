//! The authoring commands' reports for people: the merge summary, the stats
//! tables and the lint findings.

use crate::authoring::lint::{self, Finding};
use crate::authoring::merge::Summary;
use crate::authoring::stats::{Count, Stats};
use crate::emit::readable::{count, more, printable};
use crate::load::files::Progress;
use std::fmt::Write;

/// The merge summary for people, on one line, naming the file written
/// (`out_path`).
pub fn merge_summary(s: &Summary, out_path: &str) -> String {
    let mut out = format!(
        "merged {} into {out_path}: {} read, {}, {}, {}",
        count(s.files, "file"),
        count(s.units_read, "unit"),
        count(s.unique_units, "unique unit"),
        count(s.objects, "object"),
        count(s.motions, "motion")
    );
    if s.skipped_units > 0 {
        let _ = write!(
            out,
            ", {} skipped",
            count(s.skipped_units, "defective unit")
        );
    }
    out.push('\n');
    out
}

/// One line of a progress indication (no line end: it is redrawn in place).
pub fn progress(p: &Progress) -> String {
    // One decimal always, so the line redrawn in place keeps its width.
    let mib = |b: u64| format!("{:.1}", b as f64 / (1u64 << 20) as f64);
    format!(
        "reading {}/{} files, {}/{} MiB",
        p.files_done,
        p.files,
        mib(p.bytes_done),
        mib(p.bytes)
    )
}

/// The stats for people: the counts, then one list per ranking.
pub fn stats(s: &Stats) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "level of detail  {}", s.level);
    let _ = writeln!(
        out,
        "units            {} unique ({} read, {} duplicate)",
        s.units, s.units_read, s.duplicates
    );
    let _ = writeln!(out, "objects          {} ({} labels)", s.objects, s.labels);
    let _ = writeln!(out, "motions          {}", s.motions);
    let _ = writeln!(out, "states           {}", s.states);
    let sections: [(&str, &[Count]); 5] = [
        (
            "most frequent objects (units they appear in)",
            &s.top_objects,
        ),
        ("most frequent motions (units)", &s.top_motions),
        ("most frequent states (object nodes)", &s.top_states),
        (
            "objects with the most producers (candidate units)",
            &s.most_producers,
        ),
        (
            "objects with the most consumers (units taking them)",
            &s.most_consumers,
        ),
    ];
    for (title, list) in sections {
        let _ = writeln!(out, "\n{title}:");
        for c in list {
            let _ = writeln!(out, "  {:>6}  {}", c.count, printable(&c.name));
        }
    }
    out
}

/// Findings of one kind the text lists before `… and N more` (unless asked
/// for all).
pub const LINT_LISTED: usize = 20;

/// The findings for people, one `FILE:LINE: kind: message` line each (at
/// most `LINT_LISTED` of each kind, then `… and N more KIND findings`,
/// unless `all`), then a line counting them by kind.
pub fn lint(findings: &[Finding], all: bool) -> String {
    let mut out = String::new();
    for (kind, n) in lint::counts(findings) {
        let of_kind = findings.iter().filter(|f| f.kind == kind);
        for f in of_kind.take(if all { usize::MAX } else { LINT_LISTED }) {
            let message = printable(&f.message);
            match &f.at {
                Some(at) => {
                    let _ = writeln!(out, "{}: {}: {message}", printable(at), f.kind.name());
                }
                None => {
                    let _ = writeln!(out, "{}: {message}", f.kind.name());
                }
            }
        }
        if !all && n > LINT_LISTED {
            let _ = writeln!(
                out,
                "{} {} findings (--all lists them, --json too)",
                more(n - LINT_LISTED),
                kind.name()
            );
        }
    }
    let counts: Vec<String> = lint::counts(findings)
        .into_iter()
        .filter(|&(_, n)| n > 0)
        .map(|(k, n)| format!("{n} {}", k.name()))
        .collect();
    let _ = write!(out, "{}", count(findings.len(), "finding"));
    if !counts.is_empty() {
        let _ = write!(out, ": {}", counts.join(", "));
    }
    out.push('\n');
    out
}

/// The findings for tools: `{"findings": [{"kind", "at", "message"}], "counts": {kind: n}}`.
pub fn lint_json(findings: &[Finding]) -> serde_json::Value {
    let counts: serde_json::Map<String, serde_json::Value> = lint::counts(findings)
        .into_iter()
        .map(|(k, n)| (k.name().to_string(), n.into()))
        .collect();
    serde_json::json!({ "findings": findings, "counts": counts })
}
