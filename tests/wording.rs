//! What people read: the words and numbers of every command (issue 11). Each
//! test here failed before the change it guards.

mod common;
mod hostile_util;

use hostile_util::{Bounds, Run};
use std::path::Path;

/// Runs `foon ARGS` under the bounded runner.
fn foon(args: &[&str]) -> Run {
    hostile_util::run(args, None, &Bounds::default())
}

/// Runs `foon ARGS` in `dir`.
fn foon_in(dir: &Path, args: &[&str]) -> Run {
    hostile_util::run_in(Some(dir), args, None, &Bounds::default())
}

fn stdout(r: &Run) -> String {
    String::from_utf8(r.stdout.clone()).expect("UTF-8")
}

/// `--data DIR` of the shared data, as a string.
fn shared() -> String {
    common::shared_data().display().to_string()
}

// Item 15: numbers as a person reads them.

#[test]
fn search_text_prints_integers_as_integers_and_probabilities_to_3_digits() {
    let r = foon(&["search", "--goal", "tomato salad", "-a", "optimal"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    let out = stdout(&r);
    assert!(
        out.contains("# optimal cost: 5 (proven minimal)\n"),
        "{out}"
    );
    assert!(out.contains("# probability: 0.00365\n"), "{out}");
    let r = foon(&["search", "--goal", "lemonade"]);
    assert!(stdout(&r).contains("# probability: 0.0108\n"), "{r:?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_tiny_probability_is_scientific_not_zero() {
    let data = shared();
    let r = foon(&[
        "search",
        "--data",
        &data,
        "--goal",
        "greek salad",
        "-a",
        "optimal",
    ]);
    let out = stdout(&r);
    assert!(
        out.contains("# optimal cost: 25 (proven minimal)\n"),
        "{out}"
    );
    assert!(out.contains("# probability: 1.83e-10\n"), "{out}");
    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("r");
    let r = foon(&[
        "experiment",
        "--data",
        &data,
        "--report",
        report.to_str().unwrap(),
    ]);
    assert_eq!(r.code, Some(0), "{r:?}");
    let page = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert!(!page.contains("p = 0.0000"), "a probability printed as 0");
    assert!(page.contains("p = 1.83e-10"), "greek salad's optimum");
}

#[test]
fn json_times_are_rounded_and_numbers_stay_numbers() {
    let r = foon(&["experiment", "--json"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    for line in stdout(&r).lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        let t = &v["time_ms"];
        assert!(t.is_number(), "{line}");
        let text = t.to_string();
        let decimals = text.split_once('.').map_or(0, |(_, d)| d.len());
        assert!(decimals <= 3, "time_ms {text} in {line}");
        if !v["probability"].is_null() {
            assert!(v["probability"].is_number());
        }
    }
}

#[test]
fn report_times_and_rates_are_rounded() {
    let dir = tempfile::tempdir().unwrap();
    let r = foon_in(dir.path(), &["experiment", "--report", "r"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    let page = std::fs::read_to_string(dir.path().join("r/index.html")).unwrap();
    // The lemonade's IDS tree: 0.0108, not 0.0108 to four decimals (0.0108)
    // nor a probability rounded away.
    assert!(page.contains("p = 0.0108"), "lemonade");
    assert!(page.contains("p = 0.00365"), "tomato salad: {page}");
    let pic = std::fs::read_to_string(
        std::fs::read_dir(dir.path().join("r/trees"))
            .unwrap()
            .next()
            .unwrap()
            .unwrap()
            .path(),
    )
    .unwrap();
    assert!(!pic.contains("p = 0.90<"), "success rates as 0.9: {pic}");
}

// Item 16: every blocking object gets its chain.

/// A FOON in a temporary directory, with an empty kitchen and `goals`.
fn data_dir(foon: &str, goals: &str) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("FOON.txt"), foon).unwrap();
    std::fs::write(d.path().join("kitchen.json"), "[]").unwrap();
    std::fs::write(d.path().join("goal_nodes.json"), goals).unwrap();
    std::fs::write(d.path().join("motion.txt"), "cook\t0.5\nmix\t0.9\n").unwrap();
    std::fs::write(d.path().join("utensils.txt"), "").unwrap();
    d
}

/// g needs a and b; a needs p and b needs w, neither of which any unit
/// makes.
const TWO_MISSING: &str = "O\tp\nS\traw\nM\tcook\nO\ta\nS\tdone\n//\n\
                           O\tw\nS\traw\nM\tcook\nO\tb\nS\tdone\n//\n\
                           O\ta\nS\tdone\nO\tb\nS\tdone\nM\tmix\nO\tg\nS\tmixed\n";

#[test]
fn why_not_explains_every_blocking_object_not_only_the_first() {
    let d = data_dir(TWO_MISSING, r#"[{"label":"g","states":["mixed"]}]"#);
    let r = foon_in(d.path(), &["search", "--data", ".", "--goal", "g"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    let out = stdout(&r);
    let derivation: Vec<&str> = out
        .lines()
        .take_while(|l| !l.contains("Every route fails on"))
        .collect();
    let numbered = |what: &str| {
        derivation
            .iter()
            .any(|l| l.trim_start_matches("#   ").starts_with(char::is_numeric) && l.contains(what))
    };
    for what in [
        "p (raw) is not in the kitchen",
        "w (raw) is not in the kitchen",
        "a (done)",
        "b (done)",
    ] {
        assert!(numbered(what), "no numbered cause for {what}:\n{out}");
    }
    let so = derivation.iter().find(|l| l.contains("So:")).unwrap();
    assert!(so.contains("a (done)") && so.contains("b (done)"), "{so}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn fried_rice_explains_the_bottle_of_water_too() {
    let data = shared();
    let r = foon(&["search", "--data", &data, "--goal", "fried rice"]);
    assert_eq!(r.code, Some(1));
    let out = stdout(&r);
    let derivation: String = out
        .lines()
        .take_while(|l| !l.contains("Every route fails on"))
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        derivation.contains("needs bottle (contains {water})"),
        "the bottle's chain: {out}"
    );
    assert!(
        derivation.contains("needs packet (contains {carrot, corn, green pea})"),
        "the packet's chain: {out}"
    );
    let r = foon(&[
        "search",
        "--data",
        &data,
        "--goal",
        "fried rice",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&r)).unwrap();
    let blocking: Vec<&str> = v["cannot_make"]["blocking"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["label"].as_str().unwrap())
        .collect();
    assert_eq!(blocking.len(), 2, "{blocking:?}");
    assert!(blocking.contains(&"bottle") && blocking.contains(&"packet"));
}

// Item 17: every printed list is bounded.

/// A FOON whose lists are long: the goal `g` needs 50 objects no unit
/// makes (50 blocking objects, 50 additions, 50 objects labelled `x`), and
/// 30 units with motions the motion list lacks, each requiring its own
/// output.
fn wide() -> tempfile::TempDir {
    let mut foon = String::new();
    for i in 0..50 {
        foon.push_str(&format!("O\tx\nS\ts{i}\n"));
    }
    foon.push_str("M\tmix\nO\tg\nS\tmixed\n");
    for i in 0..30 {
        foon.push_str(&format!("//\nO\tz\nS\tk{i}\nM\tm{i}\nO\tz\nS\tk{i}\n"));
    }
    data_dir(&foon, r#"[{"label":"g","states":["mixed"]}]"#)
}

/// The longest line of `text`, in characters.
fn longest(text: &str) -> usize {
    text.lines().map(|l| l.chars().count()).max().unwrap_or(0)
}

#[test]
fn why_not_lists_are_bounded() {
    let d = wide();
    let r = foon_in(d.path(), &["search", "--data", ".", "--goal", "g"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    let out = stdout(&r);
    let fails = out
        .lines()
        .find(|l| l.contains("Every route fails on"))
        .unwrap();
    assert!(fails.contains("… and 38 more"), "{fails}");
    let adding = out
        .lines()
        .find(|l| l.contains("Adding 50 objects"))
        .unwrap();
    assert!(adding.contains("… and 38 more"), "{adding}");
    assert!(longest(&out) < 1000, "{out}");
    let r = foon_in(d.path(), &["experiment", "--data", "."]);
    let table = stdout(&r);
    assert!(longest(&table) < 400, "{table}");
    assert!(table.contains("more"), "{table}");
}

#[test]
fn warnings_lint_and_errors_bound_their_lists() {
    let d = wide();
    let r = foon_in(d.path(), &["search", "--data", ".", "--goal", "g"]);
    let warning = r
        .stderr
        .lines()
        .find(|l| l.contains("motion list"))
        .unwrap();
    assert!(
        warning.starts_with(
            "warning: 30 motions used by the FOON are not in the motion list (m0, m1,"
        ),
        "{warning}"
    );
    assert!(warning.contains("… and 20 more"), "{warning}");
    let r = foon_in(d.path(), &["lint", "--data", "."]);
    let text = stdout(&r);
    assert_eq!(text.lines().count(), 3 * 21 + 1, "{text}");
    assert!(
        text.contains("\n… and 10 more self-requiring findings"),
        "{text}"
    );
    assert!(
        text.contains("\n… and 30 more unobtainable findings"),
        "{text}"
    );
    assert!(
        text.contains("\n… and 10 more unknown-motion findings"),
        "{text}"
    );
    assert!(
        text.ends_with("110 findings: 30 self-requiring, 50 unobtainable, 30 unknown-motion\n"),
        "{text}"
    );
    let r = foon_in(d.path(), &["lint", "--data", ".", "--all"]);
    assert_eq!(stdout(&r).lines().count(), 111, "--all lists every finding");
    let r = foon_in(
        d.path(),
        &["search", "--data", ".", "--goal-json", r#"{"label": "x"}"#],
    );
    assert_eq!(r.code, Some(2));
    assert!(r.stderr.contains("… and 45 more"), "{}", r.stderr);
}

// Item 14 and the report's part of item 20: "cannot be made" where that is
// the answer, said once per goal, and charts on one scale with an axis.

fn parse(page: &str) -> roxmltree::Document<'_> {
    roxmltree::Document::parse_with_options(
        page,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .expect("well-formed")
}

fn text_of(n: roxmltree::Node) -> String {
    n.descendants()
        .filter(|d| d.is_text())
        .filter_map(|d| d.text())
        .collect()
}

/// The report of `experiment ARGS --report DIR`, as text.
fn report(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let mut a = vec!["experiment"];
    a.extend_from_slice(args);
    a.extend(["--report", out.to_str().unwrap()]);
    let r = foon(&a);
    assert_eq!(r.code, Some(0), "{r:?}");
    std::fs::read_to_string(out.join("index.html")).unwrap()
}

fn cell(doc: &roxmltree::Document, goal: &str, algorithm: &str) -> String {
    let row = doc
        .descendants()
        .find(|n| n.has_tag_name("tr") && n.attribute("data-goal") == Some(goal))
        .unwrap();
    text_of(
        row.children()
            .find(|c| c.attribute("data-algorithm") == Some(algorithm))
            .unwrap(),
    )
}

fn check_cannot_make(page: &str, goal: &str, additions: &str) {
    let doc = parse(page);
    assert!(!page.contains("not in the FOON"), "{goal}: not in the FOON");
    for a in ["optimal", "max-success"] {
        assert!(cell(&doc, goal, a).contains("cannot be made"), "{goal}/{a}");
    }
    let section = doc
        .descendants()
        .find(|n| n.has_tag_name("section") && n.attribute("data-goal") == Some(goal))
        .unwrap();
    let said = text_of(section);
    assert_eq!(
        said.matches(additions).count(),
        1,
        "{goal}: the additions once: {said}"
    );
    assert!(said.contains("cannot be made"), "{said}");
}

#[test]
fn the_report_says_cannot_be_made_once_per_goal() {
    let page = report(&[]);
    check_cannot_make(&page, "pancake", "would make it possible");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_report_says_cannot_be_made_for_whipped_cream_and_fried_rice() {
    let data = shared();
    let page = report(&["--data", &data]);
    check_cannot_make(&page, "whipped cream", "would make it possible");
    check_cannot_make(&page, "fried rice", "would make it possible");
    let page = report(&["--data", &data, "--paper"]);
    let doc = parse(&page);
    let ids = cell(&doc, "whipped cream", "ids");
    assert!(
        ids.contains("10 units") && ids.contains("not executable"),
        "{ids}"
    );
    assert!(cell(&doc, "whipped cream", "optimal").contains("cannot be made"));
    assert!(!page.contains("not in the FOON"));
}

#[test]
fn the_charts_share_one_scale_with_an_axis() {
    let page = report(&[]);
    let doc = parse(&page);
    let charts: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("svg") && n.attribute("class") == Some("chart"))
        .collect();
    assert_eq!(charts.len(), 3);
    let mut per_unit: Vec<f64> = Vec::new();
    for c in &charts {
        assert!(
            c.descendants()
                .any(|n| n.attribute("class") == Some("axis")),
            "an axis in every chart"
        );
        for bar in c
            .descendants()
            .filter(|n| n.attribute("class") == Some("bar ours"))
        {
            let w: f64 = bar.attribute("width").unwrap().parse().unwrap();
            let units: f64 = bar.attribute("data-units").unwrap().parse().unwrap();
            per_unit.push(w / units);
        }
    }
    assert!(per_unit.len() > 4);
    for w in &per_unit {
        assert!((w - per_unit[0]).abs() < 0.2, "one scale: {per_unit:?}");
    }
}

// Item 18: dead ends that now say where to go.

#[test]
fn a_label_no_unit_makes_suggests_close_goals() {
    let d = data_dir(
        "O\tramen\nS\traw\nM\tcook\nO\tbowl\nS\tfull\n//\nO\tbowl\nS\tfull\nM\tmix\nO\traman\nS\thot\n",
        r#"[{"label":"raman","states":["hot"]}]"#,
    );
    let r = foon_in(d.path(), &["search", "--data", ".", "--goal", "ramen"]);
    assert_eq!(r.code, Some(2));
    assert!(
        r.stderr
            .contains("`ramen` is in the FOON but no unit makes it"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("raman"),
        "the goal list's raman: {}",
        r.stderr
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn ramen_suggests_raman_on_the_shared_data() {
    let r = foon(&["search", "--data", &shared(), "--goal", "ramen"]);
    assert_eq!(r.code, Some(2));
    assert!(r.stderr.contains("raman"), "{}", r.stderr);
}

#[test]
fn draw_around_an_unknown_label_offers_close_labels() {
    let r = foon(&["draw", "--around", "lemn"]);
    assert_eq!(r.code, Some(2));
    assert!(
        r.stderr
            .contains("no object of the FOON is labelled `lemn`"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("closest labels: lemon"), "{}", r.stderr);
}

#[test]
fn an_empty_foon_says_it_has_no_units() {
    let d = data_dir("", r#"[{"label":"g","states":["mixed"]}]"#);
    let r = foon_in(d.path(), &["search", "--data", ".", "--goal", "g"]);
    assert_eq!(r.code, Some(2));
    assert!(r.stderr.contains("0 units"), "{}", r.stderr);
    let r = foon_in(d.path(), &["experiment", "--data", "."]);
    assert!(stdout(&r).contains("0 units"), "{r:?}");
}

#[test]
fn a_goal_already_in_the_kitchen_says_so() {
    let d = data_dir(
        "O\ta\nS\traw\nM\tcook\nO\tg\nS\tmixed\n",
        r#"[{"label":"g","states":["mixed"]}]"#,
    );
    std::fs::write(
        d.path().join("kitchen.json"),
        r#"[{"label":"g","states":["cold"]}]"#,
    )
    .unwrap();
    let r = foon_in(
        d.path(),
        &["search", "--data", ".", "--level", "1", "--goal", "g"],
    );
    assert_eq!(r.code, Some(0), "{r:?}");
    let out = stdout(&r);
    assert!(out.contains("already in the kitchen"), "{out}");
    assert!(!out.contains("steps in execution order"), "{out}");
    let r = foon_in(d.path(), &["experiment", "--data", ".", "--level", "1"]);
    assert!(stdout(&r).contains("in kitchen"), "{r:?}");
}

// Item 20: consistency.

#[test]
fn experiment_takes_format_and_a_short_algorithms_flag() {
    let json = foon(&["experiment", "--format", "json", "-a", "ids,optimal"]);
    assert_eq!(json.code, Some(0), "{json:?}");
    let old = foon(&["experiment", "--json", "--algorithms", "ids,optimal"]);
    let strip = |r: &Run| -> Vec<serde_json::Value> {
        stdout(r)
            .lines()
            .map(|l| {
                let mut v: serde_json::Value = serde_json::from_str(l).unwrap();
                v.as_object_mut().unwrap().remove("time_ms");
                v
            })
            .collect()
    };
    assert_eq!(strip(&json), strip(&old), "--json is --format json");
    assert_eq!(strip(&json).len(), 6);
    let table = foon(&["experiment", "--format", "table"]);
    assert_eq!(stdout(&table), stdout(&foon(&["experiment"])));
}

#[test]
fn every_option_of_every_command_has_help() {
    let commands: [&[&str]; 12] = [
        &["search"],
        &["experiment"],
        &["merge"],
        &["convert"],
        &["stats"],
        &["lint"],
        &["draw"],
        &["export", "pddl"],
        &["check"],
        &["generate"],
        &["shape"],
        &[],
    ];
    for c in commands {
        let mut args = c.to_vec();
        args.push("-h");
        let r = foon(&args);
        assert_eq!(r.code, Some(0), "{args:?}");
        for line in stdout(&r).lines() {
            let t = line.trim_start();
            if !t.starts_with('-') {
                continue;
            }
            let help = t.split_once("  ").map_or("", |(_, h)| h.trim());
            assert!(
                !help.is_empty() && !help.starts_with('['),
                "{args:?}: no help for {t:?}"
            );
        }
    }
}

#[test]
fn draw_and_shape_take_only_the_files_they_use() {
    for args in [
        &["shape", "--goals", "g.json"][..],
        &["shape", "--kitchen", "k.json"],
        &["shape", "--motions", "m.txt"],
        &["draw", "--goals", "g.json"],
    ] {
        let r = foon(args);
        assert_eq!(r.code, Some(2), "{args:?}");
        assert!(r.stderr.contains("unexpected argument"), "{}", r.stderr);
    }
    assert_eq!(foon(&["shape"]).code, Some(0));
    assert_eq!(foon(&["draw", "--around", "lemon"]).code, Some(0));
}

#[test]
fn a_missing_goal_points_at_goal_json() {
    let r = foon(&["search", "--goal", "lemonadd"]);
    assert_eq!(r.code, Some(2));
    assert!(r.stderr.contains("--goal-json"), "{}", r.stderr);
}

#[test]
fn writers_say_what_they_wrote() {
    let d = tempfile::tempdir().unwrap();
    let r = foon_in(
        d.path(),
        &[
            "experiment",
            "--out",
            "trees",
            "--svg",
            "pictures",
            "--report",
            "report",
        ],
    );
    assert_eq!(r.code, Some(0), "{r:?}");
    let count = |dir: &str| std::fs::read_dir(d.path().join(dir)).unwrap().count();
    assert_eq!(count("trees"), 10);
    assert!(r.stderr.contains("wrote 10 files to trees"), "{}", r.stderr);
    assert!(
        r.stderr.contains("wrote 10 files to pictures"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("wrote 11 files to report"),
        "index.html and 10 pictures: {}",
        r.stderr
    );
}

#[test]
fn a_picture_of_a_goal_that_cannot_be_made_says_why() {
    for format in ["svg", "dot"] {
        let r = foon(&["search", "--goal", "pancake", "--format", format]);
        assert_eq!(r.code, Some(1), "cannot be made is still a no");
        let out = stdout(&r);
        assert!(out.contains("cannot be made"), "{format}: {out}");
        assert!(out.contains("milk (in [carton])"), "{format}: the reason");
        if format == "svg" {
            roxmltree::Document::parse(&out).expect("an SVG");
        }
    }
}

#[test]
fn counts_have_proper_plurals() {
    let d = tempfile::tempdir().unwrap();
    let r = foon_in(d.path(), &["generate", "--units", "1", "--out", "g"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    let out = stdout(&r);
    assert!(out.starts_with("wrote 1 unit, "), "{out}");
    let r = foon(&["draw", "--unit-range", "0", "--format", "dot"]);
    let out = stdout(&r);
    assert!(out.contains("(1 unit)"), "{out}");
    let r = foon(&["draw", "--around", "lemon", "--format", "dot"]);
    assert!(stdout(&r).contains("within 1 step of lemon"), "{r:?}");
}

#[test]
fn memory_is_in_mib() {
    let d = tempfile::tempdir().unwrap();
    let r = foon_in(
        d.path(),
        &[
            "generate",
            "--units",
            "1000",
            "--out",
            "g",
            "--memory-limit",
            "0",
        ],
    );
    assert_eq!(r.code, Some(2));
    assert!(
        r.stderr.contains("1 MiB of memory") && r.stderr.contains("0 MiB set by --memory-limit"),
        "{}",
        r.stderr
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_paper_table_fits_100_columns() {
    let data = shared();
    let r = foon(&[
        "experiment",
        "--data",
        &data,
        "--goals",
        &format!("{data}/paper_goals.json"),
        "--paper",
    ]);
    assert_eq!(r.code, Some(0));
    let out = stdout(&r);
    let table: String = out
        .lines()
        .take_while(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("\n");
    assert!(longest(&table) <= 100, "{table}");
    // The paper's figures are there beside ours, and the line that says so.
    let enchilada = table.lines().find(|l| l.starts_with("enchilada")).unwrap();
    assert!(
        enchilada.contains("43/43 ok") && enchilada.contains("45/15 ok"),
        "{enchilada}"
    );
    assert!(out.contains("ours/the paper's"), "{out}");
}

#[test]
fn control_characters_in_labels_do_not_reach_the_terminal() {
    let d = data_dir(
        "O\ta\x07b\nS\traw\nM\tcook\nO\tg\x07h\nS\tmixed\n",
        "[{\"label\":\"g\\u0007h\",\"states\":[\"mixed\"]}]",
    );
    for args in [
        &["experiment", "--data", "."][..],
        &["search", "--data", ".", "--goal", "g\x07h"],
        &["lint", "--data", "."],
        &["stats", "FOON.txt"],
    ] {
        let r = foon_in(d.path(), args);
        let all = format!("{}{}", stdout(&r), r.stderr);
        assert!(!all.contains('\x07'), "{args:?}: {all:?}");
        assert!(all.contains("\\x07"), "{args:?}: {all:?}");
    }
}

/// The note on standard error when a tree was judged against the embedded
/// example (moved from the unit test of `src/emit/reference.rs`).
#[test]
fn only_the_example_lacking_labels_is_named() {
    let mut r = foon::Reference {
        foon: "the embedded example".into(),
        example: true,
        labels: 3,
        unknown: vec!["beet".into(), "vinegar".into()],
    };
    assert_eq!(
        foon::print::reference::warning(&r, "the tree").unwrap(),
        "note: the tree judged against the embedded example (examples/kitchen/foon.txt, a few dishes), which has no object of 2 of the 3 labels named (beet, vinegar); give --data DIR or --foon FILE to judge against another FOON"
    );
    r.example = false;
    assert_eq!(foon::print::reference::warning(&r, "the tree"), None);
    r.example = true;
    r.unknown.clear();
    assert_eq!(foon::print::reference::warning(&r, "the tree"), None);
}
