//! Fidelity to the lab's data (issue 11): what the lab's FOONs write that
//! foon used to lose or misread — starred motions, units without outputs and
//! repeated objects (lint), the subgraphs' `# Source:` video links, and the
//! lab's JSON form.

mod authoring_util;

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
