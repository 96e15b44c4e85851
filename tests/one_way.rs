//! One way to say each thing (issue 25): the same default algorithm and
//! the same `label#N` in the command and `/api/search` (Python's are in
//! python/tests/test_one_way.py), and the paper's goal list under `--paper`.

mod common;
mod serve_util;

use serve_util::{Server, cli, enc, untimed};
use std::process::Command;

fn foon(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .unwrap()
}

fn json_of(args: &[&str]) -> serde_json::Value {
    untimed(serde_json::from_str(&cli(args)).expect("the command answers JSON"))
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn search_defaults_to_optimal_in_the_command_and_the_api() {
    let data = common::shared_data();
    let d = data.to_str().unwrap();
    let text = cli(&["search", "--data", d, "--goal", "greek salad"]);
    assert!(
        text.contains("\n# algorithm: optimal (sound)\n# units: 25\n"),
        "{text}"
    );
    let s = Server::start(&["--data", d]);
    let api = untimed(s.get("/api/search?goal=greek%20salad").json());
    assert_eq!(
        api,
        json_of(&[
            "search",
            "--data",
            d,
            "--goal",
            "greek salad",
            "--format",
            "json"
        ])
    );
    assert_eq!(
        (api["algorithm"].as_str(), api["units"].as_u64()),
        (Some("optimal"), Some(25))
    );
    // The paper's mode keeps the paper's own first algorithm.
    let paper = untimed(s.get("/api/search?goal=greek%20salad&paper=1").json());
    assert_eq!(
        paper,
        json_of(&[
            "search",
            "--data",
            d,
            "--goal",
            "greek salad",
            "--paper",
            "--json"
        ])
    );
    assert_eq!(
        (paper["algorithm"].as_str(), paper["units"].as_u64()),
        (Some("ids"), Some(28))
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn salad_3_picks_the_third_salad_in_the_command_and_the_api() {
    let data = common::shared_data();
    let d = data.to_str().unwrap();
    let o = foon(&["search", "--data", d, "--goal", "salad"]);
    let err = String::from_utf8_lossy(&o.stderr);
    let third = "  salad#3: salad (mixed; contains {carrot, cherry tomato, green olive, olive oil, lettuce, mushroom, onion, oregano, salt}; in [bowl])\n";
    assert!(err.contains(third), "{err}");
    assert!(err.contains("pick one as `salad#N`"), "{err}");
    let picked = json_of(&["search", "--data", d, "--goal", "salad#3", "--json"]);
    let full = json_of(&[
        "search",
        "--data",
        d,
        "--goal-json",
        r#"{"label": "salad", "states": ["mixed"], "ingredients": ["carrot", "cherry tomato", "green olive", "olive oil", "lettuce", "mushroom", "onion", "oregano", "salt"], "container": "bowl"}"#,
        "--json",
    ]);
    assert_eq!(picked, full);
    assert_eq!(picked["units"], 27);
    let s = Server::start(&["--data", d]);
    assert_eq!(
        untimed(
            s.get(&format!("/api/search?goal={}", enc("salad#3")))
                .json()
        ),
        picked
    );
    let past = s.get(&format!("/api/search?goal={}", enc("salad#8")));
    assert!(
        past.body
            .contains("`salad` names 7 objects that units make; N counts them from 1 to 7"),
        "{}",
        past.body
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_papers_experiment_runs_the_papers_goals_and_says_so() {
    let data = common::shared_data();
    let d = data.to_str().unwrap();
    let o = foon(&["experiment", "--data", d, "--paper", "-a", "ids"]);
    assert!(o.status.success());
    let goals: Vec<String> = String::from_utf8(o.stdout)
        .unwrap()
        .lines()
        .skip(2)
        .take_while(|l| !l.starts_with('('))
        .map(|l| l.split("  ").next().unwrap().to_string())
        .collect();
    assert_eq!(
        goals,
        [
            "whipped cream",
            "greek salad",
            "macaroni",
            "sweet potato",
            "ice",
            "fried rice",
            "enchilada"
        ]
    );
    assert_eq!(
        String::from_utf8_lossy(&o.stderr),
        format!(
            "goals: 7 goals from {}\n",
            data.join("paper_goals.json").display()
        )
    );
    // Goals given are the goals run.
    let o = foon(&[
        "experiment",
        "--data",
        d,
        "--paper",
        "-a",
        "ids",
        "--goals",
        &format!("{d}/goal_nodes.json"),
    ]);
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("goals: 25 goals from "));
}
