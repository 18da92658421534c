//! A recurrence network's measures as the shells write them: the scalars of the `network`
//! section (JSON, or columns appended to the measures' CSV row) and the table of its nodes,
//! for `roadchaos rqa --network` and the Python package's `recurrence_network`.

use roadchaos_rqa::RecurrenceNetwork;
use roadchaos_rqa::network::{Clustering, Graph, ShortestPaths};
use roadchaos_rqa::transitivity_dimension;
use serde_json::{Value, json};

/// A recurrence network and its measures.
pub struct NetworkResult {
    network: RecurrenceNetwork,
    clustering: Clustering,
    paths: Option<ShortestPaths>,
}

impl NetworkResult {
    /// The measures of `network`: its clustering, and with `paths` its shortest paths (one
    /// breadth-first search per node, `O(N × links)` work).
    pub fn new(network: RecurrenceNetwork, paths: bool) -> Self {
        let clustering = network.graph.clustering();
        let paths = paths.then(|| network.graph.shortest_paths());
        Self {
            network,
            clustering,
            paths,
        }
    }

    /// The network's graph.
    pub fn graph(&self) -> &Graph {
        &self.network.graph
    }

    /// Each node's local clustering coefficient (0 where its degree is below 2, as pyunicorn).
    pub fn local_clustering(&self) -> &[f64] {
        &self.clustering.local
    }

    /// Each node's betweenness, when the paths were computed.
    pub fn betweenness(&self) -> Option<&[f64]> {
        self.paths.as_ref().map(|p| p.betweenness.as_slice())
    }

    /// `(name, value)` of every scalar, in the order of the CSV columns (`null`: undefined).
    pub fn scalars(&self) -> Vec<(&'static str, Value)> {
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
