//! Triangles: local clustering, the global (average local) clustering and the transitivity.

use crate::Graph;
use crate::parallel::map_nodes;

impl Graph {
    /// Triangles through each node: `T_i`, the links among node `i`'s neighbours.
    ///
    /// Node by node (in parallel), node `i`'s neighbours marked in a bitmap of `N` bits; for each
    /// neighbour `j`, its neighbours `k > j` are read against it (each link `j–k` among them
    /// once): `O(Σ_j k_j² / 2)` work, `N / 8` bytes per thread and 4 per node, integer counts (exact, on any
    /// thread count).
    pub fn triangles(&self) -> Vec<u64> {
        let n = self.len();
        // where each list passes its own node: the neighbours k > j start there
        let upper: Vec<u32> = map_nodes(
            n,
            || (),
            |_, j| self.neighbours(j).partition_point(|&k| (k as usize) < j) as u32,
        );
        map_nodes(
            n,
            || vec![0u64; n.div_ceil(64)],
            |marked, i| {
                let own = self.neighbours(i);
                for &j in own {
                    marked[j as usize / 64] |= 1 << (j % 64);
                }
                let mut links = 0u64;
                for &j in own {
                    let theirs = &self.neighbours(j as usize)[upper[j as usize] as usize..];
                    links += theirs
                        .iter()
                        .map(|&k| (marked[(k >> 6) as usize] >> (k & 63)) & 1)
                        .sum::<u64>();
                }
                for &j in own {
                    marked[j as usize / 64] = 0;
                }
                links
            },
        )
    }

    /// Watts-Strogatz local clustering `C_i = 2 T_i / (k_i (k_i − 1))`: the fraction of node
    /// `i`'s neighbour pairs that are linked; `0` for nodes of degree below 2 (pyunicorn's and
    /// igraph's convention).
    pub fn local_clustering(&self) -> Vec<f64> {
        self.triangles()
            .iter()
            .enumerate()
            .map(|(i, &t)| clustering(t, self.degree(i)))
            .collect()
    }

    /// Global clustering: the mean of [`local_clustering`](Self::local_clustering) over all
    /// nodes (Newman's `C₂`, pyunicorn's `global_clustering`); `None` without nodes.
    pub fn global_clustering(&self) -> Option<f64> {
        (!self.is_empty()).then(|| mean(&self.local_clustering()))
    }

    /// Transitivity `T = 3 × triangles / connected triples = Σ_i T_i / Σ_i k_i (k_i − 1) / 2`
    /// (Newman's `C₁`, pyunicorn's `transitivity`); `None` without connected triples.
    pub fn transitivity(&self) -> Option<f64> {
        transitivity_of(&self.triangles(), &self.degrees())
    }

    /// Local clustering, global clustering and transitivity from one count of the triangles.
    pub fn clustering(&self) -> Clustering {
        let triangles = self.triangles();
        let degrees = self.degrees();
        let local: Vec<f64> = triangles
            .iter()
            .zip(&degrees)
            .map(|(&t, &k)| clustering(t, k))
            .collect();
        Clustering {
            global: (!local.is_empty()).then(|| mean(&local)),
            transitivity: transitivity_of(&triangles, &degrees),
            local,
            triangles: triangles.iter().sum::<u64>() / 3,
        }
    }
}

/// The triangle measures of a [`Graph`], from one count ([`Graph::clustering`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Clustering {
    /// Number of triangles of the network.
    pub triangles: u64,
    /// [`Graph::local_clustering`].
    pub local: Vec<f64>,
    /// [`Graph::global_clustering`].
    pub global: Option<f64>,
    /// [`Graph::transitivity`].
    pub transitivity: Option<f64>,
}

fn clustering(triangles: u64, degree: usize) -> f64 {
    if degree < 2 {
        return 0.0;
    }
    let k = degree as f64;
    2.0 * triangles as f64 / (k * (k - 1.0))
}

fn transitivity_of(triangles: &[u64], degrees: &[usize]) -> Option<f64> {
    let closed: u128 = triangles.iter().map(|&t| u128::from(t)).sum();
    let triples: u128 = degrees
        .iter()
        .map(|&k| (k as u128) * (k as u128).saturating_sub(1) / 2)
        .sum();
    (triples > 0).then(|| closed as f64 / triples as f64)
}

/// The mean, summed in index order.
fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}
