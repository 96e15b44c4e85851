//! Hostile tests of what the command writes: standard output closed early
//! or full, file names made from odd goal labels, files written over
//! (modes, symlinks), the PDDL pair and the generator's directory, and
//! interruptions (Ctrl-C and SIGKILL) at random moments of every writing
//! command. Issue 11.

mod hostile_util;

use hostile_util::{Bounds, EXAMPLE, run};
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
