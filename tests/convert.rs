//! `foon convert`: plain text, ID'd text and JSON, with lossless round trips.

mod authoring_util;
mod common;

use authoring_util::{dump, foon, p, read, stderr, stdout, write};
use std::path::{Path, PathBuf};

/// Notes on motions and objects, ingredients in a written order, a state
/// before and after a container, a duplicate, `{}` and `[]` naming nothing.
const RICH: &str = "# made for the test\n//\nO\tbowl\t1\nS\tempty\nO\tonion\t0\nS\tchopped\nS\tin\t[cutting board]\nM\tpour\t0:05\t0:08\nO\tbowl\t0\nS\tcontains\t{onion,salt}\nS\tfull\nO\tcutting board\n//\nO\tbowl\nS\tcontains\t{salt,onion}\nS\tfull\nM\tmix\tAssumed\nO\tbowl\nS\tmixed\nS\ton\t[]\nS\tof\t{}\n//\nO\tbowl\t1\nS\tempty\nO\tonion\t0\nS\tin\t[cutting board]\nS\tchopped\nM\tpour\tlater\nO\tcutting board\nO\tbowl\t0\nS\tfull\nS\tcontains\t{salt,onion}\n//\n";

fn convert(input: &Path, out: &Path, to: &str) {
    let o = foon(&["convert", p(input), "-o", p(out), "--to", to]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
}

/// Converts `start` through every form and back, checking the graph at
/// every step; returns the JSON written first.
fn round_trip(start: &Path, dir: &Path) -> String {
    let expected = dump(&read(&[start], false));
    let steps = [
        ("a.json", "json"),
        ("b.txt", "ided"),
        ("c.txt", "plain"),
        ("d.json", "json"),
        ("e.txt", "plain"),
        ("f.txt", "ided"),
    ];
    let mut from: PathBuf = start.to_path_buf();
    for (name, to) in steps {
        let next = dir.join(name);
        convert(&from, &next, to);
        assert_eq!(dump(&read(&[&next], false)), expected, "after {name}");
        from = next;
    }
    let first = std::fs::read_to_string(dir.join("a.json")).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("d.json")).unwrap(),
        first,
        "JSON read and written again is the same text"
    );
    first
}

#[test]
fn round_trips_through_every_form_lose_nothing() {
    let d = tempfile::tempdir().unwrap();
    let start = write(d.path(), "rich.txt", RICH);
    let json = round_trip(&start, d.path());
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["format"], "foon");
    assert_eq!(v["version"], 1);
    assert_eq!(
        v["units"].as_array().unwrap().len(),
        2,
        "the duplicate is dropped"
    );
    assert_eq!(
        v["units"][0],
        serde_json::json!({
            "motion": "pour", "note": "0:05\t0:08",
            "source": {"file": p(&start), "line": 8},
            "inputs": [
                {"label": "bowl", "states": ["empty"], "ingredients": [], "container": null, "note": "1"},
                {"label": "onion", "states": ["chopped"], "ingredients": [], "container": "cutting board", "note": "0"}],
            "outputs": [
                {"label": "bowl", "states": ["full"], "ingredients": ["onion", "salt"], "container": null, "note": "0"},
                {"label": "cutting board", "states": [], "ingredients": [], "container": null}]
        })
    );
    let ided = std::fs::read_to_string(d.path().join("b.txt")).unwrap();
    assert!(ided.contains("O0\tbowl\t1\nS0\tempty\nO1\tonion\t0\nS1\tchopped\nS2\tin\t[cutting board]\nM0\tpour\t0:05\t0:08\n"), "{ided}");
}

#[test]
fn the_output_format_follows_the_extension_and_stdout_is_the_default() {
    let d = tempfile::tempdir().unwrap();
    let start = write(d.path(), "rich.txt", RICH);
    let out = d.path().join("x.json");
    let o = foon(&["convert", p(&start), "-o", p(&out)]);
    assert!(o.status.success());
    assert!(
        std::fs::read_to_string(&out)
            .unwrap()
            .starts_with("{\n  \"format\": \"foon\"")
    );
    let o = foon(&["convert", p(&out), "--no-sources"]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(text.starts_with("//\nO\tbowl\t1\n"));
    assert!(!text.contains('#'));
    // Without the comments, units are placed where they now stand.
    let back = write(d.path(), "back.txt", &text);
    assert_eq!(
        read(&[&back], false).locate(foon::UnitId(1)),
        format!("{}:16", p(&back))
    );
}

#[test]
fn bad_inputs_are_errors_naming_file_and_line() {
    let d = tempfile::tempdir().unwrap();
    let json = write(
        d.path(),
        "bad.json",
        "{\"format\": \"foon\", \"version\": 1, \"units\": [\n  {\"motion\": \"pour\", \"inputs\": [], \"outputs\": []},\n  {\"motion\": \"mix\", \"inputs\": [{\"label\": \"\"}], \"outputs\": []}\n]}\n",
    );
    let o = foon(&["convert", p(&json)]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o),
        format!(
            "error: {}:3: empty label (--skip-bad-units leaves such units out, with a warning each)\n",
            p(&json)
        )
    );
    let unknown = write(
        d.path(),
        "unknown.json",
        "{\"format\": \"foon\", \"version\": 1, \"units\": [\n {\"motion\": \"a\", \"inputs\": [], \"outputs\": [], \"time\": 3}]}",
    );
    let o = foon(&["convert", p(&unknown)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with(&format!("error: {}:2:", p(&unknown))),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("unknown field `time`"));
    let truncated = write(
        d.path(),
        "cut.json",
        "{\"format\": \"foon\", \"version\": 1, \"units\": [\n",
    );
    let o = foon(&["convert", p(&truncated)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with(&format!("error: {}:2:", p(&truncated))),
        "{}",
        stderr(&o)
    );
    let mixed = write(d.path(), "mixed.txt", "O1\ta\nM\tm\n");
    let out = write(d.path(), "out.json", "keep me");
    let o = foon(&["convert", p(&mixed), "-o", p(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with(&format!("error: {}:2: line in the plain", p(&mixed))));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "keep me");
    let o = foon(&["convert", p(&mixed), "--to", "yaml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("expected plain, ided, json or lab-json"));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn shared_subgraph_and_universal_foon_round_trip() {
    let data = common::shared_data();
    let d = tempfile::tempdir().unwrap();
    round_trip(
        &data.join("subgraphs/FOON-111/0001-whipped_cream.txt"),
        d.path(),
    );
    let d = tempfile::tempdir().unwrap();
    round_trip(&data.join("FOON.txt"), d.path());
}

#[test]
fn the_schema_documents_what_is_read() {
    let doc = include_str!("../docs/json-schema.md");
    let start = doc.find("```json\n").unwrap() + 8;
    let end = start + doc[start..].find("```").unwrap();
    let mut b = foon::FoonBuilder::default();
    let s = foon::formats::read_foon_json(
        &doc[start..end],
        "schema.md",
        &mut b,
        foon::formats::OnBadUnit::Fail,
    )
    .unwrap();
    assert_eq!(s.units, 1);
    let f = b.finish();
    assert_eq!(
        f.locate(foon::UnitId(0)),
        "subgraphs/FOON-111/0001-whipped_cream.txt:33"
    );
    assert_eq!(
        f.unit(foon::UnitId(0)).note.as_deref(),
        Some("Assumed\tAssumed")
    );
}
