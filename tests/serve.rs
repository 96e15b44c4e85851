//! `foon serve`: its answers are the CLI's, its limits hold, nothing
//! outside the data is read or served, it answers concurrent requests, and
//! Ctrl-C stops it cleanly. The HTTP client is the tests' own
//! (`serve_util`), and every expected answer comes from running the `foon`
//! command itself.

mod common;
mod serve_util;

use serde_json::Value;
use serve_util::{ALGORITHMS, Server, cli, enc, search_cli, untimed};

const EXAMPLE_GOALS: [&str; 3] = ["tomato salad", "lemonade", "pancake"];

fn example_kitchen() -> Vec<Value> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/kitchen/kitchen.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

#[test]
fn the_embedded_example_is_served_with_the_page_and_its_files() {
    let s = Server::start(&[]);
    assert!(
        s.first_line.contains("the embedded example"),
        "{}",
        s.first_line
    );
    assert!(
        s.first_line.contains("http://127.0.0.1:"),
        "loopback by default: {}",
        s.first_line
    );
    for (path, file, kind) in [
        ("/", "index.html", "text/html"),
        ("/index.html", "index.html", "text/html"),
        ("/app.js", "app.js", "text/javascript"),
        ("/style.css", "style.css", "text/css"),
    ] {
        let r = s.get(path);
        assert_eq!(r.status, 200, "{path}");
        assert!(
            r.header("content-type").unwrap().starts_with(kind),
            "{path}"
        );
        let want =
            std::fs::read_to_string(format!("{}/web/{file}", env!("CARGO_MANIFEST_DIR"))).unwrap();
        assert_eq!(r.body, want, "{path} is web/{file}");
    }
    // The page names nothing outside the server.
    let page = s.get("/").body + &s.get("/app.js").body + &s.get("/style.css").body;
    assert!(!page.contains("http://") && !page.contains("https://") && !page.contains("//cdn"));
    let info = s.get("/api/info").json();
    assert_eq!(info["goals"], 3);
    assert_eq!(s.get("/api/goals").json().as_array().unwrap().len(), 3);
}

#[test]
fn search_answers_exactly_as_foon_search_format_json() {
    let s = Server::start(&[]);
    for goal in EXAMPLE_GOALS {
        for a in ALGORITHMS {
            for paper in [false, true] {
                let mut path = format!("/api/search?goal={}&algorithm={a}", enc(goal));
                if paper {
                    path += "&paper=1";
                }
                let r = s.get(&path);
                assert_eq!(r.status, 200, "{path}: {}", r.body);
                let extra: &[&str] = if paper { &["--paper"] } else { &[] };
                assert_eq!(untimed(r.json()), search_cli(goal, a, extra), "{path}");
            }
        }
    }
}

#[test]
fn pictures_are_exactly_the_commands_svg() {
    let s = Server::start(&[]);
    for goal in EXAMPLE_GOALS {
        let r = s.get(&format!(
            "/api/tree.svg?goal={}&algorithm=optimal",
            enc(goal)
        ));
        assert_eq!(r.status, 200);
        assert!(
            r.header("content-type")
                .unwrap()
                .starts_with("image/svg+xml")
        );
        assert_eq!(
            r.body,
            cli(&[
                "search",
                "--goal",
                goal,
                "--algorithm",
                "optimal",
                "--format",
                "svg"
            ]),
            "{goal}"
        );
    }
    let r = s.get("/api/around.svg?label=tomato&radius=2");
    assert_eq!(r.status, 200);
    assert_eq!(
        r.body,
        cli(&["draw", "--around", "tomato", "--radius", "2"])
    );
    let around = s.get("/api/around?label=tomato&radius=2").json();
    let drawn = r.body.matches("<g class=\"motion\"").count();
    assert_eq!(around["units"].as_array().unwrap().len(), drawn);
}

#[test]
fn a_posted_kitchen_answers_as_the_command_with_that_kitchen_file() {
    let s = Server::start(&[]);
    // Without the lemon the lemonade cannot be made; without the tomato,
    // the salad.
    for left_out in ["lemon", "tomato", "sugar"] {
        let kitchen: Vec<Value> = example_kitchen()
            .into_iter()
            .filter(|o| o["label"] != left_out)
            .collect();
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("kitchen.json");
        std::fs::write(&file, serde_json::to_string(&kitchen).unwrap()).unwrap();
        let file = file.to_str().unwrap();
        for goal in EXAMPLE_GOALS {
            for a in ["ids", "optimal"] {
                let body = serde_json::json!({"goal": goal, "algorithm": a, "kitchen": kitchen});
                let r = s.post("/api/search", &body.to_string());
                assert_eq!(r.status, 200, "{}", r.body);
                assert_eq!(
                    untimed(r.json()),
                    search_cli(goal, a, &["--kitchen", file]),
                    "{goal} {a} without {left_out}"
                );
            }
        }
        let r = s.post(
            "/api/experiment",
            &serde_json::json!({ "kitchen": kitchen }).to_string(),
        );
        assert_eq!(r.status, 200);
        let want = cli(&["experiment", "--format", "json", "--kitchen", file]);
        same_lines(&r.body, &want);
    }
    // The loaded kitchen is untouched by the posted ones.
    let r = s.get("/api/search?goal=lemonade&algorithm=optimal");
    assert_eq!(r.json()["executable"], true);
}

fn same_lines(got: &str, want: &str) {
    let parse = |t: &str| -> Vec<Value> {
        t.lines()
            .map(|l| untimed(serde_json::from_str(l).unwrap()))
            .collect()
    };
    assert_eq!(parse(got), parse(want));
    assert!(!want.is_empty());
}

#[test]
fn the_experiment_is_exactly_foon_experiment_format_json() {
    let s = Server::start(&[]);
    for paper in [false, true] {
        let r = s.get(if paper {
            "/api/experiment?paper=1"
        } else {
            "/api/experiment"
        });
        assert_eq!(r.status, 200);
        assert!(
            r.header("content-type")
                .unwrap()
                .starts_with("application/x-ndjson")
        );
        let mut args = vec!["experiment", "--format", "json"];
        if paper {
            args.push("--paper");
        }
        same_lines(&r.body, &cli(&args));
    }
}

#[test]
fn why_not_names_the_blocking_objects_as_the_derivation_does() {
    let s = Server::start(&[]);
    let w = s.get("/api/why-not?goal=pancake").json();
    assert_eq!(w["can_make"], false);
    assert!(w["report"].as_str().unwrap().contains("milk"));
    let search = s.get("/api/search?goal=pancake&algorithm=optimal").json();
    assert_eq!(w["cannot_make"], search["cannot_make"]);
    assert_eq!(s.get("/api/why-not?goal=lemonade").json()["can_make"], true);
}

/// A unit's lines, checked against the file itself: the line the answer
/// names is the unit's motion line, and the unit's text is the file's lines
/// from the `//` before it to the `//` after it.
fn check_unit_lines(s: &Server, id: u32, file_of: impl Fn(&str) -> String) {
    let u = s.get(&format!("/api/unit?id={id}")).json();
    let at = u["at"].as_str().unwrap();
    let (file, line) = at.rsplit_once(':').unwrap();
    let line: usize = line.parse().unwrap();
    let text = file_of(file);
    let lines: Vec<&str> = text.lines().collect();
    let motion = lines[line - 1];
    assert_eq!(
        motion.split('\t').nth(1).map(str::trim),
        u["motion"].as_str(),
        "{at}: {motion}"
    );
    let start = (0..line)
        .rev()
        .find(|&i| lines[i].trim() == "//")
        .map_or(0, |i| i + 1);
    let end = (line..lines.len())
        .find(|&i| lines[i].trim() == "//")
        .unwrap_or(lines.len());
    let from_file: Vec<String> = lines[start..end]
        .iter()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect();
    let answered: Vec<String> = u["text"]
        .as_str()
        .unwrap()
        .lines()
        .filter(|l| l.trim() != "//")
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect();
    assert_eq!(answered, from_file, "unit {id} at {at}");
}

#[test]
fn a_unit_is_its_lines_with_file_and_line() {
    let s = Server::start(&[]);
    let units = s.get("/api/info").json()["units"].as_u64().unwrap() as u32;
    for id in 0..units {
        check_unit_lines(&s, id, |file| {
            assert_eq!(file, "<example>/foon.txt");
            std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/examples/kitchen/foon.txt"
            ))
            .unwrap()
        });
    }
    let o = s.get("/api/object?id=0").json();
    assert!(
        o["object"]["describe"].is_string() && o["made_by"].is_array() && o["used_by"].is_array()
    );
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn on_the_shared_data_search_is_the_command_and_units_are_their_lines() {
    let data = common::shared_data();
    let d = data.to_str().unwrap();
    let s = Server::start(&["--data", d]);
    let goals = s.get("/api/goals").json();
    for g in goals.as_array().unwrap() {
        let goal = g["label"].as_str().unwrap();
        let r = s.get(&format!("/api/search?goal={}&algorithm=optimal", enc(goal)));
        assert_eq!(
            untimed(r.json()),
            search_cli(goal, "optimal", &["--data", d]),
            "{goal}"
        );
    }
    let greek = s
        .get("/api/search?goal=greek%20salad&algorithm=optimal")
        .json();
    assert_eq!(greek["units"], 25);
    for step in greek["steps"].as_array().unwrap() {
        check_unit_lines(&s, step["unit"].as_u64().unwrap() as u32, |file| {
            std::fs::read_to_string(file).unwrap()
        });
    }
}

fn assert_fails(r: &serve_util::Response, status: u16, says: &str, what: &str) {
    assert_eq!(r.status, status, "{what}: {}", r.body);
    assert!(
        r.header("content-type")
            .unwrap_or("")
            .starts_with("application/json"),
        "{what}"
    );
    let message = r.json()["error"].as_str().unwrap_or("").to_string();
    assert!(
        message.contains(says),
        "{what}: {message:?} should say {says:?}"
    );
}

#[test]
fn bad_requests_are_400_with_a_message() {
    let s = Server::start(&[]);
    for (path, says) in [
        ("/api/search", "\"goal\" is missing"),
        (
            "/api/search?goal=lemonade&colour=red",
            "unknown parameter \"colour\"",
        ),
        ("/api/search?goal=lemonade&goal=pancake", "given twice"),
        (
            "/api/search?goal=lemonade&algorithm=fastest",
            "unknown algorithm `fastest`",
        ),
        (
            "/api/search?goal=lemonade&algorithm=min-cost",
            "min-cost needs motion costs",
        ),
        (
            "/api/search?goal=lemonade&paper=maybe",
            "expected 1, true, 0 or false",
        ),
        ("/api/search?goal=caviar", "caviar"),
        ("/api/search?goal_json=%7B%22label%22", "goal_json"),
        ("/api/search?goal=a&goal_json=%7B%7D", "not both"),
        ("/api/unit?id=9999", "no unit 9999"),
        ("/api/unit?id=-1", "whole number"),
        ("/api/unit", "\"id\" is missing"),
        ("/api/object?id=99999", "no object 99999"),
        ("/api/objects", "\"q\" is missing"),
        ("/api/objects?q=a&limit=100000", "from 0 to"),
        ("/api/around?label=tomato&radius=99", "from 0 to 20"),
        ("/api/around?label=caviar", "caviar"),
        ("/api/around.svg", "\"label\" is missing"),
        ("/api/goals?x=1", "no parameters"),
        ("/api/experiment?paper=2", "expected 1"),
        ("/api/search?goal=%ZZ%FF", "not in the FOON"),
    ] {
        assert_fails(&s.get(path), 400, says, path);
    }
    for (path, body, says) in [
        ("/api/search", "{\"goal\":", "request body"),
        ("/api/search", "[]", "request body"),
        (
            "/api/search",
            "{\"goal\": \"lemonade\", \"colour\": 1}",
            "unknown field `colour`",
        ),
        (
            "/api/search",
            "{\"goal\": \"lemonade\", \"kitchen\": [{\"states\": []}]}",
            "request body",
        ),
        (
            "/api/search",
            "{\"goal\": \"lemonade\", \"algorithm\": \"fast\"}",
            "unknown algorithm",
        ),
        ("/api/experiment", "{\"kitchen\": 3}", "request body"),
        (
            "/api/search?goal=lemonade",
            "{\"goal\": \"lemonade\"}",
            "no parameters",
        ),
    ] {
        assert_fails(
            &s.post(path, body),
            400,
            says,
            &format!("POST {path} {body}"),
        );
    }
    // A method a path does not take.
    let r = s.raw(b"DELETE /api/search HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    assert_eq!(r.status, 405);
}

#[test]
fn unknown_paths_are_404_and_nothing_outside_the_data_is_served() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    std::fs::create_dir(&data).unwrap();
    for f in [
        "foon.txt",
        "kitchen.json",
        "goal_nodes.json",
        "motion.txt",
        "utensils.txt",
    ] {
        std::fs::copy(
            format!("{}/examples/kitchen/{f}", env!("CARGO_MANIFEST_DIR")),
            data.join(f),
        )
        .unwrap();
    }
    // A secret beside the data, and the data's own files: none is served.
    std::fs::write(dir.path().join("secret.txt"), "SECRET-beside-the-data").unwrap();
    let s = Server::start(&["--data", data.to_str().unwrap()]);
    let targets = [
        "/secret.txt",
        "/../secret.txt",
        "/..%2fsecret.txt",
        "/%2e%2e/secret.txt",
        "/%2e%2e%2fsecret.txt",
        "/%252e%252e%252fsecret.txt",
        "/..%5csecret.txt",
        "/....//secret.txt",
        "/api/../../secret.txt",
        "/api/..%2f..%2fsecret.txt",
        "/web/../../secret.txt",
        "//secret.txt",
        "/foon.txt",
        "/kitchen.json",
        "/../data/foon.txt",
        "/app.js/../../secret.txt",
        "/app.js%00.txt",
        "/index.html/",
        "/api/",
        "/api/goals/../../secret.txt",
        "/api/unit/../../../etc/passwd",
        "/../../../../../../etc/passwd",
        "/%2e%2e/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
        "/%c0%ae%c0%ae/%c0%ae%c0%ae/etc/passwd",
        "/web/app.js",
        "/src/main.rs",
        "/Cargo.toml",
    ];
    for t in targets {
        let r =
            s.raw(format!("GET {t} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n").as_bytes());
        assert!(r.status == 404 || r.status == 400, "{t}: {}", r.status);
        for leaked in ["SECRET", "root:", "[package]", "fn main", "//\nO\t"] {
            assert!(!r.body.contains(leaked), "{t} served {leaked:?}");
        }
        if r.status == 404 {
            assert_fails(&r, 404, "nothing at", t);
        }
    }
    // The absolute form, and a request target that is no path at all.
    for request in [
        "GET http://x/../secret.txt HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        "GET ../secret.txt HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
        "GET * HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
    ] {
        let r = s.raw(request.as_bytes());
        assert!(
            r.status == 404 || r.status == 400,
            "{request:?}: {}",
            r.status
        );
        assert!(!r.body.contains("SECRET"));
    }
    // Parameters are never paths either.
    let r = s.get("/api/around.svg?label=..%2F..%2Fsecret.txt");
    assert_eq!(r.status, 400);
    assert!(!r.body.contains("SECRET"));
}

#[test]
fn a_body_or_a_head_too_large_is_refused() {
    let s = Server::start(&[]);
    let big = format!(
        "{{\"goal\": \"lemonade\", \"algorithm\": \"{}\"}}",
        "x".repeat(5 << 20)
    );
    let r = s.post("/api/search", &big);
    assert_eq!(r.status, 413, "{}", r.body);
    // As JSON, as every other error (tower-http's own answer is plain text).
    assert!(
        r.body
            .contains(r#""error":"the request's body is over 4 MiB""#),
        "{}",
        r.body
    );
    let head = format!(
        "GET /api/goals HTTP/1.1\r\nHost: x\r\nX-Long: {}\r\nConnection: close\r\n\r\n",
        "y".repeat(200 << 10)
    );
    let r = s.raw(head.as_bytes());
    assert!(
        r.status == 431 || r.status == 400 || r.status == 0,
        "{}",
        r.status
    );
    // A head of 100 KB sent in one piece, which hyper's buffer bound let
    // through (200): refused with 431 (by our check, with the JSON error,
    // or by hyper's, should the head come in reads past its buffer).
    let head = format!(
        "GET /api/goals HTTP/1.1\r\nHost: x\r\nX-Long: {}\r\nConnection: close\r\n\r\n",
        "y".repeat(100_000)
    );
    let r = s.raw(head.as_bytes());
    assert_eq!(r.status, 431, "{}", r.body);
    // And the server still answers.
    assert_eq!(s.get("/api/goals").status, 200);
}

#[test]
fn a_client_that_sends_its_head_too_slowly_is_cut_off() {
    use std::io::{Read, Write};
    let s = Server::start(&[]);
    let mut c = std::net::TcpStream::connect(s.addr).unwrap();
    c.write_all(b"GET /api/goals HTTP/1.1\r\nHost: x\r\n")
        .unwrap();
    c.set_read_timeout(Some(std::time::Duration::from_secs(30)))
        .unwrap();
    let started = std::time::Instant::now();
    let mut buf = Vec::new();
    // The server closes the connection (perhaps with a 408) instead of
    // waiting for the rest of the head.
    let _ = c.read_to_end(&mut buf);
    assert!(started.elapsed() < std::time::Duration::from_secs(25));
    assert!(buf.is_empty() || String::from_utf8_lossy(&buf).starts_with("HTTP/1.1 408"));
}

#[test]
fn concurrent_requests_are_all_answered_correctly() {
    let s = std::sync::Arc::new(Server::start(&[]));
    let mut expected = Vec::new();
    for goal in EXAMPLE_GOALS {
        for a in ALGORITHMS {
            expected.push((
                format!("/api/search?goal={}&algorithm={a}", enc(goal)),
                search_cli(goal, a, &[]),
            ));
        }
    }
    let expected = std::sync::Arc::new(expected);
    let threads: Vec<_> = (0..8)
        .map(|t| {
            let (s, expected) = (s.clone(), expected.clone());
            std::thread::spawn(move || {
                for i in 0..25 {
                    let (path, want) = &expected[(t * 7 + i) % expected.len()];
                    let r = s.get(path);
                    assert_eq!(r.status, 200, "{path}");
                    assert_eq!(&untimed(r.json()), want, "{path}");
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
}

#[test]
fn ctrl_c_stops_the_server_cleanly() {
    use std::io::Read;
    let mut s = Server::start(&[]);
    assert_eq!(s.get("/api/goals").status, 200);
    // An idle connection left open does not hold the server up.
    let _idle = std::net::TcpStream::connect(s.addr).unwrap();
    let pid = s.child.id() as i32;
    assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0);
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(st) = s.child.try_wait().unwrap() {
            break st;
        }
        assert!(
            started.elapsed() < std::time::Duration::from_secs(15),
            "still running after Ctrl-C"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    assert!(status.success(), "{status:?}");
    let mut err = String::new();
    s.stderr().read_to_string(&mut err).unwrap();
    assert!(err.contains("foon serve: stopped"), "{err}");
    assert!(
        std::net::TcpStream::connect(s.addr).is_err(),
        "nothing listens any more"
    );
}

#[test]
fn another_host_only_when_asked_and_a_busy_port_is_an_error() {
    let s = Server::start(&["--host", "127.0.0.2"]);
    assert!(
        s.first_line.contains("http://127.0.0.2:"),
        "{}",
        s.first_line
    );
    let port = s.addr.port().to_string();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_foon"))
        .args(["serve", "--host", "127.0.0.2", "--port", &port])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("listening on 127.0.0.2:") && err.contains("in use"),
        "{err}"
    );
}

#[test]
fn suggestions_are_every_object_that_holds_the_text_labels_first() {
    let s = Server::start(&[]);
    let n = s.get("/api/info").json()["objects"].as_u64().unwrap();
    let all: Vec<Value> = (0..n)
        .map(|id| s.get(&format!("/api/object?id={id}")).json()["object"].clone())
        .collect();
    for q in ["tom", "LEMON", " bowl ", "in [bowl]", "salad", "zzz"] {
        let t = q.trim().to_lowercase();
        let rank = |o: &Value| {
            let label = o["label"].as_str().unwrap().to_lowercase();
            let describe = o["describe"].as_str().unwrap().to_lowercase();
            if label.starts_with(&t) {
                Some(0)
            } else if label.contains(&t) {
                Some(1)
            } else if describe.contains(&t) {
                Some(2)
            } else {
                None
            }
        };
        let mut want: Vec<u64> = all
            .iter()
            .filter(|o| rank(o).is_some())
            .map(|o| o["id"].as_u64().unwrap())
            .collect();
        want.sort();
        let found = s
            .get(&format!("/api/objects?q={}&limit=200", enc(q)))
            .json();
        let found = found["objects"].as_array().unwrap();
        let mut got: Vec<u64> = found.iter().map(|o| o["id"].as_u64().unwrap()).collect();
        let ranks: Vec<u8> = found.iter().map(|o| rank(o).unwrap()).collect();
        assert!(ranks.windows(2).all(|w| w[0] <= w[1]), "{q}: {ranks:?}");
        got.sort();
        assert_eq!(got, want, "{q}");
        let two = s.get(&format!("/api/objects?q={}&limit=2", enc(q))).json();
        assert_eq!(two["objects"].as_array().unwrap().len(), want.len().min(2));
    }
}
