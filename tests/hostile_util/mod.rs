//! Running the `foon` binary as a hostile tester would: under a bound on
//! time (the process is killed past it) and on address space (so a runaway
//! allocation fails inside the process instead of taking the machine), and
//! measuring its peak resident memory. Shared by the `tests/hostile_*.rs`
//! suites.
#![allow(dead_code)]

use std::io::Write;
use std::os::unix::process::CommandExt;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What a bounded run gave.
#[derive(Debug)]
pub struct Run {
    /// The exit status, or `None` when a signal ended it.
    pub code: Option<i32>,
    /// The signal that ended it, if any.
    pub signal: Option<i32>,
    /// Standard output.
    pub stdout: Vec<u8>,
    /// Standard error.
    pub stderr: String,
    /// Peak resident memory, in bytes, from wait4. It counts the pages of
    /// the test process that the child held between fork and exec, so it is
    /// never below the test process's own resident size: see [`Run::hwm`].
    pub peak_rss: u64,
    /// Peak resident memory of the command itself, in bytes: `VmHWM` of
    /// `/proc/PID/status`, read every millisecond while it runs (0 where
    /// `/proc` is missing). Its last look is at most a millisecond before
    /// the exit.
    pub hwm: u64,
    /// Wall-clock time.
    pub elapsed: Duration,
    /// CPU time of the command (user and system, from `wait4`): a bound on
    /// work that other processes on the machine do not move, as they move
    /// the wall clock.
    pub cpu: Duration,
    /// The time bound was reached and the process killed.
    pub timed_out: bool,
}

impl Run {
    /// The first line of standard error.
    pub fn first_line(&self) -> &str {
        self.stderr.lines().next().unwrap_or("")
    }

    /// Asserts the exit status, that nothing panicked, and that standard
    /// error starts with `prefix`.
    pub fn expect(&self, code: i32, prefix: &str) -> &Self {
        assert!(
            !self.timed_out,
            "timed out after {:?}: {self:?}",
            self.elapsed
        );
        assert!(!self.stderr.contains("panicked"), "panic: {}", self.stderr);
        assert_eq!(self.code, Some(code), "{self:?}");
        assert!(
            self.first_line().starts_with(prefix),
            "first line {:?}, expected it to start with {prefix:?}",
            self.first_line()
        );
        self
    }
}

/// How a run is bounded.
#[derive(Clone, Debug)]
pub struct Bounds {
    /// Killed past this.
    pub time: Duration,
    /// Address space the process may map (RLIMIT_AS).
    pub address_space: u64,
}

impl Default for Bounds {
    fn default() -> Self {
        Bounds {
            time: Duration::from_secs(20),
            address_space: 4 << 30,
        }
    }
}

/// Runs `foon ARGS` with `stdin` (or nothing) under `bounds`.
pub fn run(args: &[&str], stdin: Option<&[u8]>, bounds: &Bounds) -> Run {
    run_in(None, args, stdin, bounds)
}

/// [`run`] in the directory `dir`.
pub fn run_in(
    dir: Option<&std::path::Path>,
    args: &[&str],
    stdin: Option<&[u8]>,
    bounds: &Bounds,
) -> Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_foon"));
    cmd.args(args)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if let Some(d) = dir {
        cmd.current_dir(d);
    }
    let limit = bounds.address_space;
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        cmd.pre_exec(move || {
            let r = libc::rlimit {
                rlim_cur: limit,
                rlim_max: limit,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &r) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let start = Instant::now();
    let mut child = cmd.spawn().expect("the foon binary starts");
    let pid = child.id() as libc::pid_t;
    if let Some(bytes) = stdin {
        let mut input = child.stdin.take().unwrap();
        let bytes = bytes.to_vec();
        // A writer thread, so that a process that stops reading early (and
        // a pipe that fills) cannot block the test.
        std::thread::spawn(move || {
            let _ = input.write_all(&bytes);
        });
    }
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let out_t = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = std::io::Read::read_to_end(&mut out, &mut v);
        v
    });
    let err_t = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = std::io::Read::read_to_end(&mut err, &mut v);
        v
    });
    let mut status = 0;
    // SAFETY: plain system calls on our own child's pid.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let mut timed_out = false;
    let mut hwm = 0;
    let status_file = format!("/proc/{pid}/status");
    loop {
        // Before the exec the child is a copy of this process: a look then
        // would count this process's pages.
        if let Ok(text) = std::fs::read_to_string(&status_file)
            && text.lines().any(|l| l == "Name:\tfoon")
            && let Some(kb) = text
                .lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        {
            hwm = hwm.max(kb * 1024);
        }
        let r = unsafe { libc::wait4(pid, &mut status, libc::WNOHANG, &mut usage) };
        if r == pid {
            break;
        }
        if start.elapsed() > bounds.time {
            timed_out = true;
            unsafe {
                libc::kill(pid, libc::SIGKILL);
                libc::wait4(pid, &mut status, 0, &mut usage);
            }
            break;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    let elapsed = start.elapsed();
    let stdout = out_t.join().unwrap();
    let stderr = String::from_utf8_lossy(&err_t.join().unwrap()).into_owned();
    // The child is reaped; std must not wait for it again.
    std::mem::forget(child);
    let (code, signal) = if libc::WIFEXITED(status) {
        (Some(libc::WEXITSTATUS(status)), None)
    } else {
        (None, Some(libc::WTERMSIG(status)))
    };
    Run {
        code,
        signal,
        stdout,
        stderr,
        peak_rss: usage.ru_maxrss as u64 * 1024,
        hwm,
        elapsed,
        cpu: cpu_of(&usage),
        timed_out,
    }
}

fn cpu_of(u: &libc::rusage) -> Duration {
    let t = |v: libc::timeval| Duration::new(v.tv_sec as u64, v.tv_usec as u32 * 1000);
    t(u.ru_utime) + t(u.ru_stime)
}

/// The embedded example's kitchen directory, for runs that need files.
pub const EXAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/kitchen");

/// Bytes in MiB, for messages.
pub fn mib(bytes: u64) -> f64 {
    bytes as f64 / (1u64 << 20) as f64
}
