//! What a run may use and how it shows its progress: the thread count (`--jobs`), the memory
//! a run would need against what is available (`sysinfo`), a progress bar with an ETA on a
//! terminal, and the signals that cut a run short (SIGINT, SIGTERM, SIGHUP: `signal-hook`).

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use roadchaos_escape::Progress;

use crate::error::{CliError, Failure};

/// Threads allowed per core: `--jobs` above this many times the cores is refused.
pub const JOBS_PER_CORE: usize = 4;

/// Sets the number of worker threads for the whole run, refusing 0 and more than
/// [`JOBS_PER_CORE`] × the cores.
pub fn set_jobs(jobs: Option<usize>) -> Result<(), CliError> {
    let Some(n) = jobs else { return Ok(()) };
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    let max = JOBS_PER_CORE * cores;
    if n == 0 || n > max {
        return Err(CliError::usage(format!(
            "--jobs {n}: must be between 1 and {max} ({JOBS_PER_CORE} x the {cores} cores)"
        )));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build_global()
        .map_err(|e| CliError::usage(format!("--jobs {n}: {e}")))
}

/// What [`available_memory_mb`] assumes where the system does not say.
const FALLBACK_MB: u64 = 4096;

/// Memory available to this process in MB: the system's available memory, or the cgroup's
/// free memory when that is less (a container, a Slurm job).
pub fn available_memory_mb() -> u64 {
    let Ok(mut sys) = sysinfo::System::new() else {
        return FALLBACK_MB;
    };
    sys.refresh_memory();
    let mut bytes = sys.available_memory();
    if let Some(c) = sys.cgroup_limits() {
        bytes = bytes.min(c.free_memory);
    }
    bytes / (1 << 20)
}

/// The memory a run may use in MB: `limit_mb` (`--max-memory`), by default half of what is
/// available.
fn memory_limit_mb(limit_mb: Option<u64>) -> u64 {
    limit_mb.unwrap_or_else(|| available_memory_mb() / 2)
}

/// [`memory_limit_mb`] in bytes.
pub fn memory_limit_bytes(limit_mb: Option<u64>) -> u64 {
    memory_limit_mb(limit_mb).saturating_mul(1 << 20)
}

/// Refuses a run that would need more than `limit_mb` (default: half of what is available).
pub fn check_memory(what: &str, need_bytes: u64, limit_mb: Option<u64>) -> Result<(), CliError> {
    let limit = memory_limit_mb(limit_mb);
    let need_mb = need_bytes.div_ceil(1 << 20);
    if need_mb > limit {
        return Err(CliError::usage(format!(
            "{what} needs about {need_mb} MB, over the limit of {limit} MB (--max-memory; default half of the available memory)"
        )));
    }
    Ok(())
}

/// Set by the first SIGINT, SIGTERM or SIGHUP during a watched run.
static INTERRUPTED: OnceLock<Arc<AtomicBool>> = OnceLock::new();
/// Whether a signal now ends the process at once: outside a watched run
/// ([`with_progress_bar`]), and after a first signal inside one.
static AT_ONCE: OnceLock<Arc<AtomicBool>> = OnceLock::new();

fn flag(f: &'static OnceLock<Arc<AtomicBool>>, initial: bool) -> &'static Arc<AtomicBool> {
    f.get_or_init(|| Arc::new(AtomicBool::new(initial)))
}

/// Installs the signal handlers: a signal during a long run asks it to stop (it stops at its
/// next work unit and writes nothing; exit 130); a signal at any other moment, or a second
/// one, ends the process at once with exit 130, as without a handler.
pub fn handle_signals() {
    #[cfg(unix)]
    let signals = [
        signal_hook::consts::SIGINT,
        signal_hook::consts::SIGTERM,
        signal_hook::consts::SIGHUP,
    ];
    #[cfg(not(unix))]
    let signals = [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM];
    let (interrupted, at_once) = (flag(&INTERRUPTED, false), flag(&AT_ONCE, true));
    for signal in signals {
        // in this order: end now if so asked, else note the signal and end at the next one;
        // a handler that cannot be installed leaves the signal's default (it ends the process)
        let _ = signal_hook::flag::register_conditional_shutdown(
            signal,
            Failure::Interrupted as i32,
            Arc::clone(at_once),
        );
        let _ = signal_hook::flag::register(signal, Arc::clone(interrupted));
        let _ = signal_hook::flag::register(signal, Arc::clone(at_once));
    }
}

/// Whether a signal asked the run to stop.
pub fn interrupted() -> bool {
    flag(&INTERRUPTED, false).load(Ordering::SeqCst)
}

/// Runs `work` on a worker thread while a progress bar (on a terminal only) shows `progress`
/// with the elapsed time and an ETA; a signal cancels `progress`, and a run a signal cut short
/// is an error (exit 130), whatever `work` returned, so that nothing is written.
pub fn with_progress_bar<R: Send>(
    label: &str,
    progress: &Progress,
    work: impl FnOnce() -> R + Send,
) -> Result<R, CliError> {
    watched(label, &|| progress.get(), &|| progress.cancel(), work)
}

/// [`with_progress_bar`] for a run that reports its progress by `poll() = (done, total)` and
/// cannot be cancelled: a signal is an error once it ends.
pub fn with_progress_poll<R: Send>(
    label: &str,
    poll: impl Fn() -> (u64, u64) + Sync,
    work: impl FnOnce() -> R + Send,
) -> Result<R, CliError> {
    watched(label, &poll, &|| {}, work)
}

fn watched<R: Send>(
    label: &str,
    poll: &(dyn Fn() -> (u64, u64) + Sync),
    cancel: &(dyn Fn() + Sync),
    work: impl FnOnce() -> R + Send,
) -> Result<R, CliError> {
    let at_once = flag(&AT_ONCE, true);
    if !interrupted() {
        at_once.store(false, Ordering::SeqCst);
    }
    let r = std::thread::scope(|scope| {
        let watcher = std::thread::current();
        let worker = scope.spawn(move || {
            let r = work();
            watcher.unpark();
            r
        });
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(1);
            bar.set_style(
                indicatif::ProgressStyle::with_template(&format!(
                    "{{spinner}} {label} {{percent:>3}}% [{{bar:40}}] {{pos}}/{{len}} {{elapsed}} (eta {{eta}})"
                ))
                .expect("a fixed template")
                .progress_chars("=> "),
            );
            bar
        });
        let mut said = false;
        while !worker.is_finished() {
            if interrupted() {
                if !said {
                    eprintln!(
                        "roadchaos: interrupted; stopping without writing (a second signal stops at once)"
                    );
                    said = true;
                }
                cancel();
            }
            if let Some(bar) = &bar {
                let (done, total) = poll();
                bar.set_length(total.max(1));
                bar.set_position(done);
            }
            std::thread::park_timeout(Duration::from_millis(100));
        }
        if let Some(bar) = bar {
            bar.finish_and_clear();
        }
        match worker.join() {
            Ok(r) => r,
            Err(panic) => std::panic::resume_unwind(panic),
        }
    });
    at_once.store(true, Ordering::SeqCst);
    if interrupted() {
        return Err(CliError::interrupted());
    }
    Ok(r)
}
