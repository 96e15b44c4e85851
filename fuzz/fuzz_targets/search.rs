//! Reader, problem and every algorithm in both modes on arbitrary FOON
//! text: whatever reads must search and check without a panic, for every
//! object as goal, and sound mode must return only trees that run.
//! The kitchen is every object no unit makes (the usual shape of a kitchen).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = foon::FoonBuilder::default();
    if foon::formats::read_foon(data, "fuzz.txt", &mut b).is_err() {
        return;
    }
    let f = b.finish();
    let kitchen: Vec<_> = (0..f.objects().len() as u32)
        .map(foon::ObjId)
        .filter(|&o| f.producers(o).is_empty())
        .map(|o| f.object(o).to_spec(&f.names))
        .collect();
    let utensils = foon::formats::read_utensils_str("bowl\ncup\n", "u.txt").unwrap();
    let p = foon::Problem::new(f, &kitchen, &utensils, &Default::default());
    let reach = foon::Reachability::compute(&p);
    use foon::{Mode, Retrieval, retrieve};
    for o in (0..p.foon.objects().len() as u32).take(64).map(foon::ObjId) {
        for &alg in &foon::Algorithm::DEFAULT {
            for mode in [Mode::Paper, Mode::Sound] {
                match retrieve(&p, &reach, o, alg, mode, None) {
                    Retrieval::Tree(found) => match found.tree.check(&p) {
                        foon::Verdict::Blocked(why) => {
                            // Sound mode promises trees that run.
                            assert!(mode == Mode::Paper);
                            let _ = foon::print::why_not::blocked(&p, &why);
                        }
                        foon::Verdict::Executable { .. } => {}
                    },
                    Retrieval::CannotMake(why) => {
                        assert!(!reach.can_make(o));
                        let _ = foon::print::why_not::report(&p, &why);
                    }
                }
            }
        }
    }
});
