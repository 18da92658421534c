//! Loops over work units, in parallel with the `rayon` feature and serially without it, with the
//! same results either way (folds merge per-task states; maps keep the order).

/// Folds `f` over `range` into per-task states from `init`, then merges them with `merge`.
pub(crate) fn fold_range<S: Send>(
    range: std::ops::Range<usize>,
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
pub(crate) fn for_each_in(
    parallel: bool,
    range: std::ops::Range<usize>,
    f: impl Fn(usize) + Sync + Send,
) {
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

/// `f` of every item, in order.
pub(crate) fn map_in_order<T: Sync, R: Send>(
    items: &[T],
    f: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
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

/// `f(k, chunk)` for every `size`-long chunk of `data`.
pub(crate) fn for_each_chunk_mut<T: Send>(
    data: &mut [T],
    size: usize,
    f: impl Fn((usize, &mut [T])) + Sync + Send,
) {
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

/// Threads that may run tasks at once.
pub(crate) fn worker_count() -> usize {
    #[cfg(feature = "rayon")]
    {
        rayon::current_num_threads().max(1)
    }
    #[cfg(not(feature = "rayon"))]
    {
        1
    }
}

/// The index of the calling worker thread (0 outside a pool).
pub(crate) fn worker_index() -> usize {
    #[cfg(feature = "rayon")]
    {
        rayon::current_thread_index().unwrap_or(0)
    }
    #[cfg(not(feature = "rayon"))]
    {
        0
    }
}

/// `f(item)` for every item of `items`, in parallel with the feature.
pub(crate) fn for_each_mut<T: Send>(items: &mut [T], f: impl Fn(&mut T) + Sync + Send) {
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
