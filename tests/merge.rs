//! `foon merge`: subgraphs into a universal FOON.

mod authoring_util;
mod common;

use authoring_util::{dump, foon, p, read, stderr, stdout, write};
use foon::FoonBuilder;
use foon::{formats::OnBadUnit, formats::read_foon_with};
use std::path::PathBuf;

const PLAIN: &str =
    "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\t0:01\t0:03\nO\tonion\nS\tchopped\nO\tknife\n//\n";
const IDED: &str = "# Source:\thttp://example.org\r\n//\r\nO7\tonion\t1\r\nS2\tchopped\r\nO9\tpan\t0\r\nM4\tpour\t0:05\t0:08\r\nO9\tpan\t0\r\nS3\tcontains\t{onion}\r\n//\r\nO7\tonion\t1\r\nS2\twhole\r\nO8\tknife\t1\r\nM5\tchop\t0:01\t0:03\r\nO7\tonion\t0\r\nS2\tchopped\r\nO8\tknife\t1\r\n//\r\n";

#[test]
fn merges_both_dialects_dropping_duplicates_and_keeping_times_and_sources() {
    let d = tempfile::tempdir().unwrap();
    let a = write(d.path(), "a.txt", PLAIN);
    let b = write(d.path(), "b.txt", IDED);
    let out = d.path().join("u.txt");
    let o = foon(&["merge", p(&a), p(&b), "-o", p(&out), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(
        summary,
        serde_json::json!({"files": 2, "units_read": 3, "unique_units": 2, "objects": 5,
                           "motions": 2, "skipped_units": 0})
    );
    let text = std::fs::read_to_string(&out).unwrap();
    // The chop of b.txt repeats a.txt's (the flags differ, but they are notes,
    // not identity), so a.txt's is kept, with its place and times.
    assert!(text.contains(&format!(
        "# source: {}:5\nO\tonion\nS\twhole\nO\tknife\nM\tchop\t0:01\t0:03\n",
        p(&a)
    )));
    assert!(text.contains(&format!(
        "# source: {}:6\nO\tonion\t1\nS\tchopped\nO\tpan\t0\nM\tpour\t0:05\t0:08\n",
        p(&b)
    )));
    let f = read(&[&out], false);
    assert_eq!(f.locate(foon::UnitId(1)), format!("{}:6", p(&b)));
    assert_eq!(dump(&f), dump(&read(&[a, b], false)));
}

#[test]
fn a_directory_is_read_in_name_order_and_the_summary_is_for_people_too() {
    let d = tempfile::tempdir().unwrap();
    let sub = d.path().join("subgraphs");
    std::fs::create_dir(&sub).unwrap();
    write(&sub, "2.txt", IDED);
    write(&sub, "1.txt", PLAIN);
    write(&sub, "notes.md", "not a FOON");
    let out = d.path().join("u.txt");
    let o = foon(&["merge", p(&sub), "-o", p(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        format!(
            "merged 2 files into {}: 3 units read, 2 unique units, 5 objects, 2 motions\n",
            p(&out)
        )
    );
    assert!(
        stderr(&o).is_empty(),
        "no progress when stderr is not a terminal"
    );
    let f = read(&[out], false);
    assert!(f.locate(foon::UnitId(0)).ends_with("1.txt:5"));
    let empty = d.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = foon(&["merge", p(&empty), "-o", p(&d.path().join("x.txt"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("holds no .txt or .json FOON file"));
}

#[test]
fn a_failing_merge_leaves_the_old_file_intact() {
    let d = tempfile::tempdir().unwrap();
    let good = write(d.path(), "good.txt", PLAIN);
    let bad = write(
        d.path(),
        "bad.txt",
        "//\nO\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tin\t[bowl\n//\n",
    );
    let out = write(d.path(), "universal.txt", "old universal FOON\n");
    let o = foon(&["merge", p(&good), p(&bad), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o),
        format!(
            "error: {}:6: expected `]` closing the container `[bowl` (--skip-bad-units leaves such units out, with a warning each)\n",
            p(&bad)
        )
    );
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "old universal FOON\n"
    );
    // Merging into one of the inputs: the input survives the failure.
    let o = foon(&["merge", p(&good), p(&bad), "-o", p(&good)]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&good).unwrap(), PLAIN);
    // No temporary file is left behind.
    let mut names: Vec<String> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["bad.txt", "good.txt", "universal.txt"]);
    // A target that cannot be written is an error, and changes nothing.
    let o = foon(&["merge", p(&good), "-o", p(d.path())]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with("error: "));
}

#[test]
fn bad_files_are_errors_naming_file_and_line() {
    let d = tempfile::tempdir().unwrap();
    let mixed = write(
        d.path(),
        "mixed.txt",
        "//\nO\tonion\nM\tchop\nO4\tonion\nS1\tchopped\n//\n",
    );
    let out = d.path().join("u.txt");
    let o = foon(&["merge", p(&mixed), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with(&format!("error: {}:4: line in the ID'd", p(&mixed))),
        "{}",
        stderr(&o)
    );
    // Mixed dialects are the file's fault: skipping bad units does not help.
    let o = foon(&["merge", "--skip-bad-units", p(&mixed), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    let broken = write(
        d.path(),
        "broken.txt",
        &format!("{PLAIN}O\tx\nQ\ty\nM\tm\n//\n"),
    );
    let o = foon(&["merge", p(&broken), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(&format!(
        "{}:11: expected a line starting with O",
        p(&broken)
    )));
    assert!(!out.exists());
    let missing = d.path().join("missing.txt");
    let o = foon(&["merge", p(&missing), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("missing.txt"));
}

#[test]
fn skipping_bad_units_warns_with_their_place_and_keeps_the_rest() {
    let d = tempfile::tempdir().unwrap();
    let broken = write(d.path(), "broken.txt", &format!("O\tx\nO\ty\n//\n{PLAIN}"));
    let out = d.path().join("u.txt");
    let o = foon(&["merge", "--skip-bad-units", p(&broken), "-o", p(&out)]);
    assert!(o.status.success());
    assert_eq!(
        stderr(&o),
        format!(
            "warning: skipped a defective unit: {}:3: the unit that starts at line 1 has no motion line (M)\n",
            p(&broken)
        )
    );
    assert!(stdout(&o).ends_with("1 unique unit, 3 objects, 1 motion, 1 defective unit skipped\n"));
}

#[test]
fn merge_at_a_coarser_level_merges_more() {
    let d = tempfile::tempdir().unwrap();
    let two = "O\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tchopped\nS\tin\t[bowl]\n//\n\
               O\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tchopped\nS\tin\t[board]\n//\n\
               O\tonion\nS\tpeeled\nM\tchop\nO\tonion\nS\tchopped\n//\n";
    let a = write(d.path(), "a.txt", two);
    let counts = |level: &str| {
        let out = d.path().join(format!("u{level}.txt"));
        let o = foon(&["merge", p(&a), "-o", p(&out), "--level", level, "--json"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        (
            v["unique_units"].as_u64().unwrap(),
            v["objects"].as_u64().unwrap(),
        )
    };
    assert_eq!(counts("3"), (3, 5));
    assert_eq!(counts("2"), (2, 3));
    assert_eq!(counts("1"), (1, 1));
    let o = foon(&["merge", p(&a), "-o", "x.txt", "--level", "4"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("expected 1 (label), 2 (label and states) or 3 (full)"));
}

/// The FOON-111 files in name order, read in one pass by the library.
fn one_pass(dir: &std::path::Path) -> (foon::Foon, usize) {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    let mut b = FoonBuilder::default();
    for f in &files {
        let r = std::io::BufReader::new(std::fs::File::open(f).unwrap());
        read_foon_with(r, f.to_str().unwrap(), &mut b, OnBadUnit::Skip).unwrap();
    }
    (b.finish(), files.len())
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn merging_foon_111_equals_reading_it_in_one_pass_and_reads_back_the_same() {
    let data = common::shared_data();
    let dir = data.join("subgraphs/FOON-111");
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("universal.txt");
    // The shared subgraphs hold one unit without a motion line: a plain
    // merge stops there, naming it.
    let o = foon(&["merge", p(&dir), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("0083-pastel-fried_savory_pastry.txt:526: the unit that starts at line 517 has no motion line (M)"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    let o = foon(&[
        "merge",
        "--skip-bad-units",
        p(&dir),
        "-o",
        p(&out),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let (expected, files) = one_pass(&dir);
    assert_eq!(files, 111);
    assert_eq!(summary["files"], 111);
    assert_eq!(summary["skipped_units"], 1);
    assert_eq!(summary["units_read"], expected.units_read());
    assert_eq!(summary["unique_units"], expected.units().len());
    assert_eq!(summary["objects"], expected.objects().len());
    assert!(
        expected.units().len() < expected.units_read(),
        "FOON-111 repeats units"
    );
    let merged = read(&[out], false);
    assert_eq!(merged.units().len(), expected.units().len());
    assert_eq!(
        merged.units_read(),
        merged.units().len(),
        "no duplicate is written"
    );
    assert_eq!(dump(&merged), dump(&expected));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn merging_the_shared_foon_with_itself_changes_nothing() {
    let data = common::shared_data();
    let foon_txt = data.join("FOON.txt");
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("twice.txt");
    let o = foon(&["merge", p(&foon_txt), p(&foon_txt), "-o", p(&out), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(summary["units_read"], 2 * 2376);
    assert_eq!(summary["unique_units"], 2376);
    let original = read(&[&foon_txt], false);
    assert_eq!(dump(&read(&[&out], false)), dump(&original));
    // And merging the result with FOON.txt once more gives the same bytes.
    let again = d.path().join("again.txt");
    let o = foon(&["merge", p(&out), p(&foon_txt), "-o", p(&again)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(&again).unwrap(),
        std::fs::read_to_string(&out).unwrap()
    );
}
