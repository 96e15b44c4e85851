//! Ctrl-C. A long run (an experiment over many goals, generating a large
//! FOON) stops at the next safe point when interrupted: between two goals,
//! between two recipes, between two MiB of a file the generator writes.
//! Outside such runs Ctrl-C ends the process at once; the files being
//! written then are whole or absent anyway (every file the tool writes goes
//! through a whole-or-nothing write), and the handler removes the temporary
//! files of those writes before it ends the process. A second Ctrl-C during
//! a run that polls ends it at once in the same way.
//!
//! The searches that can run long (the exact searches' branch and bound and
//! landmark rounds, the sound searches' backtracking, the explanation of a
//! goal that cannot be made) look at the flag as they go, through a
//! [`Poll`], and end early once it is set: their answer is then incomplete
//! and is to be thrown away, which [`crate::search::try_retrieve`]
//! and `crate::experiment::run_with` do (the latter returns the rows done
//! before the search that was stopped).

use crate::error::{Error, Result};
use std::io::Write;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);
/// How many [`Polling`] guards are alive.
static POLLING: AtomicUsize = AtomicUsize::new(0);

/// Exit status after an interruption (128 + SIGINT), as shells report it.
pub const EXIT_STATUS: u8 = 130;

/// Installs the handler; call once, from the command's `main`.
pub fn install() -> Result<()> {
    ctrlc::set_handler(|| {
        if POLLING.load(Ordering::SeqCst) > 0 && !STOP.swap(true, Ordering::SeqCst) {
            return;
        }
        // Nothing of ours is left behind, and nothing is renamed after.
        let _held = crate::util::atomic_write::abandon_all();
        // Never a panic: a closed or full standard error loses the word.
        let _ = writeln!(std::io::stderr(), "interrupted");
        std::process::exit(EXIT_STATUS.into());
    })
    .map_err(|e| Error::Usage(format!("cannot install the Ctrl-C handler: {e}")))
}

thread_local! {
    /// This thread's deadline, under [`with_deadline`].
    static DEADLINE: std::cell::Cell<Option<std::time::Instant>> =
        const { std::cell::Cell::new(None) };
}

/// Whether Ctrl-C was pressed while someone was polling, or this thread's
/// deadline ([`with_deadline`]) has passed.
pub fn requested() -> bool {
    STOP.load(Ordering::SeqCst)
        || DEADLINE.with(|d| d.get().is_some_and(|t| std::time::Instant::now() >= t))
}

/// Runs `f` on this thread with a deadline: once it passes, [`requested`]
/// is true on this thread (and only here), so the long searches stop as
/// they stop for Ctrl-C and their answer is thrown away. The server gives
/// each piece of work its time limit so: a search past it gives its core
/// back instead of holding it to the end.
pub fn with_deadline<T>(deadline: std::time::Instant, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<std::time::Instant>);
    impl Drop for Restore {
        fn drop(&mut self) {
            DEADLINE.with(|d| d.set(self.0));
        }
    }
    let _restore = Restore(DEADLINE.with(|d| d.replace(Some(deadline))));
    f()
}

/// This thread's deadline, if it runs under [`with_deadline`]: for work
/// handed to another thread, which is to stop at the same time.
pub fn deadline() -> Option<std::time::Instant> {
    DEADLINE.with(std::cell::Cell::get)
}

/// How many steps of a loop go between two looks at the flag: see [`Poll`].
pub const POLL_EVERY: u32 = 1024;

/// The flag as a long loop reads it: [`Poll::stop`] may be asked at every
/// step, and looks at the flag once every [`POLL_EVERY`] of them (well under
/// a millisecond of work apart), so that a stopped search ends within a
/// fraction of a second however large its input.
#[derive(Debug, Default)]
pub struct Poll {
    steps: u32,
}

impl Poll {
    /// A poll that has not looked yet.
    pub fn new() -> Poll {
        Poll::default()
    }

    /// Counts one step; true once Ctrl-C was pressed under [`polling`].
    pub fn stop(&mut self) -> bool {
        self.steps += 1;
        if self.steps < POLL_EVERY {
            return false;
        }
        self.steps = 0;
        requested()
    }
}

/// While a guard is alive, Ctrl-C sets the flag that [`requested`] reads
/// instead of ending the process.
pub struct Polling(());

/// Starts polling: until the guard is dropped, Ctrl-C sets the flag that
/// [`requested`] reads instead of ending the process.
pub fn polling() -> Polling {
    POLLING.fetch_add(1, Ordering::SeqCst);
    Polling(())
}

impl Drop for Polling {
    fn drop(&mut self) {
        POLLING.fetch_sub(1, Ordering::SeqCst);
    }
}
