//! The integration driver: an [`Integrator`] checks its arguments ([`checks`]), then steps with
//! a fixed step ([`fixed`]) or under error control ([`adaptive`], the first step from
//! [`initial_step`]); both hand each accepted step to the same bookkeeping of events and outputs
//! ([`run`], [`output`]) and end in a [`Solution`].

mod adaptive;
mod checks;
mod fixed;
mod initial_step;
mod output;
mod run;
mod solution;

pub use solution::{Solution, Stats, Termination};

use checks::{all_finite, validate};
use run::Run;

use crate::{Event, Method, Observer, OdeError, Options, Output, StepControl, System};

/// Drives a [`Method`] from `t0` to `t_end` with the given [`Options`].
///
/// ```
/// use roadchaos_ode::{Dopri5, Integrator, Options, Output, Trajectory};
/// // y'' = -y with y(0) = 1, y'(0) = 0: the solution is cos t.
/// let oscillator = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
///     dy[0] = y[1];
///     dy[1] = -y[0];
/// };
/// let mut integrator = Integrator::new(Dopri5::new(), Options::default().rtol(1e-10).atol(1e-12));
/// let mut samples = Trajectory::new();
/// let sol = integrator
///     .solve(&oscillator, 0.0, [1.0, 0.0], 10.0, Output::Grid { dt: 0.5 }, &mut samples)
///     .unwrap();
/// assert_eq!(samples.len(), 21);
/// assert!((samples.y[20][0] - 10f64.cos()).abs() < 1e-8);
/// assert!((sol.y[0] - 10f64.cos()).abs() < 1e-8);
/// ```
#[derive(Debug, Clone)]
pub struct Integrator<M, const N: usize> {
    method: M,
    options: Options<N>,
}

type NoEvent<const N: usize> = fn(f64, &[f64; N]) -> f64;

impl<M: Method<N>, const N: usize> Integrator<M, N> {
    /// An integrator of `method` with `options`.
    pub fn new(method: M, options: Options<N>) -> Self {
        Self { method, options }
    }

    /// The options in use.
    pub fn options(&self) -> &Options<N> {
        &self.options
    }

    /// Replaces the options.
    pub fn set_options(&mut self, options: Options<N>) {
        self.options = options;
    }

    /// Integrates `y' = f(t, y)` from `(t0, y0)` to `t_end` (forwards or backwards), sending the
    /// selected `output` to `observer`.
    pub fn solve<S, O>(
        &mut self,
        sys: &S,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        output: Output<'_>,
        observer: &mut O,
    ) -> Result<Solution<N>, OdeError>
    where
        S: System<N>,
        O: Observer<N> + ?Sized,
    {
        let none: &[Event<NoEvent<N>>] = &[];
        self.solve_with_events(sys, t0, y0, t_end, output, none, observer)
    }

    /// As [`Integrator::solve`], also locating the zeros of `events` (see [`Event`] for the exact
    /// semantics) and stopping at the first terminal one.
    pub fn solve_with_events<S, O, G>(
        &mut self,
        sys: &S,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        output: Output<'_>,
        events: &[Event<G>],
        observer: &mut O,
    ) -> Result<Solution<N>, OdeError>
    where
        S: System<N>,
        O: Observer<N> + ?Sized,
        G: Fn(f64, &[f64; N]) -> f64,
    {
        validate(
            &self.options,
            t0,
            &y0,
            t_end,
            output,
            M::HAS_ERROR_ESTIMATE,
            M::NAME,
        )?;
        let mut stats = Stats::default();
        let mut f0 = [0.0; N];
        sys.rhs(t0, &y0, &mut f0);
        stats.rhs_evals += 1;
        if !all_finite(&f0) {
            return Err(OdeError::NonFiniteState { t: t0 });
        }
        let mut run = Run::new(
            events,
            (t0, &y0),
            (output, t_end),
            self.options.event_subdivisions.max(1),
            observer,
            S::JACOBIAN_EVALS_PER_RHS,
        );
        let mut t = t0;
        let mut y = y0;
        if t_end.to_bits() == t0.to_bits() {
            return Ok(run.into_solution(t, y, stats, Termination::Completed));
        }
        let state = (&mut t, &mut y, &mut f0);
        let stop = match self.options.step_control {
            StepControl::Fixed(h) => fixed::integrate(
                &mut self.method,
                sys,
                &self.options,
                h,
                (t0, t_end),
                &mut run,
                &mut stats,
                state,
            )?,
            StepControl::Adaptive => adaptive::integrate(
                &mut self.method,
                sys,
                &self.options,
                (t0, t_end),
                &mut run,
                &mut stats,
                state,
            )?,
        };
        if let Some((ts, ys, index)) = stop {
            return Ok(run.into_solution(ts, ys, stats, Termination::Event { index }));
        }
        Ok(run.into_solution(t, y, stats, Termination::Completed))
    }
}
