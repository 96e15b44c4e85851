//! `foon approx` and `foon search --substitute` end to end on the embedded
//! example and hand-written recipes: the JSON keys, the directory run with
//! its summary and HTML report, bad input, and stand-ins for a blocked goal.

use std::process::{Command, Output};

fn foon(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .env_remove("FOON_VECTORS")
        .output()
        .unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

#[test]
fn a_request_on_the_command_line_gives_the_json_keys_and_the_tree() {
    let o = foon(&[
        "approx",
        "--ingredients",
        "salad: tomatoes (chopped), cucumber, lemon",
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for k in [
        "recipe",
        "dish",
        "units",
        "executable",
        "coverage",
        "state_coverage",
        "substitutions",
        "uncovered",
        "tree",
    ] {
        assert!(j.get(k).is_some(), "no {k} in {j}");
    }
    assert_eq!(j["executable"], true);
    assert_eq!(
        j["units"].as_u64().unwrap() as usize,
        j["tree"].as_array().unwrap().len()
    );
    let text = foon(&[
        "approx",
        "--ingredients",
        "salad: tomatoes (chopped), cucumber",
    ]);
    assert!(stdout(&text).contains("# best:"), "{}", stdout(&text));
}

#[test]
fn a_directory_of_recipes_gives_a_line_each_a_summary_and_a_report() {
    let dir = tempfile::tempdir().unwrap();
    let sub = dir.path().join("salad");
    std::fs::create_dir(&sub).unwrap();
    std::fs::write(
        sub.join("a1.json"),
        r#"{"id": "a1", "type": "salad", "ingredients": [{"object": "tomato", "state": "sliced"}, {"object": "cucumber", "state": "chopped"}]}"#,
    )
    .unwrap();
    std::fs::write(
        sub.join("a2.json"),
        r#"{"id": "a2", "type": "drinks", "ingredients": [{"object": "lemons", "state": "juice"}, {"object": "water", "state": null}, {"object": "sugar", "state": "granulated"}]}"#,
    )
    .unwrap();
    let html = dir.path().join("report.html");
    let o = foon(&[
        "approx",
        "--recipes",
        dir.path().to_str().unwrap(),
        "--format",
        "json",
        "--html",
        html.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0]["recipe"], "a1");
    assert_eq!(lines[2]["summary"], true);
    assert_eq!(lines[2]["recipes"], 2);
    let mean =
        (lines[0]["coverage"].as_f64().unwrap() + lines[1]["coverage"].as_f64().unwrap()) / 2.0;
    assert!((lines[2]["coverage"].as_f64().unwrap() - mean).abs() < 1e-9);
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(
        page.contains("<td>a1</td>") && page.contains("<td>a2</td>"),
        "{page}"
    );
}

/// The recipes of a directory are answered on every core; the lines come
/// in the order of the files' paths all the same, and each is the answer
/// the recipe gets alone (without the tree, as `--recipes` prints it).
#[test]
fn a_directory_is_answered_in_path_order_and_as_each_recipe_alone() {
    let dir = tempfile::tempdir().unwrap();
    let foods = [
        ("tomato", "sliced"),
        ("cucumber", "chopped"),
        ("lettuce", "chopped"),
        ("lemon", "juice"),
        ("onion", "diced"),
        ("bread", "toasted"),
    ];
    let kinds = ["salad", "soup", "drinks"];
    let mut ids = Vec::new();
    for i in 0..12 {
        let (a, sa) = foods[i % foods.len()];
        let (b, sb) = foods[(i * 5 + 1) % foods.len()];
        // Names whose sorted order is not the order they were written in.
        let id = format!("r{:02}", (i * 7) % 12);
        std::fs::write(
            dir.path().join(format!("{id}.json")),
            format!(
                r#"{{"id": "{id}", "type": "{}", "ingredients": [{{"object": "{a}", "state": "{sa}"}}, {{"object": "{b}", "state": "{sb}"}}]}}"#,
                kinds[i % kinds.len()]
            ),
        )
        .unwrap();
        ids.push(id);
    }
    ids.sort();
    let o = foon(&[
        "approx",
        "--recipes",
        dir.path().to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.code().is_some_and(|c| c <= 1), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), ids.len() + 1);
    let without_time = |mut v: serde_json::Value| {
        v.as_object_mut().unwrap().remove("time_ms");
        v
    };
    for (line, id) in lines.iter().zip(&ids) {
        assert_eq!(line["recipe"], id.as_str());
        let file = dir.path().join(format!("{id}.json"));
        let alone = foon(&[
            "approx",
            "--recipe",
            file.to_str().unwrap(),
            "--format",
            "json",
        ]);
        let mut alone: serde_json::Value = serde_json::from_str(&stdout(&alone)).unwrap();
        alone.as_object_mut().unwrap().remove("tree");
        assert_eq!(without_time(line.clone()), without_time(alone), "{id}");
    }
}

/// Links that lead back up (`l1 -> .`, sixteen of them) used to multiply
/// the recipes read (9,331 copies of one with six links, 20 s and growing
/// with sixteen): each directory is now visited once.
#[cfg(unix)]
#[test]
fn links_in_a_recipe_directory_read_each_recipe_once() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a1.json"),
        r#"{"id": "a1", "type": "salad", "ingredients": [{"object": "tomato", "state": "sliced"}]}"#,
    )
    .unwrap();
    for i in 0..16 {
        std::os::unix::fs::symlink(".", dir.path().join(format!("l{i}"))).unwrap();
    }
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    std::os::unix::fs::symlink("..", dir.path().join("sub/up")).unwrap();
    let o = foon(&[
        "approx",
        "--recipes",
        dir.path().to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2, "one recipe and the summary");
    assert_eq!(lines[1]["recipes"], 1);
}

#[test]
fn a_bad_recipe_is_named_with_its_line_and_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.json");
    std::fs::write(
        &f,
        "{\"id\": \"x\",\n \"ingredients\": [{\"objct\": \"salt\"}]}",
    )
    .unwrap();
    let o = foon(&["approx", "--recipe", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("bad.json:2:") && e.contains("expected a recipe"),
        "{e}"
    );
    // Bytes that are not UTF-8 are named at their line ("stream did not
    // contain valid UTF-8", with no place, before).
    let f = dir.path().join("latin1.json");
    std::fs::write(&f, b"{\"id\": \"x\",\n \"type\": \"caf\xe9\"}").unwrap();
    let o = foon(&["approx", "--recipe", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).ends_with("latin1.json:2: not UTF-8 text: expected a recipe {\"id\", \"type\", \"ingredients\": [{\"object\", \"state\"}]}\n"),
        "{}",
        stderr(&o)
    );
    let o = foon(&["approx", "--ingredients", "salad: a (b"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does not close it"), "{}", stderr(&o));
    let o = foon(&[
        "approx",
        "--ingredients",
        "salad: tomato",
        "--vectors",
        "/nonexistent/v.txt",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("/nonexistent/v.txt"), "{}", stderr(&o));
}

#[test]
fn a_blocked_goal_gets_a_stand_in_and_a_checked_tree() {
    let dir = tempfile::tempdir().unwrap();
    let k = dir.path().join("kitchen.json");
    let mut kitchen: Vec<serde_json::Value> =
        serde_json::from_str(include_str!("../examples/kitchen/kitchen.json")).unwrap();
    kitchen.push(serde_json::json!({"label": "cream", "states": [], "ingredients": [], "container": "carton"}));
    std::fs::write(&k, serde_json::to_string(&kitchen).unwrap()).unwrap();
    let search = [
        "search",
        "--goal",
        "pancake",
        "-a",
        "optimal",
        "--kitchen",
        k.to_str().unwrap(),
        "--substitute",
    ];
    let o = foon(&search);
    assert_eq!(
        o.status.code(),
        Some(1),
        "still a no: the goal as asked cannot be made"
    );
    let out = stdout(&o);
    assert!(
        out.contains("cream (in [carton]) ← milk (in [carton])"),
        "{out}"
    );
    assert!(out.contains("executable (checked)"), "{out}");
    let o = foon(&[&search[..], &["--format", "json"]].concat());
    let j: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(j["substitutes"]["executable"], true);
    assert_eq!(j["substitutes"]["stand_ins"][0]["to"]["label"], "cream");
    // Without a stand-in in the kitchen, it says why.
    let o = foon(&["search", "--goal", "pancake", "--substitute"]);
    assert!(
        stdout(&o).contains("none for milk (in [carton])"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn the_svg_rings_the_substituted_objects() {
    let o = foon(&[
        "approx",
        "--ingredients",
        "salad: cherry tomato (sliced), cucumber",
        "--format",
        "svg",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = stdout(&o);
    roxmltree::Document::parse(&svg).expect("well-formed SVG");
    // Zucchini for cucumber is no longer a substitution (issue 23: squash
    // and cucumber are of different WordNet kinds); cherry tomato for
    // tomato is.
    assert!(svg.contains("substituted: cherry tomato ← tomato"), "{svg}");
    let marked = svg.matches(r#"class="object substituted""#).count();
    assert!(marked >= 1, "no ringed object");
    // Every ringed object is a zucchini one; no other is ringed.
    for part in svg.split(r#"<g class="object"#).skip(1) {
        let title = part
            .split("<title>")
            .nth(1)
            .unwrap()
            .split("</title>")
            .next()
            .unwrap();
        assert_eq!(
            part.starts_with(" substituted"),
            title.starts_with("cherry tomato"),
            "{title}"
        );
    }
}

/// Runs `args` in a fresh directory holding `files`; checks the exit status
/// and that stderr is exactly `stderr`.
fn case(files: &[(&str, &[u8])], args: &[&str], stderr_is: &str) {
    let t = tempfile::tempdir().unwrap();
    std::fs::create_dir(t.path().join("nodir")).unwrap();
    for (name, bytes) in files {
        std::fs::write(t.path().join(name), bytes).unwrap();
    }
    let out = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(args)
        .current_dir(t.path())
        .env_remove("FOON_VECTORS")
        .output()
        .unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        format!("error: {stderr_is}\n"),
        "args {args:?}"
    );
    assert_eq!(out.status.code(), Some(2), "args {args:?}");
}

#[test]
fn approx_errors() {
    case(
        &[(
            "bad.json",
            b"{\"id\": \"x\",\n \"ingredients\": [{\"objct\": \"salt\"}]}",
        )],
        &["approx", "--recipe", "bad.json"],
        "bad.json:2:25: expected a recipe {\"id\", \"type\", \"ingredients\": [{\"object\", \"state\"}]}: unknown field `objct`, expected `object` or `state`",
    );
    case(
        &[("empty.json", b"{\"type\": \"soup\", \"ingredients\": []}")],
        &["approx", "--recipe", "empty.json"],
        "empty.json:1: the recipe lists no ingredients (expected at least one {\"object\", \"state\"})",
    );
    // Cases that need no file but the empty directory `nodir`.
    for (args, msg) in [
        (
            &["--recipe", "nodir"][..],
            "nodir: expected a recipe file (JSON, at most 1 MiB)",
        ),
        (
            &["--recipes", "nodir"],
            "nodir: no recipe (*.json) in the directory",
        ),
        (
            &["--ingredients", "salad:"],
            "--ingredients lists no ingredient; expected \"type: a, b (state), …\"",
        ),
        (
            &["--ingredients", "banana pancake"],
            "--ingredients: 'banana pancake' names no dish type; expected \"type: a, b (state), …\" (e.g. \"pancake: banana (mashed), flour, egg\")",
        ),
        (
            &["--ingredients", "salad: a (b"],
            "--ingredients: 'a (b' opens a state with ( but does not close it; expected \"type: a, b (state), …\"",
        ),
        (
            &["--ingredients", "salad: (b)"],
            "--ingredients: '(b)' has a state but no ingredient",
        ),
        (
            &["--ingredients", "salad: a", "--vectors", "missing.txt"],
            "missing.txt: No such file or directory (os error 2)",
        ),
    ] {
        let mut all = vec!["approx"];
        all.extend_from_slice(args);
        case(&[], &all, msg);
    }
    // Word-vector files, in each form.
    for (name, text, msg) in [
        (
            "v.txt",
            &b"salt 1 0\npepper 0.6\n"[..],
            "v.txt:2: expected 2 numbers after the word, as on the first line, found 1",
        ),
        (
            "v.txt",
            b"salt 1 x\n",
            "v.txt:1: expected numbers after the word 'salt', found 'x'",
        ),
        ("v.txt", b"", "v.txt:1: no word vectors in the file"),
        (
            "v.fvec",
            b"FOONVEC1\n\x32\x00\x00\x00\x05\x00\x00\x00",
            "v.fvec:1: compact word vectors, byte 17: the file ends before its last word",
        ),
    ] {
        case(
            &[(name, text)],
            &["approx", "--ingredients", "salad: a", "--vectors", name],
            msg,
        );
    }
}

/// The text names the state a word was read by: a sauce is `(sauce)`, not
/// `(cut)` as for a cut pepper (session 12, round 2; before, every reading
/// was written `(cut)`).
#[test]
fn a_reading_as_a_sauce_is_written_with_its_state() {
    let o = foon(&["approx", "--ingredients", "salad: tomato (sauce), cucumber"]);
    assert!(o.status.code().is_some_and(|c| c < 2), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.contains("# read as: tomato (sauce) → tomato sauce"),
        "{out}"
    );
}

#[test]
fn a_kitchen_on_standard_input_is_read_once() {
    // The approximator used to read the kitchen file a second time, and
    // standard input is empty the second time: exit 2, "EOF while parsing".
    let kitchen = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen/kitchen.json");
    let ask = [
        "approx",
        "--ingredients",
        "salad: tomatoes (chopped), cucumber",
    ];
    let from_file = foon(&[&ask[..], &["--kitchen", kitchen]].concat());
    assert!(from_file.status.success(), "{}", stderr(&from_file));
    let mut child = Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(ask)
        .args(["--kitchen", "-"])
        .env_remove("FOON_VECTORS")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::io::Write::write_all(
        &mut child.stdin.take().unwrap(),
        &std::fs::read(kitchen).unwrap(),
    )
    .unwrap();
    let from_stdin = child.wait_with_output().unwrap();
    assert!(from_stdin.status.success(), "{}", stderr(&from_stdin));
    assert_eq!(stdout(&from_stdin), stdout(&from_file));
}
