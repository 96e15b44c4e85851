//! The server's memory budget: what the memory limit leaves beside the
//! loaded data, shared out to requests by an explicit estimate of what each
//! will hold (its body before it is parsed, a search, a copy of the problem
//! for a kitchen of its own, its answer before it is written). A request
//! waits for its share or is refused; the limit is judged on these shares,
//! not on the process's resident size, which the allocator keeps high after
//! a burst (docs/serve.md, docs/decisions.md).
//!
//! Half the budget is for requests as they are admitted (taken whole, in
//! the order they came), half for their answers, which are sized only once
//! the search is done and must find their share free at once: a request
//! that holds a share never waits for more, so none waits on another that
//! waits on it.

use super::answer::Fail;
use foon::{limits::MemoryLimit, limits::megabytes};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// The budget counts KiB: a request's share is rounded up to one.
const UNIT: u64 = 1 << 10;

/// The shares of the budget, and what the whole budget is.
pub struct Budget {
    admitted: Pool,
    answers: Pool,
    limit: Option<MemoryLimit>,
    /// What the process held when the server started (the loaded data).
    pub baseline: u64,
}

/// One half of the budget.
struct Pool {
    shares: Arc<Semaphore>,
    /// Its size in [`UNIT`]s.
    total: u32,
}

impl Pool {
    fn new(total: u32) -> Pool {
        Pool {
            shares: Arc::new(Semaphore::new(total as usize)),
            total,
        }
    }
}

/// What a request holds of the budget, given back when the last clone is
/// dropped (the request's answer written and its work ended).
#[derive(Clone, Default)]
pub struct Ticket(Arc<Mutex<Vec<OwnedSemaphorePermit>>>);

impl Budget {
    /// The budget under `limit`: the limit less what the process holds now.
    /// Without a limit (no `/proc` and no `--memory-limit`) nothing is
    /// counted.
    pub fn new(limit: Option<MemoryLimit>) -> Budget {
        let baseline = foon::limits::resident_memory().unwrap_or(0);
        let half = match limit {
            Some(l) => (l.bytes.saturating_sub(baseline) / UNIT / 2).min(u32::MAX as u64) as u32,
            None => u32::MAX,
        };
        Budget {
            admitted: Pool::new(half),
            answers: Pool::new(half),
            limit,
            baseline,
        }
    }

    /// The shares of `pool` that `bytes` take, `None` for none; more than
    /// the whole pool is refused.
    fn shares(&self, pool: &Pool, bytes: u64, what: &str) -> Result<Option<u32>, Fail> {
        match bytes.div_ceil(UNIT) {
            0 => Ok(None),
            n if n > pool.total as u64 => Err(self.too_much(pool, what, bytes)),
            n => Ok(Some(n as u32)),
        }
    }

    fn too_much(&self, pool: &Pool, what: &str, bytes: u64) -> Fail {
        let left = pool.total as u64 * UNIT;
        Fail::unavailable(match self.limit {
            Some(l) => format!(
                "{what} needs about {}, more than the {} (half of what {} leaves beside the {} the loaded data holds) that it may have",
                megabytes(bytes),
                megabytes(left),
                l.describe(),
                megabytes(self.baseline)
            ),
            None => format!("{what} needs about {}", megabytes(bytes)),
        })
    }

    /// Adds `bytes` of the admitted half to what `ticket` holds, waiting at
    /// most `wait` for other requests to give back theirs; more than the
    /// whole half is refused at once.
    pub async fn take(
        &self,
        ticket: &Ticket,
        bytes: u64,
        what: &str,
        wait: Duration,
    ) -> Result<(), Fail> {
        let pool = &self.admitted;
        let Some(units) = self.shares(pool, bytes, what)? else {
            return Ok(());
        };
        let permit = tokio::time::timeout(wait, pool.shares.clone().acquire_many_owned(units))
            .await
            .map_err(|_| busy(what, bytes))?
            .map_err(|_| Fail::unavailable("the server is stopping"))?;
        ticket.0.lock().expect("not poisoned").push(permit);
        Ok(())
    }

    /// Adds `bytes` of the answers' half to what `ticket` holds, if they
    /// are free now; else the request is refused.
    pub fn take_now(&self, ticket: &Ticket, bytes: u64, what: &str) -> Result<(), Fail> {
        let pool = &self.answers;
        let Some(units) = self.shares(pool, bytes, what)? else {
            return Ok(());
        };
        let permit = pool
            .shares
            .clone()
            .try_acquire_many_owned(units)
            .map_err(|_| busy(what, bytes))?;
        ticket.0.lock().expect("not poisoned").push(permit);
        Ok(())
    }
}

fn busy(what: &str, bytes: u64) -> Fail {
    Fail::unavailable(format!(
        "the server is busy: {what} needs about {} of the memory limit, which other requests hold; try again",
        megabytes(bytes)
    ))
}

/// What reading and parsing a body of `bytes` holds: the text and the
/// objects made of it ([`foon::limits::SMALL_BYTES_PER_BYTE`] a byte, as
/// for a kitchen file).
pub fn body_bytes(bytes: u64) -> u64 {
    bytes.saturating_mul(1 + foon::limits::SMALL_BYTES_PER_BYTE)
}

/// What every request holds however small: its head, its answer's
/// envelope, the task that serves it.
pub const REQUEST_BYTES: u64 = 64 << 10;
