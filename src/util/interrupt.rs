//! Ctrl-C. A long run (an experiment over many goals, generating a large
//! FOON) stops at the next safe point when interrupted: between two goals,
//! between two recipes, between two MiB of a file the generator writes.
//! Outside such runs Ctrl-C ends the process at once; the files being
//! written then are whole or absent anyway (every file the tool writes goes
//! through a whole-or-nothing write), and the handler removes the temporary
//! files of those writes before it ends the process. A second Ctrl-C during
//! a run that polls ends it at once in the same way.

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
        let _held = crate::util::atomic_file::abandon_all();
        // Never a panic: a closed or full standard error loses the word.
        let _ = writeln!(std::io::stderr(), "interrupted");
        std::process::exit(EXIT_STATUS.into());
    })
    .map_err(|e| Error::Usage(format!("cannot install the Ctrl-C handler: {e}")))
}

/// Whether Ctrl-C was pressed while someone was polling.
pub fn requested() -> bool {
    STOP.load(Ordering::SeqCst)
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
