//! `roadchaos rqa … --network`: the recurrence network of the input (the numbers come from
//! `roadchaos_rqa::recurrence_network` and `roadchaos_rqa::network`).

use std::path::PathBuf;

use clap::Args;
use roadchaos_rqa::network::{Clustering, Graph, ShortestPaths};
use roadchaos_rqa::{
    Points, Progress, RecurrenceNetwork, Settings, Threshold, recurrence_network,
    transitivity_dimension,
};
use serde_json::{Value, json};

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

/// A recurrence network and its measures.
pub struct NetworkResult {
    network: RecurrenceNetwork,
    clustering: Clustering,
    paths: Option<ShortestPaths>,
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
    let clustering = network.graph.clustering();
    let paths = args.network_paths.then(|| network.graph.shortest_paths());
    Ok(NetworkResult {
        network,
        clustering,
        paths,
    })
}

impl NetworkResult {
    fn graph(&self) -> &Graph {
        &self.network.graph
    }

    /// `(name, value)` of every scalar, in the order of the CSV columns (`None`: undefined).
    fn scalars(&self) -> Vec<(&'static str, Value)> {
        let g = self.graph();
        let degrees = g.degrees();
        let c = &self.clustering;
        let mut v = vec![
            ("network_theiler", json!(self.network.theiler)),
            ("links", json!(g.link_count())),
            ("link_density", json!(g.link_density())),
            (
                "mean_degree",
                json!(2.0 * g.link_count() as f64 / g.len() as f64),
            ),
            ("max_degree", json!(degrees.iter().max())),
            ("triangles", json!(c.triangles)),
            ("transitivity", json!(c.transitivity)),
            (
                "transitivity_dimension",
                json!(c.transitivity.and_then(transitivity_dimension)),
            ),
            ("global_clustering", json!(c.global)),
            ("assortativity", json!(g.assortativity())),
        ];
        if let Some(p) = &self.paths {
            v.push(("average_path_length", json!(p.average_path_length())));
            v.push(("diameter", json!(p.diameter)));
            v.push(("connected_pairs", json!(p.connected_pairs)));
            v.push((
                "max_betweenness",
                json!(p.betweenness.iter().copied().reduce(f64::max)),
            ));
        }
        v
    }

    /// The `network` section of the JSON.
    pub fn to_json(&self) -> Value {
        Value::Object(
            self.scalars()
                .into_iter()
                .map(|(k, v)| (k.to_owned(), v))
                .collect(),
        )
    }

    /// `csv` (a header line and one row) with the network's columns appended (an undefined
    /// value is an empty cell).
    pub fn append_to_csv(&self, csv: &str) -> String {
        let mut lines = csv.lines();
        let (head, row) = (lines.next().unwrap_or(""), lines.next().unwrap_or(""));
        let scalars = self.scalars();
        let names: Vec<&str> = scalars.iter().map(|(k, _)| *k).collect();
        let cells: Vec<String> = scalars
            .iter()
            .map(|(_, v)| match v {
                Value::Null => String::new(),
                v => v.to_string(),
            })
            .collect();
        format!("{head},{}\n{row},{}\n", names.join(","), cells.join(","))
    }

    /// One row per point: its degree, local clustering and (with the paths) betweenness.
    pub fn nodes_csv(&self) -> String {
        let g = self.graph();
        let mut out = String::from("point,degree,local_clustering");
        if self.paths.is_some() {
            out.push_str(",betweenness");
        }
        out.push('\n');
        for i in 0..g.len() {
            out.push_str(&format!("{i},{},{}", g.degree(i), self.clustering.local[i]));
            if let Some(p) = &self.paths {
                out.push_str(&format!(",{}", p.betweenness[i]));
            }
            out.push('\n');
        }
        out
    }
}
