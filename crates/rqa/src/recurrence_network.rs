//! Recurrence networks (Marwan et al. 2009, Donner et al. 2010): the recurrence matrix without
//! its main diagonal read as the adjacency matrix of an undirected network, whose nodes are the
//! points. Built from neighbour lists, column by column, never as an `N × N` matrix.

use crate::kernel::{BLOCK_WORDS, Source, with_source};
use crate::{Points, RqaError, Settings, resolve_epsilon};
use roadchaos_network::Graph;
use roadchaos_parallel::{Progress, for_each_mut, map_in_order};

/// Columns per task while the neighbour lists are built.
const COLUMNS_PER_TASK: usize = 16;

/// A recurrence network and how it was made.
#[derive(Debug, Clone, PartialEq)]
pub struct RecurrenceNetwork {
    /// The network: point `i` linked to point `j` when they recur and `|i − j| ≥ theiler`.
    pub graph: Graph,
    /// The threshold ε the settings resolved to.
    pub epsilon: f64,
    /// The smallest `|i − j|` of a link: the profile's diagonal Theiler window, at least 1 (a
    /// network has no self-loops; pyunicorn's convention, LOI excluded).
    pub theiler: usize,
}

/// The recurrence network of `points` under `settings` (norm, threshold, comparison, the
/// diagonal Theiler window), refused with [`RqaError::NetworkTooLarge`] before its lists are
/// stored when they would need more than `max_bytes`.
///
/// Two passes over the matrix, column by column, `2 N²` tests (with the engines' exact
/// screening): the first counts each point's neighbours, so the memory is known exactly
/// ([`network_bytes`]) before the second stores them, 4 bytes per link end.
///
/// ```
/// use roadchaos_rqa::{Norm, Points, Profile, Progress, Settings, recurrence_network};
/// // points on a line, 0.1 apart: each recurs with its nearest neighbours at ε = 0.15
/// let p = Points::from_columns(vec![(0..50).map(|i| 0.1 * i as f64).collect()]).unwrap();
/// let net = recurrence_network(&p, &Settings::new(Norm::Maximum, 0.15, Profile::Pyunicorn), None, &Progress::new()).unwrap();
/// assert_eq!(net.graph.link_count(), 49); // a path: no triangles
/// assert_eq!(net.graph.transitivity(), Some(0.0));
/// ```
///
/// `progress` counts the `2 N²` matrix entries tested; [`Progress::cancel`] stops the run with
/// [`RqaError::Cancelled`].
pub fn recurrence_network(
    points: &Points,
    settings: &Settings,
    max_bytes: Option<u64>,
    progress: &Progress,
) -> Result<RecurrenceNetwork, RqaError> {
    let n = points.len();
    if n > Graph::MAX_NODES {
        return Err(RqaError::Network(
            roadchaos_network::NetworkError::TooManyNodes {
                nodes: n,
                max: Graph::MAX_NODES,
            },
        ));
    }
    let eps = resolve_epsilon(points, settings, progress)?;
    let theiler = settings.conventions.theiler_diagonal.max(1);
    let c = settings.conventions;
    let graph = with_source(points, None, settings.norm, eps, c.comparison, |src| {
        progress.add_total(2 * (n as u64) * (n as u64));
        let degrees = progress
            .unless_cancelled(column_degrees(src, theiler, progress), RqaError::Cancelled)?;
        let links = degrees.iter().map(|&k| k as u64).sum::<u64>() / 2;
        let bytes = network_bytes(n, links);
        if let Some(max) = max_bytes
            && bytes > max
        {
            return Err(RqaError::NetworkTooLarge {
                links,
                bytes,
                max_bytes: max,
            });
        }
        let (offsets, neighbours) = progress.unless_cancelled(
            column_lists(src, theiler, &degrees, progress),
            RqaError::Cancelled,
        )?;
        Ok(Graph::from_neighbour_lists(offsets, neighbours)?)
    })?;
    Ok(RecurrenceNetwork {
        graph,
        epsilon: eps,
        theiler,
    })
}

/// Bytes a network of `nodes` points and `links` links needs, measured: its lists
/// ([`Graph::memory_estimate`]) and what counting its triangles adds
/// ([`Graph::triangle_scratch_bytes`]). What [`recurrence_network`] checks against its limit.
pub fn network_bytes(nodes: usize, links: u64) -> u64 {
    Graph::memory_estimate(nodes, links) + Graph::triangle_scratch_bytes(nodes, links)
}

/// The names of [`network_statistics`]' values.
pub const NETWORK_STATISTICS: [&str; 4] = [
    "transitivity",
    "transitivity_dimension",
    "global_clustering",
    "assortativity",
];

/// The recurrence network's [`NETWORK_STATISTICS`] — transitivity, its dimension, global
/// clustering and assortativity (`None` where undefined) — for a surrogate test
/// (`surrogate_test_with`, feature `surrogates`) or any loop
/// over series; the links limited to `max_bytes` as [`recurrence_network`]'s.
pub fn network_statistics(
    points: &Points,
    settings: &Settings,
    max_bytes: Option<u64>,
) -> Result<Vec<Option<f64>>, RqaError> {
    let g = recurrence_network(points, settings, max_bytes, &Progress::new())?.graph;
    let c = g.clustering();
    Ok(vec![
        c.transitivity,
        c.transitivity.and_then(transitivity_dimension),
        c.global,
        g.assortativity(),
    ])
}

/// The transitivity dimension `D_T = ln T / ln(3/4)` (Donner et al. 2011): the dimension of a
/// set of points whose recurrence network under the maximum norm has transitivity `T` (a
/// `d`-dimensional set filled uniformly gives `T → (3/4)^d` as ε → 0); `None` for `T = 0` or `T`
/// outside `(0, 1]`. With other norms it is not a dimension (for the Euclidean norm in the plane
/// `T → 1 − 3√3 / (4π)`, not `9/16`).
pub fn transitivity_dimension(transitivity: f64) -> Option<f64> {
    (transitivity > 0.0 && transitivity <= 1.0).then(|| transitivity.ln() / 0.75f64.ln())
}

/// Column `j`'s recurrent rows, `|i − j| ≥ theiler`, as words of `N` bits (in `col`).
fn column_bits(src: &dyn Source, j: usize, theiler: usize, col: &mut [u64]) {
    let n = src.rows();
    let mut off = 0;
    while off < n {
        let len = (n - off).min(BLOCK_WORDS * 64);
        let w0 = off / 64;
        src.column(off, j, len, &mut col[w0..w0 + len.div_ceil(64)]);
        off += len;
    }
    for i in j.saturating_sub(theiler - 1)..(j + theiler).min(n) {
        col[i / 64] &= !(1 << (i % 64));
    }
}

/// Each point's number of neighbours (the first pass).
fn column_degrees(src: &dyn Source, theiler: usize, progress: &Progress) -> Vec<usize> {
    let n = src.rows();
    let tasks: Vec<std::ops::Range<usize>> = (0..n)
        .step_by(COLUMNS_PER_TASK)
        .map(|j| j..(j + COLUMNS_PER_TASK).min(n))
        .collect();
    map_in_order(&tasks, |columns| {
        if progress.is_cancelled() {
            return vec![0; columns.len()];
        }
        let mut col = vec![0u64; n.div_ceil(64)];
        let degrees: Vec<usize> = columns
            .clone()
            .map(|j| {
                column_bits(src, j, theiler, &mut col);
                col.iter().map(|w| w.count_ones() as usize).sum()
            })
            .collect();
        progress.advance((columns.len() * n) as u64);
        degrees
    })
    .concat()
}

/// The neighbour lists (the second pass), into arrays sized by `degrees`.
fn column_lists(
    src: &dyn Source,
    theiler: usize,
    degrees: &[usize],
    progress: &Progress,
) -> (Vec<usize>, Vec<u32>) {
    let n = src.rows();
    let mut offsets = Vec::with_capacity(n + 1);
    offsets.push(0);
    for &k in degrees {
        offsets.push(offsets[offsets.len() - 1] + k);
    }
    let mut neighbours = vec![0u32; offsets[n]];
    // the lists of each task's columns: disjoint slices of `neighbours`
    let mut tasks: Vec<(std::ops::Range<usize>, &mut [u32])> = Vec::new();
    let mut rest: &mut [u32] = &mut neighbours;
    for j in (0..n).step_by(COLUMNS_PER_TASK) {
        let columns = j..(j + COLUMNS_PER_TASK).min(n);
        let (head, tail) = rest.split_at_mut(offsets[columns.end] - offsets[j]);
        tasks.push((columns, head));
        rest = tail;
    }
    for_each_mut(&mut tasks, |(columns, lists)| {
        if progress.is_cancelled() {
            return;
        }
        let mut col = vec![0u64; n.div_ceil(64)];
        let mut at = 0;
        for j in columns.clone() {
            column_bits(src, j, theiler, &mut col);
            for (w, &word) in col.iter().enumerate() {
                let mut bits = word;
                while bits != 0 {
                    lists[at] = (w * 64 + bits.trailing_zeros() as usize) as u32;
                    at += 1;
                    bits &= bits - 1;
                }
            }
        }
        progress.advance((columns.len() * n) as u64);
    });
    (offsets, neighbours)
}
