//! The two-thread reader builds exactly the graph the one-thread reader
//! builds, and fails exactly as it fails.

mod common;

use foon::format::{OnBadUnit, read_foon_piped, read_foon_with};
use foon::{Foon, FoonBuilder, UnitId};

fn both(text: &[u8], on_bad: OnBadUnit) -> (foon::Result<Foon>, foon::Result<Foon>) {
    let read = |piped: bool| {
        let mut b = FoonBuilder::default();
        b.add_source("before.txt");
        let r = if piped {
            read_foon_piped(text, "t.txt", &mut b, on_bad)
        } else {
            read_foon_with(text, "t.txt", &mut b, on_bad)
        };
        r.map(|_| b.finish())
    };
    (read(false), read(true))
}

fn assert_same(a: &Foon, b: &Foon) {
    assert_eq!(a.units().len(), b.units().len());
    assert_eq!(a.objects().len(), b.objects().len());
    assert_eq!(a.units_read(), b.units_read());
    assert_eq!(a.duplicates(), b.duplicates());
    assert_eq!(a.sources(), b.sources());
    for (x, y) in a.objects().iter().zip(b.objects()) {
        assert_eq!(x.describe(&a.names), y.describe(&b.names));
    }
    for u in a.unit_ids() {
        assert_eq!(a.motion_name(u), b.motion_name(u));
        assert_eq!(a.inputs(u), b.inputs(u));
        assert_eq!(a.outputs(u), b.outputs(u));
        assert_eq!(a.unit(u).note, b.unit(u).note);
        assert_eq!(a.unit(u).origin, b.unit(u).origin);
        assert_eq!(
            a.io_notes(u).collect::<Vec<_>>(),
            b.io_notes(u).collect::<Vec<_>>()
        );
        assert_eq!(a.locate(u), b.locate(u));
    }
    assert_eq!(a.producers(foon::ObjId(0)), b.producers(foon::ObjId(0)));
    let _ = UnitId(0);
}

#[test]
fn the_example_and_a_generated_foon_read_the_same_on_two_threads() {
    let (a, b) = both(foon::load::example::FOON.as_bytes(), OnBadUnit::Fail);
    assert_same(&a.unwrap(), &b.unwrap());
    let d = tempfile::tempdir().unwrap();
    let g = foon::generate::generate(foon::generate::Options {
        units: 20_000,
        seed: 3,
    });
    g.write_dir(d.path()).unwrap();
    let text = std::fs::read(d.path().join("FOON.txt")).unwrap();
    let (a, b) = both(&text, OnBadUnit::Fail);
    assert_same(&a.unwrap(), &b.unwrap());
}

#[test]
fn provenance_dialects_and_defects_read_the_same_on_two_threads() {
    let text = "# source: r1.txt:40\nO7\ta\t1\nS2\tx\nM3\tchop\t0:01\t0:02\nO8\tb\t0\nS2\tx\n//\nO7\tc\nQ\tbad\n//\n# source: r2.txt:9\nO7\ta\t1\nS2\tx\nM3\tchop\t0:01\t0:02\nO8\tb\t0\nS2\tx\n//\n";
    let (a, b) = both(text.as_bytes(), OnBadUnit::Skip);
    assert_same(&a.unwrap(), &b.unwrap());
    let (a, b) = both(text.as_bytes(), OnBadUnit::Fail);
    assert_eq!(a.unwrap_err().to_string(), b.unwrap_err().to_string());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_shared_foon_reads_the_same_on_two_threads() {
    let dir = common::shared_data();
    let text = std::fs::read(dir.join("FOON.txt")).unwrap();
    let (a, b) = both(&text, OnBadUnit::Fail);
    assert_same(&a.unwrap(), &b.unwrap());
}
