//! Loops over work units, on rayon's pool with the `rayon` feature and serially without it, with
//! the same results either way: maps keep the order of their items, folds merge per-task states
//! (the merge must not depend on how the range was split for the results to be the same).
//!
//! - [`map_in_order`], [`map_init`]: `f` of every item or index, in order (with per-task
//!   scratch).
//! - [`fold_range`]: a fold over an index range into per-task states, merged.
//! - [`for_each_in`], [`for_each_mut`], [`for_each_chunk_mut`]: side effects per index, item or
//!   chunk.
//! - [`worker_count`], [`worker_index`]: the pool's size and the calling worker (per-worker
//!   buffers).
//! - [`Progress`]: how far a long run got, and the way to stop it, passed to every
//!   long-running function of the workspace.
//!
//! ```
//! use roadchaos_parallel::{fold_range, map_in_order};
//! assert_eq!(map_in_order(&[1u64, 2, 3], |x| x * x), [1, 4, 9]);
//! assert_eq!(fold_range(0..1000, || 0u64, |s, i| s + i as u64, |a, b| a + b), 499_500);
//! ```

#![deny(missing_docs)]

use std::ops::Range;

mod progress;

pub use progress::Progress;

/// `f` of every item, in order.
pub fn map_in_order<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync + Send) -> Vec<R> {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        items.iter().map(f).collect()
    }
}

/// `f(scratch, i)` for every `i` of `0..n`, in order, with one `scratch` from `init` per task.
pub fn map_init<S, R: Send>(
    n: usize,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(&mut S, usize) -> R + Sync + Send,
) -> Vec<R> {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        (0..n).into_par_iter().map_init(init, f).collect()
    }
    #[cfg(not(feature = "rayon"))]
    {
        let mut s = init();
        (0..n).map(|i| f(&mut s, i)).collect()
    }
}

/// Folds `f` over `range` into per-task states from `init`, then merges them with `merge`.
pub fn fold_range<S: Send>(
    range: Range<usize>,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(S, usize) -> S + Sync + Send,
    merge: impl Fn(S, S) -> S + Sync + Send,
) -> S {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        range.into_par_iter().fold(&init, &f).reduce(&init, &merge)
    }
    #[cfg(not(feature = "rayon"))]
    {
        let _ = &merge;
        range.fold(init(), f)
    }
}

/// `f(i)` for every `i` of `range`, in parallel when `parallel` (and the feature) allow it.
pub fn for_each_in(parallel: bool, range: Range<usize>, f: impl Fn(usize) + Sync + Send) {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        if parallel && range.len() > 1 {
            range.into_par_iter().for_each(f);
            return;
        }
    }
    let _ = parallel;
    range.for_each(f);
}

/// `f(item)` for every item of `items`.
pub fn for_each_mut<T: Send>(items: &mut [T], f: impl Fn(&mut T) + Sync + Send) {
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        items.par_iter_mut().for_each(f);
    }
    #[cfg(not(feature = "rayon"))]
    {
        items.iter_mut().for_each(f);
    }
}

/// `f((k, chunk))` for every `size`-long chunk `k` of `data` (the last one shorter); nothing for
/// `size` 0.
pub fn for_each_chunk_mut<T: Send>(
    data: &mut [T],
    size: usize,
    f: impl Fn((usize, &mut [T])) + Sync + Send,
) {
    if size == 0 {
        return;
    }
    #[cfg(feature = "rayon")]
    {
        use rayon::prelude::*;
        data.par_chunks_mut(size).enumerate().for_each(f);
    }
    #[cfg(not(feature = "rayon"))]
    {
        data.chunks_mut(size).enumerate().for_each(f);
    }
}

/// Threads that may run tasks at once (1 without the feature).
pub fn worker_count() -> usize {
    #[cfg(feature = "rayon")]
    {
        rayon::current_num_threads().max(1)
    }
    #[cfg(not(feature = "rayon"))]
    {
        1
    }
}

/// The index of the calling worker thread, below [`worker_count`] (0 outside a pool).
pub fn worker_index() -> usize {
    #[cfg(feature = "rayon")]
    {
        rayon::current_thread_index().unwrap_or(0)
    }
    #[cfg(not(feature = "rayon"))]
    {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicU64, Ordering};

    #[test]
    fn maps_keep_order_and_folds_and_loops_see_every_unit_once() {
        let items: Vec<u64> = (0..10_000).collect();
        assert_eq!(
            map_in_order(&items, |x| 3 * x + 1),
            items.iter().map(|x| 3 * x + 1).collect::<Vec<_>>()
        );
        let mapped = map_init(10_000, Vec::<u64>::new, |scratch, i| {
            scratch.push(i as u64);
            i * i
        });
        assert_eq!(mapped, (0..10_000).map(|i| i * i).collect::<Vec<_>>());
        let histogram = fold_range(
            0..10_000,
            || [0u64; 7],
            |mut h, i| {
                h[i % 7] += 1;
                h
            },
            |mut a, b| {
                a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
                a
            },
        );
        assert_eq!(histogram.iter().sum::<u64>(), 10_000);
        assert_eq!(histogram[0], 1429);
        let seen = AtomicU64::new(0);
        for_each_in(true, 0..1000, |i| {
            seen.fetch_add(i as u64, Ordering::Relaxed);
        });
        assert_eq!(seen.into_inner(), 499_500);
        let mut data: Vec<usize> = vec![0; 1001];
        for_each_chunk_mut(&mut data, 10, |(k, chunk)| {
            chunk.iter_mut().for_each(|v| *v = k)
        });
        assert!(data.iter().enumerate().all(|(i, &k)| k == i / 10));
        for_each_chunk_mut(&mut data, 0, |_| unreachable!("no chunks of size 0"));
        for_each_mut(&mut data, |v| *v += 1);
        assert_eq!(data[1000], 101);
        assert!(worker_index() < worker_count());
    }
}
