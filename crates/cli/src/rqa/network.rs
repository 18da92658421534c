//! `roadchaos rqa … --network`: the recurrence network of the input (the numbers come from
//! `roadchaos_rqa::recurrence_network` and `roadchaos_rqa::network`).

use std::path::PathBuf;

use clap::Args;
use roadchaos_files::NetworkResult;
use roadchaos_rqa::{Points, Progress, Settings, Threshold, recurrence_network};

use crate::error::CliError;
use crate::limits::with_progress_bar;

/// The options of a recurrence network (part of `roadchaos rqa`).
#[derive(Debug, Args)]
pub struct NetworkArgs {
    /// Also analyse the recurrence network (points as nodes, recurrences as links, none with
    /// |i − j| below the diagonal Theiler window or 1): the JSON gains a `network` section
    /// (links, link density, triangles, transitivity and its dimension ln T / ln(3/4),
    /// global clustering, assortativity), the CSV its columns. In the profile's conventions
    /// (pyunicorn: d < ε, LOI excluded). Memory: 8 bytes per link (and for dense networks an
    /// N × N bit matrix while the triangles are counted, never more), checked against
    /// --max-memory after the links are counted and before they are stored.
    /// With --surrogates, the transitivity, its dimension, the global clustering and the
    /// assortativity are tested against the surrogates' networks as the measures are.
    #[arg(long, conflicts_with_all = ["cross", "joint", "window", "rr_curve", "tile"])]
    pub network: bool,
    /// With --network: the shortest paths too (average path length over connected pairs,
    /// diameter, betweenness): one breadth-first search per node, O(N × links) work.
    #[arg(long, requires = "network")]
    pub network_paths: bool,
    /// With --network: write one row per point here (CSV: point, degree, local_clustering,
    /// and with --network-paths betweenness).
    #[arg(long, value_name = "FILE", requires = "network")]
    pub network_nodes: Option<PathBuf>,
}

/// The network of `points` at the ε the analysis resolved (a `--rr` search is not repeated),
/// its links limited to `max_bytes`.
pub fn run(
    args: &NetworkArgs,
    points: &Points,
    settings: &Settings,
    epsilon: f64,
    max_bytes: u64,
) -> Result<NetworkResult, CliError> {
    // ε = 0 comes only from a --rr search; no fixed ε can be 0, so that one is searched again
    let resolved = if epsilon > 0.0 {
        Settings {
            threshold: Threshold::Fixed(epsilon),
            ..*settings
        }
    } else {
        *settings
    };
    let progress = Progress::new();
    let network = with_progress_bar("network", &progress, || {
        recurrence_network(points, &resolved, Some(max_bytes), &progress)
    })??;
    Ok(NetworkResult::new(network, args.network_paths))
}
