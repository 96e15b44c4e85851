//! The experiment report: every goal and every algorithm in index.html, every
//! link pointing at a picture that was written, nothing fetched.

mod common;

use foon::Algorithm;
use std::path::Path;
use std::process::Command;

fn check_report(dir: &Path, goals: &[String], algorithms: &[&str]) {
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let doc = roxmltree::Document::parse_with_options(
        &page,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .expect("index.html is well-formed");
    assert!(!page.contains("<script"), "no scripts");
    assert!(
        !page
            .replace("http://www.w3.org/2000/svg", "")
            .contains("http://"),
        "nothing fetched"
    );
    assert!(!page.contains("https://"), "nothing fetched");
    for g in goals {
        let row = doc
            .descendants()
            .find(|n| n.has_tag_name("tr") && n.attribute("data-goal") == Some(g))
            .unwrap_or_else(|| panic!("no table row for {g}"));
        for a in algorithms {
            let td = row
                .children()
                .find(|c| c.has_tag_name("td") && c.attribute("data-algorithm") == Some(a))
                .unwrap_or_else(|| panic!("no cell for {g} / {a}"));
            let text: String = td.descendants().filter_map(|n| n.text()).collect();
            // A cell says one thing (issue 25): a tree's units, or why
            // there is none, never "no tree" beside "cannot be made".
            assert!(
                text.contains("unit")
                    || text.contains("cannot be made")
                    || text.contains("not in the FOON"),
                "{g}/{a}: {text}"
            );
            assert!(!text.contains("no tree"), "{g}/{a}: {text}");
        }
        let chart = doc
            .descendants()
            .find(|n| n.has_tag_name("section") && n.attribute("data-goal") == Some(g))
            .unwrap_or_else(|| panic!("no chart for {g}"));
        for a in algorithms {
            assert!(
                chart
                    .descendants()
                    .any(|n| n.attribute("data-algorithm") == Some(a) || n.text() == Some(a)),
                "{g}: no bar for {a}"
            );
        }
    }
    let links: Vec<&str> = doc
        .descendants()
        .filter_map(|n| n.attribute("href"))
        .collect();
    assert!(!links.is_empty());
    for href in links {
        let svg = std::fs::read_to_string(dir.join(href)).unwrap_or_else(|_| panic!("{href}"));
        roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{href}: {e}"));
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_report_on_the_shared_data_has_every_goal_and_algorithm() {
    let dir = common::shared_data();
    let out = tempfile::tempdir().unwrap();
    let status = Command::new(env!("CARGO_BIN_EXE_foon"))
        // Every goal: --paper alone runs the paper's seven (paper_goals.json).
        .args(["experiment", "--paper", "--goals"])
        .arg(dir.join("goal_nodes.json"))
        .arg("--data")
        .arg(&dir)
        .arg("--report")
        .arg(out.path())
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let goals: Vec<String> = foon::formats::read_objects(&dir.join("goal_nodes.json"))
        .unwrap()
        .into_iter()
        .map(|g| g.label)
        .collect();
    assert_eq!(goals.len(), 25);
    let algorithms: Vec<&str> = Algorithm::DEFAULT.iter().map(|a| a.name()).collect();
    check_report(out.path(), &goals, &algorithms);
    let page = std::fs::read_to_string(out.path().join("index.html")).unwrap();
    assert!(page.contains("paper: 33"), "the paper's greek salad figure");
}

#[test]
fn the_report_and_pictures_of_the_example() {
    let out = tempfile::tempdir().unwrap();
    let report = out.path().join("report");
    let pictures = out.path().join("svg");
    let run = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["experiment", "--algorithms", "ids,gbfs-inputs", "--report"])
        .arg(&report)
        .arg("--svg")
        .arg(&pictures)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let stdout = String::from_utf8(run.stdout).unwrap();
    assert!(
        !stdout.contains('\x1b'),
        "no colour when stdout is not a terminal"
    );
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.lines().all(|l| l.starts_with("wrote ")),
        "no progress bar off a terminal, only what was written: {stderr}"
    );
    let d = foon::Dataset::example();
    let goals: Vec<String> = d.goals.iter().map(|g| g.label.clone()).collect();
    check_report(&report, &goals, &["ids", "gbfs-inputs"]);
    for g in &goals {
        for a in [Algorithm::Ids, Algorithm::GbfsInputs] {
            let goal = foon::ObjectSpec {
                label: g.clone(),
                ..Default::default()
            };
            let name = foon::picture_file_name(&goal, a);
            // The pancake cannot be made: in sound mode it has no tree.
            assert_eq!(pictures.join(&name).is_file(), g != "pancake", "{name}");
        }
    }
}

#[test]
fn draw_refuses_a_picture_too_big_and_draws_a_piece() {
    let foon = env!("CARGO_BIN_EXE_foon");
    let whole = Command::new(foon)
        .args(["draw", "--max-units", "3"])
        .output()
        .unwrap();
    assert_eq!(whole.status.code(), Some(2));
    let err = String::from_utf8_lossy(&whole.stderr);
    assert!(
        err.contains("--unit-range") && err.contains("--around"),
        "{err}"
    );
    let piece = Command::new(foon)
        .args(["draw", "--around", "lemon", "--radius", "1"])
        .output()
        .unwrap();
    assert!(piece.status.success());
    let svg = String::from_utf8(piece.stdout).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let motions = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("motion"))
        .count();
    let d = foon::Dataset::example();
    assert_eq!(
        motions,
        d.select(&foon::Selection::Around {
            label: "lemon".into(),
            radius: 1
        })
        .unwrap()
        .len()
    );
    let dot = Command::new(foon)
        .args(["draw", "--unit-range", "0-2", "--format", "dot"])
        .output()
        .unwrap();
    let dot = String::from_utf8(dot.stdout).unwrap();
    assert!(dot.starts_with("digraph"));
    assert_eq!(dot.matches("shape=square").count(), 3);
    let bad = Command::new(foon)
        .args(["draw", "--unit-range", "7-x"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}
