//! Inputs kept from fuzzing (`fuzz/`, docs/fuzzing.md) and written by hand:
//! every file under `tests/fuzz_regressions/<target>/` goes through what its
//! fuzz target does, and must give exactly the outcome recorded for it in
//! `tests/fuzz_regressions/expected.txt` — a parse error at a given line, or
//! a graph of so many units and objects — never a panic. The `search`
//! inputs all parse, and each is searched by every algorithm in both modes.
//!
//! A new input gets its line by running this test with
//! `FUZZ_REGRESSIONS_RECORD=1`, which prints the outcomes instead of
//! comparing them; the printed lines are then read and added by hand.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions")
}

fn inputs(target: &str) -> Vec<(String, Vec<u8>)> {
    let d = dir().join(target);
    let mut v: Vec<_> = std::fs::read_dir(&d)
        .unwrap_or_else(|e| panic!("{}: {e}", d.display()))
        .map(|e| e.unwrap().path())
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            let name = format!("{target}/{}", p.file_name().unwrap().to_string_lossy());
            (name, bytes)
        })
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no inputs in {}", d.display());
    v
}

fn expected() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(dir().join("expected.txt")).unwrap();
    text.lines()
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let (k, v) = l.split_once(' ').expect("NAME OUTCOME");
            (k.to_string(), v.to_string())
        })
        .collect()
}

/// Compares each input's outcome with the recorded one; returns how many
/// were compared.
fn compare(outcomes: Vec<(String, String)>) -> usize {
    if std::env::var_os("FUZZ_REGRESSIONS_RECORD").is_some() {
        for (k, v) in &outcomes {
            println!("{k} {v}");
        }
        return outcomes.len();
    }
    let want = expected();
    for (k, v) in &outcomes {
        let w = want
            .get(k)
            .unwrap_or_else(|| panic!("{k}: no line in expected.txt"));
        assert_eq!(v, w, "{k}");
    }
    outcomes.len()
}

fn read_foon(bytes: &[u8]) -> Result<foon::Foon, String> {
    let mut b = foon::FoonBuilder::default();
    match foon::formats::read_foon(bytes, "fuzz.txt", &mut b) {
        Ok(_) => Ok(b.finish()),
        Err(foon::Error::Parse(e)) => {
            assert!(e.line >= 1);
            Err(format!("error line {}", e.line))
        }
        Err(e) => panic!("not a parse error: {e}"),
    }
}

#[test]
fn foon_text_inputs_read_as_recorded_and_round_trip() {
    let mut outcomes = Vec::new();
    for (name, bytes) in inputs("foon_text") {
        let outcome = match read_foon(&bytes) {
            Err(e) => e,
            Ok(f) => {
                let ids: Vec<_> = f.unit_ids().collect();
                let mut text = String::new();
                foon::formats::foon_text::write_units(&f, &ids, &mut text);
                let again = foon::formats::read_foon_str(&text, "again.txt")
                    .unwrap_or_else(|e| panic!("{name}: written text: {e}"));
                assert_eq!(again.units().len(), f.units().len(), "{name}");
                assert_eq!(again.objects().len(), f.objects().len(), "{name}");
                format!("ok units {} objects {}", f.units().len(), f.objects().len())
            }
        };
        outcomes.push((name, outcome));
    }
    assert_eq!(compare(outcomes), 15);
}

#[test]
fn search_inputs_parse_and_every_algorithm_answers_soundly() {
    use foon::{Mode, Retrieval};
    let mut outcomes = Vec::new();
    let mut searches = 0;
    for (name, bytes) in inputs("search") {
        let f = read_foon(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let kitchen: Vec<_> = (0..f.objects().len() as u32)
            .map(foon::ObjId)
            .filter(|&o| f.producers(o).is_empty())
            .map(|o| f.object(o).to_spec(&f.names))
            .collect();
        let utensils = foon::formats::read_utensils_str("bowl\ncup\nglass\n", "u.txt").unwrap();
        let p = foon::Problem::new(f, &kitchen, &utensils, &Default::default());
        let reach = foon::Reachability::compute(&p);
        let (mut trees, mut cannot) = (0, 0);
        for o in (0..p.foon.objects().len() as u32).map(foon::ObjId) {
            for &alg in &foon::Algorithm::DEFAULT {
                for mode in [Mode::Paper, Mode::Sound] {
                    searches += 1;
                    match foon::retrieve(&p, &reach, o, alg, mode, None) {
                        Retrieval::Tree(found) => match found.tree.check(&p) {
                            foon::Verdict::Blocked(why) => {
                                assert!(
                                    mode == Mode::Paper && alg.is_paper(),
                                    "{name}: sound trees run"
                                );
                                assert!(!foon::print::why_not::blocked(&p, &why).is_empty());
                            }
                            foon::Verdict::Executable { .. } => {
                                assert!(p.in_kitchen(o) || reach.can_make(o), "{name}");
                                if mode == Mode::Sound {
                                    trees += 1;
                                }
                            }
                        },
                        Retrieval::CannotMake(why) => {
                            assert!(!reach.can_make(o), "{name}");
                            assert!(!foon::print::why_not::report(&p, &why).is_empty());
                            cannot += 1;
                        }
                    }
                }
            }
        }
        outcomes.push((
            name,
            format!(
                "units {} sound-trees {trees} cannot-make {cannot}",
                p.foon.units().len()
            ),
        ));
    }
    assert_eq!(compare(outcomes), 6);
    assert!(searches > 100, "{searches} searches");
}

#[test]
fn json_inputs_read_as_recorded() {
    let mut outcomes = Vec::new();
    for (name, bytes) in inputs("json_objects") {
        let outcome = match std::str::from_utf8(&bytes) {
            Err(_) => "not utf-8".to_string(),
            Ok(text) => match foon::formats::read_objects_str(text, "fuzz.json") {
                Ok(list) => format!("ok objects {}", list.len()),
                Err(foon::Error::Parse(e)) => format!("error line {}", e.line),
                Err(e) => panic!("{name}: not a parse error: {e}"),
            },
        };
        outcomes.push((name, outcome));
    }
    assert_eq!(compare(outcomes), 13);
}

#[test]
fn list_inputs_read_as_recorded() {
    let mut outcomes = Vec::new();
    for (name, bytes) in inputs("lists") {
        let outcome = match std::str::from_utf8(&bytes) {
            Err(_) => "not utf-8".to_string(),
            Ok(text) => {
                let u = foon::formats::read_utensils_str(text, "utensils.txt").unwrap();
                match foon::formats::read_motions_str(text, "motion.txt") {
                    Ok(m) => {
                        assert!(m.rates.values().all(|r| (0.0..=1.0).contains(r)));
                        format!("ok motions {} utensils {}", m.rates.len(), u.labels.len())
                    }
                    Err(foon::Error::Parse(e)) => format!("error line {}", e.line),
                    Err(e) => panic!("{name}: not a parse error: {e}"),
                }
            }
        };
        outcomes.push((name, outcome));
    }
    assert_eq!(compare(outcomes), 11);
}
