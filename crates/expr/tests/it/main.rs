//! The expression crate's tests: derivatives against finite differences and closed forms, the
//! tape against the graph, the parser's errors and limits.

mod derivatives;
mod parser;
mod tape;
