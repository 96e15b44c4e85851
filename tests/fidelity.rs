//! Fidelity to the lab's data (issue 11): what the lab's FOONs write that
//! foon used to lose or misread — starred motions, units without outputs and
//! repeated objects (lint), the subgraphs' `# Source:` video links, and the
//! lab's JSON form.

mod authoring_util;
mod common;

use authoring_util::{foon, p, stderr, stdout, write};
use foon::{Problem, UnitId};
use foon::{
    formats::Dialect, formats::SuccessRates, formats::read_foon_str, formats::read_motions_str,
};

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
    let motions: SuccessRates = read_motions_str("pour\t0.9\nsprinkle\t0.7\n", "m.txt").unwrap();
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
        foon::formats::foon_text::write_foon(&f, dialect, false, &mut text);
        assert!(text.contains("\tpour*\t0:01\t0:02\n"), "{text}");
        assert!(text.contains("\tsprinkle*\n"), "{text}");
        let back = read_foon_str(&text, "t.txt").unwrap();
        assert_eq!(back.units().len(), 3);
        assert!(back.unit(UnitId(0)).starred && !back.unit(UnitId(1)).starred);
    }
    let mut json = String::new();
    foon::formats::foon_json::write_foon(&f, &mut json);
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
fn lint_reports_each_repeated_object_once_where_it_first_appears() {
    let dir = tempfile::tempdir().unwrap();
    // Outputs a, b, a, c, b, a: a three times, b twice, c once.
    let mut text = String::from("O\tbowl\nM\tmix\n");
    for l in ["a", "b", "a", "c", "b", "a"] {
        text += &format!("O\t{l}\n");
    }
    let f = write(dir.path(), "FOON.txt", &text);
    let found: Vec<String> = lint_findings(&[p(&f)])
        .into_iter()
        .filter(|f| f.0 == "repeated-object")
        .map(|f| f.2)
        .collect();
    assert_eq!(
        found,
        [
            "unit `mix` lists a 3 times among its outputs",
            "unit `mix` lists b 2 times among its outputs"
        ]
    );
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

const LINKED: &str = "# Source:\thttp://foonets.com/a.mp4\r\n# Source:\thttps://www.youtube.com/watch?v=x\r\n//\r\nO1\tbowl\t1\r\nM2\tpour\tAssumed\r\nO1\tbowl\t0\r\nS3\tcontains\t{salt}\r\n//\r\n";

#[test]
fn merge_and_convert_carry_the_video_links() {
    let dir = tempfile::tempdir().unwrap();
    let a = write(dir.path(), "a.txt", LINKED);
    let b = write(dir.path(), "b.txt", &STARRED.replace("salt", "sugar"));
    let out = dir.path().join("u.txt");
    let o = foon(&["merge", p(&a), p(&b), "-o", p(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let merged = std::fs::read_to_string(&out).unwrap();
    let expected = format!(
        "//\n# Source:\thttp://foonets.com/a.mp4\n# Source:\thttps://www.youtube.com/watch?v=x\n# source: {}:5\nO\tbowl\t1\n",
        p(&a)
    );
    assert!(merged.starts_with(&expected), "{merged}");
    assert_eq!(merged.matches("# Source:").count(), 2, "{merged}");
    // The links stay with the subgraph they came from, through a second
    // merge and a conversion.
    let f = foon::formats::read_foon_str(&merged, "u.txt").unwrap();
    let links: Vec<(&str, &str)> = f
        .links()
        .iter()
        .map(|(s, l)| (f.sources()[*s as usize].as_str(), &**l))
        .collect();
    assert_eq!(
        links,
        [
            (p(&a), "http://foonets.com/a.mp4"),
            (p(&a), "https://www.youtube.com/watch?v=x")
        ]
    );
    let again = dir.path().join("v.txt");
    assert!(foon(&["merge", p(&out), "-o", p(&again)]).status.success());
    assert_eq!(std::fs::read_to_string(&again).unwrap(), merged);
    let o = foon(&["convert", p(&a), "--to", "ided"]);
    assert!(stdout(&o).contains("# Source:\thttps://www.youtube.com/watch?v=x\n"));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn merging_foon_111_keeps_its_58_video_links() {
    let data = common::shared_data();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("u.txt");
    let sub = data.join("subgraphs/FOON-111");
    let o = foon(&["merge", p(&sub), "--skip-bad-units", "-o", p(&out)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let merged = std::fs::read_to_string(&out).unwrap();
    assert_eq!(merged.matches("\n# Source:\t").count(), 58);
    let f = foon::formats::read_foon_str(&merged, "u.txt").unwrap();
    let files: std::collections::BTreeSet<u32> = f.links().iter().map(|l| l.0).collect();
    assert_eq!((f.links().len(), files.len()), (58, 35));
    assert!(
        merged.contains(&format!(
            "# Source:\thttps://www.youtube.com/watch?v=jWvoUR_s1Vs\n# source: {}:8\n",
            p(&sub.join("0001-whipped_cream.txt"))
        )),
        "the links come before the provenance comment of their subgraph's first unit"
    );
}

/// A unit as FOON_API's `FOON_to_JSON` writes it (its keys, its string flags).
const LAB_JSON: &str = r#"{"functional_units": [{"input_nodes": [
  {"object_id": 73, "object_label": "carton", "object_states": [{"state_id": 23, "state_label": "contains"}],
   "ingredients": ["heavy cream"], "object_in_motion": "1", "has_portions": "False"},
  {"object_id": 227, "object_label": "heavy cream", "object_states": [{"state_id": 65, "state_label": "in", "relative_object": "carton"}],
   "ingredients": [], "object_in_motion": "1", "has_portions": "False"}],
 "motion_node": {"motion_id": 54, "motion_label": "pour*", "start_time": "0:05", "end_time": "0:08"},
 "output_nodes": [
  {"object_id": 227, "object_label": "heavy cream", "object_states": [{"state_id": 3, "state_label": "liquid"}, {"state_id": 65, "state_label": "in", "relative_object": "bowl"}],
   "ingredients": [], "object_in_motion": "0", "has_portions": "False"}]}],
 "source": ["https://www.youtube.com/watch?v=x"]}"#;

#[test]
fn the_labs_json_form_is_read_and_written() {
    let dir = tempfile::tempdir().unwrap();
    let lab = write(dir.path(), "lab.json", LAB_JSON);
    let o = foon(&["convert", p(&lab), "--to", "ided", "--no-sources"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.starts_with("//\n# Source:\thttps://www.youtube.com/watch?v=x\n"),
        "{text}"
    );
    assert!(
        text.contains("\tcarton\t1\nS0\tcontains\t{heavy cream}\n"),
        "{text}"
    );
    assert!(text.contains("\tpour*\t0:05\t0:08\n"), "{text}");
    assert!(text.contains("\tliquid\nS"), "{text}");
    // And back: the lab's keys, and the same graph.
    let o = foon(&["convert", p(&lab), "--to", "lab-json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let unit = &v["functional_units"][0];
    assert_eq!(unit["motion_node"]["motion_label"], "pour*");
    assert_eq!(unit["motion_node"]["start_time"], "0:05");
    assert_eq!(
        unit["input_nodes"][1]["object_states"][0]["relative_object"],
        "carton"
    );
    assert_eq!(unit["input_nodes"][0]["ingredients"][0], "heavy cream");
    assert_eq!(unit["input_nodes"][0]["object_in_motion"], "1");
    assert_eq!(v["source"][0], "https://www.youtube.com/watch?v=x");
    let again = write(dir.path(), "again.json", &stdout(&o));
    let a = authoring_util::read(&[&lab], false);
    let b = authoring_util::read(&[&again], false);
    let describe = |f: &foon::Foon| -> Vec<String> {
        f.unit_ids()
            .map(|u| {
                let io: Vec<String> = f
                    .inputs(u)
                    .iter()
                    .chain(f.outputs(u))
                    .map(|&o| f.describe(o))
                    .collect();
                format!("{} {:?} {io:?}", f.motion_written(u), f.unit(u).note)
            })
            .collect()
    };
    assert_eq!(describe(&a), describe(&b));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn foon_111_goes_to_the_labs_json_and_back() {
    let data = common::shared_data();
    let sub = data.join("subgraphs/FOON-111/0001-whipped_cream.txt");
    let dir = tempfile::tempdir().unwrap();
    let lab = dir.path().join("w.json");
    let o = foon(&["convert", p(&sub), "--to", "lab-json", "-o", p(&lab)]);
    assert!(o.status.success(), "{}", stderr(&o));
    let a = authoring_util::read(&[&sub], false);
    let b = authoring_util::read(&[&lab], false);
    assert_eq!(a.units().len(), b.units().len());
    assert_eq!(a.objects().len(), b.objects().len());
    for (x, y) in a.objects().iter().zip(b.objects()) {
        assert_eq!(x.describe(&a.names), y.describe(&b.names));
    }
    assert_eq!(b.links().len(), 2);
}
