//! Long calls: the work runs on a thread of its own with the GIL released, while the calling
//! thread wakes every 50 ms to let Python handle signals; Ctrl-C (`KeyboardInterrupt`) cancels
//! the work through [`Progress::cancel`] and returns once it has stopped. `threads=` bounds
//! the call to a rayon pool of that size.

use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;
use roadchaos_rqa::{Progress, RqaError};

use crate::errors::{ComputationFailed, InvalidArgument, TooMuchMemory};

/// How often the waiting thread looks for a signal.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// Why a call failed, before it becomes a Python exception.
#[derive(Debug)]
pub(crate) enum Failure {
    /// A bad argument or input (`ValueError`), the library's message.
    Value(String),
    /// More memory than allowed (`MemoryError`).
    Memory(String),
    /// Valid arguments, no answer (`RuntimeError`): a continuation that does not converge.
    Computation(String),
    /// Stopped by [`Progress::cancel`]: the signal's own exception is raised instead.
    Cancelled,
}

impl From<RqaError> for Failure {
    fn from(e: RqaError) -> Self {
        match e {
            RqaError::Cancelled => Failure::Cancelled,
            RqaError::NetworkTooLarge { .. } | RqaError::TooManyLines { .. } => {
                Failure::Memory(e.to_string())
            }
            e => Failure::Value(e.to_string()),
        }
    }
}

impl From<roadchaos_escape::ExperimentError> for Failure {
    fn from(e: roadchaos_escape::ExperimentError) -> Self {
        match e {
            roadchaos_escape::ExperimentError::Cancelled => Failure::Cancelled,
            e => Failure::Value(e.to_string()),
        }
    }
}

impl From<roadchaos_melnikov::MelnikovError> for Failure {
    fn from(e: roadchaos_melnikov::MelnikovError) -> Self {
        Failure::Value(e.to_string())
    }
}

impl From<Failure> for PyErr {
    fn from(f: Failure) -> Self {
        match f {
            Failure::Value(m) => InvalidArgument::new_err(m),
            Failure::Memory(m) => TooMuchMemory::new_err(m),
            Failure::Computation(m) => ComputationFailed::new_err(m),
            // only reached when the work cancelled itself, which no caller does
            Failure::Cancelled => ComputationFailed::new_err("cancelled"),
        }
    }
}

/// An `InvalidArgument` (a `ValueError`) naming the argument as Python would show it: `f"{name}={value!r}: {why}"`.
pub(crate) fn bad(name: &str, value: impl Shown, why: impl std::fmt::Display) -> PyErr {
    InvalidArgument::new_err(format!("{name}={}: {why}", value.shown()))
}

/// A value as Python's `repr()` writes it (`nan`, `True`, `'text'`, `(1, 2)`), for messages.
pub(crate) trait Shown {
    /// The text.
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        if self.is_nan() {
            "nan".into()
        } else if self.is_infinite() {
            if *self > 0.0 { "inf" } else { "-inf" }.into()
        } else {
            format!("{self:?}")
        }
    }
}

impl Shown for bool {
    fn shown(&self) -> String {
        if *self { "True" } else { "False" }.into()
    }
}

impl Shown for &str {
    fn shown(&self) -> String {
        format!("'{self}'")
    }
}

impl Shown for String {
    fn shown(&self) -> String {
        self.as_str().shown()
    }
}

macro_rules! shown_as_display {
    ($($t:ty),*) => {$(
        impl Shown for $t {
            fn shown(&self) -> String {
                self.to_string()
            }
        }
    )*};
}
shown_as_display!(usize, u64, i64, i32);

impl<A: Shown, B: Shown> Shown for (A, B) {
    fn shown(&self) -> String {
        format!("({}, {})", self.0.shown(), self.1.shown())
    }
}

impl<T: Shown> Shown for &T {
    fn shown(&self) -> String {
        (*self).shown()
    }
}

impl<T: Shown> Shown for Vec<T> {
    fn shown(&self) -> String {
        let items: Vec<String> = self.iter().map(Shown::shown).collect();
        format!("[{}]", items.join(", "))
    }
}

/// The pool of a call: `None` runs on rayon's global pool (its size from `RAYON_NUM_THREADS`,
/// else one thread per core).
pub(crate) fn pool(threads: Option<usize>) -> PyResult<Option<rayon::ThreadPool>> {
    match threads {
        None => Ok(None),
        Some(0) => Err(bad("threads", 0, "at least 1 thread (None: one per core)")),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(Some)
            .map_err(|e| bad("threads", n, e)),
    }
}

/// Runs `work` with the GIL released on a thread of its own (in the pool of `threads`),
/// handling Python's signals while it runs: a `KeyboardInterrupt` (or any exception a signal
/// handler raises) cancels the work's [`Progress`], waits for it to stop and is raised.
pub(crate) fn interruptible<T, W>(py: Python<'_>, threads: Option<usize>, work: W) -> PyResult<T>
where
    T: Send,
    W: FnOnce(&Progress) -> Result<T, Failure> + Send,
{
    let pool = pool(threads)?;
    let progress = Progress::new();
    std::thread::scope(|scope| {
        let (tx, mut rx) = mpsc::channel();
        let progress = &progress;
        let pool = pool.as_ref();
        scope.spawn(move || {
            let result = match pool {
                Some(p) => p.install(|| work(progress)),
                None => work(progress),
            };
            // the receiver is gone only if the waiting thread panicked
            let _ = tx.send(result);
        });
        loop {
            let (back, received) = py.detach(move || {
                let r = rx.recv_timeout(SIGNAL_POLL);
                (rx, r)
            });
            rx = back;
            match received {
                Ok(result) => return result.map_err(PyErr::from),
                Err(RecvTimeoutError::Timeout) => {
                    if let Err(signal) = py.check_signals() {
                        progress.cancel();
                        // the engines stop at their next tile, column or window
                        let _ = py.detach(move || rx.recv());
                        return Err(signal);
                    }
                }
                // the worker panicked: the scope re-raises its panic (a PanicException)
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(ComputationFailed::new_err("the computation failed"));
                }
            }
        }
    })
}
