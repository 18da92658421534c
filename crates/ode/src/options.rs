//! Tolerances, step control and output selection.

/// How the step size is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum StepControl {
    /// Error-controlled steps (Hairer's PI controller) with the method's embedded estimate.
    Adaptive,
    /// Steps of this fixed size (the last one is shortened to end exactly at `t_end`).
    /// Step `k` runs from `t0 + k h` to `t0 + (k + 1) h`, computed by multiplication, so `t` does
    /// not drift by accumulated rounding.
    Fixed(f64),
}

/// Which states are handed to the observer.
///
/// `Output::At(&times)` is scipy's `solve_ivp(..., t_eval=times)`: the states at the given times,
/// from the dense output, without constraining the step size.
///
/// ```
/// use roadchaos_ode::{Dop853, Integrator, Options, Output, Trajectory};
/// let decay = |_t: f64, y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = -y[0];
/// let times = [0.0, 0.3, 1.7, 2.0];
/// let mut samples = Trajectory::new();
/// Integrator::new(Dop853::new(), Options::default().rtol(1e-12).atol(1e-14))
///     .solve(&decay, 0.0, [1.0], 2.0, Output::At(&times), &mut samples)
///     .unwrap();
/// assert_eq!(samples.t, times);
/// assert!((samples.y[2][0] - (-1.7f64).exp()).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Output<'a> {
    /// The initial state and the state after every accepted step.
    Steps,
    /// The states at `t0 + k dt`, `k = 0, 1, …`, up to `t_end` (included when it is a grid point
    /// to within `1e-9 dt`), from the dense output: the step size is not constrained by `dt`.
    Grid {
        /// Grid spacing, with the sign of `t_end - t0`.
        dt: f64,
    },
    /// The states at exactly these times, from the dense output (scipy's `t_eval`). The times
    /// lie between `t0` and `t_end` (both included) and are strictly monotone in the direction
    /// of integration; otherwise the run is refused with
    /// [`OdeError::InvalidOutputTime`](crate::OdeError::InvalidOutputTime) before any step. A
    /// run stopped by a terminal event emits the times up to the event.
    At(&'a [f64]),
    /// Nothing: only the final state (in the returned [`Solution`](crate::Solution)) and events.
    None,
}

/// Integration options, per-component tolerances included.
///
/// The error of a step is measured in the weighted RMS norm of Hairer's codes,
/// `err = sqrt(1/N Σ (e_i / (atol_i + rtol_i max(|y_i|, |y_new_i|)))²)`, and a step is accepted
/// when `err <= 1`.
///
/// ```
/// use roadchaos_ode::{Options, StepControl};
/// let opts = Options::<2>::default().rtol(1e-9).atol(1e-12).max_steps(10_000);
/// assert_eq!(opts.step_control, StepControl::Adaptive);
/// let fixed = Options::<2>::default().fixed_step(0.01);
/// assert_eq!(fixed.step_control, StepControl::Fixed(0.01));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Options<const N: usize> {
    /// Relative tolerance per component (default `1e-6`).
    pub rtol: [f64; N],
    /// Absolute tolerance per component (default `1e-9`).
    pub atol: [f64; N],
    /// Adaptive or fixed steps (default adaptive).
    pub step_control: StepControl,
    /// First step size; `None` selects it by Hairer's `hinit` (HNW I, Sec. II.4).
    pub h_initial: Option<f64>,
    /// Largest step size; `None` means `|t_end - t0|`.
    pub h_max: Option<f64>,
    /// Most steps (accepted plus rejected) before giving up with
    /// [`OdeError::MaxSteps`](crate::OdeError::MaxSteps) (default `10^7`).
    pub max_steps: u64,
    /// Event functions are evaluated at this many equally spaced points per step (the step's end
    /// included; default 4). Sign changes between consecutive points are always found; two
    /// crossings closer together than `h / event_subdivisions` can be missed.
    pub event_subdivisions: usize,
}

impl<const N: usize> Default for Options<N> {
    fn default() -> Self {
        Self {
            rtol: [1e-6; N],
            atol: [1e-9; N],
            step_control: StepControl::Adaptive,
            h_initial: None,
            h_max: None,
            max_steps: 10_000_000,
            event_subdivisions: 4,
        }
    }
}

impl<const N: usize> Options<N> {
    /// The same relative tolerance for every component.
    pub fn rtol(mut self, rtol: f64) -> Self {
        self.rtol = [rtol; N];
        self
    }
    /// The same absolute tolerance for every component.
    pub fn atol(mut self, atol: f64) -> Self {
        self.atol = [atol; N];
        self
    }
    /// Relative and absolute tolerances per component.
    pub fn tolerances(mut self, rtol: [f64; N], atol: [f64; N]) -> Self {
        self.rtol = rtol;
        self.atol = atol;
        self
    }
    /// Fixed steps of size `h` (no error control).
    pub fn fixed_step(mut self, h: f64) -> Self {
        self.step_control = StepControl::Fixed(h);
        self
    }
    /// The first step size of an adaptive integration.
    pub fn h_initial(mut self, h: f64) -> Self {
        self.h_initial = Some(h);
        self
    }
    /// The largest step size of an adaptive integration.
    pub fn h_max(mut self, h: f64) -> Self {
        self.h_max = Some(h);
        self
    }
    /// The step limit.
    pub fn max_steps(mut self, n: u64) -> Self {
        self.max_steps = n;
        self
    }
    /// The number of event checks per step.
    pub fn event_subdivisions(mut self, n: usize) -> Self {
        self.event_subdivisions = n.max(1);
        self
    }
}
