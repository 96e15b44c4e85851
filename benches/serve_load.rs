//! The load test of `foon serve` (docs/serve.md): 1,000 search requests
//! from 8 concurrent clients on the loopback interface, every answer
//! checked against `foon search --format json` for the same goal and
//! algorithm, with the latencies' median and 99th percentile; beside it, in
//! the same run, the same requests from one client at a time. The data is
//! `FOON_DATA` (else the embedded example); the requests cycle through
//! every goal of its goal list with the five algorithms. Bounded: a fixed
//! count of requests, each with a 60 s read timeout, to 127.0.0.1 only.
//!
//! `FOON_DATA=../shared/foon cargo bench --bench serve_load`

#[path = "../tests/serve_util/mod.rs"]
mod serve_util;

use serve_util::{ALGORITHMS, Server, enc, search_cli, untimed};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const REQUESTS: usize = 1000;
const CLIENTS: usize = 8;

fn percentile(sorted: &[Duration], p: f64) -> Duration {
    let i = ((sorted.len() as f64 * p).ceil() as usize).clamp(1, sorted.len()) - 1;
    sorted[i]
}

/// Sends `REQUESTS` requests from `clients` threads; returns the latencies
/// and the wall time. Panics on any wrong answer.
fn run(
    s: &Arc<Server>,
    cases: &Arc<Vec<(String, serde_json::Value)>>,
    clients: usize,
) -> (Vec<Duration>, Duration) {
    let next = Arc::new(AtomicUsize::new(0));
    let times = Arc::new(Mutex::new(Vec::with_capacity(REQUESTS)));
    let started = Instant::now();
    let threads: Vec<_> = (0..clients)
        .map(|_| {
            let (s, cases, next, times) = (s.clone(), cases.clone(), next.clone(), times.clone());
            std::thread::spawn(move || {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= REQUESTS {
                        break;
                    }
                    let (path, want) = &cases[i % cases.len()];
                    let t = Instant::now();
                    let r = s.get(path);
                    let took = t.elapsed();
                    assert_eq!(r.status, 200, "{path}: {}", r.body);
                    assert_eq!(&untimed(r.json()), want, "{path}: a wrong answer");
                    times.lock().unwrap().push(took);
                }
            })
        })
        .collect();
    for t in threads {
        t.join().expect("every answer right");
    }
    let wall = started.elapsed();
    let mut times = Arc::try_unwrap(times).unwrap().into_inner().unwrap();
    times.sort();
    assert_eq!(times.len(), REQUESTS);
    (times, wall)
}

fn main() {
    let data = std::env::var("FOON_DATA").ok();
    let data_args: Vec<&str> = match &data {
        Some(d) => vec!["--data", d.as_str()],
        None => vec![],
    };
    let s = Arc::new(Server::start(&data_args));
    let goals = s.get("/api/goals").json();
    let mut cases = Vec::new();
    for g in goals.as_array().unwrap() {
        let goal = g["label"].as_str().unwrap();
        for a in ALGORITHMS {
            cases.push((
                format!("/api/search?goal={}&algorithm={a}", enc(goal)),
                search_cli(goal, a, &data_args),
            ));
        }
    }
    let cases = Arc::new(cases);
    println!(
        "foon serve load test: {} ({} goal-algorithm pairs), {REQUESTS} requests each run, a connection per request",
        data.as_deref().unwrap_or("the embedded example"),
        cases.len()
    );
    for clients in [1, CLIENTS] {
        let (times, wall) = run(&s, &cases, clients);
        println!(
            "{clients} client(s): all {REQUESTS} answers right; p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms; {:.0} requests/s",
            percentile(&times, 0.50).as_secs_f64() * 1e3,
            percentile(&times, 0.99).as_secs_f64() * 1e3,
            times.last().unwrap().as_secs_f64() * 1e3,
            REQUESTS as f64 / wall.as_secs_f64()
        );
    }
}
