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

/// An observer that ignores what it is given: for [`Output::None`](crate::Output::None) runs, or
/// runs that need only the [`Solution`](crate::Solution) and its events. `&mut Discard` reads
/// better than `&mut |_: f64, _: &[f64; N]| {}`, and needs no annotation of the state size.
///
/// ```
/// use roadchaos_ode::{Discard, Dopri5, Integrator, Options, Output};
/// let decay = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = -y[0];
/// let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10))
///     .solve(&decay, 0.0, [1.0], 1.0, Output::None, &mut Discard)
///     .unwrap();
/// assert!((sol.y[0] - (-1.0f64).exp()).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Discard;

impl<const N: usize> Observer<N> for Discard {
    #[inline(always)]
    fn observe(&mut self, _t: f64, _y: &[f64; N]) {}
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
