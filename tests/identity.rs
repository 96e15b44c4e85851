//! Object identity (issue 11, item 26): the course's rule by default, the
//! lab's finer rule under `--identity fine`; relation words and every
//! `[…]` line kept and written back whatever the rule.
//!
//! The expected lines and counts come from a small FOON-text reader written
//! here, apart from the product's.

mod common;

use foon::ReadOptions;
use foon::formats::foon_text::write_foon;
use foon::{Foon, Identity, Input};
use foon::{formats::Dialect, formats::foon_json, formats::lab_json};
use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::path::Path;
use std::process::Command;

/// One object occurrence as written: label and its sorted `S` lines, each
/// as (word, value) with the value `""` for a plain state.
type Written = (String, Vec<(String, String)>);

fn norm(s: &str) -> String {
    s.trim().to_lowercase()
}

/// The objects of FOON text, unit by unit, each with its `S` lines in the
/// order written (units without a motion line left out, as
/// `--skip-bad-units` does; `[]` names nothing).
fn parse_in_order(text: &str) -> Vec<Vec<Written>> {
    let mut units = Vec::new();
    let (mut unit, mut motion): (Vec<Written>, bool) = (Vec::new(), false);
    for line in text.lines().chain(std::iter::once("//")) {
        let line = line.trim_end_matches('\r').trim_start_matches('\u{feff}');
        if line.starts_with("//") {
            if motion && !unit.is_empty() {
                units.push(std::mem::take(&mut unit));
            }
            unit.clear();
            motion = false;
            continue;
        }
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split('\t').collect();
        match &f[0][..1] {
            "O" => unit.push((norm(f[1]), Vec::new())),
            "M" => motion = true,
            _ => {
                let word = norm(f[1]);
                let value = f.get(2).map(|v| v.trim()).unwrap_or("");
                let value = if let Some(inner) = value.strip_prefix('{') {
                    let items: Vec<String> = inner
                        .trim_end_matches('}')
                        .split(',')
                        .map(norm)
                        .filter(|i| !i.is_empty())
                        .collect();
                    format!("{{{}}}", items.join(","))
                } else if let Some(inner) = value.strip_prefix('[') {
                    let c = norm(inner.trim_end_matches(']'));
                    if c.is_empty() {
                        continue;
                    }
                    format!("[{c}]")
                } else {
                    String::new()
                };
                unit.last_mut().unwrap().1.push((word, value));
            }
        }
    }
    units
}

/// [`parse_in_order`] with each object's lines sorted: what a writer must
/// give back (the order of an object's lines is not kept).
fn parse_units(text: &str) -> Vec<Vec<Written>> {
    let mut units = parse_in_order(text);
    for o in units.iter_mut().flatten() {
        o.1.sort();
    }
    units
}

/// What the two rules look at in one written object.
struct Parts {
    /// Label, states, ingredients and the last container: the course's key.
    course: String,
    /// Every `[…]` line's container, words set aside.
    containers: BTreeSet<String>,
    /// The words of the `{…}` lines, and the `[…]` lines with their words.
    lines: BTreeSet<(String, String)>,
}

fn parts(o: &Written) -> Parts {
    let (mut states, mut ings) = (BTreeSet::new(), BTreeSet::new());
    let (mut last, mut containers, mut lines) = (None, BTreeSet::new(), BTreeSet::new());
    for (w, v) in &o.1 {
        if v.is_empty() {
            states.insert(w.clone());
        } else if let Some(l) = v.strip_prefix('{') {
            ings.extend(
                l.trim_end_matches('}')
                    .split(',')
                    .filter(|i| !i.is_empty())
                    .map(String::from),
            );
            lines.insert((w.clone(), "{}".to_string()));
        } else {
            last = Some(v.clone());
            containers.insert(v.clone());
            lines.insert((w.clone(), v.clone()));
        }
    }
    Parts {
        course: format!("{}|{states:?}|{ings:?}|{last:?}", o.0),
        containers,
        lines,
    }
}

/// Counts of distinct objects of FOON texts read as one FOON under the two
/// rules, and what makes them differ, by this file's reader.
struct Counts {
    course: usize,
    fine: usize,
    /// Finer objects more than the course's that differ in relation words
    /// only (same containers on their `[…]` lines).
    by_word: usize,
    /// Objects more than the course's when every `[…]` line counts, words
    /// set aside: the earlier `[…]` lines the course drops.
    by_brackets: usize,
    /// Course objects that the finer rule splits.
    split: usize,
}

fn count(texts: &[String]) -> Counts {
    let all: Vec<Parts> = texts
        .iter()
        .flat_map(|t| parse_in_order(t))
        .flatten()
        .map(|o| parts(&o))
        .collect();
    let distinct =
        |key: &dyn Fn(&Parts) -> String| all.iter().map(key).collect::<HashSet<_>>().len();
    let course = |p: &Parts| p.course.clone();
    let no_words = |p: &Parts| format!("{}|{:?}", p.course, p.containers);
    let fine = |p: &Parts| format!("{}|{:?}", p.course, p.lines);
    let (c, n, f) = (distinct(&course), distinct(&no_words), distinct(&fine));
    let mut groups: BTreeMap<String, HashSet<String>> = BTreeMap::new();
    for p in &all {
        groups.entry(course(p)).or_default().insert(fine(p));
    }
    Counts {
        course: c,
        fine: f,
        by_word: f - n,
        by_brackets: n - c,
        split: groups.values().filter(|g| g.len() > 1).count(),
    }
}

fn read(inputs: Vec<Input>, identity: Identity) -> Foon {
    let opts = ReadOptions {
        identity,
        on_bad_unit: foon::formats::OnBadUnit::Skip,
        ..Default::default()
    };
    foon::formats::read_all(&inputs, opts, |_| {}).unwrap().0
}

fn text(name: &str, text: &str) -> Input {
    Input::Text {
        name: name.into(),
        text: text.into(),
    }
}

/// Two `plate`s differing in the word only, a `sandwich` covered or
/// contained, a `water` from the faucet in a cup: merged by the course's
/// rule, apart under the lab's.
const WORDS: &str = "//\nO\tplate\nS\ton\t[table]\nO\tsandwich\nS\tcovering\t{bread, ham}\nM\tplace\nO\tplate\nS\tin\t[table]\nO\tsandwich\nS\tcontains\t{ham,bread}\n//\nO\twater\nS\tfrom\t[faucet]\nS\tin\t[measuring cup]\nM\tpour\nO\twater\nS\tin\t[measuring cup]\nO\tbowl\nS\tseasoned\t{}\n//\n";

#[test]
fn the_course_rule_merges_what_the_lab_keeps_apart() {
    let course = read(vec![text("w.txt", WORDS)], Identity::Course);
    let fine = read(vec![text("w.txt", WORDS)], Identity::Fine);
    assert_eq!(course.identity(), Identity::Course);
    // plate, sandwich (each once), water, bowl
    assert_eq!(course.objects().len(), 4);
    // plate x2, sandwich x2, water x2, bowl
    assert_eq!(fine.objects().len(), 7);
    let c = count(&[WORDS.to_string()]);
    assert_eq!((c.course, c.fine), (4, 7));
    assert_eq!((c.by_word, c.by_brackets), (2, 1));
}

fn json_of(f: &Foon) -> String {
    let mut json = String::new();
    foon_json::write_foon(f, &mut json);
    json
}

/// Every writer but the lab's gives back each occurrence's lines.
fn written_texts(f: &Foon) -> Vec<(&'static str, String)> {
    let mut plain = String::new();
    write_foon(f, Dialect::Plain, false, &mut plain);
    let mut ided = String::new();
    write_foon(f, Dialect::Ided, true, &mut ided);
    let json = json_of(f);
    // JSON goes back through the reader and out as text.
    let again = read(vec![text("j.json", &json)], f.identity());
    let mut via_json = String::new();
    write_foon(&again, Dialect::Plain, false, &mut via_json);
    vec![("plain", plain), ("ided", ided), ("json", via_json)]
}

#[test]
fn a_round_trip_keeps_every_word_and_every_bracket_line() {
    for identity in [Identity::Course, Identity::Fine] {
        let f = read(vec![text("w.txt", WORDS)], identity);
        for (form, out) in written_texts(&f) {
            assert_eq!(
                parse_units(&out),
                parse_units(WORDS),
                "{form} under {identity}"
            );
        }
    }
}

#[test]
fn json_keeps_the_lines_only_where_they_are_not_the_usual_ones() {
    let f = read(vec![text("w.txt", WORDS)], Identity::Course);
    let doc: serde_json::Value = serde_json::from_str(&json_of(&f)).unwrap();
    let second = &doc["units"][0]["outputs"][0];
    // `in [table]`, the usual line: written as before, though the object
    // (one with `on [table]` under this rule) was first written otherwise.
    assert_eq!(second["container"], "table");
    assert!(second.get("containers").is_none(), "{second}");
    let first = &doc["units"][0]["inputs"][0];
    assert_eq!(first["containers"][0]["relation"], "on");
    // A usual object is written as before.
    let plain = read(
        vec![text(
            "p.txt",
            "O\tx\nS\tin\t[y]\nS\tcontains\t{a}\nM\tm\nO\tz\n",
        )],
        Identity::Course,
    );
    let json = json_of(&plain);
    assert!(
        !json.contains("containers") && !json.contains("ingredient_lists"),
        "{json}"
    );
}

#[test]
fn the_lab_form_keeps_every_bracket_line_and_its_word() {
    let f = read(vec![text("w.txt", WORDS)], Identity::Fine);
    let mut lab = String::new();
    lab_json::write_lab_json(&f, &mut lab);
    let again = read(vec![text("l.json", &lab)], Identity::Fine);
    assert_eq!(again.objects().len(), f.objects().len());
    let mut out = String::new();
    write_foon(&again, Dialect::Plain, false, &mut out);
    let brackets = |t: &str| -> Vec<Vec<Written>> {
        parse_units(t)
            .into_iter()
            .map(|u| {
                u.into_iter()
                    .map(|(l, s)| {
                        (
                            l,
                            s.into_iter().filter(|(_, v)| v.starts_with('[')).collect(),
                        )
                    })
                    .collect()
            })
            .collect()
    };
    // The lab's form cannot say which state holds the ingredient list, so
    // only `[…]` lines are compared.
    assert_eq!(brackets(&out), brackets(WORDS));
}

fn foon_111() -> Vec<std::path::PathBuf> {
    let dir = common::shared_data().join("subgraphs/FOON-111");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    files.sort();
    files
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn foon_111_under_both_rules() {
    let files = foon_111();
    let texts: Vec<String> = files
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let c = count(&texts);
    let inputs: Vec<Input> = files.iter().cloned().map(Input::Path).collect();
    let course = read(inputs.clone(), Identity::Course);
    let fine = read(inputs, Identity::Fine);
    println!(
        "FOON-111: {} objects (course), {} (fine): {} by relation word, {} by earlier [..] lines; {} course objects split",
        c.course, c.fine, c.by_word, c.by_brackets, c.split
    );
    assert_eq!(course.objects().len(), c.course);
    assert_eq!(fine.objects().len(), c.fine);
    assert_eq!(c.fine - c.course, c.by_word + c.by_brackets);
    assert!(c.by_word > 0 && c.by_brackets > 0);
    // Written under the default rule and read back under the finer one,
    // nothing is lost: every occurrence kept its own lines.
    let mut out = String::new();
    write_foon(&course, Dialect::Ided, true, &mut out);
    let again = read(vec![text("m.txt", &out)], Identity::Fine);
    assert_eq!(again.objects().len(), c.fine);
    assert_eq!(count(&[out]).fine, c.fine);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn foon_txt_is_the_same_under_both_rules() {
    let path = common::shared_data().join("FOON.txt");
    let course = read(vec![Input::Path(path.clone())], Identity::Course);
    let fine = read(vec![Input::Path(path.clone())], Identity::Fine);
    assert_eq!(course.objects().len(), fine.objects().len());
    assert_eq!(course.units().len(), fine.units().len());
    let text = std::fs::read_to_string(&path).unwrap();
    let c = count(&[text]);
    assert_eq!(
        (c.course, c.fine),
        (course.objects().len(), course.objects().len())
    );
    // Written as before: one `contains` and one `in` line per object.
    let mut out = String::new();
    write_foon(&course, Dialect::Plain, false, &mut out);
    assert!(out.lines().filter(|l| l.starts_with("S\t")).all(|l| {
        let f: Vec<&str> = l.split('\t').collect();
        f.len() == 2 || f[1] == "in" || f[1] == "contains"
    }));
}

fn foon_bin(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn every_foon_reading_command_takes_the_rule_and_refuses_a_bad_one() {
    let t = tempfile::tempdir().unwrap();
    std::fs::write(t.path().join("w.txt"), WORDS).unwrap();
    // The objects line of `stats` under each rule (default first).
    for (rule, objects) in [(&[][..], " 4 "), (&["--identity", "fine"][..], " 7 ")] {
        let out = foon_bin(t.path(), &[&["stats", "w.txt"][..], rule].concat());
        assert!(out.status.success());
        let stats = String::from_utf8_lossy(&out.stdout);
        let line = stats.lines().find(|l| l.starts_with("objects")).unwrap();
        assert!(line.contains(objects), "{rule:?}: {line}");
    }
    for cmd in [
        &["search", "--foon", "w.txt", "--goal", "water"][..],
        &["experiment", "--foon", "w.txt"],
        &["convert", "w.txt"],
        &["merge", "w.txt", "-o", "m.txt"],
        &["lint", "w.txt"],
        &["draw", "--foon", "w.txt"],
        &["shape", "--foon", "w.txt"],
        &[
            "export", "pddl", "--foon", "w.txt", "--goal", "water", "--out", "p",
        ],
        &[
            "check", "--foon", "w.txt", "--goal", "water", "--plan", "none",
        ],
    ] {
        let mut args = cmd.to_vec();
        args.extend(["--identity", "lab"]);
        let out = foon_bin(t.path(), &args);
        assert_eq!(
            String::from_utf8_lossy(&out.stderr),
            "error: invalid value 'lab' for '--identity <course|fine>': `lab` is not an identity: expected course (label, states, ingredients, last container) or fine (also the relation words and every [...] line)\n\nFor more information, try '--help'.\n",
            "{cmd:?}"
        );
        assert_eq!(out.status.code(), Some(2), "{cmd:?}");
    }
}

#[test]
fn json_lines_must_agree_with_the_plain_fields() {
    let t = tempfile::tempdir().unwrap();
    let unit = |object: &str| {
        format!(
            "{{\"format\": \"foon\", \"version\": 1, \"units\": [\n{{\"motion\": \"m\", \"inputs\": [{object}], \"outputs\": [{{\"label\": \"y\"}}]}}]}}\n"
        )
    };
    let cases = [
        (
            r#"{"label": "x", "ingredients": ["a"], "ingredient_lists": [{"relation": "covering", "ingredients": ["b"]}]}"#,
            "error: f.json:2: object `x`: \"ingredients\" are not those of its \"ingredient_lists\" (--skip-bad-units leaves such units out, with a warning each)\n",
        ),
        (
            r#"{"label": "x", "container": "a", "containers": [{"relation": "on", "container": "a"}, {"relation": "in", "container": "b"}]}"#,
            "error: f.json:2: object `x`: \"container\" is not the last of its \"containers\" (--skip-bad-units leaves such units out, with a warning each)\n",
        ),
    ];
    for (object, message) in cases {
        std::fs::write(t.path().join("f.json"), unit(object)).unwrap();
        let out = foon_bin(t.path(), &["stats", "f.json"]);
        assert_eq!(String::from_utf8_lossy(&out.stderr), message);
        assert_eq!(out.status.code(), Some(2));
    }
    // Agreeing, they are read: the word is kept.
    std::fs::write(
        t.path().join("f.json"),
        unit(r#"{"label": "x", "container": "b", "containers": [{"relation": "on", "container": "a"}, {"relation": "in", "container": "b"}]}"#),
    )
    .unwrap();
    let out = foon_bin(t.path(), &["convert", "f.json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("S\ton\t[a]\nS\tin\t[b]\n"), "{text}");
}
