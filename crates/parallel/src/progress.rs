//! The one way a long run reports how far it got and is asked to stop: a [`Progress`] passed by
//! reference as the last argument of every long-running function of the workspace.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};

/// Progress of a running computation, readable from another thread (a progress bar), and the
/// way to stop it from there (Ctrl-C).
///
/// The function doing the work adds its units to [`total`](Self::get) when it knows them and
/// to `done` as they finish (matrix entries for a recurrence analysis, grid points for a sweep
/// or a basin, samples for a drive, parameter values for a diagram: each function says which).
/// After [`cancel`](Self::cancel) it skips the work left, checked once per work unit, and
/// returns its crate's `Cancelled` error, never a partial result. Counters are relaxed
/// atomics: cheap, and exact once the run has returned.
///
/// ```
/// use roadchaos_parallel::Progress;
/// let p = Progress::new();
/// p.add_total(10);
/// p.advance(4);
/// assert_eq!(p.get(), (4, 10));
/// assert!(!p.is_cancelled());
/// p.cancel();
/// assert!(p.is_cancelled());
/// ```
#[derive(Debug, Default)]
pub struct Progress {
    done: AtomicU64,
    total: AtomicU64,
    cancelled: AtomicBool,
}

impl Progress {
    /// A fresh counter at `(0, 0)`, not cancelled: what a caller passes that wants neither.
    pub fn new() -> Self {
        Self::default()
    }
    /// `(done, total)` units so far.
    pub fn get(&self) -> (u64, u64) {
        (self.done.load(Relaxed), self.total.load(Relaxed))
    }
    /// Asks the run to stop as soon as it can (from any thread).
    pub fn cancel(&self) {
        self.cancelled.store(true, Relaxed);
    }
    /// Whether [`cancel`](Self::cancel) was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Relaxed)
    }
    /// Adds `n` units to the total (by the function doing the work).
    pub fn add_total(&self, n: u64) {
        self.total.fetch_add(n, Relaxed);
    }
    /// Adds `n` finished units (by the function doing the work).
    pub fn advance(&self, n: u64) {
        self.done.fetch_add(n, Relaxed);
    }
    /// `Err(cancelled)` once [`cancel`](Self::cancel) was called, else `Ok(value)`: what a
    /// function doing the work returns after its run, so that a result computed with skipped
    /// work never leaves it.
    pub fn unless_cancelled<T, E>(&self, value: T, cancelled: E) -> Result<T, E> {
        if self.is_cancelled() {
            Err(cancelled)
        } else {
            Ok(value)
        }
    }
}
