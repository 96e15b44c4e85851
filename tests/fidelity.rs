//! Fidelity to the lab's data (issue 11): what the lab's FOONs write that
//! foon used to lose or misread — starred motions, units without outputs and
//! repeated objects (lint), the subgraphs' `# Source:` video links, and the
//! lab's JSON form.

mod authoring_util;
mod common;

use authoring_util::{foon, p, stderr, stdout, write};
use foon::format::{Dialect, Motions, read_foon_str, read_motions_str};
use foon::{Problem, UnitId};

/// Two pours of the same objects, one starred (done on several objects at
/// once), and a starred sprinkle.
const STARRED: &str = "//\nO\tsalt\nO\tbowl\nM\tpour*\t0:01\t0:02\nO\tbowl\nS\tcontains\t{salt}\n//\n\
O\tsalt\nO\tbowl\nM\tpour\nO\tbowl\nS\tcontains\t{salt}\n//\n\
O\tpepper\nO\tbowl\nM\tsprinkle*\nO\tbowl\nS\tcontains\t{pepper}\n//\n";

#[test]
fn a_starred_motion_is_its_base_motion_marked() {
    let f = read_foon_str(STARRED, "s.txt").unwrap();
    assert_eq!(f.units().len(), 2 + 1, "pour* and pour stay two units");
    let u = UnitId(0);
    assert_eq!(f.motion_name(u), "pour");
    assert!(f.unit(u).starred);
    assert_eq!(f.motion_written(u), "pour*");
    assert!(!f.unit(UnitId(1)).starred);
    assert_eq!(f.motion_name(UnitId(2)), "sprinkle");
    let motions: Motions = read_motions_str("pour\t0.9\nsprinkle\t0.7\n", "m.txt").unwrap();
    let problem = Problem::new(f, &[], &Default::default(), &motions);
    assert_eq!(problem.success(UnitId(0)), 0.9, "the base motion's rate");
    assert_eq!(problem.success(UnitId(2)), 0.7);
    assert!(problem.unknown_motions().is_empty());
}

#[test]
fn the_star_is_written_back_in_every_form() {
    let f = read_foon_str(STARRED, "s.txt").unwrap();
    for dialect in [Dialect::Plain, Dialect::Ided] {
        let mut text = String::new();
        foon::format::foon_text::write_foon(&f, dialect, false, &mut text);
        assert!(text.contains("\tpour*\t0:01\t0:02\n"), "{text}");
        assert!(text.contains("\tsprinkle*\n"), "{text}");
        let back = read_foon_str(&text, "t.txt").unwrap();
        assert_eq!(back.units().len(), 3);
        assert!(back.unit(UnitId(0)).starred && !back.unit(UnitId(1)).starred);
    }
    let mut json = String::new();
    foon::format::foon_json::write_foon(&f, &mut json);
    assert!(json.contains("\"motion\": \"pour*\""), "{json}");
}

#[test]
fn lint_knows_starred_motions() {
    let dir = tempfile::tempdir().unwrap();
    let foon_txt = write(dir.path(), "FOON.txt", STARRED);
    let motions = write(dir.path(), "motion.txt", "pour\t0.9\nsprinkle\t0.7\n");
    let o = foon(&["lint", p(&foon_txt), "--motions", p(&motions)]);
    assert!(
        !stdout(&o).contains("unknown-motion"),
        "{}{}",
        stdout(&o),
        stderr(&o)
    );
}

/// Runs `foon lint --json ARGS` and returns the findings as (kind, at, message).
fn lint_findings(args: &[&str]) -> Vec<(String, String, String)> {
    let o = foon(&[&["lint", "--json"], args].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    v["findings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            (
                x["kind"].as_str().unwrap().to_string(),
                x["at"].as_str().unwrap_or_default().to_string(),
                x["message"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn lint_reports_units_without_outputs_and_repeated_objects() {
    let dir = tempfile::tempdir().unwrap();
    let text = "//\nO\ttong\nM\tpick\n//\nO\tsugar\nS\tin\t[bowl]\nO\tsugar\nS\tin\t[bowl]\nM\tbeat\nO\tbowl\nS\tcontains\t{sugar}\n//\n";
    let f = write(dir.path(), "FOON.txt", text);
    let found = lint_findings(&[p(&f)]);
    let at = |line: u32| format!("{}:{line}", p(&f));
    assert!(
        found.contains(&(
            "no-outputs".into(),
            at(3),
            "unit `pick` has no output object: nothing follows its motion line".into()
        )),
        "{found:?}"
    );
    assert!(
        found.contains(&(
            "repeated-object".into(),
            at(9),
            "unit `beat` lists sugar (in [bowl]) 2 times among its inputs".into()
        )),
        "{found:?}"
    );
    let o = foon(&["lint", p(&f)]);
    let text = stdout(&o);
    assert!(text.contains(":3: no-outputs: unit `pick`"), "{text}");
    assert!(text.contains("1 no-outputs, 1 repeated-object"), "{text}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn lint_finds_the_shared_foons_unit_without_outputs_and_repeated_sugar() {
    let data = common::shared_data();
    let found = lint_findings(&["--data", p(&data)]);
    let at = |line: u32| format!("{}:{line}", p(&data.join("FOON.txt")));
    let of = |kind: &str| -> Vec<&(String, String, String)> {
        found.iter().filter(|f| f.0 == kind).collect()
    };
    let none = of("no-outputs");
    assert!(none.iter().any(|f| f.1 == at(25433)), "{none:?}");
    let repeated = of("repeated-object");
    assert!(
        repeated.iter().any(|f| f.1 == at(15746)
            && f.2
                .contains("`beat` lists sugar (granulated; in [bowl]) 2 times")),
        "{repeated:?}"
    );
    eprintln!(
        "FOON.txt: {} unit(s) without outputs, {} repeated object(s)",
        none.len(),
        repeated.len()
    );
}
