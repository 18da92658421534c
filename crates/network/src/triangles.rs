//! Triangles: local clustering, the global (average local) clustering and the transitivity.

use crate::Graph;
use roadchaos_parallel::{for_each_chunk_mut, map_init};

impl Graph {
    /// Triangles through each node: `T_i`, the links among node `i`'s neighbours. Integer
    /// counts, node by node in parallel: exact, the same on any thread count.
    ///
    /// Two ways, whichever needs less memory (and is then the faster): for a sparse network,
    /// node `i`'s neighbours are marked in a bitmap of `N` bits and, for each neighbour `j`, its
    /// neighbours `k > j` read against it (`O(Σ_j k_j² / 2)` lookups, `N / 8` bytes per thread);
    /// when the neighbour lists take more memory than an `N × N` bit matrix (link density above
    /// about 1/32, as in many recurrence networks), the matrix is built from them and each
    /// `T_i = Σ_{j ∈ N(i)} |row_i ∧ row_j ∧ {k > j}|` is counted 64 bits at a time
    /// ([`Graph::triangle_scratch_bytes`]).
    pub fn triangles(&self) -> Vec<u64> {
        if Self::bit_rows_fit(self.len(), self.link_count()) {
            self.triangles_by_rows()
        } else {
            self.triangles_by_lists()
        }
    }

    /// Bytes [`triangles`](Self::triangles) needs besides the network, for a network of
    /// `nodes` nodes and `links` links: the bit matrix where it is used (never more than the
    /// lists' own size), else 4 bytes per node.
    pub fn triangle_scratch_bytes(nodes: usize, links: u64) -> u64 {
        if Self::bit_rows_fit(nodes, links) {
            Self::bit_rows_bytes(nodes)
        } else {
            4 * nodes as u64
        }
    }

    fn bit_rows_bytes(nodes: usize) -> u64 {
        nodes as u64 * nodes.div_ceil(64) as u64 * 8
    }

    /// Whether an `N × N` bit matrix is no larger than the neighbour lists.
    fn bit_rows_fit(nodes: usize, links: u64) -> bool {
        Self::bit_rows_bytes(nodes) <= 8 * links
    }

    fn triangles_by_lists(&self) -> Vec<u64> {
        let n = self.len();
        // where each list passes its own node: the neighbours k > j start there
        let upper: Vec<u32> = map_init(
            n,
            || (),
            |_, j| self.neighbours(j).partition_point(|&k| (k as usize) < j) as u32,
        );
        map_init(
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

    fn triangles_by_rows(&self) -> Vec<u64> {
        let n = self.len();
        let w = n.div_ceil(64);
        let mut rows = vec![0u64; n * w];
        for_each_chunk_mut(&mut rows, w, |(i, row)| {
            for &j in self.neighbours(i) {
                row[j as usize / 64] |= 1 << (j % 64);
            }
        });
        map_init(
            n,
            || (),
            |_, i| links_among(&rows, w, i, self.neighbours(i)),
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

/// `T_i` from the bit rows: `Σ_{j ∈ N(i)} |row_i ∧ row_j ∧ {k > j}|`, 64 bits at a time up to
/// `i`'s last neighbour. Compiled for AVX2 and AVX-512 (with their population count) besides the
/// baseline, chosen at run time (`multiversion`, as the RQA kernels are).
#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx512vpopcntdq+avx2+popcnt",
    "x86_64+avx2+popcnt"
))]
fn links_among(rows: &[u64], w: usize, i: usize, own: &[u32]) -> u64 {
    let Some(&last) = own.last() else {
        return 0;
    };
    let end = last as usize / 64 + 1;
    let row_i = &rows[i * w..i * w + end];
    let mut links = 0u64;
    for &j in own {
        let (j, first) = (j as usize, j as usize / 64);
        let row_j = &rows[j * w..j * w + end];
        // the bits k > j of the first word
        let above = (!0u64).checked_shl(j as u32 % 64 + 1).unwrap_or(0);
        links += u64::from((row_i[first] & row_j[first] & above).count_ones());
        links += row_i[first + 1..]
            .iter()
            .zip(&row_j[first + 1..])
            .map(|(a, b)| u64::from((a & b).count_ones()))
            .sum::<u64>();
    }
    links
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
