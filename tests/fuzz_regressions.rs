//! Inputs kept from fuzzing (`fuzz/`, docs/fuzzing.md): every file under
//! `tests/fuzz_regressions/<target>/` goes through what its fuzz target
//! does, and must give `Ok` or a clean error, never a panic. A crash the
//! fuzzers find is added here with the fix.

use std::path::{Path, PathBuf};

fn inputs(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions")
        .join(target);
    let mut v: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p, bytes)
        })
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no inputs in {}", dir.display());
    v
}

#[test]
fn foon_text_inputs_read_or_fail_cleanly_and_round_trip() {
    for (path, bytes) in inputs("foon_text") {
        let mut b = foon::FoonBuilder::default();
        match foon::format::read_foon(&bytes[..], "fuzz.txt", &mut b) {
            Err(foon::Error::Parse(e)) => assert!(e.line >= 1, "{}", path.display()),
            Err(e) => panic!("{}: not a parse error: {e}", path.display()),
            Ok(_) => {
                let f = b.finish();
                let ids: Vec<_> = f.unit_ids().collect();
                let mut text = String::new();
                foon::format::foon_text::write_units(&f, &ids, &mut text);
                let again = foon::format::read_foon_str(&text, "again.txt")
                    .unwrap_or_else(|e| panic!("{}: written text: {e}", path.display()));
                assert_eq!(again.units().len(), f.units().len(), "{}", path.display());
                assert_eq!(again.objects().len(), f.objects().len());
            }
        }
    }
}

#[test]
fn search_inputs_search_and_check_without_panic() {
    for (_, bytes) in inputs("search") {
        let mut b = foon::FoonBuilder::default();
        if foon::format::read_foon(&bytes[..], "fuzz.txt", &mut b).is_err() {
            continue;
        }
        let f = b.finish();
        let kitchen: Vec<_> = (0..f.objects().len() as u32)
            .map(foon::ObjId)
            .filter(|&o| f.producers(o).is_empty())
            .map(|o| f.object(o).to_spec(&f.names))
            .collect();
        let utensils = foon::format::read_utensils_str("bowl\ncup\n", "u.txt").unwrap();
        let p = foon::Problem::new(f, &kitchen, &utensils, &Default::default());
        let reach = foon::search::reachability::Reachability::compute(&p);
        for o in (0..p.foon.objects().len() as u32).map(foon::ObjId) {
            for &alg in &foon::Algorithm::DEFAULT {
                for mode in [foon::search::Mode::Paper, foon::search::Mode::Sound] {
                    match foon::search::retrieve(&p, &reach, o, alg, mode, None) {
                        foon::search::Retrieval::Tree(found) => match found.tree.check(&p) {
                            foon::Verdict::Blocked(why) => {
                                assert!(mode == foon::search::Mode::Paper, "sound trees run");
                                assert!(!foon::emit::why_not::blocked(&p, &why).is_empty());
                            }
                            foon::Verdict::Executable { .. } => {}
                        },
                        foon::search::Retrieval::CannotMake(why) => {
                            assert!(!reach.can_make(o));
                            assert!(!foon::emit::why_not::report(&p, &why).is_empty());
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn json_inputs_read_or_fail_with_a_location() {
    for (path, bytes) in inputs("json_objects") {
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        match foon::format::read_objects_str(text, "fuzz.json") {
            Ok(_) => {}
            Err(foon::Error::Parse(e)) => assert!(e.line >= 1, "{}", path.display()),
            Err(e) => panic!("{}: not a parse error: {e}", path.display()),
        }
    }
}

#[test]
fn list_inputs_read_or_fail_cleanly() {
    for (path, bytes) in inputs("lists") {
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        match foon::format::read_motions_str(text, "motion.txt") {
            Ok(m) => assert!(m.rates.values().all(|r| (0.0..=1.0).contains(r))),
            Err(foon::Error::Parse(e)) => assert!(e.line >= 1, "{}", path.display()),
            Err(e) => panic!("{}: not a parse error: {e}", path.display()),
        }
        foon::format::read_utensils_str(text, "utensils.txt").unwrap();
    }
}
