//! Levels of detail: a transform applied while the graph is built, so that
//! search, merge and the other commands see the same coarser FOON.

mod authoring_util;

use authoring_util::{foon, stderr, stdout};
use foon::{Dataset, Level, ObjectSpec};

#[test]
fn coarser_levels_merge_objects_and_units_and_match_the_kitchen_coarsely() {
    let full = Dataset::load_at(&foon::Inputs::default(), Level::Full).unwrap();
    let two = Dataset::load_at(&foon::Inputs::default(), Level::States).unwrap();
    let one = Dataset::load_at(&foon::Inputs::default(), Level::Label).unwrap();
    let n = |d: &Dataset| (d.problem.foon.objects().len(), d.problem.foon.units().len());
    assert!(
        n(&one).0 < n(&two).0 && n(&two).0 < n(&full).0,
        "{:?} {:?} {:?}",
        n(&one),
        n(&two),
        n(&full)
    );
    assert!(n(&one).1 <= n(&two).1 && n(&two).1 <= n(&full).1);
    for d in [&two, &one] {
        let f = &d.problem.foon;
        for o in f.objects() {
            assert!(o.ingredients().is_empty() && o.container().is_none());
        }
    }
    assert!(
        one.problem
            .foon
            .objects()
            .iter()
            .all(|o| o.states().is_empty())
    );
    // A full description finds its coarse node.
    let spec = ObjectSpec {
        label: "lemonade".into(),
        states: vec!["mixed".into()],
        ingredients: vec!["water".into()],
        container: Some("glass".into()),
    };
    let at_two = two.problem.foon.find_spec(&spec).unwrap();
    assert_eq!(two.problem.foon.describe(at_two), "lemonade (mixed)");
    let at_one = one.problem.foon.find_spec(&spec).unwrap();
    assert_eq!(one.problem.foon.describe(at_one), "lemonade");
    // Below level 3 a label-only output is made by its unit unless the unit
    // also takes it (a tool handed back).
    assert!(!one.problem.foon.producers(at_one).is_empty());
    let knife = one
        .problem
        .foon
        .find_spec(&ObjectSpec {
            label: "knife".into(),
            ..Default::default()
        })
        .unwrap();
    assert!(one.problem.foon.producers(knife).is_empty());
}

#[test]
fn search_takes_the_level() {
    let o = foon(&["search", "--goal", "lemonade", "--level", "3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).starts_with(
        "# goal: lemonade (mixed; contains {lemon juice, water, sugar}; in [glass])\n"
    ));
    // Coarser levels lose the utensil rule and break the example's lemonade,
    // so the paper's search (which returns its tree regardless) shows them.
    let o = foon(&["search", "--goal", "lemonade", "--level", "2", "--paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).starts_with("# goal: lemonade (mixed)\n"),
        "{}",
        stdout(&o)
    );
    let o = foon(&["search", "--goal", "lemonade", "--level", "1", "--paper"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).starts_with("# goal: lemonade\n"));
    let o = foon(&["search", "--goal", "lemonade", "--level", "0"]);
    assert_eq!(o.status.code(), Some(2));
}
