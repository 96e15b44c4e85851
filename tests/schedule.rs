//! Schedules: the choice of tree (the shortest schedule is not the fewest units), a
//! meal over a robot and a person with a shared container, and the greek
//! salad on two arms.

mod common;

use foon::{Agent, Schedule, ScheduleOutcome, ScheduleRequest, TreeChoice};
use foon::{Dataset, Goal, Input, Inputs, ObjectSpec};

// The exact search against a brute force on small instances: moved into
// the crate, src/kitchen/schedule/solve_oracle.rs, to reach the solver
// without exporting it.

/// A FOON with two trees for a stew: mash then cook (two units, 660 s for
/// a person), or chop potato and carrot and stir (three units, two of them
/// side by side).
const STEW: &str = "O\tpotato\nS\twhole\nM\tmash\nO\tpotato\nS\tmashed\n//\n\
O\tpotato\nS\tmashed\nM\tcook\nO\tstew\nS\tcooked\n//\n\
O\tpotato\nS\twhole\nO\tknife\nM\tchop\nO\tpotato\nS\tchopped\n//\n\
O\tcarrot\nS\twhole\nO\tknife\nM\tchop\nO\tcarrot\nS\tchopped\n//\n\
O\tpotato\nS\tchopped\nO\tcarrot\nS\tchopped\nM\tstir\nO\tstew\nS\tcooked\n//\n";

/// Two dishes that each end in the one bowl.
const BOWL: &str = "O\ttomato\nS\twhole\nO\tknife\nM\tchop\nO\ttomato\nS\tchopped\n//\n\
O\ttomato\nS\tchopped\nO\tbowl\nS\tempty\nM\tpick-and-place\nO\ttomato\nS\tchopped\nS\tin\t[bowl]\n//\n\
O\tbread\nS\twhole\nO\tknife\nM\tslice\nO\tbread\nS\tsliced\n//\n\
O\tbread\nS\tsliced\nO\tbowl\nS\tempty\nM\tpick-and-place\nO\tbread\nS\tsliced\nS\tin\t[bowl]\n//\n";

fn small(foon: &str, kitchen: &str) -> Dataset {
    Dataset::load(&Inputs {
        foon: vec![Input::text("small.txt", foon.to_string())],
        kitchen: Some(Input::text("kitchen.json", kitchen.to_string())),
        goals: Some(Input::text("goals.json", "[]")),
        motions: Some(Input::text(
            "motion.txt",
            "mash\t0.9\ncook\t0.9\nchop\t0.9\ndice\t0.9\nstir\t0.9\nslice\t0.9\npick-and-place\t0.9\n",
        )),
        utensils: Some(Input::text("utensils.txt", "knife\n")),
        ..Inputs::default()
    })
    .expect("the small FOON loads")
}

fn spec(label: &str, states: &[&str], container: Option<&str>) -> Goal {
    Goal::Object(ObjectSpec {
        label: label.into(),
        states: states.iter().map(|s| s.to_string()).collect(),
        ingredients: Vec::new(),
        container: container.map(String::from),
    })
}

fn request(agents: &str, tree: TreeChoice) -> ScheduleRequest {
    ScheduleRequest {
        agents: agents.split(',').map(Agent::named).collect(),
        tree,
        human: None,
        nodes: 1_000_000,
    }
}

/// The three rules hold in `s`: inputs first, one unit at a time per agent
/// and per container.
fn assert_valid(s: &Schedule) {
    for (k, a) in s.slots.iter().enumerate() {
        for &p in &a.after {
            assert!(
                s.slots[p].end <= a.start,
                "unit {} before its input",
                a.unit.0
            );
        }
        for b in &s.slots[k + 1..] {
            let apart = a.end <= b.start || b.end <= a.start;
            if a.agent == b.agent {
                assert!(apart, "one agent, two units at once");
            }
            if a.containers.iter().any(|c| b.containers.contains(c)) {
                assert!(
                    apart,
                    "units {} and {} share a container at once",
                    a.unit.0, b.unit.0
                );
            }
        }
        assert!(s.makespan >= a.end);
    }
}

fn planned(o: &ScheduleOutcome) -> &foon::Planned {
    match o {
        ScheduleOutcome::Scheduled(p) => p,
        other => panic!("no schedule: {other:?}"),
    }
}

#[test]
fn the_shortest_schedule_is_not_the_tree_of_fewest_units() {
    let d = small(
        STEW,
        r#"[{"label":"potato","states":["whole"]},{"label":"carrot","states":["whole"]},{"label":"knife","states":[]}]"#,
    );
    let goal = [spec("stew", &["cooked"], None)];
    let rates = d.rates(None);
    let fewest = d
        .tree_for(&goal, foon::Algorithm::Optimal)
        .unwrap()
        .expect("a tree");
    assert_eq!(fewest.len(), 2, "the fewest units: mash, cook");
    let given = d
        .schedule(
            &goal,
            &rates,
            &request("robot,person", TreeChoice::Given(fewest)),
        )
        .unwrap();
    let best = d
        .schedule(&goal, &rates, &request("robot,person", TreeChoice::Best))
        .unwrap();
    let (g, b) = (planned(&given.outcome), planned(&best.outcome));
    assert!(g.proven && b.proven);
    // mash 60 s and cook 600 s, one after the other, by the person.
    assert_eq!(g.schedule.makespan, 660_000);
    // chop (person 30 s, robot 60 s side by side), then stir: 60 + 30.
    assert_eq!(b.schedule.makespan, 90_000);
    assert_eq!(b.schedule.slots.len(), 3);
    assert_eq!(b.lower_bound, b.schedule.makespan);
    assert_valid(&b.schedule);
}

#[test]
fn a_meal_on_a_robot_and_a_person_beats_the_trees_one_after_the_other() {
    let d = small(
        BOWL,
        r#"[{"label":"tomato","states":["whole"]},{"label":"bread","states":["whole"]},{"label":"knife","states":[]},{"label":"bowl","states":["empty"]}]"#,
    );
    let meal = [
        spec("tomato", &["chopped"], Some("bowl")),
        spec("bread", &["sliced"], Some("bowl")),
    ];
    let rates = d.rates(None);
    let req = request("robot,person", TreeChoice::Best);
    let both = d.schedule(&meal, &rates, &req).unwrap();
    let m = planned(&both.outcome);
    assert!(m.proven);
    assert_valid(&m.schedule);
    let alone: u64 = meal
        .iter()
        .map(|g| {
            let one = d.schedule(std::slice::from_ref(g), &rates, &req).unwrap();
            planned(&one.outcome).schedule.makespan
        })
        .sum();
    assert!(
        m.schedule.makespan < alone,
        "meal {} ms, the two trees one after the other {alone} ms",
        m.schedule.makespan
    );
    // Both placements go into the one bowl: never at once.
    let into_bowl: Vec<_> = m
        .schedule
        .slots
        .iter()
        .filter(|s| s.containers.iter().any(|c| c == "bowl"))
        .collect();
    assert_eq!(into_bowl.len(), 2);
    assert!(into_bowl[0].end <= into_bowl[1].start || into_bowl[1].end <= into_bowl[0].start);
}

/// The rib's trap, small: the last unit hands back the bowl holding the
/// tomato, which the chopping needs from the first placement.
const SIDE: &str = "O\tbowl\nS\tempty\nO\ttomato\nS\twhole\nM\tpick-and-place\nO\tbowl\nS\tcontains\t{tomato}\nO\ttomato\nS\twhole\nS\tin\t[bowl]\n//\n\
O\tbowl\nS\tcontains\t{tomato}\nO\ttomato\nS\twhole\nS\tin\t[bowl]\nO\tknife\nM\tchop\nO\ttomato\nS\tchopped\nS\tin\t[bowl]\n//\n\
O\ttomato\nS\tchopped\nS\tin\t[bowl]\nM\tstir\nO\ttomato\nS\tmixed\nS\tin\t[bowl]\nO\tbowl\nS\tcontains\t{tomato}\n//\n";

#[test]
fn a_side_output_of_the_last_unit_does_not_hide_the_tree() {
    let d = small(
        SIDE,
        r#"[{"label":"tomato","states":["whole"]},{"label":"knife","states":[]},{"label":"bowl","states":["empty"]}]"#,
    );
    let goal = [spec("tomato", &["mixed"], Some("bowl"))];
    let rates = d.rates(None);
    let a = d
        .schedule(
            &goal,
            &rates,
            &request("left-arm,right-arm", TreeChoice::Best),
        )
        .unwrap();
    // Before, the stir was taken as the bowl's maker for the chop, a
    // cycle, and the answer was "no agent can do 0 units".
    let p = planned(&a.outcome);
    assert!(p.proven);
    assert_eq!(p.schedule.slots.len(), 3);
    assert_valid(&p.schedule);
}

/// The least makespan of the trees listed, each scheduled alone (as
/// `--algorithm` does): the oracle of the walk over trees, apart from it.
fn best_of_given(d: &Dataset, goals: &[Goal], agents: &str, trees: &[&[u32]]) -> u64 {
    let rates = d.rates(None);
    trees
        .iter()
        .map(|t| {
            let units = t.iter().map(|&u| foon::UnitId(u)).collect();
            let a = d
                .schedule(goals, &rates, &request(agents, TreeChoice::Given(units)))
                .unwrap();
            let p = planned(&a.outcome);
            assert!(p.proven, "tree {t:?}");
            p.schedule.makespan
        })
        .min()
        .expect("a tree")
}

/// A dish stirred from three chopped foods or from one diced food, the
/// latter twice (a spoon aside, which no schedule sees). On two people
/// the three chops look soonest at any number of agents (30 s) but take
/// 60 s; the dice takes 45 s.
const TWO_WAYS: &str = "O\tp1\nS\twhole\nO\tknife\nM\tchop\nO\tp1\nS\tchopped\n//\n\
O\tp2\nS\twhole\nO\tknife\nM\tchop\nO\tp2\nS\tchopped\n//\n\
O\tp3\nS\twhole\nO\tknife\nM\tchop\nO\tp3\nS\tchopped\n//\n\
O\tp1\nS\tchopped\nO\tp2\nS\tchopped\nO\tp3\nS\tchopped\nM\tstir\nO\tdish\nS\tmixed\n//\n\
O\tq\nS\twhole\nO\tknife\nM\tdice\nO\tq\nS\tdiced\n//\n\
O\tq\nS\tdiced\nM\tstir\nO\tdish\nS\tmixed\n//\n\
O\tq\nS\tdiced\nO\tspoon\nM\tstir\nO\tdish\nS\tmixed\n//\n";

/// Makers of one shape are walked once (`shapes.rs`): the two stirs of
/// the diced food are; the stir of the chopped foods, of the same motion,
/// duration and output but other inputs, is not one of them.
#[test]
fn makers_of_other_inputs_are_not_taken_for_the_same_shape() {
    let d = small(
        TWO_WAYS,
        r#"[{"label":"p1","states":["whole"]},{"label":"p2","states":["whole"]},{"label":"p3","states":["whole"]},{"label":"q","states":["whole"]},{"label":"knife","states":[]},{"label":"spoon","states":[]}]"#,
    );
    let goal = [spec("dish", &["mixed"], None)];
    let agents = "person,person2";
    let best = d
        .schedule(&goal, &d.rates(None), &request(agents, TreeChoice::Best))
        .unwrap();
    let b = planned(&best.outcome);
    assert!(b.proven);
    assert_valid(&b.schedule);
    let oracle = best_of_given(&d, &goal, agents, &[&[0, 1, 2, 3], &[4, 5], &[4, 6]]);
    // dice 45 s, stir 30 s.
    assert_eq!(oracle, 75_000);
    assert_eq!(b.schedule.makespan, oracle);
}

/// A salad stirred in the bowl the tomato is placed into, or on a plate
/// no other unit handles: the bowl's stir waits for the placement.
const BOWL_OR_PLATE: &str = "O\ttomato\nS\twhole\nO\tknife\nM\tchop\nO\ttomato\nS\tchopped\n//\n\
O\ttomato\nS\tchopped\nO\tbowl\nS\tempty\nM\tpick-and-place\nO\ttomato\nS\tchopped\nS\tin\t[bowl]\n//\n\
O\tlettuce\nS\twhole\nO\tknife\nM\tchop\nO\tlettuce\nS\tchopped\n//\n\
O\tlettuce\nS\tchopped\nO\tbowl\nS\tempty\nM\tstir\nO\tsalad\nS\tmixed\n//\n\
O\tlettuce\nS\tchopped\nO\tplate\nS\tempty\nM\tstir\nO\tsalad\nS\tmixed\n//\n";

/// Two makers alike but for a container they handle (the bowl is a place
/// of the tree, the plate is not) are of two shapes.
#[test]
fn makers_that_handle_other_containers_are_not_taken_for_the_same_shape() {
    let d = small(
        BOWL_OR_PLATE,
        r#"[{"label":"tomato","states":["whole"]},{"label":"lettuce","states":["whole"]},{"label":"knife","states":[]},{"label":"bowl","states":["empty"]},{"label":"plate","states":["empty"]}]"#,
    );
    let meal = [
        spec("tomato", &["chopped"], Some("bowl")),
        spec("salad", &["mixed"], None),
    ];
    let agents = "person,person2";
    let best = d
        .schedule(&meal, &d.rates(None), &request(agents, TreeChoice::Best))
        .unwrap();
    let b = planned(&best.outcome);
    assert!(b.proven);
    assert_valid(&b.schedule);
    let oracle = best_of_given(&d, &meal, agents, &[&[0, 1, 2, 3], &[0, 1, 2, 4]]);
    // the chops side by side, then the plate's stir beside the placement.
    assert_eq!(oracle, 60_000);
    assert_eq!(b.schedule.makespan, oracle);
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA")]
fn greek_salad_on_two_arms() {
    let d = common::shared_dataset();
    let rates = d.rates(None);
    let goal = [Goal::Label("greek salad".into())];
    let mut req = request("left-arm,right-arm", TreeChoice::Best);
    req.nodes = 20_000;
    let a = d.schedule(&goal, &rates, &req).unwrap();
    let p = planned(&a.outcome);
    assert_valid(&p.schedule);
    // Proven over every tree within the budget: 800 s, the bound written
    // in docs/schedule.md (before the heads and tails over containers, the
    // search stopped at 820 s with a bound of 370 s).
    assert!(p.proven, "not proven: {} nodes", p.nodes);
    assert_eq!(p.schedule.makespan, 800_000);
    assert_eq!(p.lower_bound, p.schedule.makespan);
    // Two arms at once: shorter than the work done one unit after another.
    let work: u64 = p.schedule.slots.iter().map(|s| s.end - s.start).sum();
    assert!(p.schedule.makespan < work);
    let text = foon::print::schedule::text(&d.problem, &a);
    assert!(text.contains("lower bound"), "{text}");
    let svg = foon::print::schedule::svg(&d.problem, &a).unwrap();
    assert_eq!(
        svg.matches("class=\"slot\"").count(),
        p.schedule.slots.len()
    );
}

/// The walk over trees gives a maker first to the open object that can
/// be had latest, so that a partial tree holds the salad's spine early and
/// is cut high up: proven within 5,000 nodes (the last-opened-first walk
/// spent 58,268, and at 5,000 stopped at 715 s with a bound of 185 s).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA")]
fn greek_salad_on_a_robot_and_a_person_is_proven_in_few_nodes() {
    let d = common::shared_dataset();
    let rates = d.rates(None);
    let goal = [Goal::Label("greek salad".into())];
    let mut req = request("robot,person", TreeChoice::Best);
    req.nodes = 5_000;
    let a = d.schedule(&goal, &rates, &req).unwrap();
    let p = planned(&a.outcome);
    assert_valid(&p.schedule);
    assert!(p.proven, "not proven: {} nodes", p.nodes);
    assert_eq!(p.schedule.makespan, 400_000);
    assert_eq!(p.lower_bound, p.schedule.makespan);
}

#[test]
fn durations_are_read_to_the_millisecond_and_bad_ones_named_by_line() {
    let d =
        foon::formats::read_durations_str("# mine\nchop\t1.5\nstir\t0.0004\n", "d.txt").unwrap();
    assert_eq!(d.get("chop"), Some(1500));
    assert_eq!(d.get("stir"), Some(1), "at least a millisecond");
    for bad in [
        "chop\t0\n",
        "chop\t-3\n",
        "chop\tsoon\n",
        "chop\n",
        "chop\t2e6\n",
    ] {
        let e = foon::formats::read_durations_str(bad, "d.txt")
            .unwrap_err()
            .to_string();
        assert!(e.contains("d.txt:1"), "{bad:?}: {e}");
    }
}

#[test]
fn the_command_refuses_a_bad_duration_list_with_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let list = dir.path().join("durations.txt");
    std::fs::write(&list, "chop\t30\nstir\tlong\n").unwrap();
    let foon_file = dir.path().join("stew.txt");
    std::fs::write(&foon_file, STEW).unwrap();
    let kitchen = dir.path().join("kitchen.json");
    std::fs::write(
        &kitchen,
        r#"[{"label":"potato","states":["whole"]},{"label":"carrot","states":["whole"]},{"label":"knife","states":[]}]"#,
    )
    .unwrap();
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(["schedule", "--foon"])
            .arg(&foon_file)
            .arg("--kitchen")
            .arg(&kitchen)
            .args([
                "--goal-json",
                r#"{"label":"stew","states":["cooked"],"ingredients":[],"container":null}"#,
            ])
            .args(extra)
            .output()
            .unwrap()
    };
    let bad = run(&["--durations", list.to_str().unwrap()]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(err.contains("durations.txt:2"), "{err}");
    // A motion on two lines, as a prices list refuses a thing priced twice
    // (issue 27: the last line won, silently).
    let twice = dir.path().join("twice.txt");
    std::fs::write(&twice, "chop\t30\nstir\t20\n Chop \t40\n").unwrap();
    let bad = run(&["--durations", twice.to_str().unwrap()]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("twice.txt:3: `chop` has a duration already, on line 1"),
        "{err}"
    );
    let good = run(&["--agents", "left-arm,right-arm", "--format", "json"]);
    assert_eq!(
        good.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&good.stderr)
    );
    let j: serde_json::Value = serde_json::from_slice(&good.stdout).unwrap();
    assert_eq!(j["outcome"], "scheduled");
    assert_eq!(j["proven"], true);
    // Two robot arms: chop 60 s side by side, then stir 60 s.
    assert_eq!(j["makespan"], 120.0);
    let bt = std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["export", "bt", "--foon"])
        .arg(&foon_file)
        .arg("--kitchen")
        .arg(&kitchen)
        .args([
            "--goal-json",
            r#"{"label":"stew","states":["cooked"],"ingredients":[],"container":null}"#,
            "-a",
            "ids",
        ])
        .output()
        .unwrap();
    let xml = String::from_utf8(bt.stdout).unwrap();
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    assert_eq!(doc.root_element().attribute("BTCPP_format"), Some("4"));
    let units = doc
        .descendants()
        .filter(|n| n.has_tag_name("FoonUnit"))
        .count();
    assert!(units >= 2, "{xml}");
}

#[test]
fn the_human_steps_answer_is_scheduled_with_its_assignment() {
    let d = small(
        STEW,
        r#"[{"label":"potato","states":["whole"]},{"label":"carrot","states":["whole"]},{"label":"knife","states":[]}]"#,
    );
    let goal = [spec("stew", &["cooked"], None)];
    let rates = d.rates(None);
    let plan = d.human_steps(&goal, &rates, 1).unwrap();
    let (a, _) = plan.last().expect("an answer");
    assert_eq!(
        a.human.len(),
        1,
        "a person's rate (1.0) beats the robot's (0.9)"
    );
    let mut req = request("robot,person", TreeChoice::Given(a.units.clone()));
    req.human = Some(a.human.clone());
    let s = d.schedule(&goal, &rates, &req).unwrap();
    let p = planned(&s.outcome);
    assert!(p.proven);
    for slot in &p.schedule.slots {
        let by_person = s.agents[slot.agent].name == "person";
        assert_eq!(
            by_person,
            a.human.contains(&slot.unit),
            "unit {}",
            slot.unit.0
        );
    }
    // The schedule's probability is the assignment's.
    assert!((p.schedule.probability - a.probability).abs() < 1e-12);
}

/// A hostile pass (issue 27): 500 agents ran past a minute within the node
/// budget, and `--max-nodes` took any number; both are refused at once.
#[test]
fn too_many_agents_or_nodes_are_refused_at_once() {
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(["schedule", "--goal", "tomato salad"])
            .args(extra)
            .output()
            .unwrap()
    };
    let many: Vec<String> = (0..500).map(|i| format!("r{i}")).collect();
    let o = run(&["--agents", &many.join(",")]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&o.stderr),
        "error: --agents names 500 agents: at most 8\n"
    );
    let o = run(&["--max-nodes", "18446744073709551615"]);
    assert_eq!(o.status.code(), Some(2));
    let long = "r".repeat(5000);
    let o = run(&["--agents", &format!("{long},{long}")]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        o.stderr.len() < 200,
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The stew FOON and its kitchen written in `dir`, as `foon schedule`
/// reads them: the arguments that name them and the goal.
fn stew_args(dir: &std::path::Path) -> Vec<String> {
    let foon_file = dir.join("stew.txt");
    std::fs::write(&foon_file, STEW).unwrap();
    let kitchen = dir.join("kitchen.json");
    std::fs::write(
        &kitchen,
        r#"[{"label":"potato","states":["whole"]},{"label":"carrot","states":["whole"]},{"label":"knife","states":[]}]"#,
    )
    .unwrap();
    vec![
        "schedule".into(),
        "--foon".into(),
        foon_file.to_str().unwrap().into(),
        "--kitchen".into(),
        kitchen.to_str().unwrap().into(),
        "--goal-json".into(),
        r#"{"label":"stew","states":["cooked"],"ingredients":[],"container":null}"#.into(),
    ]
}

/// A hostile pass: two `--durations` lists for one agent, the later one
/// silently winning where both name a motion; now a usage error naming
/// both files (and so for two lists for every agent).
#[test]
fn two_duration_lists_for_one_agent_are_refused_naming_both() {
    let dir = tempfile::tempdir().unwrap();
    let args = stew_args(dir.path());
    let fast = dir.path().join("fast.txt");
    let slow = dir.path().join("slow.txt");
    std::fs::write(&fast, "chop\t10\n").unwrap();
    std::fs::write(&slow, "chop\t90\n").unwrap();
    let run = |extra: &[String]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
            .args(&args)
            .args(["--agents", "robot,person"])
            .args(extra)
            .output()
            .unwrap()
    };
    let (f, s) = (fast.to_str().unwrap(), slow.to_str().unwrap());
    for extra in [
        vec![
            "--durations".into(),
            format!("robot={f}"),
            "--durations".into(),
            format!("robot={s}"),
        ],
        vec![
            "--durations".into(),
            f.to_string(),
            "--durations".into(),
            s.to_string(),
        ],
    ] {
        let o = run(&extra);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains("fast.txt") && err.contains("slow.txt") && err.contains("two lists"),
            "{err}"
        );
    }
    // One list for every agent and one for the robot: the robot's wins
    // there, as before.
    let o = run(&[
        "--durations".into(),
        f.to_string(),
        "--durations".into(),
        format!("robot={s}"),
        "--format".into(),
        "json".into(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Ctrl-C in a long schedule: the best schedule found is printed, marked
/// not proven because the search was interrupted (it used to say the
/// budget ran out), and the status is 130.
#[cfg(unix)]
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA")]
fn ctrl_c_during_a_schedule_says_it_was_interrupted() {
    use std::process::{Command, Stdio};
    let data = std::env::var("FOON_DATA").unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["schedule", "--data", &data, "--goal", "beef stroganoff"])
        .args(["--agents", "left-arm,right-arm", "--max-nodes", "100000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let (text, err) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(130), "{text}\n{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(text.contains("interrupted"), "{text}");
    assert!(!text.contains("budget"), "{text}");
}

/// The same through the library, with a deadline (as `foon serve` gives
/// each request): the answer says it was interrupted, in text and JSON.
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA")]
fn a_schedule_stopped_by_its_deadline_says_it_was_interrupted() {
    let d = common::shared_dataset();
    let rates = d.rates(None);
    let goal = [Goal::Label("beef stroganoff".into())];
    let req = request("left-arm,right-arm", TreeChoice::Best);
    let a = foon::interrupt::with_deadline(std::time::Instant::now(), || {
        d.schedule(&goal, &rates, &req).unwrap()
    });
    assert!(a.interrupted);
    let text = foon::print::schedule::text(&d.problem, &a);
    assert!(text.contains("interrupted"), "{text}");
    assert!(!text.contains("budget"), "{text}");
    assert!(foon::print::schedule::json(&d.problem, &a).interrupted);
    // Not stopped: not interrupted.
    let a = d
        .schedule(&[Goal::Label("macaroni".into())], &rates, &req)
        .unwrap();
    assert!(!a.interrupted && planned(&a.outcome).proven);
}

/// A chain of `n` chops, x0 (in the kitchen) to x`n`.
fn chain(n: usize) -> Dataset {
    let mut t = String::new();
    for i in 0..n {
        t.push_str(&format!(
            "O\tx{i}\nS\traw\nM\tchop\nO\tx{}\nS\traw\n//\n",
            i + 1
        ));
    }
    small(&t, r#"[{"label":"x0","states":["raw"]}]"#)
}

/// The walk over trees and the search over start orders go one call
/// deeper per unit: at the bound (1,000 units, docs/limits.md) a debug
/// build stays within a thread's default 2 MiB stack; one more unit is
/// refused.
#[test]
fn a_chain_of_a_thousand_units_fits_a_two_mib_thread_stack() {
    let t = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(|| {
            let d = chain(1_000);
            let rates = d.rates(None);
            let goal = [spec("x1000", &["raw"], None)];
            let req = request("left-arm,right-arm", TreeChoice::Best);
            let a = d.schedule(&goal, &rates, &req).unwrap();
            let p = planned(&a.outcome);
            assert!(p.proven);
            assert_eq!(p.schedule.slots.len(), 1_000);
            // 60 s a chop on a robot, one after another.
            assert_eq!(p.schedule.makespan, 60_000_000);
            let d = chain(1_001);
            let goal = [spec("x1001", &["raw"], None)];
            assert!(d.schedule(&goal, &rates, &req).is_err());
        })
        .unwrap();
    t.join().expect("no overflow");
}
