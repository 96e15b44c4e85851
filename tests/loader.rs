//! One loader for every input form: a JSON FOON written by `convert`, a
//! directory of subgraphs, standard input and `--goals /dev/stdin` give the
//! same tree as the text file.

mod common;

use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};

fn foon(args: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(bytes) = stdin {
        child.stdin.take().unwrap().write_all(bytes).unwrap();
    }
    child.wait_with_output().unwrap()
}

/// The tree (FOON text) of a search, which must succeed.
fn tree(args: &[&str], stdin: Option<&[u8]>) -> String {
    let o = foon(args, stdin);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen");

fn example_args<'a>(foon_arg: &'a str, goal: &'a str) -> Vec<&'a str> {
    vec![
        "search",
        "--foon",
        foon_arg,
        "--kitchen",
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen/kitchen.json"),
        "--goals",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/kitchen/goal_nodes.json"
        ),
        "--motions",
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen/motion.txt"),
        "--utensils",
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen/utensils.txt"),
        "--goal",
        goal,
        "--algorithm",
        "optimal",
        "--format",
        "foon",
    ]
}

#[test]
fn json_directory_and_stdin_give_the_text_files_tree() {
    let text = format!("{EXAMPLE}/foon.txt");
    let want = tree(&example_args(&text, "tomato salad"), None);
    assert!(want.contains("//"), "{want}");

    let tmp = tempfile::tempdir().unwrap();
    let json = tmp.path().join("universal.json");
    tree(
        &[
            "convert",
            &text,
            "--to",
            "json",
            "-o",
            json.to_str().unwrap(),
        ],
        None,
    );
    assert!(std::fs::read_to_string(&json).unwrap().starts_with('{'));
    assert_eq!(
        tree(&example_args(json.to_str().unwrap(), "tomato salad"), None),
        want
    );

    // A directory of subgraphs: the example's units split over two files.
    let whole = std::fs::read_to_string(&text).unwrap();
    let units: Vec<&str> = whole.split_inclusive("//\n").collect();
    let dir = tmp.path().join("subgraphs");
    std::fs::create_dir(&dir).unwrap();
    let half = units.len() / 2;
    std::fs::write(dir.join("a.txt"), units[..half].concat()).unwrap();
    std::fs::write(dir.join("b.txt"), units[half..].concat()).unwrap();
    assert_eq!(
        tree(&example_args(dir.to_str().unwrap(), "tomato salad"), None),
        want
    );

    // Standard input, as text and as JSON.
    assert_eq!(
        tree(&example_args("-", "tomato salad"), Some(whole.as_bytes())),
        want
    );
    let json_text = std::fs::read(&json).unwrap();
    assert_eq!(
        tree(&example_args("-", "tomato salad"), Some(&json_text)),
        want
    );
}

#[test]
fn goals_can_come_from_standard_input() {
    let goals = std::fs::read(format!("{EXAMPLE}/goal_nodes.json")).unwrap();
    let o = foon(
        &[
            "experiment",
            "--goals",
            "/dev/stdin",
            "--algorithms",
            "optimal",
            "--json",
        ],
        Some(&goals),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lines = String::from_utf8(o.stdout).unwrap();
    assert_eq!(lines.lines().count(), 3, "{lines}");
    assert!(lines.contains("\"goal\":\"tomato salad\""), "{lines}");
}

#[test]
fn a_goal_label_that_looks_like_a_note_keeps_its_numbered_causes() {
    let tmp = tempfile::tempdir().unwrap();
    let f = tmp.path().join("odd.txt");
    std::fs::write(
        &f,
        "O\t(odd) flour\nS\tground\nM\tmix\nO\t(odd) soup\nS\tcooked\n//\nO\t(odd) water\nS\tcold\nM\tmix\nO\t(odd) flour\nS\tground\n//\n",
    )
    .unwrap();
    let k = tmp.path().join("k.json");
    std::fs::write(&k, "[]").unwrap();
    let o = foon(
        &[
            "search",
            "--foon",
            f.to_str().unwrap(),
            "--kitchen",
            k.to_str().unwrap(),
            "--goal-json",
            r#"{"label":"(odd) soup","states":["cooked"]}"#,
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1));
    let out = String::from_utf8(o.stdout).unwrap();
    assert!(
        out.contains("#   1. (odd) water (cold) is not in the kitchen"),
        "{out}"
    );
    assert!(out.contains("#   2. (odd) flour (ground)"), "{out}");
    assert!(out.contains("#   So: (odd) soup (cooked)"), "{out}");
    assert!(out.contains("needs (odd) flour (ground) (2)"), "{out}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_shared_foon_as_json_and_foon_111_as_a_directory() {
    let data = common::shared_data();
    let d = data.to_str().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let json = tmp.path().join("universal.json");
    let text = format!("{d}/FOON.txt");
    tree(
        &[
            "convert",
            &text,
            "--to",
            "json",
            "-o",
            json.to_str().unwrap(),
        ],
        None,
    );
    let search = |foon_arg: &str, goal: &str| {
        tree(
            &[
                "search",
                "--data",
                d,
                "--foon",
                foon_arg,
                "--goal",
                goal,
                "--algorithm",
                "optimal",
                "--format",
                "foon",
            ],
            None,
        )
    };
    let want = search(&text, "greek salad");
    assert_eq!(search(json.to_str().unwrap(), "greek salad"), want);

    // FOON-111 as a directory gives the answers of its merged file, for
    // every goal (most of the paper's goals are not in FOON-111: the same
    // errors then).
    let sub = Path::new(d).join("subgraphs/FOON-111");
    let merged = tmp.path().join("merged.txt");
    tree(
        &[
            "merge",
            sub.to_str().unwrap(),
            "--skip-bad-units",
            "-o",
            merged.to_str().unwrap(),
        ],
        None,
    );
    let rows = |foon_arg: &str| -> Vec<serde_json::Value> {
        let out = tree(
            &[
                "experiment",
                "--data",
                d,
                "--foon",
                foon_arg,
                "--skip-bad-units",
                "--algorithms",
                "optimal,ids",
                "--json",
            ],
            None,
        );
        out.lines()
            .map(|l| {
                let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
                v.as_object_mut().unwrap().remove("time_ms");
                v
            })
            .collect()
    };
    let from_dir = rows(sub.to_str().unwrap());
    assert_eq!(from_dir.len(), 50);
    assert!(
        from_dir.iter().any(|r| r["units"].is_u64()),
        "some goal has a tree"
    );
    assert_eq!(from_dir, rows(merged.to_str().unwrap()));
}
