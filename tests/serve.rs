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
    let r = s.raw(b"DELETE /api/search HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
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
        let r = s.raw(
            format!("GET {t} HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n").as_bytes(),
        );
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
        "GET http://localhost/../secret.txt HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n",
        "GET ../secret.txt HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n",
        "GET * HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n",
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
        "GET /api/goals HTTP/1.1\r\nHost: localhost\r\nX-Long: {}\r\nConnection: close\r\n\r\n",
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
        "GET /api/goals HTTP/1.1\r\nHost: localhost\r\nX-Long: {}\r\nConnection: close\r\n\r\n",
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
    c.write_all(b"GET /api/goals HTTP/1.1\r\nHost: localhost\r\n")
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

// ---- issue 27: the server hardened ---------------------------------------

/// `curl -s -i ARGS URL`: the status and the body.
fn curl(args: &[&str], url: &str) -> (u16, String) {
    let out = std::process::Command::new("curl")
        .args(["-s", "-i", "--max-time", "30"])
        .args(args)
        .arg(url)
        .output()
        .expect("curl runs");
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let status = text
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let body = text
        .split_once("\r\n\r\n")
        .map_or("", |(_, b)| b)
        .to_string();
    (status, body)
}

#[test]
fn a_rebound_name_or_another_site_is_refused() {
    let s = Server::start(&[]);
    let url = |path: &str| format!("http://{}{path}", s.addr);
    let own = format!("Origin: http://{}", s.addr);
    // DNS rebinding: a page of evil.example.com whose name now points here.
    for path in [
        "/api/info",
        "/api/goals",
        "/",
        "/app.js",
        "/api/search?goal=lemonade",
    ] {
        let (status, body) = curl(
            &[
                "-H",
                "Host: evil.example.com",
                "-H",
                "Origin: http://evil.example.com",
            ],
            &url(path),
        );
        assert_eq!(status, 403, "{path}: {body}");
        assert!(body.contains("not this server's"), "{path}: {body}");
        assert!(
            !body.contains("lemonade") && !body.contains("<html"),
            "{body}"
        );
        let (status, _) = curl(&["-H", "Host: evil.example.com:8321"], &url(path));
        assert_eq!(status, 403, "{path} without an Origin");
    }
    // Another site's page, the Host right: its Origin, or the browser's word.
    let (status, body) = curl(
        &["-H", "Origin: http://evil.example.com"],
        &url("/api/info"),
    );
    assert_eq!(status, 403, "{body}");
    assert!(body.contains("Origin"), "{body}");
    let (status, _) = curl(&["-H", "Origin: null"], &url("/api/info"));
    assert_eq!(status, 403);
    let (status, _) = curl(&["-H", "Sec-Fetch-Site: cross-site"], &url("/app.js"));
    assert_eq!(status, 403);
    // A POST a form or a no-cors fetch could send: not JSON.
    for t in [
        "text/plain",
        "application/x-www-form-urlencoded",
        "multipart/form-data",
    ] {
        let (status, body) = curl(
            &[
                "-H",
                &format!("Content-Type: {t}"),
                "--data",
                "{\"goal\":\"lemonade\"}",
            ],
            &url("/api/search"),
        );
        assert_eq!(status, 415, "{t}: {body}");
        assert!(body.contains("application/json"), "{body}");
    }
    // The page itself: its own Host and Origin, JSON posts.
    for host in [s.addr.to_string(), format!("localhost:{}", s.addr.port())] {
        let (status, body) = curl(&["-H", &format!("Host: {host}")], &url("/api/info"));
        assert_eq!(status, 200, "{host}: {body}");
    }
    let (status, body) = curl(
        &[
            "-H",
            &own,
            "-H",
            "Sec-Fetch-Site: same-origin",
            "-H",
            "Content-Type: application/json; charset=utf-8",
            "--data",
            "{\"goal\":\"lemonade\"}",
        ],
        &url("/api/search"),
    );
    assert_eq!(status, 200, "{body}");
    let (status, _) = curl(&["-H", "Sec-Fetch-Site: none"], &url("/"));
    assert_eq!(status, 200, "an address typed by the user");
}

#[test]
fn more_than_100_headers_are_431_with_the_json_error() {
    let s = Server::start(&[]);
    let mut head = String::from("GET /api/goals HTTP/1.1\r\nHost: localhost\r\n");
    for i in 0..120 {
        head += &format!("X-H{i}: v\r\n");
    }
    head += "Connection: close\r\n\r\n";
    let r = s.raw(head.as_bytes());
    assert_fails(&r, 431, "more than 100", "120 headers");
    assert_eq!(s.get("/api/goals").status, 200);
}

#[test]
fn messages_quote_at_most_80_characters_of_what_was_sent() {
    let s = Server::start(&[]);
    let long = "q".repeat(50_000);
    for path in [
        format!("/api/search?goal={long}"),
        format!("/api/search?goal=lemonade&algorithm={long}"),
        format!("/api/search?{long}=1"),
        format!("/api/objects?q=a&limit={long}"),
        format!("/api/around?label={long}"),
    ] {
        let r = s.get(&path);
        assert_eq!(r.status, 400, "{}", &r.body[..r.body.len().min(200)]);
        assert!(r.body.len() < 1500, "{} bytes", r.body.len());
        assert!(!r.body.contains(&"q".repeat(81)), "{}", &r.body[..200]);
    }
    let big = "w".repeat(1 << 20);
    for body in [
        format!("{{\"goal\": \"{big}\"}}"),
        format!("{{\"goal\": \"lemonade\", \"algorithm\": \"{big}\"}}"),
        format!("{{\"goal\": \"lemonade\", \"{big}\": 1}}"),
        format!("{{\"goal\": 1, \"kitchen\": [\"{big}\"]}}"),
    ] {
        let started = std::time::Instant::now();
        let r = s.post("/api/search", &body);
        assert_eq!(r.status, 400, "{}", &r.body[..r.body.len().min(200)]);
        assert!(r.body.len() < 2500, "{} bytes echoed", r.body.len());
        assert!(!r.body.contains(&"w".repeat(81)));
        assert!(started.elapsed().as_secs() < 5, "{:?}", started.elapsed());
    }
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn a_goal_label_of_millions_of_characters_is_answered_at_once() {
    let data = common::shared_data();
    let s = Server::start(&["--data", data.to_str().unwrap()]);
    // Took 38-40 s of a core in the closest-label suggestion.
    let label = "salad".repeat(800_000);
    let started = std::time::Instant::now();
    let r = s.post("/api/search", &format!("{{\"goal\": \"{label}\"}}"));
    let took = started.elapsed();
    assert_fails(
        &r,
        400,
        "is not in the FOON",
        "a label of 4,000,000 characters",
    );
    assert!(took.as_secs_f64() < 3.0, "{took:?}");
    assert!(r.body.len() < 2000, "{} bytes", r.body.len());
    assert_eq!(s.get("/api/search?goal=ice").status, 200);
}

/// A FOON whose fewest-units tree is a set cover: 60 objects, each made
/// from any of 3 of 40 shared ones (drawn by a fixed LCG), all needed by
/// the goal. `optimal` and `max-success` run past 20 s on it.
fn set_cover_data() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let (n, m) = (90, 60);
    let mut seed: u64 = 1;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) as usize
    };
    let mut foon = String::from("//\n");
    for j in 0..m {
        foon += &format!("O\tk{j}\nS\traw\nM\tprep\nO\ts{j}\nS\tdone\n//\n");
    }
    for i in 0..n {
        let mut picked: Vec<usize> = Vec::new();
        while picked.len() < 3 {
            let j = next() % m;
            if !picked.contains(&j) {
                picked.push(j);
            }
        }
        for j in picked {
            foon += &format!("O\ts{j}\nS\tdone\nM\tmake\nO\tx{i}\nS\tdone\n//\n");
        }
    }
    for i in 0..n {
        foon += &format!("O\tx{i}\nS\tdone\n");
    }
    foon += "M\tmix\nO\tgoal\nS\tdone\n//\n";
    let kitchen: Vec<String> = (0..m)
        .map(|j| format!("{{\"label\": \"k{j}\", \"states\": [\"raw\"]}}"))
        .collect();
    let p = dir.path();
    std::fs::write(p.join("FOON.txt"), foon).unwrap();
    std::fs::write(p.join("kitchen.json"), format!("[{}]", kitchen.join(","))).unwrap();
    std::fs::write(
        p.join("goal_nodes.json"),
        "[{\"label\": \"goal\", \"states\": [\"done\"]}]",
    )
    .unwrap();
    std::fs::write(p.join("motion.txt"), "prep\t0.9\nmake\t0.8\nmix\t0.9\n").unwrap();
    std::fs::write(p.join("utensils.txt"), "").unwrap();
    dir
}

#[test]
fn a_search_stopped_by_its_deadline_is_503_never_a_tree() {
    let data = set_cover_data();
    let s = Server::start(&[
        "--data",
        data.path().to_str().unwrap(),
        "--work-time",
        "0.2",
    ]);
    for a in ["optimal", "max-success"] {
        let started = std::time::Instant::now();
        let r = s.get(&format!("/api/search?goal=goal&algorithm={a}"));
        assert_fails(&r, 503, "took longer than 0.2 s", a);
        assert!(
            started.elapsed().as_secs_f64() < 3.0,
            "{a}: {:?}",
            started.elapsed()
        );
        let r = s.get(&format!("/api/tree.svg?goal=goal&algorithm={a}"));
        assert_fails(&r, 503, "took longer than 0.2 s", a);
    }
    let r = s.get("/api/experiment");
    assert_fails(&r, 503, "took longer than 0.2 s", "the experiment");
    // The quick ones still answer.
    assert_eq!(
        s.get("/api/search?goal=goal&algorithm=gbfs-inputs").status,
        200
    );
}

#[test]
fn ctrl_c_during_two_long_requests_ends_the_server_within_3_s() {
    let data = set_cover_data();
    let s = Server::start(&["--data", data.path().to_str().unwrap()]);
    let addr = s.addr;
    let clients: Vec<_> = ["optimal", "max-success"]
        .into_iter()
        .map(|a| {
            std::thread::spawn(move || {
                use std::io::{Read, Write};
                let mut c = std::net::TcpStream::connect(addr).unwrap();
                let req = format!(
                    "GET /api/search?goal=goal&algorithm={a} HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n"
                );
                c.write_all(req.as_bytes()).unwrap();
                let mut answer = Vec::new();
                let _ = c.read_to_end(&mut answer);
                String::from_utf8_lossy(&answer).to_string()
            })
        })
        .collect();
    // Both searches under way.
    std::thread::sleep(std::time::Duration::from_millis(700));
    let mut s = s;
    assert_eq!(unsafe { libc::kill(s.child.id() as i32, libc::SIGINT) }, 0);
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(st) = s.child.try_wait().unwrap() {
            break st;
        }
        assert!(
            started.elapsed() < std::time::Duration::from_secs(3),
            "still running 3 s after Ctrl-C"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    assert!(status.success(), "{status:?}");
    for c in clients {
        let answer = c.join().unwrap();
        // The stopped searches are no trees.
        assert!(!answer.starts_with("HTTP/1.1 200"), "{answer}");
    }
}

/// The shared kitchen and `n` more objects, as JSON.
fn big_kitchen(n: usize) -> String {
    let shared = std::fs::read_to_string(common::shared_data().join("kitchen.json")).unwrap();
    let mut items: Vec<Value> = serde_json::from_str(&shared).unwrap();
    items.extend(
        (0..n).map(
            |i| serde_json::json!({"label": format!("kitchen thing {i}"), "states": ["plain"]}),
        ),
    );
    serde_json::to_string(&items).unwrap()
}

/// The process's peak resident size (`VmHWM`), in KiB.
fn peak_kib(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let line = status.lines().find(|l| l.starts_with("VmHWM:")).unwrap();
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn after_a_burst_the_server_answers_again_at_once() {
    let data = common::shared_data();
    let s = std::sync::Arc::new(Server::start(&[
        "--data",
        data.to_str().unwrap(),
        "--memory-limit",
        "60",
    ]));
    // 16 kitchens of 2.5 MB at once: today's main peaked at 114 to 121 MiB,
    // kept 73 to 84 MiB resident after, and refused every search from then
    // on ("searching needs about 90 kB more, with 73 MiB in use").
    let body = std::sync::Arc::new(format!(
        "{{\"goal\": \"ice\", \"kitchen\": {}}}",
        big_kitchen(45_000)
    ));
    assert!(body.len() < 4 << 20);
    let burst = |n: usize, body: &std::sync::Arc<String>| -> Vec<u16> {
        let threads: Vec<_> = (0..n)
            .map(|_| {
                let (s, body) = (s.clone(), body.clone());
                std::thread::spawn(move || s.post("/api/search", &body).status)
            })
            .collect();
        threads.into_iter().map(|t| t.join().unwrap()).collect()
    };
    let statuses = burst(16, &body);
    // Each is answered or refused for the memory, none left hanging.
    assert!(
        statuses.iter().all(|&c| c == 200 || c == 503),
        "{statuses:?}"
    );
    let started = std::time::Instant::now();
    let r = s.get("/api/search?goal=ice");
    assert_eq!(r.status, 200, "{}", r.body);
    assert!(
        started.elapsed().as_secs_f64() < 1.0,
        "{:?}",
        started.elapsed()
    );
    let peak = peak_kib(s.child.id());
    assert!(peak < 60 << 10, "peak {peak} KiB over the limit of 60 MiB");
    // Kitchens that fit are still searched, several at once.
    let small = std::sync::Arc::new(format!(
        "{{\"goal\": \"ice\", \"kitchen\": {}}}",
        big_kitchen(500)
    ));
    assert_eq!(burst(4, &small), [200; 4]);
}

/// A chain of `n` units, c0 (in the kitchen) to cN, both ends goals.
fn chain_data(n: usize) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let mut foon = String::from("//\n");
    for i in 1..=n {
        foon += &format!("O\tc{}\nS\tdone\nM\tcook\nO\tc{i}\nS\tdone\n//\n", i - 1);
    }
    let p = dir.path();
    std::fs::write(p.join("FOON.txt"), foon).unwrap();
    std::fs::write(
        p.join("kitchen.json"),
        "[{\"label\": \"c0\", \"states\": [\"done\"]}]",
    )
    .unwrap();
    std::fs::write(
        p.join("goal_nodes.json"),
        format!("[{{\"label\": \"c{n}\", \"states\": [\"done\"]}}, {{\"label\": \"c5\", \"states\": [\"done\"]}}]"),
    )
    .unwrap();
    std::fs::write(p.join("motion.txt"), "cook\t0.9\n").unwrap();
    std::fs::write(p.join("utensils.txt"), "").unwrap();
    dir
}

#[test]
fn an_answer_past_the_memory_limit_is_refused_before_it_is_made() {
    let data = chain_data(10_000);
    let s = Server::start(&[
        "--data",
        data.path().to_str().unwrap(),
        "--memory-limit",
        "50",
    ]);
    for path in [
        "/api/tree.svg?goal=c10000&algorithm=gbfs-inputs",
        "/api/search?goal=c10000&algorithm=gbfs-inputs",
    ] {
        let started = std::time::Instant::now();
        let r = s.get(path);
        assert_fails(&r, 503, "the answer needs about", path);
        assert!(r.body.contains("--memory-limit"), "{}", r.body);
        assert!(
            started.elapsed().as_secs_f64() < 2.0,
            "{path}: {:?}",
            started.elapsed()
        );
    }
    // A small tree of the same FOON is drawn.
    let r = s.get("/api/tree.svg?goal=c5&algorithm=gbfs-inputs");
    assert_eq!(r.status, 200, "{}", r.body);
    assert!(r.body.starts_with("<svg") || r.body.starts_with("<?xml"));
}

/// Issue 27, the hostile pass after its fixes: with two `Host` (or
/// `Origin`, `Content-Type`) headers the first decided, and the authority
/// of an absolute target (`GET http://evil.example.com/…`), which HTTP/1.1
/// puts before `Host`, was not looked at.
#[test]
fn two_hosts_or_a_target_of_another_name_are_refused() {
    let s = Server::start(&[]);
    let own = s.addr.to_string();
    let twice = [
        format!(
            "GET /api/info HTTP/1.1\r\nHost: {own}\r\nHost: evil.example.com\r\nConnection: close\r\n\r\n"
        ),
        format!(
            "GET /api/info HTTP/1.1\r\nHost: {own}\r\nOrigin: http://{own}\r\nOrigin: http://evil.example.com\r\nConnection: close\r\n\r\n"
        ),
        format!(
            "POST /api/search HTTP/1.1\r\nHost: {own}\r\nContent-Type: application/json\r\nContent-Type: text/plain\r\nContent-Length: 16\r\nConnection: close\r\n\r\n{{\"goal\":\"ice\"}}\n"
        ),
    ];
    for head in &twice {
        let r = s.raw(head.as_bytes());
        assert_fails(&r, 400, "more than one", head);
    }
    for target in [
        "http://evil.example.com/api/info".to_string(),
        format!("http://evil.example.com:{}/api/info", s.addr.port()),
        format!("http://localhost:{}/api/info", s.addr.port()),
    ] {
        let head = format!("GET {target} HTTP/1.1\r\nHost: {own}\r\nConnection: close\r\n\r\n");
        let r = s.raw(head.as_bytes());
        assert_fails(&r, 403, "the target names", &target);
    }
    let head =
        format!("GET http://{own}/api/info HTTP/1.1\r\nHost: {own}\r\nConnection: close\r\n\r\n");
    assert_eq!(s.raw(head.as_bytes()).status, 200, "its own name");
}

/// 256 connections that each sent half a head held every connection slot
/// until the head timeout (10 s; about 15 s in all): now the oldest one
/// serving no request is closed for a new client.
#[test]
fn half_sent_heads_do_not_hold_the_server_off() {
    use std::io::Write;
    let s = Server::start(&[]);
    let started = std::time::Instant::now();
    let mut held = Vec::new();
    for _ in 0..256 {
        let mut c = std::net::TcpStream::connect(s.addr).unwrap();
        c.write_all(b"GET /api/info HTTP/1.1\r\nHost: localhost\r\n")
            .unwrap();
        held.push(c);
    }
    for path in ["/api/info", "/api/search?goal=lemonade"] {
        let asked = std::time::Instant::now();
        let r = s.get(path);
        assert_eq!(r.status, 200, "{path}: {r:?}");
        assert!(
            asked.elapsed() < std::time::Duration::from_secs(2),
            "{path}: {:?}",
            asked.elapsed()
        );
    }
    assert!(started.elapsed() < std::time::Duration::from_secs(8));
}

/// `foon schedule --format json`, without its time.
fn schedule_cli(args: &[&str]) -> Value {
    let mut all = vec!["schedule", "--format", "json"];
    all.extend_from_slice(args);
    let mut v: Value = serde_json::from_str(&cli(&all)).expect("the command's JSON");
    v.as_object_mut().unwrap().remove("seconds");
    v
}

#[test]
fn a_schedule_is_exactly_foon_schedule_and_its_picture_the_commands_svg() {
    let s = Server::start(&[]);
    for goal in ["tomato salad", "lemonade"] {
        for (agents, algorithm) in [
            ("robot,person", None),
            ("left-arm,right-arm", Some("optimal")),
        ] {
            let mut path = format!("/api/schedule?goal={}&agents={agents}", enc(goal));
            let mut args = vec!["--goal", goal, "--agents", agents];
            if let Some(a) = algorithm {
                path += &format!("&algorithm={a}");
                args.extend(["--algorithm", a]);
            }
            let r = s.get(&path);
            assert_eq!(r.status, 200, "{path}: {}", r.body);
            let mut got = r.json();
            got.as_object_mut().unwrap().remove("seconds");
            assert_eq!(got, schedule_cli(&args), "{path}");
            let svg = s.get(&path.replacen("/api/schedule?", "/api/schedule.svg?", 1));
            assert_eq!(svg.status, 200);
            let mut cmd = vec!["schedule", "--format", "svg"];
            cmd.extend_from_slice(&args);
            assert_eq!(svg.body, cli(&cmd), "{path}");
        }
    }
    for (path, says) in [
        (
            "/api/schedule?goal=lemonade&agents=a,b,c,d,e,f,g,h,i",
            "at most 8",
        ),
        (
            "/api/schedule?goal=lemonade&agents=robot,,person",
            "expected names",
        ),
        ("/api/schedule?goal=lemonade&max_nodes=400000", "max_nodes"),
        (
            "/api/schedule?goal=lemonade&durations=x.txt",
            "unknown parameter",
        ),
        (
            "/api/schedule?goal=lemonade&human_steps=1&algorithm=optimal",
            "drop algorithm",
        ),
    ] {
        assert_fails(&s.get(path), 400, says, path);
    }
}

/// Issue 27, hostile pass: 12 connections that each sent a search's head
/// and one byte of its 20-byte body held a search's share of the memory
/// limit each while the body never came, so a complete search waited 20 s
/// and got 503. The body is now read before the share is taken, within
/// 5 s (408 past it).
#[test]
#[cfg_attr(not(foon_data), ignore = "needs FOON_DATA, the shared data")]
fn slow_bodies_hold_no_share_of_the_memory_limit() {
    use std::io::{Read, Write};
    let data = common::shared_data();
    let s = Server::start(&["--data", data.to_str().unwrap(), "--memory-limit", "200"]);
    let head = "POST /api/search HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nContent-Length: 20\r\n\r\n{";
    let mut held = Vec::new();
    for _ in 0..12 {
        let mut c = std::net::TcpStream::connect(s.addr).unwrap();
        c.write_all(head.as_bytes()).unwrap();
        held.push(c);
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let asked = std::time::Instant::now();
    let r = s.post("/api/search", "{\"goal\": \"ice\"}");
    assert_eq!(r.status, 200, "{r:?}");
    assert!(
        asked.elapsed() < std::time::Duration::from_secs(2),
        "{:?}",
        asked.elapsed()
    );
    // A body that never comes is cut off with 408.
    let mut answer = Vec::new();
    held[0]
        .set_read_timeout(Some(std::time::Duration::from_secs(10)))
        .unwrap();
    let _ = held[0].read_to_end(&mut answer);
    let answer = String::from_utf8_lossy(&answer);
    assert!(answer.starts_with("HTTP/1.1 408"), "{answer:?}");
}
