//! Ctrl-C. A long run (an experiment over many goals, generating a large
//! FOON) stops at the next safe point when interrupted: between two goals,
//! between two recipes, never in the middle of writing a file. Outside such
//! runs Ctrl-C ends the process at once, which is safe because nothing is
//! being written (every file the tool writes goes through
//! [`crate::fsutil::write_atomic`], so it is whole or absent anyway; the
//! safe points only spare the temporary file a rename would have replaced).
//!
//! The searches that can run long (the exact searches' branch and bound and
//! landmark rounds, the sound searches' backtracking, the explanation of a
//! goal that cannot be made) look at the flag as they go, through a
//! [`Poll`], and end early once it is set: their answer is then incomplete
//! and is to be thrown away, which [`crate::search::try_retrieve`]
//! and [`crate::experiment::run_with`] do (the latter returns the rows done
//! before the search that was stopped).

use crate::error::{Error, Result};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);
/// How many [`Polling`] guards are alive.
static POLLING: AtomicUsize = AtomicUsize::new(0);

/// Exit status after an interruption (128 + SIGINT), as shells report it.
pub const EXIT_STATUS: u8 = 130;

/// Installs the handler; call once, from the command's `main`.
pub fn install() -> Result<()> {
    ctrlc::set_handler(|| {
        if POLLING.load(Ordering::SeqCst) > 0 {
            STOP.store(true, Ordering::SeqCst);
        } else {
            eprintln!("interrupted");
            std::process::exit(EXIT_STATUS.into());
        }
    })
    .map_err(|e| Error::Usage(format!("cannot install the Ctrl-C handler: {e}")))
}

/// Whether Ctrl-C was pressed while someone was polling.
pub fn requested() -> bool {
    STOP.load(Ordering::SeqCst)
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

pub fn polling() -> Polling {
    POLLING.fetch_add(1, Ordering::SeqCst);
    Polling(())
}

impl Drop for Polling {
    fn drop(&mut self) {
        POLLING.fetch_sub(1, Ordering::SeqCst);
    }
}
