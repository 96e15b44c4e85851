//! The bounded runner itself: it reports exit status, output, peak memory,
//! and kills a run past its time bound.

mod hostile_util;
use hostile_util::{Bounds, run};
use std::time::Duration;

#[test]
fn a_normal_run_is_measured() {
    let r = run(
        &["experiment", "--algorithms", "ids"],
        None,
        &Bounds::default(),
    );
    r.expect(0, "");
    assert!(String::from_utf8_lossy(&r.stdout).contains("tomato salad"));
    assert!(r.peak_rss > 1 << 20, "{} bytes", r.peak_rss);
    assert!(r.peak_rss < 200 << 20, "{} bytes", r.peak_rss);
}

#[test]
fn a_run_past_its_time_bound_is_killed() {
    // Reading a FOON from a standard input that never ends.
    let bounds = Bounds {
        time: Duration::from_millis(300),
        ..Bounds::default()
    };
    let r = hostile_util::run_in(
        None,
        &["stats", "/dev/stdin"],
        None,
        &Bounds {
            time: bounds.time,
            ..bounds.clone()
        },
    );
    // /dev/stdin is /dev/null here: it ends at once.
    assert!(!r.timed_out);
    let fifo_dir = tempfile::tempdir().unwrap();
    let fifo = fifo_dir.path().join("never");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let r = run(&["stats", fifo.to_str().unwrap()], None, &bounds);
    assert!(r.timed_out, "{r:?}");
    assert_eq!(r.signal, Some(libc::SIGKILL));
}
