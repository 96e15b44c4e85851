//! The readers of `foon::formats` from outside: FOON text (both dialects,
//! located errors, the line and unit limits, skipped units), JSON FOONs,
//! kitchens and the motion, cost and utensil lists. Moved from the unit
//! tests of `src/format/foon_text/read.rs`, `src/format/foon_json/read.rs`
//! (but the unit-size check, which stays there), `src/format/lab_json.rs`,
//! `src/format/objects.rs` and `src/format/lists.rs`.

use foon::formats::{
    OnBadUnit, read_costs_str, read_foon, read_foon_json, read_foon_str, read_foon_with,
    read_motions_str, read_objects_str, read_utensils_str,
};
use foon::{Foon, FoonBuilder, ObjId, Result, UnitId};
use std::io::Read;

/// The reader's limits as docs/limits.md gives them (`MAX_LINE`,
/// `MAX_UNIT_OBJECTS`), and the size of the blocks it reads the text in
/// (`MAX_BLOCK` in `src/format/foon_text/read.rs`).
const MAX_LINE: usize = 1 << 20;
const MAX_UNIT_OBJECTS: usize = 1 << 22;
const MAX_BLOCK: usize = 1 << 12;

mod foon_text {
    use super::*;

    fn read(text: &str) -> Result<Foon> {
        read_foon_str(text, "t.txt")
    }

    fn err(text: &str) -> String {
        read(text).unwrap_err().to_string()
    }

    const CHOP: &str = "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\t0:01\t0:03\nO\tonion\nS\tchopped\nS\tin\t[bowl]\nO\tknife\n//\n";

    #[test]
    fn reads_a_plain_unit() {
        let f = read(CHOP).unwrap();
        assert_eq!(f.units().len(), 1);
        let u = UnitId(0);
        assert_eq!(f.motion_name(u), "chop");
        assert_eq!(f.unit(u).note.as_deref(), Some("0:01\t0:03"));
        let names: Vec<String> = f.outputs(u).iter().map(|&o| f.describe(o)).collect();
        assert_eq!(names, ["onion (chopped; in [bowl])", "knife"]);
        assert_eq!(f.inputs(u)[1], f.outputs(u)[1], "same knife in and out");
    }

    #[test]
    fn crlf_comments_blank_lines_and_no_final_separator() {
        let text = "# made by hand\r\n//\r\nO\tOnion \r\nS\tWhole\r\n\r\nM\tchop\r\nO\tonion\r\nS\tchopped\r\n";
        let f = read(text).unwrap();
        assert_eq!(f.units().len(), 1);
        assert_eq!(f.describe(f.inputs(UnitId(0))[0]), "onion (whole)");
    }

    #[test]
    fn reads_the_ided_dialect() {
        let text = "//\r\nO278\tmixing bowl\t1\r\nS41\tempty\r\nM54\tpour\tAssumed\tAssumed\r\nO278\tmixing bowl\t0\r\nS23\tcontains\t{heavy cream}\r\n//\r\n";
        let f = read(text).unwrap();
        let u = UnitId(0);
        assert_eq!(
            f.describe(f.outputs(u)[0]),
            "mixing bowl (contains {heavy cream})"
        );
        let notes: Vec<_> = f.io_notes(u).collect();
        assert_eq!(notes, [Some("1"), Some("0")]);
    }

    #[test]
    fn any_word_before_brackets_sets_container_or_ingredients() {
        let text = "O\tmixer\nM\tattach\nO\tmixer\nS\twith\t[Mixing Bowl]\nS\tholding\t{a, b ,}\n";
        let f = read(text).unwrap();
        assert_eq!(
            f.describe(f.outputs(UnitId(0))[0]),
            "mixer (contains {a, b}; in [mixing bowl])"
        );
    }

    #[test]
    fn a_second_list_adds_ingredients_and_a_second_container_replaces() {
        let text =
            "O\tpot\nS\tcontains\t{a}\nS\tholds\t{b,a}\nS\tin\t[x]\nS\ton\t[y]\nM\tm\nO\tq\nS\tz\n";
        let f = read(text).unwrap();
        assert_eq!(
            f.describe(f.inputs(UnitId(0))[0]),
            "pot (contains {a, b}; in [y])"
        );
    }

    #[test]
    fn bad_lines_are_located() {
        assert_eq!(
            err("//\nS\twhole\n"),
            "t.txt:2: state line before any object line"
        );
        assert_eq!(
            err("//\nO\tx\nX\ty\n"),
            "t.txt:3: expected a line starting with O, S, M, // or #, found `X`"
        );
        assert_eq!(
            err("O\tx\nM\tm\nS\ts\n"),
            "t.txt:3: state line after the motion line but before any output object line"
        );
        assert_eq!(
            err("O\tx\n//\n"),
            "t.txt:2: the unit that starts at line 1 has no motion line (M)"
        );
        assert!(err("O\tx\nM\ta\nM\tb\n").starts_with("t.txt:3: second motion line"));
        assert!(err("O\tx\nS\tin\t[bowl\n").starts_with("t.txt:2: expected `]`"));
        assert!(err("O\tx\nS\tof\t{a,b\n").starts_with("t.txt:2: expected `}`"));
        assert!(err("O\tx\nS\tof\tbowl\n").starts_with("t.txt:2: expected {ingredients}"));
        let f = read("O\tx\nS\ton\t[]\nS\tof\t{}\nM\tm\n").unwrap();
        assert!(f.object(ObjId(0)).is_bare(), "[] and {{}} name nothing");
        assert!(err("O\t \n").starts_with("t.txt:1: object line without a label"));
        assert!(err("O\tx\nS\t\n").starts_with("t.txt:2: state line without a state"));
        assert!(err("O\tx\nM\t\n").starts_with("t.txt:2: motion line without a motion"));
        assert!(err("O\tx\nM\tm\nO7\ty\n").starts_with("t.txt:3: line in the ID'd (O12, S3, M4) dialect, but this file is in the plain (O, S, M) dialect (from line 1)"));
    }

    /// A reader that hands out one byte at a time, so that every line
    /// crosses a block boundary.
    struct Trickle<'a>(&'a [u8]);

    impl Read for Trickle<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            let Some((&b, rest)) = self.0.split_first() else {
                return Ok(0);
            };
            buf[0] = b;
            self.0 = rest;
            Ok(1)
        }
    }

    #[test]
    fn lines_split_across_reads_are_whole() {
        let text =
            format!("{CHOP}O\tpot\nS\tcontains\t{{s\u{e9}l}}\nM\tboil\nO\tp\u{e2}te\nS\tcooked");
        let mut b = FoonBuilder::default();
        read_foon(Trickle(text.as_bytes()), "t.txt", &mut b).unwrap();
        let slow = b.finish();
        let fast = read(&text).unwrap();
        assert_eq!(slow.units().len(), 2);
        for o in 0..fast.objects().len() as u32 {
            let o = ObjId(o);
            assert_eq!(slow.describe(o), fast.describe(o));
        }
    }

    #[test]
    fn a_byte_order_mark_is_ignored() {
        let f = read("\u{feff}O\tonion\nS\twhole\nM\tchop\nO\tonion\nS\tchopped\n").unwrap();
        assert_eq!(f.units().len(), 1);
    }

    #[test]
    fn a_line_just_over_the_limit_is_refused() {
        let text = format!("O\ta\nM\tm\nO\t{}\n", "x".repeat(MAX_LINE + MAX_LINE / 2));
        let e = read(&text).unwrap_err().to_string();
        assert!(e.starts_with("t.txt:3: line longer than"), "{e}");
        let fine = format!("O\ta\nM\tm\nO\t{}\n", "x".repeat(MAX_LINE - 10));
        assert!(read(&fine).is_ok());
    }

    #[test]
    fn a_long_unclosed_list_is_quoted_in_part() {
        let text = format!("O\tx\nS\tcontains\t{{{}\n", "a,".repeat(500_000));
        let e = err(&text);
        assert_eq!(
            e,
            format!(
                "t.txt:2: expected `}}` closing the ingredient list `{{{}…`",
                &"a,".repeat(40)[..79]
            )
        );
        let e = err(&format!("O\tx\nS\tin\t[{}\n", "b".repeat(200)));
        assert!(e.ends_with(&format!("`[{}…`", "b".repeat(79))), "{e}");
    }

    #[test]
    fn a_unit_that_never_ends_is_refused() {
        let text = "M\tm\n".to_string() + &"O\tx\n".repeat(MAX_UNIT_OBJECTS + 5);
        let e = read(&text).unwrap_err().to_string();
        assert_eq!(
            e,
            format!(
                "t.txt:{}: the unit that starts at line 1 has more than {MAX_UNIT_OBJECTS} objects: is this a FOON text file?",
                MAX_UNIT_OBJECTS + 2
            )
        );
    }

    #[test]
    fn an_error_before_an_endless_line_is_the_one_reported() {
        // The block of lines 1 and 2 may go on when the endless line
        // arrives: it is read first, and its error comes first.
        let endless = "x".repeat(MAX_LINE + MAX_LINE / 4);
        let text = format!("O\tc\nS\tin\t[bowl\n{endless}");
        let e = err(&text);
        assert!(e.starts_with("t.txt:2: expected `]`"), "{e}");
        // A good block there is read, and then the line refused.
        let e = err(&format!("M\tm\nO\tc\nS\tin\t[bowl]\n{endless}"));
        assert!(e.starts_with("t.txt:4: line longer than"), "{e}");
    }

    #[test]
    fn a_long_line_is_too_long_whatever_its_bytes() {
        // Not UTF-8 and over the limit, its newline in the same read: too
        // long, which skipping units does not pass over.
        let mut text = b"O\t".to_vec();
        text.extend(std::iter::repeat_n(b'a', MAX_LINE));
        text.extend_from_slice(b"\xff\nM\tm\nO\tx\n");
        let mut b = FoonBuilder::default();
        let e = read_foon_with(&text[..], "t.txt", &mut b, OnBadUnit::Skip).unwrap_err();
        assert!(
            e.to_string().starts_with("t.txt:1: line longer than"),
            "{e}"
        );
    }

    #[test]
    fn an_object_line_longer_than_a_block_is_read_and_matched() {
        let label = "x".repeat(2 * MAX_BLOCK);
        let text = format!("O\t{label}\nS\tcut\nM\tm\nO\ty\n//\nO\t{label}\nS\tcut\nM\tn\nO\tz\n");
        let f = read(&text).unwrap();
        assert_eq!(f.units().len(), 2);
        assert_eq!(f.objects().len(), 3);
    }

    #[test]
    fn an_endless_line_is_refused() {
        let text = "O\t".to_string() + &"x".repeat(3 * MAX_LINE);
        let e = read(&text).unwrap_err().to_string();
        assert!(e.starts_with("t.txt:1: line longer than"), "{e}");
    }

    #[test]
    fn defective_units_can_be_skipped_and_are_reported() {
        let text = b"O\ta\nM\tm\nO\tb\nS\tx\n//\nO\tc\nX\tbroken\nM\tm\nO\td\n//\nO\te\nO\tf\n//\nO\tg\nM\tm\nO\th\nS\ty\n//\nO\t\xff\n";
        let mut b = FoonBuilder::default();
        let s = read_foon_with(&text[..], "t.txt", &mut b, OnBadUnit::Skip).unwrap();
        let lines: Vec<usize> = s.skipped.iter().map(|e| e.line).collect();
        assert_eq!(lines, [7, 13, 19]);
        assert_eq!(s.units, 2);
        let f = b.finish();
        let labels: Vec<String> = f.objects().iter().map(|o| o.describe(&f.names)).collect();
        assert_eq!(labels, ["a", "b (x)", "g", "h (y)"]);
        let mut b = FoonBuilder::default();
        let mixed = "O\ta\nM\tm\nO7\tb\n";
        assert!(read_foon_with(mixed.as_bytes(), "t.txt", &mut b, OnBadUnit::Skip).is_err());
        assert!(read_foon(&text[..], "t.txt", &mut FoonBuilder::default()).is_err());
    }

    #[test]
    fn invalid_utf8_is_an_error_not_a_panic() {
        let mut b = FoonBuilder::default();
        let e = read_foon(&b"O\tok\nO\t\xff\xfe\n"[..], "bin.txt", &mut b).unwrap_err();
        assert_eq!(e.to_string(), "bin.txt:2: line is not valid UTF-8 text");
    }

    #[test]
    fn duplicates_are_dropped_and_first_occurrence_wins() {
        let text = format!(
            "{CHOP}O\tonion\nS\twhole\nO\tknife\nM\tchop\tlater\nO\tknife\nO\tonion\nS\tin\t[bowl]\nS\tchopped\n//\n"
        );
        let f = read(&text).unwrap();
        assert_eq!(f.units().len(), 1);
        assert_eq!(f.units_read(), 2);
        assert_eq!(f.unit(UnitId(0)).note.as_deref(), Some("0:01\t0:03"));
        assert_eq!(f.duplicates().len(), 1);
        assert_eq!(f.duplicates()[0].0.line, 14);
    }

    #[test]
    fn object_ids_follow_first_appearance_inputs_before_outputs() {
        let text = "O\ta\nO\tb\nM\tm\nO\tc\n//\nO\tc\nO\td\nM\tm\nO\te\nO\ta\n";
        let f = read(text).unwrap();
        let labels: Vec<&str> = f
            .objects()
            .iter()
            .map(|o| f.names.resolve(o.label()))
            .collect();
        assert_eq!(labels, ["a", "b", "c", "d", "e"]);
    }
}

mod lists {
    use super::*;

    #[test]
    fn motions_parse_and_bad_rates_are_located() {
        let m = read_motions_str("chop\t0.10\r\n# c\n\nTurn On\t1\n", "m.txt").unwrap();
        assert_eq!(m.rates["chop"], 0.1);
        assert_eq!(m.rates["turn on"], 1.0);
        let e = |t: &str| read_motions_str(t, "m.txt").unwrap_err().to_string();
        assert_eq!(
            e("chop\t0.1\nmix\tfast\n"),
            "m.txt:2: success rate `fast` is not a number in [0, 1]"
        );
        assert_eq!(
            e("mix\t1.5\n"),
            "m.txt:1: success rate 1.5 is not in [0, 1]"
        );
        assert_eq!(
            e("mix\t-0\nchop 0.1\n"),
            "m.txt:2: expected motion<TAB>success rate"
        );
        assert_eq!(
            e("\t0.5\n"),
            "m.txt:1: expected a motion name before the tab"
        );
        assert!(e("mix\tNaN\n").starts_with("m.txt:1: success rate NaN is not in"));
        // A third field was read as part of the name ("chop\t0.5" with
        // rate 9) and reported as a bad rate.
        assert_eq!(
            e("chop\t0.5\t9\n"),
            "m.txt:1: expected motion<TAB>success rate, found 3 fields (a motion's name holds no tab)"
        );
    }

    #[test]
    fn costs_parse_and_bad_costs_are_located() {
        let c = read_costs_str("Chop\t2.5\n# robot costs\npour\t0\n", "c.txt").unwrap();
        assert_eq!(
            (c.per_motion["chop"], c.per_motion["pour"], c.default),
            (2.5, 0.0, 1.0)
        );
        let e = |t: &str| read_costs_str(t, "c.txt").unwrap_err().to_string();
        assert_eq!(
            e("chop\t-1\n"),
            "c.txt:1: cost `-1` is not a number from 0 to 1e9"
        );
        assert!(e("chop\t1e308\n").starts_with("c.txt:1: cost `1e308` is not"));
        assert_eq!(
            e("chop\t1\nmix\tinf\n"),
            "c.txt:2: cost `inf` is not a number from 0 to 1e9"
        );
        assert_eq!(e("chop 1\n"), "c.txt:1: expected motion<TAB>cost");
    }

    #[test]
    fn both_forms_are_one_reader() {
        let json = "\u{feff}{\n  \"Chop\": 0.9,\n  \"scoop and pour\": 0.4\n}\n";
        let text = "chop\t0.9\nscoop and pour\t0.4\n";
        let (a, b) = (
            read_costs_str(json, "c.json").unwrap(),
            read_costs_str(text, "c.txt").unwrap(),
        );
        assert_eq!(a.per_motion, b.per_motion);
        let (a, b) = (
            read_motions_str(json, "m.json").unwrap(),
            read_motions_str(text, "m.txt").unwrap(),
        );
        assert_eq!(a.rates, b.rates);
        // A bad number is named at its key's line.
        assert_eq!(
            read_motions_str("{\n\"chop\": 0.5,\n\"mix\": 2\n}", "m.json")
                .unwrap_err()
                .to_string(),
            "m.json:3: the success rate of `mix` is 2, not in [0, 1]"
        );
        assert_eq!(
            read_costs_str("{\"chop\": -1}", "c.json")
                .unwrap_err()
                .to_string(),
            "c.json:1: the cost of `chop` is -1, not a number from 0 to 1e9"
        );
        let e = read_costs_str("{\"chop\": \"fast\"}", "c.json").unwrap_err();
        assert!(e.to_string().starts_with("c.json:1: "), "{e}");
        assert!(e.to_string().contains("expected a JSON object"), "{e}");
    }

    #[test]
    fn utensils_are_normalized() {
        let u = read_utensils_str("Bowl \r\n\n# x\nmixing bowl\n", "u.txt").unwrap();
        assert!(u.labels.contains("bowl") && u.labels.contains("mixing bowl"));
        assert_eq!(u.labels.len(), 2);
    }
}

mod foon_json {
    use super::*;

    fn read(text: &str) -> Result<Foon> {
        let mut b = FoonBuilder::default();
        read_foon_json(text, "f.json", &mut b, OnBadUnit::Fail)?;
        Ok(b.finish())
    }

    #[test]
    fn reads_units_with_notes_and_sources() {
        let text = r#"{"format": "foon", "version": 1, "units": [
          {"motion": "Chop", "note": "0:01 0:02",
           "inputs": [{"label": "onion", "states": ["whole"]}, {"label": "knife", "note": "1"}],
           "outputs": [{"label": "onion", "states": ["chopped"], "container": "bowl"}]},
          {"motion": "pour", "source": {"file": "a.txt", "line": 7},
           "inputs": [{"label": "onion", "states": ["chopped"], "container": "bowl"}],
           "outputs": [{"label": "pan", "ingredients": ["onion"]}]}
        ]}"#;
        let f = read(text).unwrap();
        assert_eq!(f.units().len(), 2);
        assert_eq!(f.motion_name(UnitId(0)), "chop");
        assert_eq!(f.locate(UnitId(0)), "f.json:2");
        assert_eq!(f.locate(UnitId(1)), "a.txt:7");
        let notes: Vec<_> = f.io_notes(UnitId(0)).collect();
        assert_eq!(notes, [None, Some("1"), None]);
    }

    #[test]
    fn errors_name_the_line_of_the_unit() {
        let text = "{\"format\": \"foon\", \"version\": 1, \"units\": [\n{\"motion\": \"a\", \"inputs\": [], \"outputs\": []},\n{\"motion\": \" \", \"inputs\": [], \"outputs\": []}]}";
        assert_eq!(
            read(text).unwrap_err().to_string(),
            "f.json:3: empty motion"
        );
        let tab = text.replace("\" \"", "\"x\\ty\"");
        assert!(
            read(&tab)
                .unwrap_err()
                .to_string()
                .starts_with("f.json:3: motion `x\\ty` holds a tab")
        );
        let bad = text.replace("\"inputs\": [], \"outputs\": []}]", "\"inputs\": 3}]");
        assert!(
            read(&bad)
                .unwrap_err()
                .to_string()
                .starts_with("f.json:3: invalid type")
        );
        let version = text.replace("\"version\": 1", "\"version\": 2");
        assert!(
            read(&version)
                .unwrap_err()
                .to_string()
                .starts_with("f.json:1: expected \"format\"")
        );
        assert!(
            read("[1, 2]")
                .unwrap_err()
                .to_string()
                .starts_with("f.json:1")
        );
        let mut b = FoonBuilder::default();
        let s = read_foon_json(text, "f.json", &mut b, OnBadUnit::Skip).unwrap();
        assert_eq!((s.units, s.skipped.len(), s.skipped[0].line), (1, 1, 3));
    }
}

mod objects {
    use super::*;

    #[test]
    fn reads_objects_with_nulls_and_missing_keys() {
        let text = r#"[{"label": "onion", "states": ["whole"], "ingredients": null, "container": null},
                       {"label": "salt", "container": "cup"}]"#;
        let v = read_objects_str(text, "k.json").unwrap();
        assert_eq!(v.len(), 2);
        assert!(v[0].ingredients.is_empty());
        assert_eq!(v[1].container.as_deref(), Some("cup"));
    }

    #[test]
    fn syntax_and_shape_errors_are_located() {
        let e = read_objects_str("[\n{\"label\": \"a\",}\n]", "k.json").unwrap_err();
        assert!(e.to_string().starts_with("k.json:2:"), "{e}");
        let e = read_objects_str("[\n  {\"label\": 3}\n]", "k.json").unwrap_err();
        let s = e.to_string();
        assert!(s.starts_with("k.json:2:"), "{s}");
        assert!(s.contains("expected a list of objects"), "{s}");
        let e = read_objects_str("{\"label\": \"a\"}", "g.json").unwrap_err();
        assert!(e.to_string().contains("expected a list of objects"), "{e}");
        let e =
            read_objects_str("[{\"label\": \"a\", \"colour\": \"red\"}]", "g.json").unwrap_err();
        assert!(e.to_string().contains("unknown field `colour`"), "{e}");
        let e =
            read_objects_str("[{\"label\": \"a\"},\n {\"label\": \" \"}]", "g.json").unwrap_err();
        assert_eq!(e.to_string(), "g.json:2: object 2 has an empty label");
    }
}

/// The lab's JSON form (FOON_API's), read through `read_foon_json`.
mod lab_json {
    use super::*;
    use foon::formats::{foon_text::write_units, lab_json::write_lab_json};
    use serde_json::{Value, json};

    /// One unit as FOON_API writes it with a performer on the motion.
    const DOC: &str = r#"{
       "functional_units": [
              {
                     "input_nodes": [
                            {"object_id": 1, "object_label": "Onion", "object_states": [{"state_id": 2, "state_label": "whole"}],
                             "ingredients": [], "object_in_motion": "1", "has_portions": "False"}
                     ],
                     "motion_node": {"motion_id": 5, "motion_label": "chop", "start_time": "0:05", "end_time": "0:08",
                                     "robot_type": "Human", "weight_success": 1.0},
                     "output_nodes": [
                            {"object_id": 1, "object_label": "onion", "object_states": [{"state_id": 6, "state_label": "chopped"}],
                             "ingredients": [], "object_in_motion": "1"}
                     ]
              }
       ]
}"#;

    fn read(text: &str) -> Result<Foon> {
        let mut b = FoonBuilder::default();
        read_foon_json(text, "api.json", &mut b, OnBadUnit::Fail)?;
        Ok(b.finish())
    }

    #[test]
    fn the_performer_and_its_rate_are_kept_on_the_motion_and_written_back() {
        let f = read(DOC).unwrap();
        let note = f.unit(UnitId(0)).note.as_deref().unwrap();
        // That the note's pair is read as a human rate of 1.0: the test of
        // `note_rates` in src/model/rates.rs, on this very note.
        assert_eq!(note, "0:05\t0:08\tHuman\t1.0");
        let mut text = String::new();
        write_units(&f, &[UnitId(0)], &mut text);
        assert!(text.contains("M\tchop\t0:05\t0:08\tHuman\t1.0\n"), "{text}");
        let mut json = String::new();
        write_lab_json(&f, &mut json);
        let doc: Value = serde_json::from_str(&json).unwrap();
        let motion = &doc["functional_units"][0]["motion_node"];
        assert_eq!(
            (
                &motion["start_time"],
                &motion["end_time"],
                &motion["robot_type"],
                &motion["weight_success"]
            ),
            (&json!("0:05"), &json!("0:08"), &json!("Human"), &json!(1.0))
        );
        // Read back, the same note.
        let again = read(&json).unwrap();
        assert_eq!(again.unit(UnitId(0)).note.as_deref(), Some(note));
    }

    #[test]
    fn a_unit_without_a_performer_has_none_written() {
        let plain = DOC.replace(",\n                                     \"robot_type\": \"Human\", \"weight_success\": 1.0", "");
        let f = read(&plain).unwrap();
        assert_eq!(f.unit(UnitId(0)).note.as_deref(), Some("0:05\t0:08"));
        let mut json = String::new();
        write_lab_json(&f, &mut json);
        assert!(
            !json.contains("robot_type") && !json.contains("weight_success"),
            "{json}"
        );
    }

    #[test]
    fn a_performer_with_a_tab_is_refused() {
        let bad = DOC.replace("\"Human\"", "\"Hu\\tman\"");
        let e = read(&bad).unwrap_err();
        assert_eq!(
            e.to_string(),
            "api.json:1: functional unit 1: a time, performer or rate holds a tab or line break, which a motion line cannot carry"
        );
    }
}
