//! Hostile inputs for the algorithms: deep or huge branch-and-bound
//! searches, a cyclic FOON on which the paper's IDS was quadratic, a unit of
//! very many inputs, and drawing large pieces of a FOON.
//!
//! Timing bounds here are generous (far above what the fixed code takes,
//! far below what the old code took); where a count of work is at hand, it
//! is asserted instead.

// Section 1, the hitting-set search against every subset and on a small
// stack, moved into the crate: src/search/exact/hitting_set.rs, `mod
// against_every_subset`.

// ---------------------------------------------------------------------------
// 2. A cyclic FOON: every object made only by units that need others.

use foon::Reachability;
use foon::{Algorithm, ObjectSpec, Problem};
use foon::{Mode, Retrieval};
use foon::{formats::SuccessRates, formats::Utensils, formats::read_foon_str};
use std::time::{Duration, Instant};

/// `n` objects `o0..`, each made by three units, each of which needs two
/// objects picked at random: a tangle of cycles that no kitchen enters.
fn cyclic(n: usize) -> String {
    let mut x: u64 = 1;
    let mut pick = || {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (x >> 33) as usize % n
    };
    let mut t = String::with_capacity(n * 3 * 50);
    for i in 0..n {
        for _ in 0..3 {
            let (a, b) = (pick(), pick());
            t.push_str(&format!(
                "O\to{a}\nS\tdone\nO\to{b}\nS\tdone\nM\tm\nO\to{i}\nS\tdone\n//\n"
            ));
        }
    }
    t
}

fn done(label: &str) -> ObjectSpec {
    ObjectSpec {
        label: label.into(),
        states: vec!["done".into()],
        ..Default::default()
    }
}

fn cyclic_problem(n: usize) -> (Problem, foon::ObjId) {
    let foon = read_foon_str(&cyclic(n), "cyclic.txt").unwrap();
    let p = Problem::new(foon, &[], &Utensils::default(), &SuccessRates::default());
    let goal = p.foon.find_spec(&done("o5")).unwrap();
    (p, goal)
}

/// The paper's IDS took 37 s on this FOON (release build), its passes
/// re-expanding objects each time they were met shallower; one walk takes
/// a tenth of a second (release; about 1 s in a debug build).
#[test]
fn the_papers_ids_on_a_cyclic_foon_of_20000_objects_is_fast() {
    let (p, goal) = cyclic_problem(20_000);
    assert_eq!(p.foon.units().len(), 60_000);
    let linear = linear_pass(&p);
    let start = Instant::now();
    let found = foon::paper(&p, goal, Algorithm::Ids);
    let took = start.elapsed();
    assert!(took < linear * 100, "{took:?}, a linear pass {linear:?}");
    // Every object the goal leads to needs a unit: one unit per object
    // met (its first candidate), and a bound one deeper than the deepest.
    let depth = found.depth.unwrap();
    assert!(depth > 10, "{depth}");
    let units = &found.tree.units;
    let distinct: std::collections::HashSet<_> = units.iter().collect();
    assert_eq!(distinct.len(), units.len());
    for &u in units {
        let made = p.foon.outputs(u)[0];
        assert_eq!(p.foon.producers(made)[0], u, "the first candidate");
    }
    assert!(!found.tree.check(&p).is_executable());
}

/// Every algorithm, in both modes, on the same FOON: the sound and exact
/// searches answer "cannot be made" (with the reason), the paper's return
/// their trees. All of it took about 40 s (the IDS); now well under 1 s in
/// a release build.
#[test]
fn every_algorithm_on_a_cyclic_foon_of_20000_objects_is_fast() {
    let (p, goal) = cyclic_problem(20_000);
    let reach = Reachability::compute(&p);
    let linear = linear_pass(&p);
    let start = Instant::now();
    for mode in [Mode::Paper, Mode::Sound] {
        for &alg in &Algorithm::DEFAULT {
            match foon::retrieve(&p, &reach, goal, alg, mode, None) {
                Retrieval::Tree(found) => {
                    assert!(mode == Mode::Paper && alg.is_paper(), "{alg} {mode:?}");
                    assert!(!found.tree.units.is_empty());
                }
                Retrieval::CannotMake(why) => {
                    assert!(!(mode == Mode::Paper && alg.is_paper()), "{alg} {mode:?}");
                    assert_eq!(why.goal, goal);
                }
            }
        }
    }
    // Ten algorithm-mode pairs.
    let took = start.elapsed();
    assert!(took < linear * 1000, "{took:?}, a linear pass {linear:?}");
}

/// The time of one pass over `p` that is linear in its size (reachability
/// from the kitchen, five times, the least kept), and at least 20 ms: the
/// yardstick the searches on the cyclic FOON are measured against, so that
/// a loaded host slows both alike. The quadratic searches took thousands
/// of such passes.
fn linear_pass(p: &Problem) -> Duration {
    (0..5)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(Reachability::compute(p));
            start.elapsed()
        })
        .min()
        .unwrap()
        .max(Duration::from_millis(20))
}

/// Below the size at which kitchen additions are no longer sought (5 000
/// relevant units), the same tangle made the sound searches look for the
/// fewest additions for minutes (over 100 s in a release build, 1 600
/// objects, 4 800 units): the search for them now gives up after a budget
/// of work, about a tenth of a second.
#[test]
fn cannot_be_made_on_a_tangle_of_4800_units_gives_up_on_additions_early() {
    let (p, goal) = cyclic_problem(1_600);
    let reach = Reachability::compute(&p);
    let Retrieval::CannotMake(why) =
        foon::retrieve(&p, &reach, goal, Algorithm::Ids, Mode::Sound, None)
    else {
        panic!("nothing can be made from an empty kitchen");
    };
    // The budget of work is what is asserted: the additions were given up.
    assert!(why.additions.is_none(), "too costly to find: not sought");
    assert!(!why.blockers.is_empty());
}

/// A goal whose smallest tree is a minimum vertex cover of a random graph
/// (200 vertices, 600 edges): the goal needs one object per edge, each made
/// from either end's vertex object, each vertex made from the kitchen. The
/// exact searches' branch and bound runs for hours on it.
#[cfg(unix)]
fn vertex_cover(dir: &std::path::Path) {
    let (nv, m) = (200usize, 600usize);
    let mut x: u64 = 7;
    let mut pick = || {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (x >> 33) as usize % nv
    };
    let mut edges = std::collections::BTreeSet::new();
    while edges.len() < m {
        let (a, b) = (pick(), pick());
        if a != b {
            edges.insert((a.min(b), a.max(b)));
        }
    }
    let mut t = String::new();
    for i in 0..nv {
        t.push_str(&format!("O\tk\nS\tfresh\nM\tprep\nO\tv{i}\nS\tready\n//\n"));
    }
    for (k, &(a, b)) in edges.iter().enumerate() {
        for v in [a, b] {
            t.push_str(&format!(
                "O\tv{v}\nS\tready\nM\tjoin\nO\te{k}\nS\tready\n//\n"
            ));
        }
    }
    for k in 0..m {
        t.push_str(&format!("O\te{k}\nS\tready\n"));
    }
    t.push_str("M\tserve\nO\tgoal\nS\tdone\n//\n");
    std::fs::write(dir.join("FOON.txt"), t).unwrap();
    std::fs::write(
        dir.join("kitchen.json"),
        r#"[{"label":"k","states":["fresh"]}]"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("goal_nodes.json"),
        r#"[{"label":"goal","states":["done"]}]"#,
    )
    .unwrap();
    std::fs::write(dir.join("motion.txt"), "").unwrap();
    std::fs::write(dir.join("utensils.txt"), "").unwrap();
}

/// Sends SIGINT to a command `after` it started and returns its exit
/// status, its stderr and how long it took to end after the signal; kills
/// it (and fails) if it is still running 30 s later.
#[cfg(unix)]
fn interrupt(
    args: &[&str],
    dir: &std::path::Path,
    after: Duration,
) -> (Option<i32>, String, Duration) {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(after);
    assert!(
        child.try_wait().unwrap().is_none(),
        "the command ended before it was interrupted"
    );
    let sent = Instant::now();
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    while child.try_wait().unwrap().is_none() {
        if sent.elapsed() > Duration::from_secs(30) {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("still running 30 s after Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let took = sent.elapsed();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        took,
    )
}

/// Ctrl-C in the middle of one long search of an experiment: the search
/// polls the flag, the experiment prints the goals done (none) and exits
/// with 130 at once (a few milliseconds; the target is 0.5 s). It used to
/// wait for the search to end, here for hours.
#[cfg(unix)]
#[test]
fn ctrl_c_stops_a_long_exact_search_in_an_experiment_at_once() {
    let t = tempfile::tempdir().unwrap();
    vertex_cover(t.path());
    for alg in ["optimal", "max-success"] {
        let (code, err, took) = interrupt(
            &[
                "experiment",
                "--data",
                ".",
                "--algorithms",
                &format!("ids,{alg}"),
            ],
            t.path(),
            Duration::from_millis(1500),
        );
        assert_eq!(code, Some(130), "{err}");
        assert!(err.contains("interrupted: 0 of 1 goal done"), "{err}");
        assert!(took < Duration::from_secs(5), "{alg}: {took:?}");
    }
}

/// `foon search` is not polling: Ctrl-C ends it at once, with 130.
#[cfg(unix)]
#[test]
fn ctrl_c_stops_a_long_search_command_at_once() {
    let t = tempfile::tempdir().unwrap();
    vertex_cover(t.path());
    let goal = r#"{"label":"goal","states":["done"]}"#;
    let (code, err, took) = interrupt(
        &[
            "search",
            "--data",
            ".",
            "--goal-json",
            goal,
            "-a",
            "optimal",
        ],
        t.path(),
        Duration::from_millis(1500),
    );
    assert_eq!(code, Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(took < Duration::from_secs(5), "{took:?}");
}

// ---------------------------------------------------------------------------
// 3. One very wide unit.

/// One unit of `n` inputs `x0..` (with `extra` lines before the motion),
/// making a batter.
fn wide(n: usize, extra: &str) -> String {
    let mut t = String::with_capacity(n * 16 + extra.len() + 40);
    for i in 0..n {
        t.push_str(&format!("O\tx{i}\nS\traw\n"));
    }
    t.push_str(extra);
    t.push_str("M\tmix\nO\tbatter\nS\tmixed\n//\n");
    t
}

/// The required inputs of a unit of 200 000 inputs: each input used to be
/// looked for among those kept so far, 0.2 s at 25 000 inputs, 3.2 s at
/// 100 000 (release; 3M never finished); now a mark per object.
#[test]
fn the_required_inputs_of_a_unit_of_200000_inputs_take_linear_time() {
    let n = 200_000;
    let foon = read_foon_str(&wide(n, ""), "wide.txt").unwrap();
    let start = Instant::now();
    let p = Problem::new(foon, &[], &Utensils::default(), &SuccessRates::default());
    let took = start.elapsed();
    assert_eq!(p.required(foon::UnitId(0)).len(), n);
    assert!(took < Duration::from_secs(10), "{took:?}");
}

/// In a wide unit (looked up in a table rather than scanned), duplicates
/// still count once and a utensil holding the one ingredient that is also
/// an input `in` it is still not required, exactly as in a small unit.
#[test]
fn a_wide_unit_follows_the_rules_of_required_inputs() {
    let held = "O\tbowl\nS\tcontains\t{onion}\nO\tonion\nS\tchopped\nS\tin\t[bowl]\n\
                O\tcup\nS\tcontains\t{salt}\nO\tsalt\nS\tin\t[bowl]\n\
                O\tx3\nS\traw\nO\tx1\nS\traw\n";
    let utensils = foon::formats::read_utensils_str("bowl\ncup\n", "u.txt").unwrap();
    for n in [4, 40] {
        let foon = read_foon_str(&wide(n, held), "wide.txt").unwrap();
        let p = Problem::new(foon, &[], &utensils, &SuccessRates::default());
        let required: Vec<String> = p
            .required(foon::UnitId(0))
            .iter()
            .map(|&o| p.foon.describe(o))
            .collect();
        let mut want: Vec<String> = (0..n).map(|i| format!("x{i} (raw)")).collect();
        want.push("onion (chopped; in [bowl])".into());
        // The salt is in a bowl, not in the cup: the cup stays.
        want.push("cup (contains {salt})".into());
        want.push("salt (in [bowl])".into());
        assert_eq!(required, want, "{n} inputs");
    }
}

/// One unit of a million inputs piped in under `--memory-limit 100`: the
/// memory in use is looked at every megabyte of text, so reading stops
/// near the limit, where it used to be looked at every 16 384 units only
/// and the unit was read whole (1 135 MiB for 3M inputs).
#[cfg(unix)]
#[test]
fn a_wide_unit_piped_in_stops_at_the_memory_limit() {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let t = tempfile::tempdir().unwrap();
    std::fs::write(t.path().join("k.json"), "[]").unwrap();
    std::fs::write(t.path().join("none.txt"), "").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args([
            "search",
            "--foon",
            "/dev/stdin",
            "--kitchen",
            "k.json",
            "--motions",
            "none.txt",
            "--utensils",
            "none.txt",
            "--goal-json",
            r#"{"label":"batter","states":["mixed"]}"#,
            "--paper",
            "--memory-limit",
            "100",
        ])
        .current_dir(t.path())
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let text = wide(1_000_000, "");
    let mut stdin = child.stdin.take().unwrap();
    // The reader may stop before it has all of it: a broken pipe is fine.
    let _ = stdin.write_all(text.as_bytes());
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("reading stopped"), "{err}");
    let mb: f64 = err
        .split(" MiB in use")
        .next()
        .and_then(|s| s.rsplit(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    assert!(mb < 130.0, "{mb} MB in use when reading stopped");
}

// ---------------------------------------------------------------------------
// 4. Drawing large pieces of a FOON.

// The picture of a 10 000-unit chain sharing a tool and the layout of two
// wide layers: moved into the crate, src/emit/picture/mod.rs, `mod
// large_pieces`.

/// A deadline (`interrupt::with_deadline`, as `foon serve` gives each
/// search its time limit) stops a long exact search on its thread as
/// Ctrl-C does, and only there: the server's search past its time used to
/// keep its core until it ended, hours later on this goal.
#[cfg(unix)]
#[test]
fn a_deadline_stops_a_long_exact_search_on_its_thread_only() {
    let t = tempfile::tempdir().unwrap();
    vertex_cover(t.path());
    let d = foon::Dataset::load_dir(t.path()).unwrap();
    let goal = d.problem.foon.find_spec(&done("goal")).unwrap();
    let (send, receive) = std::sync::mpsc::channel();
    let worker = std::thread::spawn(move || {
        let reach = Reachability::compute(&d.problem);
        let start = Instant::now();
        let r = foon::interrupt::with_deadline(start + Duration::from_millis(300), || {
            foon::try_retrieve(
                &d.problem,
                &reach,
                goal,
                Algorithm::Optimal,
                Mode::Sound,
                None,
            )
        });
        let _ = send.send((r.is_err(), start.elapsed(), foon::interrupt::requested()));
    });
    assert!(!foon::interrupt::requested(), "another thread's deadline");
    let (stopped, took, after) = receive
        .recv_timeout(Duration::from_secs(60))
        .expect("the search stops at its deadline");
    worker.join().unwrap();
    assert!(stopped, "the search ended with an answer");
    assert!(!after, "the deadline ends with its closure");
    assert!(took < Duration::from_secs(30), "{took:?}");
}

/// "Cannot be made" for a unit of 100,000 missing inputs: each end was
/// looked for among the chains' targets, and each input among those kept,
/// 2.8 s at 40,000 inputs and past 20 s at 200,000 in a release build; now
/// marks and sets.
#[test]
fn cannot_be_made_for_a_unit_of_100000_missing_inputs_takes_linear_time() {
    let n = 100_000;
    let foon = read_foon_str(&wide(n, ""), "wide.txt").unwrap();
    let p = Problem::new(foon, &[], &Utensils::default(), &SuccessRates::default());
    let batter = ObjectSpec {
        label: "batter".into(),
        states: vec!["mixed".into()],
        ..Default::default()
    };
    let goal = p.foon.find_spec(&batter).unwrap();
    let reach = Reachability::compute(&p);
    let start = Instant::now();
    let Retrieval::CannotMake(why) =
        foon::retrieve(&p, &reach, goal, Algorithm::Ids, Mode::Sound, None)
    else {
        panic!("nothing can be made from an empty kitchen");
    };
    let took = start.elapsed();
    assert_eq!(why.blockers.len(), n, "each input is a blocker");
    assert!(took < Duration::from_secs(20), "{took:?}");
}

/// A budget of a billion human steps: the sweep stops where no larger
/// budget can change the answer (the goal's relaxed task has no more units
/// to hand a person), instead of an answer per budget (56 GB asked of the
/// allocator, and an abort).
#[test]
fn a_huge_human_budget_costs_what_the_task_does() {
    let d = foon::Dataset::example();
    let rates = d.rates(None);
    let goal = foon::Goal::from("tomato salad");
    let small = d
        .human_steps(std::slice::from_ref(&goal), &rates, 3)
        .unwrap();
    let huge = d.human_steps(&[goal], &rates, 1_000_000_000).unwrap();
    let (Some(a), Some(b)) = (small.last(), huge.last()) else {
        panic!("tomato salad can be made")
    };
    let foon::HumanOutcome::Sweep(all) = &huge.outcome else {
        unreachable!()
    };
    assert!(
        all.len() <= d.problem.foon.units().len() + 1,
        "{}",
        all.len()
    );
    assert!(b.0.probability >= a.0.probability);
    assert_eq!(huge.max_human, 1_000_000_000);
}

/// `shop` on a set cover (40 intermediates, each made by 20 units from 3 of
/// 60 raw objects; an empty kitchen): the exact search for the cheapest
/// list ran for more than five minutes; past its budget of work it now
/// answers with the cheapest list it found, marked as not proven, whose
/// tree runs.
#[test]
fn shop_on_a_set_cover_settles_for_its_best_list_after_a_budget() {
    let mut x: u64 = 11;
    let mut pick = |n: u64| {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (x >> 33) % n
    };
    let mut t = String::new();
    for mid in 0..40 {
        for _ in 0..20 {
            t.push_str("//\n");
            for _ in 0..3 {
                t.push_str(&format!("O\traw{}\nS\tfresh\n", pick(60)));
            }
            t.push_str(&format!("M\tmix\nO\tmid{mid}\nS\tmixed\n"));
        }
    }
    t.push_str("//\n");
    for mid in 0..40 {
        t.push_str(&format!("O\tmid{mid}\nS\tmixed\n"));
    }
    t.push_str("M\tserve\nO\tfinal dish\nS\tserved\n//\n");
    let d = foon::Dataset::load(&foon::Inputs {
        foon: vec![foon::Input::text("cover.txt", t)],
        kitchen: Some(foon::Input::text("kitchen.json", "[]")),
        goals: Some(foon::Input::text("goals.json", "[]")),
        motions: Some(foon::Input::text("motion.txt", "")),
        utensils: Some(foon::Input::text("utensils.txt", "")),
        ..foon::Inputs::default()
    })
    .unwrap();
    let start = Instant::now();
    let list = d
        .shop(&[foon::Goal::from("final dish")], &Default::default())
        .unwrap();
    let took = start.elapsed();
    let foon::Shopping::Buy(b) = &list.shopping else {
        panic!("raw objects can be bought: {:?}", list.shopping)
    };
    assert!(!b.proven, "a list of {} proven cheapest", b.buy.len());
    assert!(list.verdict.as_ref().unwrap().is_executable());
    assert!(took < Duration::from_secs(60), "{took:?}");
}
