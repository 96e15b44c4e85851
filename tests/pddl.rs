//! `foon export pddl` and `foon check --plan` end to end: the files hold one
//! action per relevant unit under unique names with comments that lead back
//! to the FOON, a plan written from our optimal tree reads back as
//! executable, and a bad plan is refused with file:line and exit status 2.
//! (That the files parse with a PDDL parser and that Fast Downward agrees
//! with our optimum is checked by scripts/crosscheck-fast-downward.sh.)

mod common;

use foon::formats::pddl::{Form, action_name};
use foon::{Algorithm, Dataset, Goal, Mode, Outcome, Problem, UnitId, Verdict};
use std::collections::HashSet;
use std::path::Path;
use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).unwrap()
}

/// The execution order of the optimal tree of `label`, in sound mode.
fn optimal_order(data: &Dataset, label: &str) -> Vec<UnitId> {
    let row = data
        .search(&Goal::from(label), Algorithm::Optimal, Mode::Sound)
        .unwrap();
    let Outcome::Tree {
        verdict: Verdict::Executable { order },
        ..
    } = row.outcome
    else {
        panic!("{label} is made");
    };
    order
}

/// The action names of a domain, in order.
fn actions(domain: &str) -> Vec<String> {
    domain
        .lines()
        .filter_map(|l| l.trim().strip_prefix("(:action "))
        .map(|n| n.trim().to_string())
        .collect()
}

/// The predicate names declared by a domain.
fn predicates(domain: &str) -> Vec<String> {
    let block = domain
        .split("(:predicates")
        .nth(1)
        .unwrap()
        .split("\n  )")
        .next()
        .unwrap();
    block
        .lines()
        .filter_map(|l| l.trim().strip_prefix('('))
        .map(|l| l.split(')').next().unwrap().to_string())
        .collect()
}

fn assert_unique(names: &[String], what: &str) {
    let set: HashSet<&String> = names.iter().collect();
    assert_eq!(set.len(), names.len(), "{what} names repeat: {names:?}");
    for n in names {
        assert!(
            n.starts_with(|c: char| c.is_ascii_lowercase())
                && n.chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'),
            "{what} `{n}` is not a plain PDDL identifier"
        );
    }
}

/// Each action is introduced by `; NAME = unit ID: MOTION, FILE:LINE` for
/// its own unit.
fn assert_mapping_comments(p: &Problem, domain: &str) {
    let lines: Vec<&str> = domain.lines().collect();
    for (i, l) in lines.iter().enumerate() {
        let Some(name) = l.trim().strip_prefix("(:action ") else {
            continue;
        };
        let id: u32 = name
            .strip_prefix("fu-")
            .and_then(|r| r.split('-').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("`{name}` does not carry its unit id"));
        let u = foon::UnitId(id);
        assert_eq!(name, action_name(p, u));
        let want = format!(
            "; {name} = unit {id}: {}, {}",
            p.foon.motion_name(u),
            p.foon.locate(u)
        );
        assert_eq!(lines[i - 1].trim(), want);
    }
}

#[test]
fn lemonade_exports_its_four_units_with_names_and_comments() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("lemonade");
    let o = foon(&[
        "export",
        "pddl",
        "--goal",
        "lemonade",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("4 actions"), "{}", text(&o.stdout));
    let domain = std::fs::read_to_string(out.join("domain.pddl")).unwrap();
    let problem = std::fs::read_to_string(out.join("problem.pddl")).unwrap();

    let data = Dataset::example();
    let p = &data.problem;
    // In the example, the lemonade's relevant units are exactly its optimal tree.
    let best = optimal_order(&data, "lemonade");
    let mut want: Vec<String> = best.iter().map(|&u| action_name(p, u)).collect();
    want.sort();
    let mut got = actions(&domain);
    got.sort();
    assert_eq!(got, want);
    assert_unique(&actions(&domain), "action");
    assert_unique(&predicates(&domain), "predicate");
    assert_mapping_comments(p, &domain);

    assert!(domain.contains("(:requirements :strips :action-costs)"));
    assert_eq!(
        domain.matches("(increase (total-cost) 1)").count(),
        4,
        "every action costs 1"
    );
    assert!(!domain.contains("(not "), "the default form only adds");
    assert!(problem.contains("(:domain foon-lemonade)"));
    assert!(problem.contains("(:metric minimize (total-cost))"));
    assert!(
        problem.contains("(:goal (and (lemonade-mixed-with-lemon-juice-water-sugar-in-glass)))")
    );
    // Kitchen objects are true at the start; what the units make is not.
    let init = problem
        .split("(:init")
        .nth(1)
        .unwrap()
        .split("(:goal")
        .next()
        .unwrap();
    assert!(init.contains("(lemon-whole)") && init.contains("(knife)"));
    assert!(!init.contains("(lemon-halved)"));
}

#[test]
fn consume_deletes_changed_inputs_and_exporting_again_replaces_the_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = foon(&["export", "pddl", "--goal", "lemonade", "--out", out]);
    assert!(o.status.success());
    let o = foon(&[
        "export",
        "pddl",
        "--goal",
        "lemonade",
        "--out",
        out,
        "--consume",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let domain = std::fs::read_to_string(dir.path().join("domain.pddl")).unwrap();
    assert!(domain.contains("(not (lemon-whole))"), "{domain}");
    assert!(
        !domain.contains("(not (knife))"),
        "a tool handed back stays"
    );
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names.len(), 2, "no temporary files left: {names:?}");
}

#[test]
fn an_unreachable_goal_is_exported_with_its_units() {
    let dir = tempfile::tempdir().unwrap();
    let o = foon(&[
        "export",
        "pddl",
        "--goal",
        "pancake",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("cannot be made"));
    let domain = std::fs::read_to_string(dir.path().join("domain.pddl")).unwrap();
    // The two milk units that need each other are there, unable to run.
    assert!(actions(&domain).iter().any(|a| a.contains("pour-milk")));
    assert!(
        actions(&domain)
            .iter()
            .any(|a| a.contains("pour-and-spread"))
    );
}

fn write_plan(dir: &Path, lines: &[String]) -> String {
    let path = dir.join("sas_plan");
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn a_plan_written_from_our_optimal_tree_reads_back_as_executable() {
    let data = Dataset::example();
    let p = &data.problem;
    let best = optimal_order(&data, "lemonade");
    let dir = tempfile::tempdir().unwrap();
    // Fast Downward's format: a space before the closing parenthesis, the
    // cost as a comment at the end.
    let mut lines: Vec<String> = best
        .iter()
        .map(|&u| format!("({} )", action_name(p, u)))
        .collect();
    lines.push(format!("; cost = {} (unit cost)", lines.len()));
    let plan = write_plan(dir.path(), &lines);
    let o = foon(&["check", "--goal", "lemonade", "--plan", &plan]);
    let out = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{out}{}", text(&o.stderr));
    assert!(out.contains("executable: yes"), "{out}");
    assert!(out.contains("steps: 4"), "{out}");
    assert!(out.contains(&action_name(p, best[0])), "{out}");

    // The same units in the wrong order: not executable (exit 1).
    lines.pop();
    lines.reverse();
    let plan = write_plan(dir.path(), &lines);
    let o = foon(&["check", "--goal", "lemonade", "--plan", &plan]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stdout).contains("not in the plan's order"));

    // Short of the goal: not executable either.
    lines.reverse();
    lines.pop();
    let plan = write_plan(dir.path(), &lines);
    let o = foon(&["check", "--goal", "lemonade", "--plan", &plan]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stdout).contains("executable: no"));
}

#[test]
fn a_bad_plan_line_is_an_error_with_file_and_line() {
    let data = Dataset::example();
    let p = &data.problem;
    let first = format!("({})", action_name(p, foon::UnitId(7)));
    let dir = tempfile::tempdir().unwrap();
    for (bad, says) in [
        ("cut the lemon", "expected an action in parentheses"),
        ("(pick-up lemon)", "expected `fu-<unit id>-...`"),
        ("(fu-4000-stir)", "this FOON has 19 units"),
        ("(fu-8-cut-in-half-lemon)", "another FOON"),
    ] {
        let plan = write_plan(
            dir.path(),
            &["; from a planner".into(), first.clone(), bad.into()],
        );
        let o = foon(&["check", "--goal", "lemonade", "--plan", &plan]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains(&format!("{plan}:3: ")), "{bad}: {err}");
        assert!(err.contains(says), "{bad}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let o = foon(&[
        "check",
        "--goal",
        "lemonade",
        "--plan",
        "/nonexistent/sas_plan",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("/nonexistent/sas_plan"));
}

/// On the shared data, every goal's export has exactly the units that the
/// exact search's own relevance analysis finds (all units, runnable or not),
/// under unique names with comments.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn shared_goals_export_the_relevant_units() {
    let data = common::shared_dataset();
    let p = &data.problem;
    for spec in &data.goals {
        let Ok((g, _)) = data.goal(&Goal::Object(spec.clone())) else {
            continue;
        };
        // That these are the units the exact search finds relevant is
        // checked inside the crate (format/pddl/write.rs).
        let task = data.pddl(g, Form::DeleteFree);
        let domain = task.domain();
        assert_eq!(actions(&domain).len(), task.units().len(), "{}", spec.label);
        assert_unique(&actions(&domain), "action");
        assert_unique(&predicates(&domain), "predicate");
        assert_mapping_comments(p, &domain);
    }
}

// The tasks and plans of the example FOON (moved from the unit tests of
// `src/format/pddl/write.rs` and `plan.rs`).

fn goal(data: &Dataset, label: &str) -> foon::ObjId {
    data.goal(&Goal::from(label)).unwrap().0
}

#[test]
fn lemonade_has_its_units_and_the_utensil_rule() {
    let data = Dataset::example();
    let p = &data.problem;
    let t = data.pddl(goal(&data, "lemonade"), Form::DeleteFree);
    let motions: Vec<&str> = t.units().iter().map(|&u| p.foon.motion_name(u)).collect();
    assert_eq!(motions, ["cut in half", "squeeze", "pour", "stir"]);
    let d = t.domain();
    // The glass holding the juice is not required (utensil rule).
    assert!(!d.contains("(glass-with-lemon-juice)"), "{d}");
    assert!(d.contains("(lemon-juice-in-glass)"), "{d}");
    assert!(!d.contains("(not "), "delete-free: {d}");
}

#[test]
fn consume_deletes_what_a_unit_changes_but_not_its_tools() {
    let data = Dataset::example();
    let t = data.pddl(goal(&data, "lemonade"), Form::Consume);
    let d = t.domain();
    let cut = d
        .lines()
        .skip_while(|l| !l.contains("(:action fu-") || !l.contains("cut-in-half"))
        .nth(3)
        .unwrap();
    assert!(cut.contains("(not (lemon-whole))"), "{cut}");
    assert!(!cut.contains("(not (knife))"), "{cut}");
}

#[test]
fn an_unreachable_goal_still_gets_its_units() {
    let data = Dataset::example();
    let p = &data.problem;
    let t = data.pddl(goal(&data, "pancake"), Form::DeleteFree);
    let motions: Vec<&str> = t.units().iter().map(|&u| p.foon.motion_name(u)).collect();
    assert!(motions.contains(&"pour and spread"), "{motions:?}");
    assert_eq!(motions.iter().filter(|m| **m == "pour").count(), 4);
}

/// A plan's steps as `check --plan` reads them, through
/// `Dataset::check_plan` (moved from the unit tests of
/// `src/format/pddl/plan.rs`).
fn plan_steps(data: &Dataset, text: &str, name: &str) -> foon::Result<Vec<(usize, UnitId)>> {
    let report = data.check_plan(goal(data, "lemonade"), &foon::Input::text(name, text))?;
    Ok(report.steps.iter().map(|s| (s.line, s.unit)).collect())
}

#[test]
fn reads_fast_downward_plans_and_the_common_variants() {
    let data = Dataset::example();
    let p = &data.problem;
    let a = action_name(p, UnitId(0));
    let b = action_name(p, UnitId(1));
    let text = format!("; a comment\n({a} )\n\n0: ({b}) [1]\n; cost = 2 (unit cost)\n");
    let steps = plan_steps(&data, &text, "plan").unwrap();
    assert_eq!(steps, [(2, UnitId(0)), (4, UnitId(1))]);
}

#[test]
fn bad_plan_lines_are_located() {
    let data = Dataset::example();
    let p = &data.problem;
    let a = action_name(p, UnitId(0));
    for (text, what) in [
        (format!("({a})\nchop onion\n"), "parentheses"),
        (format!("({a})\n(fu-x-chop)\n"), "fu-<unit id>"),
        (format!("({a})\n(fu-999-chop)\n"), "has 19 units"),
        (format!("({a})\n(fu-1-chop-onion)\n"), "another FOON"),
        (format!("({a})\n({a} knife)\n"), "arguments"),
        (format!("({a})\n()\n"), "empty"),
    ] {
        let e = plan_steps(&data, &text, "sas_plan")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("sas_plan:2: "), "{e}");
        assert!(e.contains(what), "{what}: {e}");
    }
}
