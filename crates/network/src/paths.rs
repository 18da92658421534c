//! Shortest paths: the average path length and the betweenness, from one breadth-first search
//! per node (Brandes 2001).

use crate::Graph;
use roadchaos_parallel::map_in_order;

/// Sources are split into this many fixed chunks, summed in order: the floating-point sums are
/// the same on any thread count.
const CHUNKS: usize = 32;

/// The shortest-path measures of a [`Graph`] ([`Graph::shortest_paths`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ShortestPaths {
    /// Ordered pairs `(i, j)`, `i ≠ j`, joined by a path.
    pub connected_pairs: u64,
    /// The sum of the shortest path lengths (links) over those pairs.
    pub total_length: u64,
    /// The longest shortest path (the diameter of the connected parts; 0 without links).
    pub diameter: usize,
    /// Each node's betweenness: `Σ_{s < t, s ≠ v ≠ t} σ_st(v) / σ_st`, the shortest paths
    /// between other nodes that pass through it, each pair counted once (igraph's and pyunicorn's
    /// `betweenness`, not normalised).
    pub betweenness: Vec<f64>,
}

impl ShortestPaths {
    /// The mean shortest path length over the connected pairs (pyunicorn's and igraph's
    /// `average_path_length`: pairs without a path are left out); `None` when no pair is
    /// connected.
    pub fn average_path_length(&self) -> Option<f64> {
        (self.connected_pairs > 0).then(|| self.total_length as f64 / self.connected_pairs as f64)
    }
}

impl Graph {
    /// Shortest paths from every node (in parallel): `O(N E)` work, `O(N)` memory per task plus
    /// one betweenness array per chunk of sources.
    pub fn shortest_paths(&self) -> ShortestPaths {
        let n = self.len();
        let size = n.div_ceil(CHUNKS).max(1);
        let chunks: Vec<std::ops::Range<usize>> =
            (0..n).step_by(size).map(|s| s..(s + size).min(n)).collect();
        let parts = map_in_order(&chunks, |sources| self.paths_from(sources));
        let mut total = ShortestPaths {
            connected_pairs: 0,
            total_length: 0,
            diameter: 0,
            betweenness: vec![0.0; n],
        };
        for part in parts {
            total.connected_pairs += part.connected_pairs;
            total.total_length += part.total_length;
            total.diameter = total.diameter.max(part.diameter);
            for (b, p) in total.betweenness.iter_mut().zip(&part.betweenness) {
                *b += p;
            }
        }
        // every unordered pair was reached from both ends
        for b in &mut total.betweenness {
            *b /= 2.0;
        }
        total
    }

    /// [`ShortestPaths::average_path_length`].
    pub fn average_path_length(&self) -> Option<f64> {
        self.shortest_paths().average_path_length()
    }

    /// [`ShortestPaths::betweenness`].
    pub fn betweenness(&self) -> Vec<f64> {
        self.shortest_paths().betweenness
    }

    /// Brandes' accumulation from each source in `sources`, in order.
    fn paths_from(&self, sources: &std::ops::Range<usize>) -> ShortestPaths {
        let n = self.len();
        const UNSEEN: u32 = u32::MAX;
        let mut distance = vec![UNSEEN; n];
        let mut paths = vec![0.0f64; n];
        let mut dependency = vec![0.0f64; n];
        let mut order: Vec<u32> = Vec::with_capacity(n);
        let mut out = ShortestPaths {
            connected_pairs: 0,
            total_length: 0,
            diameter: 0,
            betweenness: vec![0.0; n],
        };
        for s in sources.clone() {
            order.clear();
            order.push(s as u32);
            distance[s] = 0;
            paths[s] = 1.0;
            let mut head = 0;
            while head < order.len() {
                let v = order[head] as usize;
                head += 1;
                let next = distance[v] + 1;
                for &w in self.neighbours(v) {
                    let w = w as usize;
                    if distance[w] == UNSEEN {
                        distance[w] = next;
                        order.push(w as u32);
                    }
                    if distance[w] == next {
                        paths[w] += paths[v];
                    }
                }
            }
            // dependencies, farthest first: δ_v = Σ_{w: v precedes w} σ_v / σ_w (1 + δ_w)
            for &v in order.iter().rev() {
                let v = v as usize;
                let next = distance[v] + 1;
                let mut d = 0.0;
                for &w in self.neighbours(v) {
                    let w = w as usize;
                    if distance[w] == next {
                        d += (1.0 + dependency[w]) / paths[w];
                    }
                }
                dependency[v] = paths[v] * d;
                if v != s {
                    out.betweenness[v] += dependency[v];
                }
            }
            out.connected_pairs += order.len() as u64 - 1;
            for &v in &order {
                let v = v as usize;
                out.total_length += u64::from(distance[v]);
                out.diameter = out.diameter.max(distance[v] as usize);
                distance[v] = UNSEEN;
                paths[v] = 0.0;
                dependency[v] = 0.0;
            }
        }
        out
    }
}
