//! Why a network could not be built.

/// A bad list of links or neighbours, named with its values.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum NetworkError {
    /// More nodes than 32-bit neighbour indices can name.
    #[error("{nodes} nodes: a network holds at most {max} (32-bit neighbour indices)")]
    TooManyNodes {
        /// The nodes asked for.
        nodes: usize,
        /// The most there can be.
        max: usize,
    },
    /// A link to a node that does not exist.
    #[error("link {i}–{j}: the network has {nodes} nodes (0 to {last})", last = nodes.saturating_sub(1))]
    NodeOutOfRange {
        /// One end.
        i: usize,
        /// The other end.
        j: usize,
        /// Nodes of the network.
        nodes: usize,
    },
    /// A link from a node to itself: the networks here are simple.
    #[error("link {i}–{i} is a self-loop: the networks here have none")]
    SelfLoop {
        /// The node.
        i: usize,
    },
    /// A link given twice.
    #[error("link {i}–{j} is given twice")]
    DuplicateLink {
        /// One end.
        i: usize,
        /// The other end.
        j: usize,
    },
    /// A neighbour list whose offsets do not fit the neighbours.
    #[error(
        "offsets: {offsets} offsets must start at 0, never decrease and end at the {neighbours} neighbours ({reason})"
    )]
    BadOffsets {
        /// Number of offsets given (nodes + 1).
        offsets: usize,
        /// Number of neighbours given.
        neighbours: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A neighbour list that is not strictly increasing.
    #[error("the neighbours of node {i} are not strictly increasing at {previous}, {next}")]
    Unsorted {
        /// The node.
        i: usize,
        /// The earlier neighbour.
        previous: usize,
        /// The neighbour that follows it.
        next: usize,
    },
    /// `j` lists `i` as a neighbour, but `i` does not list `j`.
    #[error(
        "node {j} lists {i} as a neighbour but node {i} does not list {j}: links are undirected"
    )]
    Asymmetric {
        /// The node missing the link.
        i: usize,
        /// The node that has it.
        j: usize,
    },
}
