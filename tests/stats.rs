//! `foon stats`: counts and rankings.

mod authoring_util;
mod common;

use authoring_util::{foon, p, stderr, stdout, write};

const FOON: &str = "O\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nO\tknife\n//\n\
O\tonion\nS\twhole\nO\tknife\nM\tslice\nO\tonion\nS\tchopped\nS\tin\t[bowl]\nO\tknife\n//\n\
O\tonion\nS\tchopped\nM\tfry\nO\tonion\nS\tfried\n//\n\
O\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nO\tknife\n//\n";

#[test]
fn counts_and_rankings_as_json_and_as_text() {
    let d = tempfile::tempdir().unwrap();
    let f = write(d.path(), "f.txt", FOON);
    let o = foon(&["stats", p(&f), "--json", "--top", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let pairs = |key: &str| -> Vec<(String, u64)> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                (
                    c["name"].as_str().unwrap().to_string(),
                    c["count"].as_u64().unwrap(),
                )
            })
            .collect()
    };
    let s = |x: &str, n: u64| (x.to_string(), n);
    assert_eq!(
        (
            v["units_read"].as_u64(),
            v["units"].as_u64(),
            v["duplicates"].as_u64()
        ),
        (Some(4), Some(3), Some(1))
    );
    assert_eq!(
        (
            v["objects"].as_u64(),
            v["labels"].as_u64(),
            v["motions"].as_u64(),
            v["states"].as_u64()
        ),
        (Some(5), Some(2), Some(3), Some(3))
    );
    assert_eq!(pairs("top_objects"), [s("onion (whole)", 2), s("knife", 2)]);
    assert_eq!(pairs("top_motions"), [s("chop", 1), s("slice", 1)]);
    assert_eq!(pairs("top_states"), [s("chopped", 2), s("whole", 1)]);
    assert_eq!(
        pairs("most_producers"),
        [s("onion (chopped)", 1), s("onion (chopped; in [bowl])", 1)]
    );
    assert_eq!(
        pairs("most_consumers"),
        [s("onion (whole)", 2), s("knife", 2)]
    );
    let o = foon(&["stats", p(&f)]);
    assert!(o.status.success());
    let text = stdout(&o);
    assert!(text.starts_with("level of detail  3\nunits            3 unique (4 read, 1 duplicate)\nobjects          5 (2 labels)\nmotions          3\nstates           3\n"), "{text}");
    assert!(text.contains("\nmost frequent motions (units):\n       1  chop\n"));
    // At level 1 the onions are one object.
    let o = foon(&["stats", p(&f), "--json", "--level", "1"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(
        (v["objects"].as_u64(), v["level"].as_u64()),
        (Some(2), Some(1))
    );
}

#[test]
fn a_bad_file_is_an_error_naming_file_and_line() {
    let d = tempfile::tempdir().unwrap();
    let f = write(d.path(), "f.txt", "O\tonion\nS\twhole\nM\tchop\nM\tslice\n");
    let o = foon(&["stats", p(&f)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with(&format!("error: {}:4: second motion line", p(&f))));
    assert!(stdout(&o).is_empty());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_shared_foon_in_numbers() {
    let data = common::shared_data();
    let o = foon(&["stats", p(&data.join("FOON.txt")), "--json"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let d = common::shared_dataset();
    assert_eq!(v["units"], 2376);
    assert_eq!(v["objects"], d.problem.foon.objects().len());
    assert_eq!(v["top_objects"].as_array().unwrap().len(), 10);
}

/// The library's counts (moved from the unit test of
/// `src/authoring/stats.rs`).
#[test]
fn counts_and_rankings() {
    let text = "O\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\nO\tknife\n//\n\
                O\tonion\nS\twhole\nO\tknife\nM\tslice\nO\tonion\nS\tchopped\nO\tknife\n//\n\
                O\tonion\nS\tchopped\nM\tfry\nO\tonion\nS\tfried\nS\tchopped\n//\n\
                O\tonion\nS\tchopped\nM\tfry\nO\tonion\nS\tchopped\nS\tfried\n";
    let input = foon::Input::text("t.txt", text);
    let (s, _) = foon::stats(&[input], 2, foon::ReadOptions::default()).unwrap();
    assert_eq!((s.units_read, s.units, s.duplicates), (4, 3, 1));
    assert_eq!((s.objects, s.labels, s.motions, s.states), (4, 2, 3, 3));
    macro_rules! c {
        ($v:expr) => {
            $v.iter()
                .map(|c| (c.name.clone(), c.count))
                .collect::<Vec<(String, usize)>>()
        };
    }
    assert_eq!(
        c!(s.top_objects),
        [("onion (chopped)".into(), 3), ("onion (whole)".into(), 2)]
    );
    assert_eq!(c!(s.top_motions), [("chop".into(), 1), ("slice".into(), 1)]);
    assert_eq!(
        c!(s.top_states),
        [("chopped".into(), 2), ("whole".into(), 1)]
    );
    assert_eq!(
        c!(s.most_producers),
        [
            ("onion (chopped)".into(), 2),
            ("onion (fried, chopped)".into(), 1)
        ]
    );
    assert_eq!(
        c!(s.most_consumers),
        [("onion (whole)".into(), 2), ("knife".into(), 2)]
    );
}
