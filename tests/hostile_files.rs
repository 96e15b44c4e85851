//! Hostile tests of what the command writes: standard output closed early
//! or full, file names made from odd goal labels, files written over
//! (modes, symlinks), the PDDL pair and the generator's directory, and
//! interruptions (Ctrl-C and SIGKILL) at random moments of every writing
//! command. Issue 11.

mod hostile_util;

use hostile_util::{Bounds, EXAMPLE, run, run_in};
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const FOON: &str = env!("CARGO_BIN_EXE_foon");

fn example(file: &str) -> String {
    format!("{EXAMPLE}/{file}")
}

/// Every command, with arguments that make it print something on standard
/// output; files it writes go under `dir`.
fn every_command(dir: &Path) -> Vec<Vec<String>> {
    let d = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let plan = d("sas_plan");
    std::fs::write(&plan, "; cost = 0 (unit cost)\n").unwrap();
    let strs = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        strs(&["search", "--goal", "lemonade"]),
        strs(&["search", "--goal", "lemonade", "--format", "svg"]),
        strs(&["search", "--goal", "pancake"]),
        strs(&["experiment"]),
        strs(&["experiment", "--json"]),
        strs(&["merge", &example("foon.txt"), "--out", &d("merged.txt")]),
        strs(&["convert", &example("foon.txt")]),
        strs(&["stats", &example("foon.txt")]),
        strs(&["stats", &example("foon.txt"), "--json"]),
        strs(&["lint", &example("foon.txt")]),
        strs(&["draw"]),
        strs(&["draw", "--format", "dot"]),
        strs(&["export", "pddl", "--goal", "lemonade", "--out", &d("pddl")]),
        strs(&["check", "--goal", "lemonade", "--plan", &plan]),
        strs(&["generate", "--units", "10", "--out", &d("gen")]),
        strs(&["shape"]),
        // clap's own printing, which dropped a failure and ended with 0.
        strs(&["--help"]),
        strs(&["search", "--help"]),
        strs(&["--version"]),
    ]
}

/// Waits for `child` under a time bound; its exit status and standard
/// error.
fn finish(mut child: Child, what: &str) -> (Option<i32>, String) {
    let mut err = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("{what}: still running after 30 s");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    (status.code(), reader.join().unwrap())
}

fn spawn(args: &[String], stdout: Stdio) -> Child {
    Command::new(FOON)
        .args(args)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn assert_quiet_success(code: Option<i32>, err: &str, what: &str) {
    assert!(!err.contains("panicked"), "{what}: panic: {err}");
    assert_eq!(code, Some(0), "{what}: {err}");
    assert!(
        !err.contains("error") && !err.contains("Broken pipe"),
        "{what}: a closed pipe is not an error: {err}"
    );
}

/// `foon X | head -1` for every command: the reader takes one line and
/// goes; the command ends quietly with status 0 (it used to panic in
/// `print!`, status 101).
#[test]
fn every_command_piped_into_head_1_ends_quietly() {
    let t = tempfile::tempdir().unwrap();
    for args in every_command(t.path()) {
        let what = args.join(" ");
        let mut child = spawn(&args, Stdio::piped());
        let mut out = BufReader::new(child.stdout.take().unwrap());
        let mut first = String::new();
        let _ = out.read_line(&mut first);
        drop(out);
        let (code, err) = finish(child, &what);
        // A small output may have gone whole into the pipe before the
        // reader left: then the command ends with its own status.
        let code = if code == Some(no_status(&args)) {
            Some(0)
        } else {
            code
        };
        assert_quiet_success(code, &err, &what);
    }
}

/// The status of a command whose answer is "no" (a goal that cannot be
/// made, a plan that does not run), 0 for the others.
fn no_status(args: &[String]) -> i32 {
    let no = args.iter().any(|a| a == "pancake") || args[0] == "check";
    i32::from(no)
}

/// The same with the pipe closed before the command writes anything, so
/// that every command meets the broken pipe on its first write (`| head
/// -1` may close after a small output was already taken whole).
#[test]
fn every_command_into_a_closed_pipe_ends_quietly() {
    let t = tempfile::tempdir().unwrap();
    for args in every_command(t.path()) {
        let what = args.join(" ");
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let child = spawn(&args, Stdio::from(writer));
        let (code, err) = finish(child, &what);
        assert_quiet_success(code, &err, &what);
    }
}

/// A large output cut after its first line: the command is still writing
/// when the reader goes.
#[test]
fn a_large_conversion_cut_after_one_line_ends_quietly() {
    let t = tempfile::tempdir().unwrap();
    let g = t.path().join("g");
    run(
        &["generate", "--units", "3000", "--out", g.to_str().unwrap()],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    let foon_txt = g.join("FOON.txt").to_str().unwrap().to_string();
    for args in [
        vec!["convert".to_string(), foon_txt.clone()],
        vec![
            "convert".to_string(),
            foon_txt.clone(),
            "--to".into(),
            "json".into(),
        ],
        vec!["stats".to_string(), foon_txt.clone(), "--json".into()],
    ] {
        let what = args.join(" ");
        let mut child = spawn(&args, Stdio::piped());
        let mut out = BufReader::new(child.stdout.take().unwrap());
        let mut first = String::new();
        out.read_line(&mut first).unwrap();
        assert!(!first.is_empty(), "{what}");
        drop(out);
        let (code, err) = finish(child, &what);
        assert_quiet_success(code, &err, &what);
    }
}

/// `foon X > /dev/full` for every command: an error naming standard
/// output, status 2, no panic.
#[test]
fn every_command_into_a_full_disk_is_an_error_naming_standard_output() {
    let t = tempfile::tempdir().unwrap();
    for args in every_command(t.path()) {
        let what = args.join(" ");
        let full = std::fs::File::create("/dev/full").unwrap();
        let child = spawn(&args, Stdio::from(full));
        let (code, err) = finish(child, &what);
        assert!(!err.contains("panicked"), "{what}: panic: {err}");
        assert_eq!(code, Some(2), "{what}: {err}");
        assert!(
            err.lines()
                .any(|l| l.starts_with("error: standard output: ")),
            "{what}: {err}"
        );
    }
}

/// Warnings, notes and errors on a full standard error: no panic, the
/// status is the command's own.
#[test]
fn a_full_standard_error_loses_the_words_but_not_the_status() {
    let t = tempfile::tempdir().unwrap();
    let motions = t.path().join("motions.txt");
    std::fs::write(&motions, "").unwrap();
    let cases: Vec<(Vec<&str>, i32)> = vec![
        // A warning: every motion is missing from the motion list.
        (vec!["draw", "--motions", motions.to_str().unwrap()], 0),
        // An error.
        (vec!["search", "--goal", "no such dish"], 2),
        // "Cannot be made", told on standard error with --format svg.
        (vec!["search", "--goal", "pancake", "--format", "svg"], 1),
    ];
    for (args, want) in cases {
        let full = std::fs::File::create("/dev/full").unwrap();
        let status = Command::new(FOON)
            .args(&args)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::from(full))
            .status()
            .unwrap();
        assert_eq!(status.code(), Some(want), "{args:?}");
    }
}

/// A generated FOON of `units` units in `dir/g` (FOON.txt, kitchen.json,
/// goal_nodes.json, motion.txt, utensils.txt).
fn generated(dir: &Path, units: usize) -> std::path::PathBuf {
    let g = dir.join("g");
    run(
        &[
            "generate",
            "--units",
            &units.to_string(),
            "--out",
            g.to_str().unwrap(),
        ],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    g
}

/// Entries of `dir` that are temporary files (hidden, as every temporary
/// file foon has written is).
fn temporaries(dir: &Path) -> Vec<String> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    entries
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect()
}

fn signal(child: &Child, sig: i32) {
    // SAFETY: a signal to our own child.
    unsafe {
        libc::kill(child.id() as libc::pid_t, sig);
    }
}

/// Ctrl-C while `merge` writes its output: the temporary file goes too
/// (it used to stay, 212 MB for a 1M-unit FOON), the output is the old
/// one, the status 130.
#[test]
fn ctrl_c_during_the_write_of_merge_leaves_no_temporary_file() {
    let t = tempfile::tempdir().unwrap();
    let g = generated(t.path(), 20_000);
    let input = g.join("FOON.txt");
    let reference = t.path().join("reference.txt");
    run(
        &[
            "merge",
            input.to_str().unwrap(),
            "--out",
            reference.to_str().unwrap(),
        ],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    let reference = std::fs::read(&reference).unwrap();
    let out_dir = t.path().join("out");
    std::fs::create_dir(&out_dir).unwrap();
    let out = out_dir.join("merged.txt");
    let mut caught = 0;
    for _ in 0..10 {
        std::fs::write(&out, "old\n").unwrap();
        let child = Command::new(FOON)
            .args(["merge", input.to_str().unwrap(), "--out"])
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Wait for the temporary file to appear, then interrupt.
        let start = Instant::now();
        while temporaries(&out_dir).is_empty() && start.elapsed() < Duration::from_secs(20) {
            if std::fs::read(&out).is_ok_and(|b| b != b"old\n") {
                break;
            }
            std::thread::sleep(Duration::from_micros(200));
        }
        signal(&child, libc::SIGINT);
        let (code, err) = finish(child, "merge");
        assert!(!err.contains("panicked"), "{err}");
        assert_eq!(temporaries(&out_dir), Vec::<String>::new(), "{err}");
        let now = std::fs::read(&out).unwrap();
        let old = now == b"old\n";
        assert!(
            old || now == reference,
            "{} bytes: neither the old output nor the new",
            now.len()
        );
        // The signal may come after the rename (130, the new output) or
        // after the end (0).
        assert!(
            code == Some(130) || (code == Some(0) && !old),
            "{code:?} {err}"
        );
        if code == Some(130) && old {
            caught += 1;
            if caught == 2 {
                break;
            }
        }
    }
    assert!(caught > 0, "no interruption fell during the write");
}

/// Another writer's temporary file in the same directory is left alone: it
/// may be a live writer's (in another PID namespace, say), which the old
/// clean-up by PID removed. A write leaves nothing of its own.
#[test]
fn another_writers_temporary_file_is_left_alone() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("merged.txt");
    let other = ".merged.txt.Ab12Cd.foon-tmp";
    std::fs::write(t.path().join(other), "partial").unwrap();
    let old_style = ".merged.txt.foon-tmp-4194305-12345-0";
    std::fs::write(t.path().join(old_style), "partial").unwrap();
    run(
        &[
            "merge",
            &example("foon.txt"),
            "--out",
            out.to_str().unwrap(),
        ],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    let mut left = temporaries(t.path());
    left.sort();
    assert_eq!(left, [other.to_string(), old_style.to_string()]);
    assert!(out.is_file());
}

/// Writing over a file keeps its mode (a 600 file used to become 644) and
/// writes through a symlink to its target (the link was replaced by a
/// regular file).
#[cfg(unix)]
#[test]
fn writing_over_a_file_keeps_its_mode_and_its_symlink() {
    use std::os::unix::fs::PermissionsExt;
    let t = tempfile::tempdir().unwrap();
    let real_dir = t.path().join("real");
    std::fs::create_dir(&real_dir).unwrap();
    let real = real_dir.join("universal.txt");
    std::fs::write(&real, "old\n").unwrap();
    std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o600)).unwrap();
    let link = t.path().join("link.txt");
    std::os::unix::fs::symlink("real/universal.txt", &link).unwrap();
    let foon_txt = example("foon.txt");
    for args in [
        vec!["merge", &foon_txt, "--out"],
        vec!["convert", &foon_txt, "--out"],
    ] {
        let mut args: Vec<&str> = args;
        let l = link.to_str().unwrap();
        args.push(l);
        run(&args, None, &Bounds::default()).expect(0, "");
        let meta = std::fs::symlink_metadata(&link).unwrap();
        assert!(meta.file_type().is_symlink(), "{args:?}: the link stays");
        let text = std::fs::read_to_string(&real).unwrap();
        assert!(text.contains("//"), "{args:?}: the target has the FOON");
        let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600, "{args:?}");
        assert_eq!(temporaries(&real_dir), Vec::<String>::new());
        assert_eq!(temporaries(t.path()), Vec::<String>::new());
        std::fs::write(&real, "old\n").unwrap();
    }
}

/// The goal a PDDL file names: `(define (domain foon-X)` in a domain,
/// `(:domain foon-X)` in a problem.
fn pddl_goal(text: &str) -> Option<String> {
    let at = text
        .find("(define (domain ")
        .map(|i| i + "(define (domain ".len())
        .or_else(|| text.find("(:domain ").map(|i| i + "(:domain ".len()))?;
    let rest = &text[at..];
    Some(rest[..rest.find(')')?].to_string())
}

/// The pair in `dir` as one reader sees it: both files opened through one
/// handle on the directory, so that a swap between the two opens does not
/// mix them. `None` while the pair is missing or going.
fn read_pair(dir: &Path) -> Option<(String, String)> {
    use std::os::fd::AsRawFd;
    let d = std::fs::File::open(dir).ok()?;
    let at = format!("/proc/self/fd/{}", d.as_raw_fd());
    let domain = std::fs::read_to_string(format!("{at}/domain.pddl")).ok()?;
    let problem = std::fs::read_to_string(format!("{at}/problem.pddl")).ok()?;
    Some((domain, problem))
}

/// `export pddl` again and again for two goals, alternately, while a reader
/// reads the pair: it never sees the domain of one goal beside the problem
/// of the other (the files used to be renamed one after the other, the
/// problem's write and sync between them).
#[test]
fn a_reader_never_sees_a_mixed_pddl_pair() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("task");
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let reader = {
        let (out, stop) = (out.clone(), stop.clone());
        std::thread::spawn(move || {
            let (mut reads, mut mixed) = (0, Vec::new());
            while !stop.load(std::sync::atomic::Ordering::SeqCst) {
                if let Some((d, p)) = read_pair(&out) {
                    reads += 1;
                    let (dg, pg) = (pddl_goal(&d), pddl_goal(&p));
                    if dg.is_none() || dg != pg {
                        mixed.push((dg, pg));
                    }
                }
            }
            (reads, mixed)
        })
    };
    for i in 0..30 {
        let goal = if i % 2 == 0 {
            "lemonade"
        } else {
            "tomato salad"
        };
        run(
            &[
                "export",
                "pddl",
                "--goal",
                goal,
                "--out",
                out.to_str().unwrap(),
            ],
            None,
            &Bounds::default(),
        )
        .expect(0, "");
    }
    stop.store(true, std::sync::atomic::Ordering::SeqCst);
    let (reads, mixed) = reader.join().unwrap();
    assert!(reads > 0);
    assert!(
        mixed.is_empty(),
        "{} of {reads} reads mixed: {mixed:?}",
        mixed.len()
    );
    assert_eq!(temporaries(t.path()), Vec::<String>::new());
    assert_eq!(temporaries(&out), Vec::<String>::new());
}

/// The pair's directory keeps its other files (a planner's plan and log)
/// and its own mode, and each file its mode.
#[cfg(unix)]
#[test]
fn export_pddl_keeps_the_other_files_of_its_directory() {
    use std::os::unix::fs::PermissionsExt;
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("task");
    let export = |goal: &str| {
        run(
            &[
                "export",
                "pddl",
                "--goal",
                goal,
                "--out",
                out.to_str().unwrap(),
            ],
            None,
            &Bounds::default(),
        )
        .expect(0, "");
    };
    export("lemonade");
    std::fs::write(out.join("sas_plan"), "(fu-1-cut)\n").unwrap();
    std::os::unix::fs::symlink("sas_plan", out.join("plan.link")).unwrap();
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o750)).unwrap();
    let domain = out.join("domain.pddl");
    std::fs::set_permissions(&domain, std::fs::Permissions::from_mode(0o640)).unwrap();
    export("tomato salad");
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["domain.pddl", "plan.link", "problem.pddl", "sas_plan"]
    );
    assert_eq!(
        std::fs::read_to_string(out.join("plan.link")).unwrap(),
        "(fu-1-cut)\n"
    );
    let (d, p) = read_pair(&out).unwrap();
    assert_eq!(pddl_goal(&d).as_deref(), Some("foon-tomato-salad"));
    assert_eq!(pddl_goal(&p).as_deref(), Some("foon-tomato-salad"));
    let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&out), 0o750);
    assert_eq!(mode(&domain), 0o640);
    assert_eq!(temporaries(t.path()), Vec::<String>::new());
}

/// `generate --out DIR` refuses a directory that holds anything (it used
/// to overwrite FOON.txt, kitchen.json, … without a word); `--force`
/// replaces the five files and keeps the others.
#[test]
fn generate_refuses_a_directory_that_is_not_empty_unless_forced() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("data");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("FOON.txt"), "my own FOON\n").unwrap();
    std::fs::write(out.join("notes.md"), "mine\n").unwrap();
    let o = out.to_str().unwrap();
    let r = run(
        &["generate", "--units", "10", "--out", o],
        None,
        &Bounds::default(),
    );
    r.expect(
        2,
        &format!("error: {o}: not empty (2 entries: FOON.txt, notes.md)"),
    );
    assert!(r.first_line().contains("--force"), "{}", r.stderr);
    assert_eq!(
        std::fs::read_to_string(out.join("FOON.txt")).unwrap(),
        "my own FOON\n"
    );
    run(
        &["generate", "--units", "10", "--out", o, "--force"],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    let foon = std::fs::read_to_string(out.join("FOON.txt")).unwrap();
    assert!(foon.starts_with("# synthetic FOON"), "{foon}");
    assert_eq!(
        std::fs::read_to_string(out.join("notes.md")).unwrap(),
        "mine\n"
    );
    // A new or empty directory needs no --force.
    let empty = t.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    for d in [empty, t.path().join("new")] {
        run(
            &["generate", "--units", "10", "--out", d.to_str().unwrap()],
            None,
            &Bounds::default(),
        )
        .expect(0, "");
        assert!(d.join("utensils.txt").is_file());
    }
}

/// Ctrl-C while `generate` writes its files: status 130, "interrupted:
/// nothing was written", and indeed nothing (it used to be ignored: status
/// 0, everything written).
#[test]
fn ctrl_c_during_the_writing_of_generate_writes_nothing() {
    let t = tempfile::tempdir().unwrap();
    let mut caught = 0;
    for i in 0..4 {
        let out = t.path().join(format!("g{i}"));
        let child = Command::new(FOON)
            .args(["generate", "--units", "100000", "--out"])
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        // The writing has begun when a temporary entry (or the directory)
        // appears.
        while temporaries(t.path()).is_empty()
            && !out.exists()
            && start.elapsed() < Duration::from_secs(30)
        {
            std::thread::sleep(Duration::from_micros(200));
        }
        signal(&child, libc::SIGINT);
        let (code, err) = finish(child, "generate");
        assert_eq!(temporaries(t.path()), Vec::<String>::new(), "{err}");
        if code == Some(130) {
            assert_eq!(err, "interrupted: nothing was written\n");
            assert!(!out.exists(), "nothing was written, but {out:?} is there");
            caught += 1;
        } else {
            assert_eq!(code, Some(0), "{err}");
            assert!(out.join("utensils.txt").is_file());
        }
    }
    assert!(caught > 0, "no interruption fell during the writing");
}

/// A dataset whose goals share labels (two `onion` goals) or have odd ones
/// (300 characters, `\ : * ?`, `/`, a leading dot, a control character):
/// every goal is made from a whole onion by one unit.
fn odd_goals(dir: &Path) -> Vec<serde_json::Value> {
    let long = "very long dish name ".repeat(15);
    let labels = [
        long.trim_end(),
        "a\\b:c*d?e",
        "x/y",
        ".hidden",
        "bell\u{7}dish",
        "..",
    ];
    let mut foon = String::new();
    let mut goals = Vec::new();
    let mut unit = |out_label: &str, state: &str, motion: &str| {
        foon.push_str(&format!(
            "//\nO\tonion\nS\twhole\nO\tknife\nM\t{motion}\nO\t{out_label}\nS\t{state}\nO\tknife\n"
        ));
        goals.push(serde_json::json!({"label": out_label, "states": [state]}));
    };
    unit("onion", "chopped", "chop");
    unit("onion", "sliced", "slice");
    unit("onion salad", "mixed", "mix");
    for l in labels {
        unit(l, "done", "cook");
    }
    std::fs::write(dir.join("FOON.txt"), foon).unwrap();
    std::fs::write(
        dir.join("kitchen.json"),
        r#"[{"label": "onion", "states": ["whole"]}, {"label": "knife"}]"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("goal_nodes.json"),
        serde_json::to_string(&goals).unwrap(),
    )
    .unwrap();
    std::fs::write(
        dir.join("motion.txt"),
        "chop\t0.5\nslice\t0.5\nmix\t0.5\ncook\t0.5\n",
    )
    .unwrap();
    std::fs::write(dir.join("utensils.txt"), "knife\n").unwrap();
    goals
}

fn file_names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

fn assert_safe(name: &str) {
    assert!(name.len() < 200, "{} bytes: {name}", name.len());
    assert!(!name.starts_with('.'), "hidden: {name}");
    assert!(
        name.chars()
            .all(|c| c.is_alphanumeric() || "-_~.".contains(c)),
        "unsafe: {name:?}"
    );
}

/// Two goals with the same label used to give one table row and one
/// `output_*_onion.txt` (the first tree lost, status 0, no warning); a
/// 300-character label stopped `--out`, `--svg` and `--report` with "File
/// name too long" half-way. Now every goal has its own, safe names in every
/// writer, and its own line in the table.
#[test]
fn goals_sharing_a_label_or_with_odd_labels_get_files_of_their_own() {
    let t = tempfile::tempdir().unwrap();
    let data = t.path().join("data");
    std::fs::create_dir(&data).unwrap();
    let goals = odd_goals(&data);
    let algorithms = ["ids", "optimal"];
    let r = run_in(
        Some(t.path()),
        &[
            "experiment",
            "--data",
            "data",
            "--algorithms",
            &algorithms.join(","),
            "--out",
            "out",
            "--svg",
            "svg",
            "--report",
            "report",
        ],
        None,
        &Bounds::default(),
    );
    r.expect(0, "");
    let table = String::from_utf8(r.stdout.clone()).unwrap();
    assert!(table.contains("onion (chopped)"), "{table}");
    assert!(table.contains("onion (sliced)"), "{table}");
    assert_eq!(
        table.lines().count(),
        2 + goals.len(),
        "a line per goal: {table}"
    );
    let want = goals.len() * algorithms.len();
    let texts = file_names(&t.path().join("out"));
    let svgs = file_names(&t.path().join("svg"));
    let report = file_names(&t.path().join("report/trees"));
    for (names, kind) in [(&texts, "txt"), (&svgs, "svg"), (&report, "svg")] {
        assert_eq!(
            names.len(),
            want,
            "one file per goal and algorithm: {names:?}"
        );
        for n in names.iter() {
            assert_safe(n);
            assert!(n.ends_with(kind), "{n}");
        }
    }
    // Ordinary labels keep today's names, and every writer uses one rule.
    assert!(
        texts.contains(&"output_ids_onion_salad.txt".to_string()),
        "{texts:?}"
    );
    assert_eq!(svgs, report);
    let stems = |v: &[String], pre: &str, ext: &str| -> Vec<String> {
        v.iter()
            .map(|n| {
                n.strip_prefix(pre)
                    .unwrap()
                    .strip_suffix(ext)
                    .unwrap()
                    .to_string()
            })
            .collect()
    };
    assert_eq!(
        stems(&texts, "output_", ".txt"),
        stems(&svgs, "tree_", ".svg")
    );
    // Each onion goal's file holds its own tree.
    let onion: Vec<&String> = texts
        .iter()
        .filter(|n| n.starts_with("output_ids_onion~"))
        .collect();
    assert_eq!(onion.len(), 2, "{texts:?}");
    let motions: std::collections::BTreeSet<String> = onion
        .iter()
        .map(|n| {
            let text = std::fs::read_to_string(t.path().join("out").join(n)).unwrap();
            text.lines()
                .find_map(|l| l.strip_prefix("M\t"))
                .unwrap()
                .to_string()
        })
        .collect();
    assert_eq!(motions.into_iter().collect::<Vec<_>>(), ["chop", "slice"]);
    // The report tells the two onions apart too.
    let html = std::fs::read_to_string(t.path().join("report/index.html")).unwrap();
    assert!(html.contains("onion (chopped)") && html.contains("onion (sliced)"));
    // The same run again gives the same names.
    let again = t.path().join("again");
    run_in(
        Some(t.path()),
        &[
            "experiment",
            "--data",
            "data",
            "--algorithms",
            &algorithms.join(","),
            "--out",
            again.to_str().unwrap(),
        ],
        None,
        &Bounds::default(),
    )
    .expect(0, "");
    assert_eq!(file_names(&again), texts);
}

// ---------------------------------------------------------------------------
// The kill loop.

/// A small random number generator (xorshift64*), seeded for repeatable runs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in [lo, hi).
    fn between(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The files of a directory (not its hidden ones), with their contents.
fn contents(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    let mut m = std::collections::BTreeMap::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries {
            let name = e.unwrap().file_name().into_string().unwrap();
            if !name.starts_with('.') {
                m.insert(name.clone(), std::fs::read(dir.join(&name)).unwrap());
            }
        }
    }
    m
}

/// One command of the loop: how to run it, and what its output may be.
struct Target {
    name: &'static str,
    /// Arguments of the run numbered `i` (some alternate between two
    /// versions of their output, so that a mix would show).
    args: Box<dyn Fn(usize) -> Vec<String>>,
    /// Checks the output after any run, interrupted or not; `Err` says
    /// what is wrong.
    check: Box<dyn Fn() -> Result<(), String>>,
    /// Directories where temporary files could be left.
    dirs: Vec<std::path::PathBuf>,
    /// How long an uninterrupted run takes.
    took: Duration,
}

fn run_plain(args: &[String]) -> Duration {
    let start = Instant::now();
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    run(&a, None, &Bounds::default()).expect(0, "");
    start.elapsed()
}

fn args(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Sets up the five writing commands on a generated FOON of `units` units
/// under `root`, with their reference outputs.
fn targets(root: &Path, units: usize) -> Vec<Target> {
    let g = generated(root, units);
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let foon_txt = s(&g.join("FOON.txt"));
    let mut out = Vec::new();

    // merge and convert: the output is the old one or the complete new one.
    for (name, file, extra) in [
        ("merge", "merged.txt", &[][..]),
        ("convert", "converted.txt", &["--to", "ided"][..]),
    ] {
        let dir = root.join(name);
        std::fs::create_dir(&dir).unwrap();
        let reference = root.join(format!("reference-{file}"));
        let make = {
            let (foon_txt, name) = (foon_txt.clone(), name.to_string());
            let extra: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
            move |to: &Path| {
                let mut a = vec![name.clone(), foon_txt.clone(), "--out".into(), s(to)];
                a.extend(extra.iter().cloned());
                a
            }
        };
        let took = run_plain(&make(&reference));
        let reference = std::fs::read(&reference).unwrap();
        let target = dir.join(file);
        std::fs::write(&target, "old\n").unwrap();
        let t2 = target.clone();
        out.push(Target {
            name,
            args: Box::new(move |_| make(&t2)),
            check: Box::new(move || {
                let now = std::fs::read(&target).map_err(|e| e.to_string())?;
                if now == b"old\n" || now == reference {
                    Ok(())
                } else {
                    Err(format!("{} bytes, neither old nor new", now.len()))
                }
            }),
            dirs: vec![dir],
            took,
        });
    }

    // export pddl: two goals in turn; the pair is one goal's, whole.
    let goal_list: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(g.join("goal_nodes.json")).unwrap()).unwrap();
    let goal_labels: Vec<String> = goal_list[..2]
        .iter()
        .map(|v| v["label"].as_str().unwrap().to_string())
        .collect();
    let pddl_args = {
        let g = s(&g);
        move |goal: &str, to: &Path| {
            args(&[
                "export",
                "pddl",
                "--data",
                &g,
                "--goal",
                goal,
                "--out",
                &s(to),
            ])
        }
    };
    let mut pairs = Vec::new();
    let mut took = Duration::ZERO;
    for (i, goal) in goal_labels.iter().enumerate() {
        let to = root.join(format!("reference-pddl-{i}"));
        took = took.max(run_plain(&pddl_args(goal, &to)));
        pairs.push(read_pair(&to).unwrap());
    }
    let pddl_dir = root.join("pddl");
    let task = pddl_dir.join("task");
    std::fs::create_dir(&pddl_dir).unwrap();
    {
        let (task2, dirs) = (task.clone(), vec![pddl_dir.clone(), task.clone()]);
        out.push(Target {
            name: "export pddl",
            args: Box::new(move |i| pddl_args(&goal_labels[i % 2], &task2)),
            check: Box::new(move || match read_pair(&task) {
                None if !task.exists() => Ok(()),
                None => Err("the pair is incomplete".into()),
                Some(p) if pairs.contains(&p) => Ok(()),
                Some((d, p)) => Err(format!(
                    "mixed or damaged pair: domain of {:?}, problem of {:?}",
                    pddl_goal(&d),
                    pddl_goal(&p)
                )),
            }),
            dirs,
            took,
        });
    }

    // generate: two seeds in turn; the five files are one seed's, whole.
    let gen_args = move |seed: u64, to: &Path| {
        args(&[
            "generate",
            "--units",
            &units.to_string(),
            "--seed",
            &seed.to_string(),
            "--out",
            &s(to),
            "--force",
        ])
    };
    let mut sets = Vec::new();
    let mut took = Duration::ZERO;
    for seed in [1, 2] {
        let to = root.join(format!("reference-generate-{seed}"));
        took = took.max(run_plain(&gen_args(seed, &to)));
        sets.push(contents(&to));
    }
    let gen_dir = root.join("generate");
    std::fs::create_dir(&gen_dir).unwrap();
    let data = gen_dir.join("data");
    {
        let (data2, dirs) = (data.clone(), vec![gen_dir.clone(), data.clone()]);
        out.push(Target {
            name: "generate",
            args: Box::new(move |i| gen_args(1 + (i % 2) as u64, &data2)),
            check: Box::new(move || {
                let now = contents(&data);
                if (now.is_empty() && !data.exists()) || sets.contains(&now) {
                    Ok(())
                } else {
                    Err(format!(
                        "not one seed's five files: {:?}",
                        now.keys().collect::<Vec<_>>()
                    ))
                }
            }),
            dirs,
            took,
        });
    }

    // experiment --out: every tree file there is whole.
    let exp_args = {
        let g = s(&g);
        move |to: &Path| args(&["experiment", "--data", &g, "--out", &s(to)])
    };
    let reference = root.join("reference-trees");
    let took = run_plain(&exp_args(&reference));
    let reference = contents(&reference);
    let trees = root.join("trees");
    {
        let (trees2, dirs) = (trees.clone(), vec![root.to_path_buf(), trees.clone()]);
        out.push(Target {
            name: "experiment --out",
            args: Box::new(move |_| exp_args(&trees2)),
            check: Box::new(move || {
                for (name, bytes) in contents(&trees) {
                    if reference.get(&name) != Some(&bytes) {
                        return Err(format!("{name}: not the whole tree"));
                    }
                }
                Ok(())
            }),
            dirs,
            took,
        });
    }
    out
}

/// What the loop saw.
#[derive(Default, Debug)]
struct Tally {
    runs: usize,
    /// Ended by the signal before it was done (130, or killed).
    stopped: usize,
    /// SIGKILL left temporary files (they stay: docs/limits.md).
    temporaries_left: usize,
    /// Signals sent while a temporary file was there (a write under way).
    writes_caught: usize,
}

/// Runs each target `per_target` times, interrupting each run with SIGINT
/// or SIGKILL at a random moment of its duration, and checks its output
/// after each; then one run to the end, after which no temporary file may
/// be left but those SIGKILL left (nothing can remove another process's
/// temporary file safely: docs/decisions.md).
fn kill_loop(per_target: usize, seed: u64) -> Tally {
    let t = tempfile::tempdir().unwrap();
    let targets = targets(t.path(), 20_000);
    let mut rng = Rng(seed);
    let mut tally = Tally::default();
    for target in &targets {
        let mut killed_left = Vec::new();
        for i in 0..per_target {
            let a = (target.args)(i);
            let sig = if rng.next().is_multiple_of(2) {
                libc::SIGINT
            } else {
                libc::SIGKILL
            };
            // A third of the moments anywhere, a third near the end, and a
            // third while a file is being written: within 3 ms of a
            // temporary file appearing.
            let mode = rng.next() % 3;
            let u = match mode {
                0 => rng.between(0.0, 1.1),
                1 => rng.between(0.6, 1.05),
                _ => rng.between(0.0, 0.003),
            };
            // Left by earlier killed runs.
            let temps =
                || -> Vec<String> { target.dirs.iter().flat_map(|d| temporaries(d)).collect() };
            let before = temps();
            let child = Command::new(FOON)
                .args(&a)
                .stdin(Stdio::null())
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            let start = Instant::now();
            let delay = if mode < 2 {
                let d = target.took.mul_f64(u);
                std::thread::sleep(d);
                d
            } else {
                let d = Duration::from_secs_f64(u);
                while start.elapsed() < target.took * 3 {
                    if temps().iter().any(|n| !before.contains(n)) {
                        tally.writes_caught += 1;
                        break;
                    }
                    std::thread::sleep(Duration::from_micros(100));
                }
                std::thread::sleep(d);
                start.elapsed()
            };
            signal(&child, sig);
            let what = format!(
                "{} run {i}, signal {sig} after {delay:?} (mode {mode})",
                target.name
            );
            let mut child = child;
            let mut err = String::new();
            let _ = child.stderr.take().unwrap().read_to_string(&mut err);
            let status = child.wait().unwrap();
            use std::os::unix::process::ExitStatusExt;
            tally.runs += 1;
            match (status.code(), status.signal()) {
                (Some(0), _) => {}
                (Some(130), _) if sig == libc::SIGINT => tally.stopped += 1,
                // Before the handler was installed, SIGINT kills.
                (None, Some(s)) if s == sig => tally.stopped += 1,
                other => panic!("{what}: ended with {other:?}: {err}"),
            }
            assert!(!err.contains("panicked"), "{what}: {err}");
            if let Err(e) = (target.check)() {
                panic!("{what}: {e}");
            }
            let left: Vec<String> = temps()
                .into_iter()
                .filter(|n| !before.contains(n))
                .collect();
            if !left.is_empty() {
                assert_eq!(sig, libc::SIGKILL, "{what}: temporary files left: {left:?}");
                tally.temporaries_left += 1;
                killed_left.extend(left);
            }
        }
        // A run to the end leaves nothing of its own.
        let a = (target.args)(per_target);
        run_plain(&a);
        (target.check)().unwrap();
        let mut left: Vec<String> = target.dirs.iter().flat_map(|d| temporaries(d)).collect();
        left.sort();
        killed_left.sort();
        assert_eq!(
            left, killed_left,
            "{}: left after the next run, besides what SIGKILL left",
            target.name
        );
    }
    tally
}

/// The kill loop, 50 runs in all (10 for each of merge, convert, export
/// pddl, generate and experiment --out) on a 20,000-unit FOON: never a
/// damaged or mixed output, never a temporary file but SIGKILL's.
#[test]
fn kill_loop_never_leaves_a_damaged_or_mixed_output_nor_a_temporary_file() {
    let start = Instant::now();
    let tally = kill_loop(4, 0x5eed_f00d);
    eprintln!("kill loop: {tally:?} in {:?}", start.elapsed());
    assert_eq!(tally.runs, 20);
    assert!(tally.stopped > 0, "{tally:?}");
}

/// The same, 1,000 runs (200 a command): `cargo test --test hostile_files
/// -- --ignored kill_loop_long --nocapture` (figures in docs/limits.md;
/// `FOON_KILL_SEED` changes the moments).
#[test]
#[ignore]
fn kill_loop_long() {
    let start = Instant::now();
    let seed = std::env::var("FOON_KILL_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0xdead_beef);
    let tally = kill_loop(200, seed);
    eprintln!("kill loop: {tally:?} in {:?}", start.elapsed());
    assert_eq!(tally.runs, 1000);
}

/// `-o /dev/stdout` (and `/dev/fd/1`, `/proc/self/fd/1`) writes to the
/// standard output the shell gave: appended to a `>> log` without touching
/// what the log held, and into a pipe. The link used to be followed to the
/// log, which was replaced whole; into a pipe it failed.
#[cfg(target_os = "linux")]
#[test]
fn output_to_dev_stdout_goes_through_the_descriptor() {
    let t = tempfile::tempdir().unwrap();
    let want = std::fs::read_to_string(example("foon.txt")).unwrap();
    for name in ["/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"] {
        let log = t.path().join("log.txt");
        std::fs::write(&log, "old line\n").unwrap();
        let appending = std::fs::OpenOptions::new().append(true).open(&log).unwrap();
        let o = Command::new(FOON)
            .args(["convert", &example("foon.txt"), "-o", name])
            .stdout(Stdio::from(appending))
            .output()
            .unwrap();
        assert!(o.status.success(), "{name}: {o:?}");
        let text = std::fs::read_to_string(&log).unwrap();
        assert!(text.starts_with("old line\n//\n"), "{name}: {text}");
        let o = Command::new(FOON)
            .args(["convert", &example("foon.txt"), "-o", name])
            .output()
            .unwrap();
        assert!(o.status.success(), "{name} into a pipe: {o:?}");
        let piped = String::from_utf8(o.stdout).unwrap();
        assert_eq!(piped, text.strip_prefix("old line\n").unwrap(), "{name}");
        assert!(piped.lines().count() >= want.lines().count() / 2, "{piped}");
    }
}
