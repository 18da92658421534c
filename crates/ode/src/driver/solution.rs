//! What an integration returns: the final state, why it ended, the events, the work done.

use crate::event::EventHit;

/// Work done by one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Stats {
    /// Right-hand-side evaluations (initial slope, step-size selection and dense output included;
    /// event-function evaluations are not counted).
    pub rhs_evals: u64,
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps (error too large, or a non-finite trial state).
    pub rejected: u64,
    /// Jacobian evaluations (scipy's `njev`): the explicit methods never ask for one, so this is
    /// nonzero only for systems that evaluate their Jacobian inside the right-hand side
    /// ([`System::JACOBIAN_EVALS_PER_RHS`](crate::System::JACOBIAN_EVALS_PER_RHS), 1 for [`Variational`](crate::Variational)).
    pub jac_evals: u64,
}

/// Why an integration ended. A failed integration is not a termination but an
/// [`OdeError`](crate::OdeError).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Termination {
    /// `t_end` was reached.
    Completed,
    /// A terminal event fired; `index` is its position in the event slice.
    Event {
        /// Index of the event.
        index: usize,
    },
}

impl Termination {
    /// scipy's `status` of `solve_ivp`: 0 when `t_end` was reached, 1 at a terminal event (the
    /// failure status −1 of scipy is an `Err(OdeError)` here, so never a `Termination`).
    pub fn status(self) -> i32 {
        match self {
            Termination::Completed => 0,
            Termination::Event { .. } => 1,
        }
    }

    /// A human-readable reason, as scipy's `message`.
    pub fn message(self) -> &'static str {
        match self {
            Termination::Completed => {
                "The solver successfully reached the end of the integration interval."
            }
            Termination::Event { .. } => "A termination event occurred.",
        }
    }
}

/// The result of an integration: the final state, why it ended, events and statistics — the
/// fields of scipy's `OdeResult` that do not concern stored output (the states go to the
/// [`Observer`](crate::Observer)): `status` and `message` through [`Termination`], `nfev` and `njev` in
/// [`Stats`], `t_events` and `y_events` per event function.
///
/// ```
/// use roadchaos_ode::{Direction, Discard, Dopri5, Event, Integrator, Options, Output};
/// // x' = 1 from 0 to 3: the event sin(π x) crosses zero at x = 1 and x = 2.
/// let clock = |_t: f64, _y: &[f64; 1], dy: &mut [f64; 1]| dy[0] = 1.0;
/// let events = [Event::recorded(|_t: f64, y: &[f64; 1]| (std::f64::consts::PI * y[0]).sin(), Direction::Both)];
/// let sol = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10))
///     .solve_with_events(&clock, 0.0, [0.0], 3.0, Output::None, &events, &mut Discard)
///     .unwrap();
/// assert_eq!(sol.termination.status(), 0);
/// assert_eq!(sol.t_events[0].len(), 2);
/// assert!((sol.t_events[0][1] - 2.0).abs() < 1e-9);
/// assert!((sol.y_events[0][0][0] - 1.0).abs() < 1e-9);
/// assert_eq!(sol.stats.jac_evals, 0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Solution<const N: usize> {
    /// Final time: `t_end`, or the time of the terminal event.
    pub t: f64,
    /// State at `t` (at a terminal event: the dense output at the event time).
    pub y: [f64; N],
    /// Why the integration ended.
    pub termination: Termination,
    /// Every event located, in time order (the terminal one last).
    pub events: Vec<EventHit<N>>,
    /// The times of the zeros of each event function: `t_events[i]` for `events[i]` of the call,
    /// in time order (scipy's `t_events`; empty vectors for a run without events).
    pub t_events: Vec<Vec<f64>>,
    /// The states at those times (scipy's `y_events`): `y_events[i][k]` at `t_events[i][k]`.
    pub y_events: Vec<Vec<[f64; N]>>,
    /// Work done.
    pub stats: Stats,
}
