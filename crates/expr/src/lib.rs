//! Arithmetic expressions read from text: the equations a user writes instead of Rust.
//!
//! - [`parse`]: text to a node of a [`Graph`], every error a [`ParseError`] at a line and
//!   column, with a "did you mean" for an unknown name; bounded in size and nesting.
//! - [`Graph`]: hash-consed nodes (an equal subexpression is one node), constants folded and
//!   neutral elements dropped as nodes are made (`x·0` is 0: the graph is algebra, not IEEE).
//! - [`derivative`]: `∂e/∂x`, a node of the same graph.
//! - [`Tape`]: the straight-line program of some outputs, its shared phase (time, frequency:
//!   once per call) apart from its lane phase (`L` lanes at once).
//!
//! ```
//! use roadchaos_expr::{Graph, derivative, parse};
//! let mut g = Graph::new();
//! let e = parse("x^2 * sin(x)", &["x"], &mut g).unwrap();
//! let d = derivative(&mut g, e, 0);
//! let x = 0.7f64;
//! assert!((g.eval(d, &[x]) - (2.0 * x * x.sin() + x * x * x.cos())).abs() < 1e-15);
//! ```

mod diff;
mod error;
mod graph;
mod parse;
mod tape;

pub use diff::derivative;
pub use error::{ParseError, line_column};
pub use graph::{Cmp, Fun, Graph, Node, NodeId, children};
pub use parse::{CALLS, MAX_DEPTH, MAX_TEXT, is_reserved, parse};
pub use tape::{Input, SHARED, SharedValues, Tape, TapeError};
