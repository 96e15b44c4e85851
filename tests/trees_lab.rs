//! Trees written by language models, checked against what the lab knows
//! (issue 28): its cost list in either form, its motion list, its three
//! transition lists.

mod common;

use foon::Detail;
use foon::{Input, Inputs, TreeChecker};
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn generated() -> PathBuf {
    common::shared_data()
        .parent()
        .expect("FOON_DATA has a parent")
        .join("generated_trees")
}

fn out(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The lab's `motion_cost.json`, as this test reads it.
fn lab_costs() -> Vec<(String, f64)> {
    let text = std::fs::read_to_string(generated().join("motion_cost.json")).unwrap();
    let v: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).unwrap();
    v.into_iter()
        .map(|(k, n)| (k, n.as_f64().unwrap()))
        .collect()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn min_cost_takes_the_labs_json_costs_as_their_text_form() {
    let d = tempfile::tempdir().unwrap();
    let text = d.path().join("costs.txt");
    let lines: String = lab_costs()
        .iter()
        .map(|(m, c)| format!("{m}\t{c}\n"))
        .collect();
    std::fs::write(&text, lines).unwrap();
    let data = common::shared_data().display().to_string();
    let json = generated().join("motion_cost.json").display().to_string();
    let run = |costs: &str| {
        let mut args = vec![
            "search",
            "--data",
            &data,
            "--goal",
            "greek salad",
            "-a",
            "min-cost",
            "--format",
            "json",
        ];
        args.extend(["--costs", costs]);
        let o = foon(&args);
        assert!(o.status.success(), "{}", err(&o));
        let v: serde_json::Value = serde_json::from_str(&out(&o)).unwrap();
        (v["cost"].as_f64().unwrap(), v["tree"].clone())
    };
    let from_json = run(&json);
    let from_text = run(text.to_str().unwrap());
    assert!(
        from_json == from_text,
        "{} against {}",
        from_json.0,
        from_text.0
    );
    // The costs were read: with every motion at 1 the cost differs.
    let ones = d.path().join("ones.txt");
    std::fs::write(&ones, "chop\t1\n").unwrap();
    assert_ne!(from_json.0, run(ones.to_str().unwrap()).0);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn no_motion_the_lab_lists_is_unknown_renamed_or_dropped() {
    let listed: BTreeSet<String> = lab_costs()
        .into_iter()
        .map(|(m, _)| m.trim().to_lowercase())
        .collect();
    let mut checker = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let plain = checker.clone();
    let costs = checker
        .read_costs(&Input::Path(generated().join("motion_cost.json")))
        .unwrap();
    checker.also_know(&costs);
    checker.know_lab(&foon::read_lab_lists(&generated()).unwrap());
    let unknown_listed = |c: &foon::TreeCheck| -> Vec<String> {
        c.faults
            .iter()
            .filter_map(|f| match &f.detail {
                Detail::UnknownMotion(m) if listed.contains(m) => Some(m.clone()),
                _ => None,
            })
            .collect()
    };
    let (mut trees, mut unknown_before) = (0, 0);
    for (recipe, inputs) in foon::trees_by_recipe(&generated()).unwrap() {
        for (i, input) in inputs.iter().enumerate() {
            trees += 1;
            let t = checker.read(input).unwrap();
            // Without the lab's list these motions are unknown (so this test
            // can fail); with it, none is.
            unknown_before += unknown_listed(&plain.check(&t, None)).len();
            assert_eq!(
                unknown_listed(&checker.check(&t, None)),
                Vec::<String>::new()
            );
            // No fix writes a listed motion as another.
            let r = checker.repair(&t, None);
            let motions = |units: &[foon::formats::ListedUnit]| -> BTreeSet<String> {
                units
                    .iter()
                    .map(|u| u.motion_node.trim().to_lowercase())
                    .filter(|m| listed.contains(m))
                    .collect()
            };
            let renamed: Vec<_> = r
                .fixes
                .iter()
                .filter(|f| {
                    motions(&t.units)
                        .iter()
                        .any(|m| f.fix.contains(&format!("`{m}` as")))
                })
                .collect();
            assert!(renamed.is_empty(), "{recipe} {i}: {renamed:?}");
        }
    }
    assert_eq!(trees, 30);
    assert!(unknown_before >= 10, "{unknown_before}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn check_takes_the_labs_costs_and_transition_lists() {
    let data = common::shared_data().display().to_string();
    let tree = generated().join("1/00cd17969f.json").display().to_string();
    let costs = generated().join("motion_cost.json").display().to_string();
    let dir = generated().display().to_string();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "check", "--tree", &tree, "--data", &data, "--format", "json",
        ];
        args.extend(extra);
        let o = foon(&args);
        assert_eq!(o.status.code(), Some(1), "{}", err(&o));
        serde_json::from_str::<serde_json::Value>(&out(&o)).unwrap()
    };
    let count = |v: &serde_json::Value, what: &str| {
        v["faults"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|f| f["message"].as_str().unwrap().contains(what))
            .count()
    };
    let plain = run(&[]);
    assert!(count(&plain, "`toss` is in neither") > 0);
    let lab = run(&["--costs", &costs, "--transitions", &dir]);
    assert_eq!(count(&lab, "is in neither"), 0);
    let transitions = |v: &serde_json::Value| {
        v["faults"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|f| f["kind"] == "transition")
            .count()
    };
    assert!(transitions(&lab) <= transitions(&plain));
    // A transition folder without the lists is refused, naming the file.
    let o = foon(&[
        "check",
        "--tree",
        &tree,
        "--data",
        &data,
        "--transitions",
        &data,
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("motion_transitions.json"), "{}", err(&o));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn check_says_which_foon_it_judged_against() {
    let tree = generated().join("1/00cd17969f.json").display().to_string();
    let o = foon(&["check", "--tree", &tree]);
    assert_eq!(o.status.code(), Some(1));
    let e = err(&o);
    assert!(
        e.contains("judged against the embedded example")
            && e.contains("beet")
            && e.contains("--data DIR"),
        "{e}"
    );
    // Against the shared FOON, no note: it is the FOON asked for.
    let data = common::shared_data().display().to_string();
    let o = foon(&["check", "--tree", &tree, "--data", &data]);
    assert!(!err(&o).contains("judged against"), "{}", err(&o));
    // consolidate and approx say it too.
    let o = foon(&["consolidate", &tree]);
    assert!(err(&o).contains("the trees judged against the embedded example"));
    let o = foon(&["approx", "--ingredients", "salad: beet, vinegar"]);
    assert!(
        err(&o).contains("the recipe judged against the embedded example"),
        "{}",
        err(&o)
    );
}

/// The products the judge saw added as inputs of the units making them.
const PRODUCTS: [&str; 6] = [
    "mixture",
    "drink",
    "smoothie",
    "dressing",
    "blendedmango",
    "avocadomilkshake",
];

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn repaired_with_the_labs_knowledge_every_tree_runs_and_no_product_is_bought() {
    let mut checker = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let costs = checker
        .read_costs(&Input::Path(generated().join("motion_cost.json")))
        .unwrap();
    checker.also_know(&costs);
    checker.know_lab(&foon::read_lab_lists(&generated()).unwrap());
    let (mut trees, mut sound) = (0, 0);
    for (recipe, inputs) in foon::trees_by_recipe(&generated()).unwrap() {
        for (i, input) in inputs.iter().enumerate() {
            trees += 1;
            let t = checker.read(input).unwrap();
            let r = checker.repair(&t, None);
            assert!(
                r.check.executable(),
                "{recipe} {i}: {:?}",
                r.check.why_not()
            );
            sound += usize::from(r.check.sound());
            // The products the blind judgement found bought at the unit
            // that makes them (docs/repair-judged.md) are no longer added
            // bare, nor bought: a product wired from the unit that made it
            // (the blend's smoothie, with its contents, to the pour) is the
            // fix.
            for f in &r.fixes {
                for p in PRODUCTS {
                    assert!(
                        !f.fix.starts_with(&format!("added the input {p},"))
                            && f.fix != format!("added the input {p}"),
                        "{recipe} {i}: {}",
                        f.fix
                    );
                }
            }
            for o in &r.check.at_hand {
                assert!(
                    !PRODUCTS.contains(&o.label.as_str()) || r.before.at_hand.contains(o),
                    "{recipe} {i}: {o:?} bought"
                );
            }
        }
    }
    assert_eq!(trees, 30);
    // Measured: 23 of 30 (20 before session 12's merged fills, folded
    // restating pour and unfolded chop; 10 before the states were mended
    // and the units that change nothing and the folded transfers written
    // out; issue 28 asks for 27; see docs/generated-trees.md and
    // scripts/repair-left-table.py).
    assert!(
        sound >= 23,
        "{sound} of 30 repaired trees pass the checker's rules"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_faults_a_repair_leaves_are_listed_with_why() {
    let d = tempfile::tempdir().unwrap();
    let data = common::shared_data().display().to_string();
    let tree = generated().join("4/00cd17969f.json").display().to_string();
    let fixed = d.path().join("f.json").display().to_string();
    let o = foon(&[
        "check", "--tree", &tree, "--data", &data, "--repair", "-o", &fixed, "--format", "json",
    ]);
    // Without the lab's cost list, `toss` is unknown and not placed: exit 1.
    assert_eq!(o.status.code(), Some(1), "{}", err(&o));
    let v: serde_json::Value = serde_json::from_str(&out(&o)).unwrap();
    let left = v["left"].as_array().unwrap();
    assert_eq!(
        left.len(),
        v["repaired"]["faults"].as_array().unwrap().len()
    );
    assert!(left.iter().all(|l| !l["why"].as_str().unwrap().is_empty()));
    assert!(
        left.iter().any(|l| l["message"]
            .as_str()
            .unwrap()
            .contains("`toss` is in neither")
            && l["why"].as_str().unwrap().contains("left as written")),
        "{left:?}"
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_requested_ingredient_the_tree_never_uses_is_reported() {
    // 2/00a9331933.json makes the smoothie of recipe 00a9331933 without its
    // mango (the blind judgement found it; the tool said nothing).
    let d = tempfile::tempdir().unwrap();
    let data = common::shared_data().display().to_string();
    let recipes = common::shared_data().parent().unwrap().join("recipes");
    let recipe = recipes.join("drinks/00a9331933.json").display().to_string();
    let tree = generated().join("2/00a9331933.json").display().to_string();
    let fixed = d.path().join("f.json").display().to_string();
    let base = [
        "check", "--tree", &tree, "--data", &data, "--recipe", &recipe,
    ];
    let text = foon(&base);
    assert_eq!(text.status.code(), Some(1), "{}", err(&text));
    assert!(
        out(&text).contains(
            "recipe 00a9331933: 1 requested ingredient the tree never uses\n  - mango (halved)\n"
        ),
        "{}",
        out(&text)
    );
    let json = foon(&[&base[..], &["--format", "json"]].concat());
    let v: serde_json::Value = serde_json::from_str(&out(&json)).unwrap();
    assert_eq!(
        v["recipe_unused"],
        serde_json::json!([{"object": "mango", "state": "halved"}])
    );
    let fb = foon(&[&base[..], &["--format", "feedback"]].concat());
    assert!(
        out(&fb)
            .lines()
            .any(|l| l.starts_with("recipe: the recipe asks for mango (halved), which no unit")),
        "{}",
        out(&fb)
    );
    // The repaired tree is judged the same way, in the repair's JSON; the
    // repair puts the requested mango into the blender before the last
    // blend (session 16), so the repaired tree uses it.
    let rep = foon(&[&base[..], &["--repair", "-o", &fixed, "--format", "json"]].concat());
    let v: serde_json::Value = serde_json::from_str(&out(&rep)).unwrap();
    assert_eq!(
        v["recipe_unused"],
        serde_json::json!([]),
        "{}",
        v["repaired"]
    );
    let repaired = std::fs::read_to_string(&fixed).unwrap();
    assert!(repaired.contains("\"mango\""), "{repaired}");
    // A tree that uses every ingredient: an empty list, and the recipe
    // alone makes no fault (1/00a9331933.json has the mango).
    let whole = generated().join("1/00a9331933.json").display().to_string();
    let o = foon(&[
        "check", "--tree", &whole, "--data", &data, "--recipe", &recipe, "--format", "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out(&o)).unwrap();
    assert_eq!(v["recipe_unused"], serde_json::json!([]));
    // A recipe file that is not one: exit 2, the file named.
    let bad = d.path().join("bad.json");
    std::fs::write(&bad, "{\"ingredients\": 3}").unwrap();
    let o = foon(&[
        "check",
        "--tree",
        &tree,
        "--data",
        &data,
        "--recipe",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("bad.json"), "{}", err(&o));
}

/// The lab-informed checker of the tests above.
fn lab_checker() -> TreeChecker {
    let mut checker = TreeChecker::load(&Inputs::dir(common::shared_data())).unwrap();
    let costs = checker
        .read_costs(&Input::Path(generated().join("motion_cost.json")))
        .unwrap();
    checker.also_know(&costs);
    checker.know_lab(&foon::read_lab_lists(&generated()).unwrap());
    checker
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_salads_only_toss_stays_and_a_pour_that_changes_nothing_goes() {
    // The blind judgement's one harm (docs/repair-judged.md, case 02): the
    // repair dropped the only toss of 1/00cd17969f.json and ended on a pour
    // from the bowl into the same bowl.
    let checker = lab_checker();
    let t = checker
        .read(&Input::Path(generated().join("1/00cd17969f.json")))
        .unwrap();
    let r = checker.repair(&t, None);
    assert!(r.check.executable(), "{:?}", r.check.why_not());
    let motions: Vec<&str> = r
        .tree
        .units
        .iter()
        .map(|u| u.motion_node.as_str())
        .collect();
    assert!(motions.contains(&"toss"), "{motions:?}");
    // No unit gives back only what it took alone (the bowl poured into
    // itself); the last pour now takes the tossed beet.
    for (k, u) in r.tree.units.iter().enumerate() {
        let same = u
            .output_nodes
            .iter()
            .all(|o| u.input_nodes.iter().any(|i| foon::same_object(i, o)));
        assert!(
            !(same && u.input_nodes.len() == u.output_nodes.len()),
            "unit {} ({}) changes nothing",
            k + 1,
            u.motion_node
        );
    }
    let toss = motions.iter().position(|m| *m == "toss").unwrap();
    let made = &r.tree.units[toss].output_nodes;
    assert!(
        toss + 1 == r.tree.units.len()
            || r.tree.units[toss + 1..].iter().any(|u| u
                .input_nodes
                .iter()
                .any(|i| made.iter().any(|o| foon::same_object(o, i)))),
        "the toss leads nowhere"
    );
    assert!(r.fixes.iter().any(|f| f.fix.contains("the only `toss`")));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn an_ingredient_written_as_a_state_becomes_an_ingredient() {
    // 3/117a4f45f2.json writes the blender's contents as its states
    // (`blender (blender, banana)`): a cook reads a blender holding banana.
    let checker = lab_checker();
    let t = checker
        .read(&Input::Path(generated().join("3/117a4f45f2.json")))
        .unwrap();
    let r = checker.repair(&t, None);
    let blender_states: BTreeSet<String> = r
        .tree
        .units
        .iter()
        .flat_map(|u| u.input_nodes.iter().chain(u.output_nodes.iter()))
        .filter(|o| o.label == "blender")
        .flat_map(|o| o.states.iter().cloned())
        .collect();
    for s in ["blender", "banana", "strawberry", "milk", "ice"] {
        assert!(!blender_states.contains(s), "{blender_states:?}");
    }
    assert!(r.tree.units.iter().any(|u| {
        u.output_nodes
            .iter()
            .any(|o| o.label == "blender" && o.ingredients.iter().any(|i| i == "banana"))
    }));
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_blend_that_changes_nothing_makes_the_product_the_later_pour_takes() {
    // The blind judge (seed 2830): blends that give the blender back as it
    // was, so the drink is never blended. Before this repair the blend was
    // dropped as a unit nothing needs and the smoothie bought.
    let d = tempfile::tempdir().unwrap();
    let path = d.path().join("t.json");
    std::fs::write(
        &path,
        r#"[
 {"input_nodes":[{"label":"strawberry","states":["sliced"],"container":"cutting board"},{"label":"blender","ingredients":["milk"]}],"motion_node":"pour","output_nodes":[{"label":"blender","ingredients":["milk","strawberry"]}]},
 {"input_nodes":[{"label":"blender","ingredients":["milk","strawberry"]}],"motion_node":"blend","output_nodes":[{"label":"blender","ingredients":["milk","strawberry"]}]},
 {"input_nodes":[{"label":"smoothie","states":["liquid"],"container":"blender"},{"label":"glass"}],"motion_node":"pour","output_nodes":[{"label":"smoothie","states":["liquid"],"container":"glass"},{"label":"glass","ingredients":["smoothie"]}]}
]"#,
    )
    .unwrap();
    let checker = lab_checker();
    let t = checker.read(&Input::Path(path)).unwrap();
    let r = checker.repair(&t, None);
    assert!(r.succeeded(), "{:?}", r.check.faults);
    let blend = r
        .tree
        .units
        .iter()
        .find(|u| u.motion_node == "blend")
        .expect("the blend stays");
    assert!(
        blend.output_nodes.iter().any(|o| o.label == "smoothie"
            && o.container.as_deref() == Some("blender")
            && o.ingredients.iter().any(|i| i == "strawberry")),
        "{:?}",
        blend.output_nodes
    );
    let at_hand: Vec<String> = r.check.at_hand.iter().map(|o| o.label.clone()).collect();
    assert!(!at_hand.iter().any(|l| l == "smoothie"), "{at_hand:?}");
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_blend_that_changes_nothing_before_the_pulse_that_blends_goes() {
    // 1/00a9331933.json: a blend gives the blender back as it took it, and
    // the pulse after it takes that blender and makes the mango blended.
    let checker = lab_checker();
    let t = checker
        .read(&Input::Path(generated().join("1/00a9331933.json")))
        .unwrap();
    let r = checker.repair(&t, None);
    for u in &r.tree.units {
        let same = !u.output_nodes.is_empty()
            && u.output_nodes
                .iter()
                .all(|o| u.input_nodes.iter().any(|i| foon::same_object(i, o)));
        assert!(
            !(same && u.motion_node == "blend"),
            "a blend that changes nothing stays"
        );
    }
    assert!(r.tree.units.iter().any(|u| u.motion_node == "pulse"));
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

fn repaired(name: &str) -> (foon::TreeCheck, foon::Repair) {
    let checker = lab_checker();
    let t = checker.read(&Input::Path(generated().join(name))).unwrap();
    (checker.check(&t, None), checker.repair(&t, None))
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_cut_with_no_knife_is_a_fault_and_the_repair_gives_it_one() {
    // The blind judges (seeds 2830, 2831): "unit 2 cuts with a cutting
    // board and no knife" on 2/00a9331933.json. The FOON's cuts take a
    // knife in 39 of 46 writings.
    let (before, r) = repaired("2/00a9331933.json");
    let no_knife = |c: &foon::TreeCheck| {
        c.faults
            .iter()
            .filter(|f| {
                matches!(
                    &f.detail,
                    Detail::Change(foon::Implausible::NoTool { tool, .. })
                        if tool == "knife"
                )
            })
            .map(|f| f.unit)
            .collect::<Vec<_>>()
    };
    assert_eq!(no_knife(&before), vec![1]);
    assert!(no_knife(&r.check).is_empty(), "{:?}", r.check.faults);
    for u in &r.tree.units {
        if ["cut", "slice", "chop", "dice"].contains(&u.motion_node.as_str()) {
            assert!(u.input_nodes.iter().any(|i| i.label == "knife"), "{u:?}");
        }
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_peel_a_rinse_did_for_it_gets_its_state_back_and_stays() {
    // The blind judge (seed 2831), 4/00cd17969f.json: the repair dropped a
    // peel with the tree's only knife as changing nothing, because the
    // rinse before it had written the beet peeled.
    let (_, r) = repaired("4/00cd17969f.json");
    let units = &r.tree.units;
    let peel = units
        .iter()
        .position(|u| u.motion_node == "peel")
        .expect("the peel stays");
    let peeled = |o: &foon::ObjectSpec| o.label == "beet" && o.states.iter().any(|s| s == "peeled");
    assert!(units[peel].input_nodes.iter().any(|i| i.label == "knife"));
    assert!(!units[peel].input_nodes.iter().any(peeled));
    assert!(units[peel].output_nodes.iter().any(peeled));
    let rinse = units.iter().position(|u| u.motion_node == "rinse").unwrap();
    assert!(rinse < peel);
    assert!(!units[rinse].output_nodes.iter().any(peeled));
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_cut_that_leaves_the_avocado_whole_is_written_as_the_foons_cut() {
    // 3/08f04b3cb4.json: `cut` makes the avocado `whole`, which the
    // FOON's cut takes away; the FOON's cut makes an avocado slit, always.
    let (_, r) = repaired("3/08f04b3cb4.json");
    let cut = &r.tree.units[0];
    assert_eq!(cut.motion_node, "cut");
    let avocado = cut
        .output_nodes
        .iter()
        .find(|o| o.label == "avocado")
        .unwrap();
    assert_eq!(avocado.states, vec!["slit".to_string()]);
    assert!(r.succeeded(), "{:?}", r.check.faults);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_slice_into_the_blender_slices_in_place_and_a_pick_and_place_puts_it_in() {
    // 1/0de6cbc2be.json: the slice's banana comes out in the blender; the
    // FOON's slice never puts anything into anything.
    let (_, r) = repaired("1/0de6cbc2be.json");
    let units = &r.tree.units;
    let k = units.iter().position(|u| u.motion_node == "slice").unwrap();
    assert!(!units[k].output_nodes.iter().any(|o| o.label == "blender"));
    assert!(
        units[k]
            .output_nodes
            .iter()
            .any(|o| o.label == "banana" && o.container.as_deref() == Some("bowl"))
    );
    let place = &units[k + 1];
    assert_eq!(place.motion_node, "pick-and-place");
    assert!(
        place
            .output_nodes
            .iter()
            .any(|o| o.label == "blender" && o.ingredients.iter().any(|i| i == "banana"))
    );
    assert!(r.succeeded(), "{:?}", r.check.faults);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_blender_the_last_unit_empties_is_not_the_goal() {
    // 3/00a9331933.json ends pouring the blender out into nothing; the goal
    // was `blender (empty)`, and the repair's dropping that pour read as
    // another dish.
    let (before, r) = repaired("3/00a9331933.json");
    let goal = before.goal.as_ref().unwrap();
    assert_eq!(goal.label, "blender");
    assert!(!goal.ingredients.is_empty(), "{goal:?}");
    assert!(!r.goal_changed());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_peel_after_a_rinse_goes_through_the_board_and_a_move_does_not_unpeel() {
    // 5/00cd17969f.json: the FOON shows no peel taking what a rinse made,
    // but rinse, pick-and-place, peel; and the model's pick-and-place after
    // the peel wrote the beet `whole` again.
    let (_, r) = repaired("5/00cd17969f.json");
    let units = &r.tree.units;
    let peel = units.iter().position(|u| u.motion_node == "peel").unwrap();
    let place = &units[peel - 1];
    assert_eq!(place.motion_node, "pick-and-place");
    assert!(
        place
            .output_nodes
            .iter()
            .any(|o| o.label == "beet" && o.container.as_deref() == Some("cuttingboard")),
        "{place:?}"
    );
    for u in &units[peel..] {
        assert!(
            !u.output_nodes
                .iter()
                .any(|o| o.label == "beet" && o.states.iter().any(|s| s == "whole")),
            "{u:?}"
        );
    }
    assert!(r.succeeded(), "{:?}", r.check.faults);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_serving_pour_takes_the_blended_drink_not_the_raw_ingredients() {
    // 5/08f04b3cb4.json: the last pour's glass holds avocado, milk, ice,
    // vanilla and sugar with no inputs; the repair gave it the raw
    // ingredients as they came into the blender, so they were served
    // unblended. The blend before it made them into the milkshake.
    let (_, r) = repaired("5/08f04b3cb4.json");
    let units = &r.tree.units;
    let blend = units
        .iter()
        .rposition(|u| u.motion_node == "blend")
        .unwrap();
    let pour = units.last().unwrap();
    assert_eq!(pour.motion_node, "pour");
    let shake = |o: &foon::ObjectSpec| o.ingredients == vec!["avocadomilkshake".to_string()];
    assert!(
        units[blend]
            .output_nodes
            .iter()
            .any(|o| o.label == "blender" && shake(o))
    );
    assert!(
        pour.input_nodes
            .iter()
            .any(|o| o.label == "blender" && shake(o)),
        "{pour:?}"
    );
    assert!(
        !pour.input_nodes.iter().any(|o| o.label == "sugar"),
        "{pour:?}"
    );
    assert!(
        pour.output_nodes
            .iter()
            .any(|o| o.label == "glass" && shake(o))
    );
    let goal = r.check.goal.as_ref().unwrap();
    assert!(goal.label == "glass" && shake(goal), "{goal:?}");
    assert!(!r.goal_changed());
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_only_remove_of_the_stone_is_wired_on_not_dropped() {
    // The blind judge (seed 2832, case 06), 2/08f04b3cb4.json: nothing took
    // what the remove made (the avocado, the stone out), as the next unit
    // took the avocado from the cut before it; the repair dropped the only
    // step that takes the stone out. That unit now takes the remove's
    // avocado, still on the board.
    let (_, r) = repaired("2/08f04b3cb4.json");
    let units = &r.tree.units;
    let remove = units
        .iter()
        .position(|u| u.motion_node == "remove")
        .expect("the remove is kept");
    // The stone it takes out is the avocado's own (session 16, case 11 of
    // `a895b4f`: a seed bought beside it made the remove a no-op).
    assert!(
        units[remove]
            .input_nodes
            .iter()
            .any(|o| o.label == "avocado" && o.ingredients.iter().any(|i| i == "seed"))
    );
    assert!(units[remove].output_nodes.iter().any(|o| o.label == "seed"));
    let out = units[remove]
        .output_nodes
        .iter()
        .find(|o| o.label == "avocado")
        .unwrap();
    assert_eq!(out.container.as_deref(), Some("cuttingboard"), "{out:?}");
    assert!(
        units[remove + 1].input_nodes.contains(out),
        "{:?}",
        units[remove + 1]
    );
    assert!(!r.goal_changed());
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_trees_own_placement_on_the_board_goes_before_the_peel() {
    // The blind judge (seed 2833, case 13), 5/00cd17969f.json: the repair
    // added a pick-and-place onto the board before the peel, and the tree's
    // own one after the peel then put the beet where it already was. The
    // tree's own placement moves before the peel instead; no placement is
    // left putting the beet where it is.
    let (_, r) = repaired("5/00cd17969f.json");
    let units = &r.tree.units;
    let onto_board = |u: &&foon::formats::ListedUnit| {
        u.motion_node == "pick-and-place"
            && u.output_nodes
                .iter()
                .any(|o| o.label == "beet" && o.container.as_deref() == Some("cuttingboard"))
    };
    assert_eq!(units.iter().filter(onto_board).count(), 1, "{units:?}");
    let peel = units.iter().position(|u| u.motion_node == "peel").unwrap();
    assert!(onto_board(&&units[peel - 1]), "{:?}", units[peel - 1]);
    // The tree's own unit (read from the file), not one the repair added.
    assert_ne!(r.tree.lines[peel - 1], 0);
    for u in units.iter().filter(|u| u.motion_node == "pick-and-place") {
        for o in &u.output_nodes {
            assert!(
                !(o.container.is_some() && u.input_nodes.contains(o)),
                "a placement onto where the object already is: {u:?}"
            );
        }
    }
    assert!(r.succeeded(), "{:?}", r.check.faults);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn the_blends_product_reaches_the_glass_and_no_pour_restates_it() {
    // The blind judge (e3e8d67, case 01), 2/08f04b3cb4.json: the serving
    // pour took `blender contains {avocado, …}` as it was before the blend,
    // the blend's shake went only to a pour that gave everything back, and
    // a last pour gave back the glass and the cut avocado. The serving pour
    // takes the blend's product; the two restating pours go.
    let (_, r) = repaired("2/08f04b3cb4.json");
    let units = &r.tree.units;
    let blend = units.iter().position(|u| u.motion_node == "blend").unwrap();
    let product = units[blend]
        .output_nodes
        .iter()
        .find(|o| o.container.as_deref() == Some("blender"))
        .expect("the blend's product in the blender");
    assert_eq!(blend + 2, units.len(), "{units:?}");
    let serve = units.last().unwrap();
    assert_eq!(serve.motion_node, "pour");
    assert!(serve.input_nodes.contains(product), "{serve:?}");
    assert!(
        serve.output_nodes.iter().any(
            |o| o.container.as_deref() == Some("glass") && o.ingredients == product.ingredients
        ),
        "{serve:?}"
    );
    // The remove of the stone writes no change either, but does its work
    // (kept, as above); the pours only restated.
    for u in units.iter().filter(|u| u.motion_node == "pour") {
        let restated = u.output_nodes.iter().all(|o| {
            u.input_nodes.iter().any(|i| {
                i.label == o.label
                    && i.states == o.states
                    && i.ingredients == o.ingredients
                    && (o.container.is_none() || i.container == o.container)
            })
        });
        assert!(!restated, "a unit that gives back what it took: {u:?}");
    }
    assert!(!r.goal_changed());
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_last_pour_back_into_the_blender_does_not_unserve_the_shake() {
    // The blind judge (aea375c, case 11), 4/08f04b3cb4.json: the last unit
    // pours the served shake from the glass back into the blender, so the
    // dish was the shake in the blender. The shake in the glass is the
    // goal, and the pour back is a step nothing needs.
    let (before, r) = repaired("4/08f04b3cb4.json");
    let goal = before.goal.as_ref().unwrap();
    assert_eq!(goal.container.as_deref(), Some("glass"), "{goal:?}");
    let units = &r.tree.units;
    let last = units.last().unwrap();
    assert!(last.output_nodes.contains(goal), "{last:?}");
    assert!(
        !units.iter().any(|u| u
            .input_nodes
            .iter()
            .any(|o| o.container.as_deref() == Some("glass") && !o.ingredients.is_empty())),
        "a unit takes the shake out of the glass: {units:?}"
    );
    assert!(!r.goal_changed());
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_state_the_foon_has_no_word_for_stays_on_the_cut() {
    // The blind judge (4a8ca59, case 09), 4/00cd17969f.json: the beet is cut
    // `thin, slices`; the repair wrote `slices` the FOON's way and left out
    // `thin` as not what `cut` makes, so the salad lost the thin slices the
    // dish asks for. No unit of the FOON makes anything `thin`: it stays,
    // flagged, and the repair says the tree still has that fault.
    let (_, r) = repaired("4/00cd17969f.json");
    let cut = r
        .tree
        .units
        .iter()
        .find(|u| u.motion_node == "cut")
        .expect("the cut stays");
    assert!(
        cut.output_nodes
            .iter()
            .any(|o| o.label == "beet" && o.states.iter().any(|s| s == "thin")),
        "{cut:?}"
    );
    assert!(
        !r.check.sound(),
        "the `thin` no FOON unit makes is still a fault"
    );
    assert!(r.check.executable(), "{:?}", r.check.why_not());
}
