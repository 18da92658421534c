//! Measures of simple undirected networks, for recurrence networks (Marwan et al. 2009, Donner
//! et al. 2010): the nodes are the points of a trajectory, the links its recurrences.
//!
//! - [`Graph`]: sorted neighbour lists in one array ([`Graph::from_links`],
//!   [`Graph::from_neighbour_lists`], both checked: [`NetworkError`]); degrees, link density,
//!   [`Graph::assortativity`].
//! - Triangles ([`Graph::triangles`]): [`Graph::local_clustering`],
//!   [`Graph::global_clustering`] (their mean), [`Graph::transitivity`]; all at once as
//!   [`Clustering`].
//! - Shortest paths (Brandes 2001, one breadth-first search per node): the average path length
//!   and the betweenness, as [`ShortestPaths`].
//!
//! The conventions are pyunicorn's (and igraph's, which it calls): clustering 0 for nodes of
//! degree below 2, the average path length over connected pairs only, betweenness counting each
//! pair once. Undefined values (a transitivity without connected triples) are `None`, never NaN.
//! Work runs over the nodes in parallel with the `rayon` feature; counts are integers and
//! floating-point sums run in a fixed order, so every result is the same on any thread count.
//! The crate knows nothing of recurrence and does no I/O.
//!
//! # Example
//! ```
//! use roadchaos_network::Graph;
//! // pyunicorn's `Network.SmallTestNetwork()`:   3 - 1
//! //                                              |   | \
//! //                                          5 - 0 - 4 - 2
//! let g = Graph::from_links(6, &[(0, 3), (0, 4), (0, 5), (1, 2), (1, 3), (1, 4), (2, 4)]).unwrap();
//! assert_eq!(g.transitivity(), Some(3.0 / 11.0));
//! let paths = g.shortest_paths();
//! assert_eq!(paths.betweenness, vec![4.5, 1.5, 0.0, 1.0, 3.0, 0.0]);
//! assert_eq!(paths.average_path_length(), Some(50.0 / 30.0));
//! ```
#![deny(missing_docs)]

mod error;
mod graph;
mod paths;
mod triangles;

pub use error::NetworkError;
pub use graph::Graph;
pub use paths::ShortestPaths;
pub use triangles::Clustering;

/// Bytes the measures of an `n`-node network need besides its links, on `threads` threads:
/// per-node results (degrees, triangles, local clustering, offsets) and a bitmap of `n` bits
/// per thread for the triangles; with `paths`, 32 chunks' betweenness and each thread's
/// distances, path counts, dependencies and queue. An estimate for refusing a run before it
/// allocates.
pub fn measures_memory(n: usize, paths: bool, threads: usize) -> u64 {
    let (n, threads) = (n as u64, threads as u64);
    let measures = 32 * n + threads * n.div_ceil(8);
    let paths = if paths {
        8 * 32 * n + 24 * threads * n
    } else {
        0
    };
    measures + paths
}

/// The README's example, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
