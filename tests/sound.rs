//! Sound mode on FOONs built to break it (found in review): every tree it
//! returns must run, and every answer must agree with reachability.

use foon::Reachability;
use foon::{Algorithm, Mode, Retrieval};
use foon::{ObjectSpec, Problem};
use foon::{
    formats::read_foon_str, formats::read_motions_str, formats::read_objects_str,
    formats::read_utensils_str,
};

/// `units` as (motion, inputs, outputs); every object has state `s`; the
/// kitchen holds `k`.
fn problem(units: &[(&str, &[&str], &[&str])], level: Option<&str>) -> Problem {
    let mut text = String::new();
    for (m, ins, outs) in units {
        for i in *ins {
            text.push_str(&format!("O\t{i}\nS\ts\n"));
        }
        text.push_str(&format!("M\t{m}\n"));
        for o in *outs {
            text.push_str(&format!("O\t{o}\nS\ts\n"));
        }
        text.push_str("//\n");
    }
    // Kitchen entries and goals are matched at the graph's level.
    let mut b =
        foon::FoonBuilder::at_level(level.map_or(foon::Level::Full, |l| l.parse().unwrap()));
    foon::formats::read_foon(text.as_bytes(), "t.txt", &mut b).unwrap();
    let kitchen = read_objects_str(r#"[{"label":"k","states":["s"]}]"#, "k.json").unwrap();
    Problem::new(
        b.finish(),
        &kitchen,
        &read_utensils_str("", "u.txt").unwrap(),
        &read_motions_str("chop\t0.5\npour\t0.5\nmix\t0.5\n", "m.txt").unwrap(),
    )
}

fn goal(p: &Problem, label: &str) -> foon::ObjId {
    p.foon
        .find_spec(&ObjectSpec {
            label: label.into(),
            states: vec!["s".into()],
            ..Default::default()
        })
        .unwrap()
}

fn assert_all_sound(p: &Problem, g: foon::ObjId) {
    let reach = Reachability::compute(p);
    for &a in &Algorithm::DEFAULT {
        match foon::retrieve(p, &reach, g, a, Mode::Sound, None) {
            Retrieval::Tree(found) => {
                assert!(reach.can_make(g), "{a}: a tree for what cannot be made");
                let v = found.tree.check(p);
                assert!(v.is_executable(), "{a}: {v:?}");
            }
            Retrieval::CannotMake(_) => assert!(!reach.can_make(g), "{a}: said cannot be made"),
        }
    }
}

/// An object solved deep, then again shallower in a branch that fails: the
/// deeper solution must come back when the branch is undone.
#[test]
fn a_failed_shallower_branch_restores_the_earlier_solution() {
    let p = problem(
        &[
            ("chop", &["k"], &["a1"]),
            ("chop", &["a1"], &["a2"]),
            ("chop", &["a2"], &["x"]),
            ("pour", &["k"], &["x"]),
            ("chop", &["k"], &["e1"]),
            ("chop", &["e1"], &["e2"]),
            ("chop", &["e2"], &["d"]),
            ("chop", &["x"], &["p"]),
            ("chop", &["z"], &["w"]),
            ("mix", &["p", "w"], &["z"]),
            ("pour", &["k"], &["z"]),
            ("mix", &["x", "z", "d"], &["g"]),
        ],
        None,
    );
    assert_all_sound(&p, goal(&p, "g"));
}

#[test]
fn a_stale_choice_never_reaches_the_tree() {
    let p = problem(
        &[
            ("chop", &["k"], &["a1"]),
            ("chop", &["a1"], &["x"]),
            ("pour", &["k"], &["x"]),
            ("chop", &["k"], &["e"]),
            ("chop", &["e"], &["d"]),
            ("mix", &["x", "d"], &["y"]),
            ("chop", &["x"], &["p"]),
            ("chop", &["z"], &["w"]),
            ("mix", &["p", "w"], &["z"]),
            ("pour", &["k"], &["z"]),
            ("mix", &["y", "z"], &["g"]),
        ],
        None,
    );
    assert_all_sound(&p, goal(&p, "g"));
}

#[test]
fn coarse_levels_make_what_the_paper_mode_makes() {
    for level in ["1", "2"] {
        let p = problem(&[("chop", &["k"], &["g"])], Some(level));
        let g = goal(&p, "g");
        assert!(Reachability::compute(&p).can_make(g), "level {level}");
        assert_all_sound(&p, g);
    }
}

#[test]
fn a_tool_handed_out_is_not_made_by_any_rule() {
    // `unpack` outputs a bare knife it did not take in. Bare outputs are
    // tools handed back, never made: for the check as for reachability.
    let mut text = String::new();
    text.push_str("O\tk\nS\ts\nM\tunpack\nO\tknife\nO\ty\nS\ts\n//\n");
    text.push_str("O\tknife\nO\ty\nS\ts\nM\tchop\nO\tg\nS\ts\n//\n");
    let p = Problem::new(
        read_foon_str(&text, "t.txt").unwrap(),
        &read_objects_str(r#"[{"label":"k","states":["s"]}]"#, "k.json").unwrap(),
        &Default::default(),
        &Default::default(),
    );
    let g = goal(&p, "g");
    let paper = foon::paper(&p, g, Algorithm::Ids).tree;
    assert!(!paper.check(&p).is_executable());
    assert!(!Reachability::compute(&p).can_make(g));
    assert_all_sound(&p, g);
}

#[test]
fn small_user_costs_are_not_outweighed() {
    // k -slow-> g costs 1e-7; k -free-> h -free-> g costs nothing.
    let p = problem(
        &[
            ("slow", &["k"], &["g"]),
            ("free", &["k"], &["h"]),
            ("free", &["h"], &["g"]),
        ],
        None,
    );
    let costs = foon::formats::read_costs_str("slow\t0.0000001\nfree\t0\n", "c.txt").unwrap();
    let reach = Reachability::compute(&p);
    let Retrieval::Tree(found) = foon::retrieve(
        &p,
        &reach,
        goal(&p, "g"),
        Algorithm::MinCost,
        Mode::Sound,
        Some(&costs),
    ) else {
        panic!()
    };
    assert_eq!(found.cost, Some(0.0));
    assert_eq!(found.tree.units.len(), 2);
}
