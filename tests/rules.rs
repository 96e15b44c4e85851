//! Every rule of `retrieval.md`, each on a small hand-written FOON.

use foon::BlockCause;
use foon::Reachability;
use foon::{Algorithm, ObjId, Problem, UnitId, Verdict};
use foon::{
    formats::read_foon_str, formats::read_motions_str, formats::read_objects_str,
    formats::read_utensils_str,
};

fn problem(foon: &str, kitchen: &str, motions: &str, utensils: &str) -> Problem {
    Problem::new(
        read_foon_str(foon, "t.txt").unwrap(),
        &read_objects_str(kitchen, "k.json").unwrap(),
        &read_utensils_str(utensils, "u.txt").unwrap(),
        &read_motions_str(motions, "m.txt").unwrap(),
    )
}

fn obj(p: &Problem, label: &str, states: &[&str]) -> ObjId {
    let spec = foon::ObjectSpec {
        label: label.into(),
        states: states.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    p.foon
        .find_spec(&spec)
        .unwrap_or_else(|| panic!("{label} {states:?} not in FOON"))
}

fn tree(p: &Problem, goal: ObjId, a: Algorithm) -> Vec<u32> {
    let mut u: Vec<u32> = foon::paper(p, goal, a)
        .tree
        .units
        .iter()
        .map(|u| u.0)
        .collect();
    u.sort();
    u
}

const K: &str = r#"[{"label":"a","states":["raw"]},{"label":"knife"}]"#;

/// Two candidate units for `b cooked`: unit 0 (`slow`, 2 inputs) and unit 1
/// (`fast`, 1 input) — each algorithm picks by its own rule.
const TWO_WAYS: &str = "\
O\ta\nS\traw\nO\tknife\nM\tslow\nO\tb\nS\tcooked\n//\n\
O\ta\nS\traw\nM\tfast\nO\tb\nS\tcooked\n//\n";

#[test]
fn ids_takes_the_first_candidate_in_file_order() {
    let p = problem(TWO_WAYS, K, "slow\t0.1\nfast\t0.9\n", "");
    assert_eq!(tree(&p, obj(&p, "b", &["cooked"]), Algorithm::Ids), [0]);
}

#[test]
fn heuristic_1_takes_the_highest_success_rate() {
    let p = problem(TWO_WAYS, K, "slow\t0.1\nfast\t0.9\n", "");
    assert_eq!(
        tree(&p, obj(&p, "b", &["cooked"]), Algorithm::GbfsSuccess),
        [1]
    );
}

#[test]
fn heuristic_1_ties_go_to_the_earlier_unit() {
    let p = problem(TWO_WAYS, K, "slow\t0.5\nfast\t0.5\n", "");
    assert_eq!(
        tree(&p, obj(&p, "b", &["cooked"]), Algorithm::GbfsSuccess),
        [0]
    );
}

#[test]
fn heuristic_2_counts_inputs_plus_their_ingredients() {
    // unit 0: one input holding three ingredients (1 + 3 = 4);
    // unit 1: three plain inputs (3). Heuristic 2 takes unit 1.
    let text = "\
O\tbowl\nS\tcontains\t{x,y,z}\nM\tmix\nO\tsoup\nS\tready\n//\n\
O\tx\nS\tfresh\nO\ty\nS\tfresh\nO\tz\nS\tfresh\nM\tmix\nO\tsoup\nS\tready\n//\n";
    let p = problem(text, "[]", "", "");
    assert_eq!(
        tree(&p, obj(&p, "soup", &["ready"]), Algorithm::GbfsInputs),
        [1]
    );
}

#[test]
fn heuristic_2_ties_go_to_the_earlier_unit() {
    let text =
        "O\ta\nS\traw\nM\tm1\nO\tb\nS\tcooked\n//\nO\ta\nS\traw\nM\tm2\nO\tb\nS\tcooked\n//\n";
    let p = problem(text, K, "", "");
    assert_eq!(
        tree(&p, obj(&p, "b", &["cooked"]), Algorithm::GbfsInputs),
        [0]
    );
}

#[test]
fn bare_outputs_get_no_candidates() {
    // The knife comes out of the chop unit bare: that unit does not make knives.
    let text = "O\ta\nS\traw\nO\tknife\nM\tchop\nO\ta\nS\tchopped\nO\tknife\n//\n";
    let p = problem(text, "[]", "", "");
    let knife = obj(&p, "knife", &[]);
    assert!(p.foon.producers(knife).is_empty());
    assert_eq!(p.foon.producers(obj(&p, "a", &["chopped"])), &[UnitId(0)]);
}

#[test]
fn objects_in_the_kitchen_are_not_searched() {
    let text =
        "O\ta\nS\traw\nM\tcut\nO\tb\nS\tcut\n//\nO\tb\nS\tcut\nM\tcook\nO\tc\nS\tcooked\n//\n";
    let with_b = r#"[{"label":"b","states":["cut"]}]"#;
    let p = problem(text, with_b, "", "");
    assert_eq!(tree(&p, obj(&p, "c", &["cooked"]), Algorithm::Ids), [1]);
    let p = problem(text, K, "", "");
    assert_eq!(tree(&p, obj(&p, "c", &["cooked"]), Algorithm::Ids), [0, 1]);
}

#[test]
fn the_utensil_rule_decides_whether_a_goal_can_be_made() {
    // `cup contains {salt}` is made by no unit; `salt in [cup]` is. With
    // `cup` a utensil only the salt is searched for.
    let text = "\
O\tsalt\nS\tgranulated\nM\tscoop\nO\tsalt\nS\tin\t[cup]\n//\n\
O\tcup\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[cup]\nO\tpot\nS\tempty\nM\tpour\nO\tpot\nS\tcontains\t{salt}\n//\n";
    let kitchen =
        r#"[{"label":"salt","states":["granulated"]},{"label":"pot","states":["empty"]}]"#;
    let goal_spec = foon::ObjectSpec {
        label: "pot".into(),
        ingredients: vec!["salt".into()],
        ..Default::default()
    };
    for (utensils, executable) in [("cup\n", true), ("", false)] {
        let p = problem(text, kitchen, "", utensils);
        let goal = p.foon.find_spec(&goal_spec).unwrap();
        let found = foon::paper(&p, goal, Algorithm::Ids);
        assert_eq!(
            found.tree.check(&p).is_executable(),
            executable,
            "utensils {utensils:?}"
        );
        assert_eq!(Reachability::compute(&p).can_make(goal), executable);
    }
}

#[test]
fn ids_reports_the_depth_at_which_nothing_was_left_unexpanded() {
    let text = "O\ta\nS\t0\nM\tm\nO\ta\nS\t1\n//\nO\ta\nS\t1\nM\tm\nO\ta\nS\t2\n//\nO\ta\nS\t2\nM\tm\nO\ta\nS\t3\n//\n";
    let p = problem(text, r#"[{"label":"a","states":["0"]}]"#, "", "");
    let found = foon::paper(&p, obj(&p, "a", &["3"]), Algorithm::Ids);
    assert_eq!(found.tree.units.len(), 3);
    assert_eq!(found.depth, Some(3));
    let found = foon::paper(&p, obj(&p, "a", &["0"]), Algorithm::Ids);
    assert_eq!((found.tree.units.len(), found.depth), (0, Some(0)));
}

#[test]
fn an_executable_tree_comes_in_execution_order() {
    let text = "O\tc\nS\tx\nO\tb\nS\tx\nM\tjoin\nO\td\nS\tx\n//\nO\ta\nS\tx\nM\tmake\nO\tb\nS\tx\n//\nO\ta\nS\tx\nM\tmake\nO\tc\nS\tx\n//\n";
    let p = problem(text, r#"[{"label":"a","states":["x"]}]"#, "", "");
    let found = foon::paper(&p, obj(&p, "d", &["x"]), Algorithm::Ids);
    let Verdict::Executable { order } = found.tree.check(&p) else {
        panic!()
    };
    assert_eq!(order.last(), Some(&UnitId(0)), "the join comes last");
    assert_eq!(order.len(), 3);
}

#[test]
fn a_unit_that_needs_its_own_output_is_named() {
    let text = "O\tdough\nS\tsoft\nO\tflour\nS\tdry\nM\tknead\nO\tdough\nS\tsoft\n//\n";
    let p = problem(text, r#"[{"label":"flour","states":["dry"]}]"#, "", "");
    let goal = obj(&p, "dough", &["soft"]);
    let found = foon::paper(&p, goal, Algorithm::Ids);
    let Verdict::Blocked(b) = found.tree.check(&p) else {
        panic!()
    };
    assert_eq!(
        (b.unit, b.missing, b.cause),
        (Some(UnitId(0)), goal, BlockCause::OwnOutput)
    );
    assert!(
        foon::print::why_not::blocked(&p, &b).contains("only that same unit makes"),
        "{}",
        foon::print::why_not::blocked(&p, &b)
    );
}

#[test]
fn two_units_that_need_each_other_are_a_cycle() {
    let text = "O\tx\nS\t1\nM\tm\nO\ty\nS\t1\n//\nO\ty\nS\t1\nM\tm\nO\tx\nS\t1\n//\nO\tx\nS\t1\nM\tm\nO\tz\nS\t1\n//\n";
    let p = problem(text, "[]", "", "");
    let found = foon::paper(&p, obj(&p, "z", &["1"]), Algorithm::Ids);
    assert_eq!(found.tree.units.len(), 3);
    let Verdict::Blocked(b) = found.tree.check(&p) else {
        panic!()
    };
    assert_eq!(b.cause, BlockCause::Cycle);
}

#[test]
fn a_missing_input_is_preferred_as_the_reason() {
    // Unit 1 lacks `salt`, which nothing makes: that, not the unit waiting
    // on unit 1, is the root cause.
    let text = "O\tb\nS\t1\nM\tm\nO\tc\nS\t1\n//\nO\tsalt\nS\tfine\nM\tm\nO\tb\nS\t1\n//\n";
    let p = problem(text, "[]", "", "");
    let found = foon::paper(&p, obj(&p, "c", &["1"]), Algorithm::Ids);
    let Verdict::Blocked(b) = found.tree.check(&p) else {
        panic!()
    };
    assert_eq!(
        (b.unit, b.cause),
        (Some(UnitId(1)), BlockCause::NotAvailable)
    );
    assert_eq!(b.missing, obj(&p, "salt", &["fine"]));
}

#[test]
fn a_goal_no_unit_makes_is_not_executable() {
    let text = "O\ta\nS\t1\nM\tm\nO\tb\nS\t1\n//\n";
    let p = problem(text, "[]", "", "");
    let found = foon::paper(&p, obj(&p, "a", &["1"]), Algorithm::Ids);
    assert!(found.tree.units.is_empty());
    let Verdict::Blocked(b) = found.tree.check(&p) else {
        panic!()
    };
    assert_eq!(b.unit, None);
}

#[test]
fn reachability_levels_count_units_from_the_kitchen() {
    let text = "O\ta\nS\t0\nM\tm\nO\ta\nS\t1\n//\nO\ta\nS\t1\nM\tm\nO\ta\nS\t2\n//\nO\tq\nS\t0\nM\tm\nO\tq\nS\t1\n//\n";
    let p = problem(text, r#"[{"label":"a","states":["0"]}]"#, "", "");
    let r = Reachability::compute(&p);
    let levels: Vec<u32> = ["0", "1", "2"]
        .iter()
        .map(|s| r.object_level(obj(&p, "a", &[s])))
        .collect();
    assert_eq!(levels, [0, 1, 2]);
    assert!(!r.can_make(obj(&p, "q", &["1"])));
}

#[test]
fn written_trees_read_back_to_the_same_units() {
    let data = foon::Dataset::example();
    let p = &data.problem;
    let all: Vec<UnitId> = p.foon.unit_ids().collect();
    let mut text = String::new();
    foon::formats::foon_text::write_units(&p.foon, &all, &mut text);
    let back = read_foon_str(&text, "back.txt").unwrap();
    assert_eq!(back.units().len(), p.foon.units().len());
    assert_eq!(back.objects().len(), p.foon.objects().len());
    for u in p.foon.unit_ids() {
        assert_eq!(back.motion_name(u), p.foon.motion_name(u));
        let d = |f: &foon::Foon, v: &[ObjId]| v.iter().map(|&o| f.describe(o)).collect::<Vec<_>>();
        assert_eq!(d(&back, back.inputs(u)), d(&p.foon, p.foon.inputs(u)));
        assert_eq!(d(&back, back.outputs(u)), d(&p.foon, p.foon.outputs(u)));
    }
}

const POUR: &str = "O\tbowl\nS\tcontains\t{onion}\nO\tonion\nS\tchopped\nS\tin\t[bowl]\nO\tpan\nM\tpour\nO\tpan\nS\tcontains\t{onion}\n";

// The problem's tables: moved from the unit tests of `src/model/problem.rs`.

#[test]
fn utensil_holding_its_one_ingredient_is_not_required() {
    let p = problem(POUR, "[]", "", "bowl\n");
    let req: Vec<String> = p
        .required(UnitId(0))
        .iter()
        .map(|&o| p.foon.describe(o))
        .collect();
    assert_eq!(req, ["onion (chopped; in [bowl])", "pan"]);
    assert_eq!(p.consumers(p.required(UnitId(0))[0]), &[UnitId(0)]);
}

#[test]
fn the_rule_needs_the_label_to_be_a_utensil() {
    let p = problem(POUR, "[]", "", "cup\n");
    assert_eq!(p.required(UnitId(0)).len(), 3);
}

#[test]
fn the_rule_needs_exactly_one_ingredient_in_that_same_utensil() {
    let two = POUR.replace("{onion}\nO\tonion", "{onion,salt}\nO\tonion");
    assert_eq!(problem(&two, "[]", "", "bowl").required(UnitId(0)).len(), 3);
    let elsewhere = POUR.replace("[bowl]", "[cup]");
    assert_eq!(
        problem(&elsewhere, "[]", "", "bowl")
            .required(UnitId(0))
            .len(),
        3
    );
}

#[test]
fn kitchen_matches_whole_identity_in_any_order() {
    let text = "O\tbowl\nS\tclean\nS\tdry\nO\tsalt\nS\tin\t[cup]\nM\tpour\nO\tbowl\nS\tcontains\t{salt,pepper}\n";
    let kitchen = r#"[{"label":"Bowl","states":["dry","clean"],"ingredients":[],"container":null},
        {"label":"salt","states":[],"ingredients":null,"container":"bowl"},
        {"label":"bowl","states":[],"ingredients":["pepper","salt"],"container":null}]"#;
    let p = problem(text, kitchen, "", "");
    let ids: Vec<bool> = (0..3).map(|i| p.in_kitchen(ObjId(i))).collect();
    assert_eq!(ids, [true, false, true], "salt is in a cup, not a bowl");
    assert_eq!(p.kitchen_not_in_foon(), 1);
}

#[test]
fn unknown_motions_get_even_odds_and_are_listed_once() {
    let p = problem(
        "O\ta\nM\tzap\nO\tb\nS\tx\n//\nO\tb\nS\tx\nM\tzap\nO\tc\nS\ty\n",
        "[]",
        "",
        "",
    );
    assert_eq!(p.unknown_motions(), ["zap"]);
    assert_eq!(p.success(UnitId(1)), foon::UNKNOWN_MOTION_RATE);
}

/// The meal's problem: one serving unit that takes every goal (moved from
/// the unit test of `src/model/problem/derive.rs`).
#[test]
fn serve_requires_every_goal_and_alone_makes_the_meal() {
    let f = read_foon_str(
        "O\ta\nS\tw\nM\tm\nO\tb\nS\tx\n//\nO\ta\nS\tw\nM\tm\nO\tc\nS\ty\n",
        "t.txt",
    )
    .unwrap();
    let kitchen = read_objects_str(r#"[{"label":"a","states":["w"]}]"#, "k.json").unwrap();
    let p = Problem::new(
        f,
        &kitchen,
        &foon::formats::Utensils::default(),
        &foon::formats::SuccessRates::default(),
    );
    let (b, c) = (ObjId(1), ObjId(2));
    let s = p.with_serve(&[c, b, c]);
    assert_eq!(s.goals, [c, b]);
    let q = &s.problem;
    assert_eq!(q.required(s.unit), &[c, b]);
    assert_eq!(q.consumers(b), &[s.unit]);
    assert_eq!(q.consumers(ObjId(0)), p.consumers(ObjId(0)));
    assert_eq!(q.success(s.unit), 1.0);
    assert!(!q.in_kitchen(s.meal) && q.in_kitchen(ObjId(0)));
    assert_eq!(s.without_serve(&[UnitId(1), s.unit]), [UnitId(1)]);
    let more = p.stocked_with(&[b]);
    assert!(more.in_kitchen(b) && !p.in_kitchen(b));
}
