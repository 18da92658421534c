//! Where the integrator sends its output: a streaming callback, so long runs need no storage.

/// Receives output states in time order, each time exactly once.
///
/// Any `FnMut(f64, &[f64; N])` is an observer; [`Trajectory`] stores what it sees.
pub trait Observer<const N: usize> {
    /// Called with each output time and state.
    fn observe(&mut self, t: f64, y: &[f64; N]);
}

impl<F, const N: usize> Observer<N> for F
where
    F: FnMut(f64, &[f64; N]),
{
    #[inline]
    fn observe(&mut self, t: f64, y: &[f64; N]) {
        self(t, y)
    }
}

/// An observer that keeps every output: times in `t`, states in `y` (`y[k]` at `t[k]`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory<const N: usize> {
    /// Output times, in integration order.
    pub t: Vec<f64>,
    /// States at those times.
    pub y: Vec<[f64; N]>,
}

impl<const N: usize> Trajectory<N> {
    /// An empty trajectory.
    pub fn new() -> Self {
        Self {
            t: Vec::new(),
            y: Vec::new(),
        }
    }
    /// Number of stored outputs.
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// Whether nothing was stored.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
    /// Component `i` of every stored state, as its own vector (structure of arrays).
    pub fn component(&self, i: usize) -> Vec<f64> {
        self.y.iter().map(|y| y[i]).collect()
    }
}

impl<const N: usize> Observer<N> for Trajectory<N> {
    fn observe(&mut self, t: f64, y: &[f64; N]) {
        self.t.push(t);
        self.y.push(*y);
    }
}
