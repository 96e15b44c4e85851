//! `foon check --tree`: trees written elsewhere, checked through the real
//! binary; on the shared generated trees with FOON_DATA.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn generated() -> PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

const SOUND: &str = r#"[
 {"input_nodes": [{"label": "lemon", "states": ["whole"]}, {"label": "knife"}],
  "motion_node": "cut in half",
  "output_nodes": [{"label": "lemon", "states": ["halved"]}]}
]"#;

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn a_sound_tree_exits_0_and_faults_exit_1() {
    let t = tempfile::tempdir().unwrap();
    let ok = write(t.path(), "ok.json", SOUND);
    let o = foon(&["check", "--tree", &ok]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(stdout(&o).contains("sound: yes"), "{}", stdout(&o));
    let bad = write(
        t.path(),
        "bad.json",
        &SOUND.replace(
            r#"["halved"]}]"#,
            r#"["halved"], "ingredients": ["salt"]}]"#,
        ),
    );
    let o = foon(&["check", "--tree", &bad, "--format", "json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["sound"], false);
    let faults = v["faults"].as_array().unwrap();
    assert!(
        faults
            .iter()
            .any(|f| f["kind"] == "conservation" && f["unit"] == 0),
        "{faults:?}"
    );
    assert_eq!(v["at_hand"].as_array().unwrap().len(), 2);
}

#[test]
fn an_unreadable_tree_exits_2_naming_file_and_line() {
    let t = tempfile::tempdir().unwrap();
    let bad = write(t.path(), "bad.json", "[\n{\"input_nodes\": [}\n]");
    let o = foon(&["check", "--tree", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.starts_with(&format!("error: {bad}:2:")), "{err}");
    let o = foon(&["check", "--tree", &bad, "--plan", &bad]);
    assert_eq!(o.status.code(), Some(2));
    let o = foon(&["check"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn foon_text_trees_are_read_too() {
    let t = tempfile::tempdir().unwrap();
    let txt = write(
        t.path(),
        "t.txt",
        "//\nO\tlemon\nS\twhole\nO\tknife\nM\tcut in half\nO\tlemon\nS\thalved\n//\n",
    );
    let o = foon(&["check", "--tree", &txt, "--format", "json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["form"], "plain");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_vinegar_is_a_conservation_fault_at_the_last_unit() {
    let data = common::shared_data().display().to_string();
    let tree = generated().join("1/00cd17969f.json").display().to_string();
    let o = foon(&["check", "--data", &data, "--tree", &tree]);
    assert_eq!(o.status.code(), Some(1));
    let text = stdout(&o);
    let line = text
        .lines()
        .find(|l| l.contains("vinegar appears") && l.contains("unit 9/9"))
        .unwrap_or_else(|| panic!("no vinegar fault at unit 9/9:\n{text}"));
    assert!(line.contains("conservation"), "{line}");
    let o = foon(&[
        "check", "--data", &data, "--tree", &tree, "--format", "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let faults = v["faults"].as_array().unwrap();
    assert!(
        faults
            .iter()
            .all(|f| f["unit"].is_u64() && f["kind"].is_string())
    );
    assert!(faults.iter().any(|f| f["unit"] == 8
        && f["kind"] == "conservation"
        && f["message"].as_str().unwrap().contains("vinegar")));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn every_generated_candidate_is_checked() {
    let data = common::shared_data().display().to_string();
    let mut n = 0;
    for set in 1..=5 {
        for e in std::fs::read_dir(generated().join(set.to_string())).unwrap() {
            let p = e.unwrap().path().display().to_string();
            let o = foon(&["check", "--data", &data, "--tree", &p, "--format", "json"]);
            assert!(matches!(o.status.code(), Some(0 | 1)), "{p}: {:?}", o);
            let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
            assert_eq!(v["tree"], p.as_str());
            n += 1;
        }
    }
    assert_eq!(n, 30);
}
