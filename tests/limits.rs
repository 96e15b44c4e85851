//! Deep and cyclic FOONs: nothing recurses, so nothing overflows the stack
//! (test threads have a 2 MB stack, so a recursion of 100k levels would
//! fail here).

use foon::BlockCause;
use foon::FoonStats;
use foon::Reachability;
use foon::{Algorithm, ObjectSpec, Problem, Verdict};
use foon::{Mode, Retrieval, retrieve};
use foon::{
    formats::SuccessRates, formats::Utensils, formats::read_foon_str, formats::read_objects_str,
};

const N: usize = 100_000;

/// `c0 -> c1 -> ... -> cN`, one unit a step; `ring` adds `cN -> c0`.
fn chain(ring: bool) -> String {
    let mut t = String::with_capacity(N * 40);
    let step = |t: &mut String, a: usize, b: usize| {
        t.push_str(&format!(
            "O\tc{a}\nS\tready\nO\tspoon\nM\tstir\nO\tc{b}\nS\tready\nO\tspoon\n//\n"
        ));
    };
    for i in 0..N {
        step(&mut t, i, i + 1);
    }
    if ring {
        step(&mut t, N, 0);
    }
    t
}

fn spec(label: &str) -> ObjectSpec {
    ObjectSpec {
        label: label.into(),
        states: vec!["ready".into()],
        ..Default::default()
    }
}

fn problem(text: &str, kitchen: &[ObjectSpec]) -> Problem {
    let foon = read_foon_str(text, "chain.txt").unwrap();
    let kitchen_text = serde_json::to_string(kitchen).unwrap();
    let mut kitchen = read_objects_str(&kitchen_text, "k.json").unwrap();
    kitchen.push(ObjectSpec {
        label: "spoon".into(),
        ..Default::default()
    });
    Problem::new(
        foon,
        &kitchen,
        &Utensils::default(),
        &SuccessRates::default(),
    )
}

#[test]
fn a_chain_of_100k_units_is_searched_by_every_algorithm() {
    let p = problem(&chain(false), &[spec("c0")]);
    assert_eq!(p.foon.units().len(), N);
    let goal = p.foon.find_spec(&spec(&format!("c{N}"))).unwrap();
    let reach = Reachability::compute(&p);
    assert_eq!(reach.object_level(goal), N as u32);
    for &alg in &Algorithm::PAPER {
        let found = foon::paper(&p, goal, alg);
        assert_eq!(found.tree.units.len(), N, "{alg}");
        let Verdict::Executable { order } = found.tree.check(&p) else {
            panic!("{alg}: the chain can be made");
        };
        assert_eq!(order.len(), N);
        if alg == Algorithm::Ids {
            assert_eq!(found.depth, Some(N as u32));
        }
        let mut text = String::new();
        foon::formats::foon_text::write_units(&p.foon, &order, &mut text);
        assert_eq!(read_foon_str(&text, "tree.txt").unwrap().units().len(), N);
    }
    // The sound and exact searches too: no recursion, no quadratic work.
    for &alg in &Algorithm::DEFAULT {
        let Retrieval::Tree(found) = retrieve(&p, &reach, goal, alg, Mode::Sound, None) else {
            panic!("{alg}: the chain can be made");
        };
        assert_eq!(found.tree.units.len(), N, "{alg}");
        assert!(found.tree.check(&p).is_executable(), "{alg}");
    }
    let s = FoonStats::measure(&p);
    assert_eq!(s.on_cycle, 0.0);
}

#[test]
fn a_ring_of_100k_units_ends_and_is_reported_as_a_cycle() {
    let p = problem(&chain(true), &[]);
    let goal = p.foon.find_spec(&spec(&format!("c{N}"))).unwrap();
    assert!(!Reachability::compute(&p).can_make(goal));
    for &alg in &Algorithm::PAPER {
        let found = foon::paper(&p, goal, alg);
        assert_eq!(found.tree.units.len(), N + 1, "{alg}");
        let Verdict::Blocked(why) = found.tree.check(&p) else {
            panic!("{alg}: a ring cannot start");
        };
        assert_eq!(why.cause, BlockCause::Cycle, "{alg}");
    }
    let reach = Reachability::compute(&p);
    for &alg in &Algorithm::DEFAULT {
        let Retrieval::CannotMake(why) = retrieve(&p, &reach, goal, alg, Mode::Sound, None) else {
            panic!("{alg}: a ring cannot be made");
        };
        assert!(!why.blockers.is_empty(), "{alg}");
    }
    let s = FoonStats::measure(&p);
    assert_eq!(s.on_cycle, 1.0, "every unit of the ring is on its cycle");
}

#[test]
fn deeply_nested_json_is_a_clean_error() {
    let deep = format!("{}{}", "[".repeat(N), "]".repeat(N));
    let e = read_objects_str(&deep, "deep.json")
        .unwrap_err()
        .to_string();
    // The typed reader refuses the second `[` at once, without descending.
    assert!(
        e.starts_with("deep.json:1:2: invalid type: sequence"),
        "{e}"
    );
    let deep_object = format!(
        "[{{\"label\": \"a\", \"x\": {}{}}}]",
        "[".repeat(N),
        "]".repeat(N)
    );
    let e = read_objects_str(&deep_object, "deep.json")
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown field `x`"), "{e}");
}
