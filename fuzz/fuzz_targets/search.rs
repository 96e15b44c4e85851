//! Reader, problem and every algorithm on arbitrary FOON text: whatever
//! reads must search and check without a panic, for every object as goal.
//! The kitchen is every object no unit makes (the usual shape of a kitchen).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut b = foon::FoonBuilder::default();
    if foon::parse::read_foon(data, "fuzz.txt", &mut b).is_err() {
        return;
    }
    let f = b.finish();
    let kitchen: Vec<_> = (0..f.objects().len() as u32)
        .map(foon::ObjId)
        .filter(|&o| f.producers(o).is_empty())
        .map(|o| f.object(o).to_spec(&f.names))
        .collect();
    let utensils = foon::parse::read_utensils_str("bowl\ncup\n", "u.txt").unwrap();
    let p = foon::Problem::new(f, &kitchen, &utensils, &Default::default());
    let reach = foon::search::reachability::Reachability::compute(&p);
    for o in (0..p.foon.objects().len() as u32).take(64).map(foon::ObjId) {
        for &alg in foon::Algorithm::all() {
            let found = foon::search::paper(&p, o, alg);
            if let foon::Verdict::Blocked(why) = found.tree.check(&p) {
                let _ = why.explain(&p);
            }
        }
        let _ = reach.can_make(o);
    }
});
