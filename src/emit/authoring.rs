//! The authoring commands' reports for people: the merge summary, the stats
//! tables and the lint findings.

use crate::authoring::lint::{self, Finding};
use crate::authoring::merge::Summary;
use crate::authoring::stats::{Count, Stats};
use crate::load::files::Progress;
use std::fmt::Write;

/// The merge summary for people, on one line, naming the file written
/// (`out_path`).
pub fn merge_summary(s: &Summary, out_path: &str) -> String {
    let mut out = format!(
        "merged {} file(s) into {out_path}: {} units read, {} unique units, {} objects, {} motions",
        s.files, s.units_read, s.unique_units, s.objects, s.motions
    );
    if s.skipped_units > 0 {
        let _ = write!(out, ", {} defective unit(s) skipped", s.skipped_units);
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
            let _ = writeln!(out, "  {:>6}  {}", c.count, c.name);
        }
    }
    out
}

/// The findings for people, one `FILE:LINE: kind: message` line each, then a
/// line counting them by kind.
pub fn lint(findings: &[Finding]) -> String {
    let mut out = String::new();
    for f in findings {
        match &f.at {
            Some(at) => {
                let _ = writeln!(out, "{at}: {}: {}", f.kind.name(), f.message);
            }
            None => {
                let _ = writeln!(out, "{}: {}", f.kind.name(), f.message);
            }
        }
    }
    let counts: Vec<String> = lint::counts(findings)
        .into_iter()
        .filter(|&(_, n)| n > 0)
        .map(|(k, n)| format!("{n} {}", k.name()))
        .collect();
    let _ = write!(out, "{} finding(s)", findings.len());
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
