//! The network itself: sorted neighbour lists in one array (compressed sparse rows), with the
//! measures that need only the degrees.

use crate::NetworkError;

/// A simple undirected network of `N` nodes (`0..N`): every link in both neighbour lists, no
/// self-loops, no repeated links. Stored as one sorted array of 32-bit neighbours with `N + 1`
/// offsets: `4` bytes per link end, `8` per node ([`Graph::memory_bytes`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Graph {
    offsets: Vec<usize>,
    neighbours: Vec<u32>,
}

impl Graph {
    /// The most nodes a network holds (neighbours are 32-bit indices).
    pub const MAX_NODES: usize = u32::MAX as usize;

    /// The network of `nodes` nodes with the given links, each named once in either order.
    ///
    /// ```
    /// use roadchaos_network::Graph;
    /// // a triangle 0-1-2 with a tail 2-3
    /// let g = Graph::from_links(4, &[(0, 1), (1, 2), (2, 0), (2, 3)]).unwrap();
    /// assert_eq!(g.degrees(), vec![2, 2, 3, 1]);
    /// assert_eq!(g.transitivity(), Some(0.6)); // 3 × 1 triangle / 5 connected triples
    /// ```
    pub fn from_links(nodes: usize, links: &[(usize, usize)]) -> Result<Self, NetworkError> {
        check_nodes(nodes)?;
        let mut degree = vec![0usize; nodes];
        for &(i, j) in links {
            if i >= nodes || j >= nodes {
                return Err(NetworkError::NodeOutOfRange { i, j, nodes });
            }
            if i == j {
                return Err(NetworkError::SelfLoop { i });
            }
            degree[i] += 1;
            degree[j] += 1;
        }
        let offsets = offsets_of(&degree);
        let mut fill = offsets.clone();
        let mut neighbours = vec![0u32; offsets[nodes]];
        for &(i, j) in links {
            neighbours[fill[i]] = j as u32;
            fill[i] += 1;
            neighbours[fill[j]] = i as u32;
            fill[j] += 1;
        }
        for i in 0..nodes {
            let list = &mut neighbours[offsets[i]..offsets[i + 1]];
            list.sort_unstable();
            if let Some(w) = list.windows(2).find(|w| w[0] == w[1]) {
                return Err(NetworkError::DuplicateLink {
                    i: i.min(w[0] as usize),
                    j: i.max(w[0] as usize),
                });
            }
        }
        Ok(Self {
            offsets,
            neighbours,
        })
    }

    /// The network from its neighbour lists: node `i`'s neighbours are
    /// `neighbours[offsets[i]..offsets[i + 1]]`, strictly increasing, without `i`, and each link
    /// in both lists. Every condition is checked (`O(links)`).
    pub fn from_neighbour_lists(
        offsets: Vec<usize>,
        neighbours: Vec<u32>,
    ) -> Result<Self, NetworkError> {
        let bad = |reason| NetworkError::BadOffsets {
            offsets: offsets.len(),
            neighbours: neighbours.len(),
            reason,
        };
        if offsets.is_empty() {
            return Err(bad("no offsets"));
        }
        if offsets[0] != 0 {
            return Err(bad("the first is not 0"));
        }
        if offsets.windows(2).any(|w| w[1] < w[0]) {
            return Err(bad("they decrease"));
        }
        if offsets[offsets.len() - 1] != neighbours.len() {
            return Err(bad("the last is not the number of neighbours"));
        }
        let nodes = offsets.len() - 1;
        check_nodes(nodes)?;
        let g = Self {
            offsets,
            neighbours,
        };
        // node j's list must be, in order, the nodes i whose lists hold j: read every list
        // in increasing i and advance a cursor in each j's list (O(links), 4 bytes per node)
        let mut cursor = vec![0u32; nodes];
        for i in 0..nodes {
            let list = g.neighbours(i);
            if let Some(w) = list.windows(2).find(|w| w[1] <= w[0]) {
                return Err(NetworkError::Unsorted {
                    i,
                    previous: w[0] as usize,
                    next: w[1] as usize,
                });
            }
            for &j in list {
                let j = j as usize;
                if j >= nodes {
                    return Err(NetworkError::NodeOutOfRange { i, j, nodes });
                }
                if j == i {
                    return Err(NetworkError::SelfLoop { i });
                }
                let at = cursor[j] as usize;
                match g.neighbours(j).get(at) {
                    Some(&k) if k as usize == i => cursor[j] += 1,
                    // j's next neighbour is past i, or j has no more: j does not list i
                    Some(&k) if k as usize > i => {
                        return Err(NetworkError::Asymmetric { i: j, j: i });
                    }
                    None => return Err(NetworkError::Asymmetric { i: j, j: i }),
                    // j lists a node k < i whose list (read already) does not hold j
                    Some(&k) => return Err(NetworkError::Asymmetric { i: k as usize, j }),
                }
            }
        }
        // a neighbour of j left over lists j nowhere
        if let Some(j) = (0..nodes).find(|&j| (cursor[j] as usize) < g.degree(j)) {
            let k = g.neighbours(j)[cursor[j] as usize] as usize;
            return Err(NetworkError::Asymmetric { i: k, j });
        }
        Ok(g)
    }

    /// Number of nodes `N`.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Whether the network has no nodes.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of (undirected) links `E`.
    pub fn link_count(&self) -> u64 {
        self.neighbours.len() as u64 / 2
    }

    /// Node `i`'s neighbours, increasing.
    #[inline]
    pub fn neighbours(&self, i: usize) -> &[u32] {
        &self.neighbours[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Node `i`'s degree `k_i` (its number of neighbours).
    #[inline]
    pub fn degree(&self, i: usize) -> usize {
        self.offsets[i + 1] - self.offsets[i]
    }

    /// Every node's degree `k_i`.
    pub fn degrees(&self) -> Vec<usize> {
        self.offsets.windows(2).map(|w| w[1] - w[0]).collect()
    }

    /// Link density `ρ = 2E / (N (N − 1))`: the fraction of node pairs that are linked (a
    /// recurrence network's recurrence rate without the main diagonal); `None` below 2 nodes.
    pub fn link_density(&self) -> Option<f64> {
        let n = self.len() as f64;
        (self.len() >= 2).then(|| self.neighbours.len() as f64 / (n * (n - 1.0)))
    }

    /// Newman's (2002) degree assortativity: the Pearson correlation of the degrees at the two
    /// ends of a link, `r = (⟨k_i k_j⟩ − ⟨(k_i + k_j)/2⟩²) / (⟨(k_i² + k_j²)/2⟩ − ⟨(k_i + k_j)/2⟩²)`
    /// averaged over links (pyunicorn's `assortativity`). `None` without links or when every link
    /// joins nodes of one degree (the correlation is 0/0).
    pub fn assortativity(&self) -> Option<f64> {
        let m = self.link_count();
        if m == 0 {
            return None;
        }
        // integer sums over the links i < j: exact, in any order
        let (mut product, mut sum, mut squares) = (0u128, 0u128, 0u128);
        for i in 0..self.len() {
            let ki = self.degree(i) as u128;
            for &j in self.neighbours(i).iter().filter(|&&j| j as usize > i) {
                let kj = self.degree(j as usize) as u128;
                product += ki * kj;
                sum += ki + kj;
                squares += ki * ki + kj * kj;
            }
        }
        let m = m as f64;
        let mean = sum as f64 / (2.0 * m);
        let numerator = product as f64 / m - mean * mean;
        let denominator = squares as f64 / (2.0 * m) - mean * mean;
        // the denominator is the variance of the link-end degrees: zero only if they are all equal
        (denominator > 0.0).then(|| numerator / denominator)
    }

    /// Bytes this network holds: 4 per link end, 8 per node.
    pub fn memory_bytes(&self) -> u64 {
        Self::memory_estimate(self.len(), self.link_count())
    }

    /// Bytes a network of `nodes` nodes and `links` links holds, before it is built.
    pub fn memory_estimate(nodes: usize, links: u64) -> u64 {
        8 * (nodes as u64 + 1) + 8 * links
    }
}

/// `N + 1` offsets of lists of the given lengths.
pub(crate) fn offsets_of(lengths: &[usize]) -> Vec<usize> {
    let mut offsets = Vec::with_capacity(lengths.len() + 1);
    let mut total = 0;
    offsets.push(0);
    for &k in lengths {
        total += k;
        offsets.push(total);
    }
    offsets
}

fn check_nodes(nodes: usize) -> Result<(), NetworkError> {
    if nodes > Graph::MAX_NODES {
        return Err(NetworkError::TooManyNodes {
            nodes,
            max: Graph::MAX_NODES,
        });
    }
    Ok(())
}
