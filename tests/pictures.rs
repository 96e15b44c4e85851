//! Pictures of task trees read back as XML: one motion node per unit, the
//! paper's colour for each object's role, and no two nodes on top of each
//! other.

mod common;

use foon::Outcome;
use foon::print::picture;
use foon::{Algorithm, Problem, TaskTree, Verdict};
use std::collections::{BTreeMap, BTreeSet};

/// The paper's colours as docs/pictures.md gives them.
fn expected_fill(role: &str) -> &'static str {
    match role {
        "input" => "#8fd18f",
        "output" => "#c5a3e6",
        "both" => "#8fbfef",
        other => panic!("unknown role {other}"),
    }
}

/// Each object's role in the tree, worked out here from the units alone.
fn roles(p: &Problem, tree: &TaskTree) -> BTreeMap<u32, &'static str> {
    let mut used = BTreeSet::new();
    let mut made = BTreeSet::new();
    for &u in &tree.units {
        used.extend(p.foon.inputs(u).iter().map(|o| o.0));
        made.extend(p.foon.outputs(u).iter().map(|o| o.0));
    }
    used.union(&made)
        .map(|&o| {
            let role = match (used.contains(&o), made.contains(&o)) {
                (true, true) => "both",
                (true, false) => "input",
                _ => "output",
            };
            (o, role)
        })
        .collect()
}

struct Shape {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    what: String,
}

fn num(n: roxmltree::Node, a: &str) -> f64 {
    n.attribute(a).unwrap().parse().unwrap()
}

/// Parses the SVG and checks it against the tree; returns the node boxes.
fn check_svg(p: &Problem, tree: &TaskTree, svg: &str) -> Vec<Shape> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG is well-formed XML");
    let has_class = |n: &roxmltree::Node, c: &str| {
        n.attribute("class")
            .is_some_and(|v| v.split(' ').any(|x| x == c))
    };
    let mut shapes = Vec::new();
    let motions: Vec<u32> = doc
        .descendants()
        .filter(|n| has_class(n, "motion"))
        .map(|g| {
            let r = g.children().find(|c| c.has_tag_name("rect")).unwrap();
            assert_eq!(r.attribute("fill"), Some("#d62728"), "motions are red");
            assert_eq!(num(r, "width"), num(r, "height"), "motions are squares");
            shapes.push(Shape {
                x0: num(r, "x"),
                y0: num(r, "y"),
                x1: num(r, "x") + num(r, "width"),
                y1: num(r, "y") + num(r, "height"),
                what: format!("unit {}", g.attribute("data-unit").unwrap()),
            });
            g.attribute("data-unit").unwrap().parse().unwrap()
        })
        .collect();
    let mut want: Vec<u32> = tree.units.iter().map(|u| u.0).collect();
    want.sort_unstable();
    let mut got = motions.clone();
    got.sort_unstable();
    assert_eq!(got, want, "one motion node per unit of the tree");

    let expected = roles(p, tree);
    let mut seen = BTreeSet::new();
    for g in doc.descendants().filter(|n| has_class(n, "object")) {
        let id: u32 = g.attribute("data-object").unwrap().parse().unwrap();
        let circle = g.children().find(|c| c.has_tag_name("circle")).unwrap();
        let role = expected[&id];
        assert_eq!(
            circle.attribute("fill"),
            Some(expected_fill(role)),
            "{} is {role}",
            p.foon.describe(foon::ObjId(id))
        );
        assert_eq!(g.attribute("data-role"), Some(role));
        assert!(seen.insert(id), "object {id} drawn twice");
        let (cx, cy, r) = (num(circle, "cx"), num(circle, "cy"), num(circle, "r"));
        shapes.push(Shape {
            x0: cx - r,
            y0: cy - r,
            x1: cx + r,
            y1: cy + r,
            what: p.foon.describe(foon::ObjId(id)),
        });
    }
    assert_eq!(
        seen.len(),
        expected.len(),
        "every object of the tree is drawn"
    );
    // Copies of outputs that were already there: same colour as the object.
    for g in doc.descendants().filter(|n| has_class(n, "again")) {
        let id: u32 = g.attribute("data-object").unwrap().parse().unwrap();
        assert!(seen.contains(&id), "a copy of an object that is drawn");
        let circle = g.children().find(|c| c.has_tag_name("circle")).unwrap();
        assert_eq!(circle.attribute("fill"), Some(expected_fill(expected[&id])));
        let (cx, cy, r) = (num(circle, "cx"), num(circle, "cy"), num(circle, "r"));
        shapes.push(Shape {
            x0: cx - r,
            y0: cy - r,
            x1: cx + r,
            y1: cy + r,
            what: format!("copy of {}", p.foon.describe(foon::ObjId(id))),
        });
    }
    shapes
}

fn assert_apart(shapes: &[Shape], context: &str) {
    for (i, a) in shapes.iter().enumerate() {
        for b in &shapes[i + 1..] {
            let apart = a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0;
            assert!(apart, "{context}: {} overlaps {}", a.what, b.what);
        }
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn greek_salad_from_each_paper_algorithm_as_svg() {
    let dir = common::shared_data();
    let d = common::shared_dataset();
    let p = &d.problem;
    let goals = foon::formats::read_objects(&dir.join("paper_goals.json")).unwrap();
    let salad: Vec<_> = goals
        .into_iter()
        .filter(|g| g.label == "greek salad")
        .collect();
    for r in paper_rows(&d, &salad) {
        let Outcome::Tree {
            goal,
            found,
            verdict,
            ..
        } = &r.outcome
        else {
            panic!("greek salad is in the FOON");
        };
        assert!(found.tree.units.len() >= 28);
        let pic = picture::of_tree(p, *goal, r.algorithm, &found.tree, verdict);
        let svg = foon::print::picture::svg::picture(&pic);
        let shapes = check_svg(p, &found.tree, &svg);
        assert_apart(&shapes, r.algorithm.name());
        // The goal is the one heavy outline, and it is an output.
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let goal_nodes: Vec<_> = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("object goal"))
            .collect();
        assert_eq!(goal_nodes.len(), 1);
        assert_eq!(goal_nodes[0].attribute("data-role"), Some("output"));
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_tree_of_the_shared_goals_has_overlapping_nodes() {
    let d = common::shared_dataset();
    let p = &d.problem;
    for r in paper_rows(&d, &d.goals) {
        if let Outcome::Tree {
            goal,
            found,
            verdict,
            ..
        } = &r.outcome
        {
            let pic = picture::of_tree(p, *goal, r.algorithm, &found.tree, verdict);
            let svg = foon::print::picture::svg::picture(&pic);
            let shapes = check_svg(p, &found.tree, &svg);
            assert_apart(&shapes, &format!("{} / {}", r.goal.label, r.algorithm));
        }
    }
}

#[test]
fn the_example_trees_read_back_including_a_blocked_one() {
    let d = foon::Dataset::example();
    let p = &d.problem;
    for label in ["lemonade", "pancake", "tomato salad"] {
        let (goal, _) = d.goal(&foon::Goal::from(label)).unwrap();
        for &alg in &Algorithm::PAPER {
            let found = foon::paper(p, goal, alg);
            let verdict = found.tree.check(p);
            let pic = picture::of_tree(p, goal, alg, &found.tree, &verdict);
            let svg = foon::print::picture::svg::picture(&pic);
            assert_apart(&check_svg(p, &found.tree, &svg), label);
            if let Verdict::Blocked(b) = &verdict {
                assert!(svg.contains("NOT executable"), "{label}");
                assert!(svg.contains(&p.foon.describe(b.missing)), "{label}");
            }
            let dot = foon::print::picture::dot::picture(&pic);
            assert_eq!(
                dot.matches("shape=square").count(),
                found.tree.units.len(),
                "{label}: one DOT motion per unit"
            );
        }
    }
}

/// The rows of the paper's algorithms in the paper's mode for `goals`.
fn paper_rows(d: &foon::Dataset, goals: &[foon::ObjectSpec]) -> Vec<foon::Row> {
    d.experiment_on(
        goals,
        &Algorithm::PAPER,
        foon::Mode::Paper,
        |_, _| {},
        &|| false,
    )
    .unwrap()
    .rows
}

/// The units a picture draws: `--units START-END` (moved from the unit
/// tests of `src/model/select.rs`, through `Dataset::select`).
#[test]
fn ranges_are_inclusive_and_checked() {
    let d = foon::Dataset::example();
    let range = |r: &str| d.select(&foon::Selection::Range(r.into()));
    assert_eq!(
        range("2-4").unwrap(),
        [foon::UnitId(2), foon::UnitId(3), foon::UnitId(4)]
    );
    assert_eq!(range("1").unwrap(), [foon::UnitId(1)]);
    assert!(range("4-2").is_err());
    assert!(range("0-100000").is_err());
    assert!(range("x").is_err());
}

/// `--around LABEL --radius N` (moved from the unit tests of
/// `src/model/select.rs`).
#[test]
fn around_grows_with_the_radius() {
    let d = foon::Dataset::example();
    let f = &d.problem.foon;
    let around = |label: &str, radius| {
        d.select(&foon::Selection::Around {
            label: label.into(),
            radius,
        })
    };
    let one = around("Lemon", 1).unwrap();
    assert!(!one.is_empty());
    for &u in &one {
        let label = |o: &foon::ObjId| f.names.resolve(f.object(*o).label()) == "lemon";
        assert!(f.inputs(u).iter().chain(f.outputs(u)).any(label));
    }
    let two = around("lemon", 2).unwrap();
    assert!(two.len() > one.len());
    assert!(one.iter().all(|u| two.contains(u)));
    assert!(around("unicorn", 1).is_err());
}
