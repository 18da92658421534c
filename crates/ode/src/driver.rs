//! The integration driver: step-size control, output on steps or a grid, events, statistics.

use crate::event::{EventHit, brent, sign};
use crate::method::weight;
use crate::{Event, Method, Observer, OdeError, Options, Output, StepControl, System};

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
    /// ([`System::JACOBIAN_EVALS_PER_RHS`], 1 for [`Variational`](crate::Variational)).
    pub jac_evals: u64,
}

/// Why an integration ended. A failed integration is not a termination but an
/// [`OdeError`].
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
/// [`Observer`]): `status` and `message` through [`Termination`], `nfev` and `njev` in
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
        let dir = if t_end >= t0 { 1.0 } else { -1.0 };
        let mut stats = Stats::default();
        let mut f0 = [0.0; N];
        sys.rhs(t0, &y0, &mut f0);
        stats.rhs_evals += 1;
        if !all_finite(&f0) {
            return Err(OdeError::NonFiniteState { t: t0 });
        }
        let mut run = Run {
            events,
            last_sign: events.iter().map(|e| sign((e.g)(t0, &y0))).collect(),
            g_prev: events.iter().map(|e| (e.g)(t0, &y0)).collect(),
            candidates: Vec::new(),
            hits: Vec::new(),
            out: OutputState::new(output, t0, t_end),
            subdivisions: self.options.event_subdivisions.max(1),
            observer,
            jac_evals_per_rhs: S::JACOBIAN_EVALS_PER_RHS,
        };
        run.out.initial(t0, &y0, run.observer);
        let dense = matches!(output, Output::Grid { .. } | Output::At(_)) || !events.is_empty();
        let mut t = t0;
        let mut y = y0;
        if t_end.to_bits() == t0.to_bits() {
            return Ok(run.into_solution(t, y, stats, Termination::Completed));
        }
        let opts = &self.options;
        let mut y_new = [0.0; N];
        match opts.step_control {
            StepControl::Fixed(h) => {
                let n = fixed_step_count((t_end - t0).abs(), h);
                if n > opts.max_steps {
                    return Err(OdeError::MaxSteps {
                        t: t0,
                        max_steps: opts.max_steps,
                    });
                }
                for k in 0..n {
                    let t_new = if k + 1 == n {
                        t_end
                    } else {
                        t0 + dir * (k + 1) as f64 * h
                    };
                    let hk = t_new - t;
                    self.method
                        .attempt(sys, t, &y, &f0, hk, &opts.rtol, &opts.atol, &mut y_new);
                    stats.rhs_evals += M::ATTEMPT_EVALS;
                    if !all_finite(&y_new) {
                        return Err(OdeError::NonFiniteState { t });
                    }
                    let step = Step {
                        h: hk,
                        t_new,
                        y_new: &y_new,
                    };
                    if let Some((ts, ys, index)) = accept_step(
                        &mut self.method,
                        sys,
                        &mut run,
                        &mut stats,
                        dense,
                        (&mut t, &mut y, &mut f0),
                        step,
                    )? {
                        return Ok(run.into_solution(ts, ys, stats, Termination::Event { index }));
                    }
                }
            }
            StepControl::Adaptive => {
                let ctl = self.method.controller();
                let h_max = opts.h_max.unwrap_or((t_end - t0).abs());
                let mut h = match opts.h_initial {
                    Some(h0) => dir * h0.min(h_max),
                    None => {
                        stats.rhs_evals += 1;
                        dir * hinit(sys, t0, &y0, &f0, dir, h_max, M::ORDER, opts)
                    }
                };
                let (facc1, facc2) = (1.0 / ctl.fac_min, 1.0 / ctl.fac_max);
                // ln of Hairer's `facold` (the previous accepted error, at least 1e-4): the PI
                // factor err^expo1 / facold^beta is then one exp of a difference of logs, not two
                // powf calls.
                let ln_facold_min = 1e-4f64.ln();
                let mut ln_facold = ln_facold_min;
                let mut reject = false;
                let mut steps: u64 = 0;
                loop {
                    if steps >= opts.max_steps {
                        return Err(OdeError::MaxSteps {
                            t,
                            max_steps: opts.max_steps,
                        });
                    }
                    let mut last = false;
                    if (t + 1.01 * h - t_end) * dir >= 0.0 {
                        h = t_end - t;
                        last = true;
                    }
                    if 0.1 * h.abs() <= t.abs() * f64::EPSILON || h == 0.0 {
                        return Err(OdeError::StepUnderflow { t, h });
                    }
                    let err = self
                        .method
                        .attempt(sys, t, &y, &f0, h, &opts.rtol, &opts.atol, &mut y_new);
                    stats.rhs_evals += M::ATTEMPT_EVALS;
                    steps += 1;
                    if !err.is_finite() || !all_finite(&y_new) {
                        // A trial state that overflowed: shrink hard and retry.
                        stats.rejected += 1;
                        reject = true;
                        h *= 0.1;
                        continue;
                    }
                    let ln_err = err.ln();
                    if err <= 1.0 {
                        let fac = ((ctl.expo1 * ln_err - ctl.beta * ln_facold).exp() / ctl.safety)
                            .clamp(facc2, facc1);
                        let mut h_new = h / fac;
                        ln_facold = ln_err.max(ln_facold_min);
                        let step = Step {
                            h,
                            t_new: if last { t_end } else { t + h },
                            y_new: &y_new,
                        };
                        if let Some((ts, ys, index)) = accept_step(
                            &mut self.method,
                            sys,
                            &mut run,
                            &mut stats,
                            dense,
                            (&mut t, &mut y, &mut f0),
                            step,
                        )? {
                            return Ok(run.into_solution(
                                ts,
                                ys,
                                stats,
                                Termination::Event { index },
                            ));
                        }
                        if last {
                            break;
                        }
                        if h_new.abs() > h_max {
                            h_new = dir * h_max;
                        }
                        if reject {
                            h_new = dir * h_new.abs().min(h.abs());
                        }
                        reject = false;
                        h = h_new;
                    } else {
                        h /= facc1.min((ctl.expo1 * ln_err).exp() / ctl.safety);
                        reject = true;
                        stats.rejected += 1;
                    }
                }
            }
        }
        Ok(run.into_solution(t, y, stats, Termination::Completed))
    }
}

/// An accepted step: its size and where it ends.
struct Step<'a, const N: usize> {
    h: f64,
    t_new: f64,
    y_new: &'a [f64; N],
}

/// The one accepted-step path of both step controls: the method's `accept` (the slope at the
/// step end, the dense output), the finiteness check of that slope, events and outputs
/// ([`Run::finish_step`]), and the advance of the current `(t, y, f)`. Returns the stop of a
/// terminal event, if one fired in the step.
fn accept_step<M, S, G, O, const N: usize>(
    method: &mut M,
    sys: &S,
    run: &mut Run<'_, G, O, N>,
    stats: &mut Stats,
    dense: bool,
    (t, y, f): (&mut f64, &mut [f64; N], &mut [f64; N]),
    step: Step<'_, N>,
) -> Result<Option<(f64, [f64; N], usize)>, OdeError>
where
    M: Method<N>,
    S: System<N>,
    G: Fn(f64, &[f64; N]) -> f64,
    O: Observer<N> + ?Sized,
{
    let mut f_new = [0.0; N];
    stats.accepted += 1;
    stats.rhs_evals += method.accept(sys, *t, y, step.y_new, step.h, &mut f_new, dense);
    if !all_finite(&f_new) {
        return Err(OdeError::NonFiniteState { t: step.t_new });
    }
    if let Some(stop) = run.finish_step(method, *t, step.h, step.t_new, step.y_new) {
        return Ok(Some(stop));
    }
    *t = step.t_new;
    *y = *step.y_new;
    *f = f_new;
    Ok(None)
}

/// Mutable bookkeeping of one integration: events, outputs, the observer.
struct Run<'a, G, O: ?Sized, const N: usize> {
    events: &'a [Event<G>],
    last_sign: Vec<i8>,
    g_prev: Vec<f64>,
    candidates: Vec<(f64, usize, bool)>,
    hits: Vec<EventHit<N>>,
    out: OutputState<'a>,
    subdivisions: usize,
    observer: &'a mut O,
    jac_evals_per_rhs: u64,
}

impl<G, O, const N: usize> Run<'_, G, O, N>
where
    G: Fn(f64, &[f64; N]) -> f64,
    O: Observer<N> + ?Sized,
{
    fn into_solution(
        self,
        t: f64,
        y: [f64; N],
        mut stats: Stats,
        termination: Termination,
    ) -> Solution<N> {
        stats.jac_evals = stats.rhs_evals * self.jac_evals_per_rhs;
        let mut t_events = vec![Vec::new(); self.events.len()];
        let mut y_events = vec![Vec::new(); self.events.len()];
        for hit in &self.hits {
            t_events[hit.index].push(hit.t);
            y_events[hit.index].push(hit.y);
        }
        Solution {
            t,
            y,
            termination,
            events: self.hits,
            t_events,
            y_events,
            stats,
        }
    }

    /// Handles an accepted step from `t` (size `h`) to `(t_new, y_new)`: locates events, emits
    /// outputs up to the step end or the terminal event, and returns the terminal stop if any.
    fn finish_step<M: Method<N>>(
        &mut self,
        method: &M,
        t: f64,
        h: f64,
        t_new: f64,
        y_new: &[f64; N],
    ) -> Option<(f64, [f64; N], usize)> {
        let state_at = |theta: f64| {
            if theta >= 1.0 {
                (t_new, *y_new)
            } else {
                let mut y = [0.0; N];
                method.interpolate(theta, &mut y);
                (t + theta * h, y)
            }
        };
        let mut stop = None;
        if !self.events.is_empty() {
            let k = self.subdivisions;
            let mut theta_prev = 0.0;
            'sub: for j in 1..=k {
                let theta_j = j as f64 / k as f64;
                let (t_j, y_j) = state_at(theta_j);
                self.candidates.clear();
                for (e, ev) in self.events.iter().enumerate() {
                    let g_j = (ev.g)(t_j, &y_j);
                    let s_prev = self.last_sign[e];
                    let s_j = sign(g_j);
                    if s_prev != 0 && s_j != s_prev {
                        let rising = s_prev < 0;
                        if ev.direction.accepts(rising) {
                            let theta_root = if s_j == 0 {
                                theta_j
                            } else {
                                brent(
                                    |th| {
                                        let (ts, ys) = state_at(th);
                                        (ev.g)(ts, &ys)
                                    },
                                    theta_prev,
                                    theta_j,
                                    self.g_prev[e],
                                    g_j,
                                )
                            };
                            self.candidates.push((theta_root, e, rising));
                        }
                    }
                    self.g_prev[e] = g_j;
                    self.last_sign[e] = s_j;
                }
                self.candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
                for &(theta, index, rising) in &self.candidates {
                    let (te, ye) = state_at(theta);
                    self.hits.push(EventHit {
                        index,
                        t: te,
                        y: ye,
                        rising,
                    });
                    if self.events[index].terminal {
                        stop = Some((te, ye, index));
                        break 'sub;
                    }
                }
                theta_prev = theta_j;
            }
        }
        let (t_stop, y_stop) = match stop {
            Some((ts, ys, _)) => (ts, ys),
            None => (t_new, *y_new),
        };
        if matches!(self.out, OutputState::Steps) {
            self.observer.observe(t_stop, &y_stop);
        }
        // the grid points or given times up to the step's end (or the terminal event)
        let dir = if h >= 0.0 { 1.0 } else { -1.0 };
        while let Some(tk) = self.out.next_time() {
            if (tk - t_stop) * dir > 0.0 {
                break;
            }
            if tk.to_bits() == t_stop.to_bits() {
                self.observer.observe(tk, &y_stop);
            } else {
                let (_, yk) = state_at((tk - t) / h);
                self.observer.observe(tk, &yk);
            }
            self.out.advance();
        }
        stop
    }
}

/// Output bookkeeping: for a grid, the index of the next grid point and the last one; for
/// given times, the index of the next one.
enum OutputState<'a> {
    None,
    Steps,
    Grid {
        t0: f64,
        dt: f64,
        next: u64,
        last: u64,
        t_end: f64,
    },
    At {
        times: &'a [f64],
        next: usize,
    },
}

impl<'a> OutputState<'a> {
    fn new(output: Output<'a>, t0: f64, t_end: f64) -> Self {
        match output {
            Output::At(times) => OutputState::At { times, next: 0 },
            Output::None => OutputState::None,
            Output::Steps => OutputState::Steps,
            Output::Grid { dt } => OutputState::Grid {
                t0,
                dt,
                next: 0,
                last: ((t_end - t0) / dt + 1e-9).floor().max(0.0) as u64,
                t_end,
            },
        }
    }

    /// The next output time of a grid or of given times (`None` when they are done, and for
    /// the other outputs): a grid point `t0 + k dt`, the last one clamped to `t_end`.
    fn next_time(&self) -> Option<f64> {
        match *self {
            OutputState::Grid {
                t0,
                dt,
                next,
                last,
                t_end,
            } if next <= last => {
                let tk = t0 + next as f64 * dt;
                Some(if (tk - t_end) * dt.signum() > 0.0 {
                    t_end
                } else {
                    tk
                })
            }
            OutputState::At { times, next } => times.get(next).copied(),
            _ => None,
        }
    }

    /// Moves past the time [`OutputState::next_time`] gave.
    fn advance(&mut self) {
        match self {
            OutputState::Grid { next, .. } => *next += 1,
            OutputState::At { next, .. } => *next += 1,
            OutputState::None | OutputState::Steps => {}
        }
    }

    fn initial<O: Observer<N> + ?Sized, const N: usize>(
        &mut self,
        t0: f64,
        y0: &[f64; N],
        observer: &mut O,
    ) {
        match self {
            OutputState::None => {}
            OutputState::Steps => observer.observe(t0, y0),
            OutputState::Grid { next, .. } => {
                observer.observe(t0, y0);
                *next = 1;
            }
            OutputState::At { times, next } => {
                if times.first().is_some_and(|t| t.to_bits() == t0.to_bits()) {
                    observer.observe(t0, y0);
                    *next = 1;
                }
            }
        }
    }
}

/// Number of fixed steps of size `h` covering `span`: `span / h` rounded when it is a whole
/// number to within `1e-9`, else rounded up (the last step is then shorter).
fn fixed_step_count(span: f64, h: f64) -> u64 {
    let n = span / h;
    let rounded = n.round();
    let n = if (n - rounded).abs() <= 1e-9 * rounded.max(1.0) {
        rounded
    } else {
        n.ceil()
    };
    (n as u64).max(1)
}

fn all_finite<const N: usize>(y: &[f64; N]) -> bool {
    y.iter().all(|v| v.is_finite())
}

fn validate<const N: usize>(
    opts: &Options<N>,
    t0: f64,
    y0: &[f64; N],
    t_end: f64,
    output: Output<'_>,
    adaptive_capable: bool,
    name: &'static str,
) -> Result<(), OdeError> {
    let bad = |what: String, value: f64| Err(OdeError::NonFiniteInitial { what, value });
    if !t0.is_finite() {
        return bad("t0".into(), t0);
    }
    if !t_end.is_finite() {
        return bad("t_end".into(), t_end);
    }
    for (i, &v) in y0.iter().enumerate() {
        if !v.is_finite() {
            return bad(format!("y0[{i}]"), v);
        }
    }
    let positive = |name: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(OdeError::InvalidStep { name, value: v })
        }
    };
    match opts.step_control {
        StepControl::Fixed(h) => positive("fixed step", h)?,
        StepControl::Adaptive => {
            if !adaptive_capable {
                return Err(OdeError::NoErrorEstimate { method: name });
            }
            for i in 0..N {
                let (r, a) = (opts.rtol[i], opts.atol[i]);
                for (tol_name, v) in [("rtol", r), ("atol", a)] {
                    if !v.is_finite() || v < 0.0 {
                        return Err(OdeError::InvalidTolerance {
                            name: tol_name,
                            component: i,
                            value: v,
                        });
                    }
                }
                if r <= 0.0 && a <= 0.0 {
                    return Err(OdeError::InvalidTolerance {
                        name: "atol",
                        component: i,
                        value: a,
                    });
                }
            }
            if let Some(h) = opts.h_initial {
                positive("h_initial", h)?;
            }
            if let Some(h) = opts.h_max {
                positive("h_max", h)?;
            }
        }
    }
    if let Output::Grid { dt } = output
        && (!dt.is_finite() || dt == 0.0 || dt * (t_end - t0) < 0.0)
    {
        return Err(OdeError::InvalidGrid { dt, t0, t_end });
    }
    if let Output::At(times) = output {
        validate_times(times, t0, t_end)?;
    }
    Ok(())
}

/// The times of [`Output::At`]: finite, in `[t0, t_end]`, strictly monotone towards `t_end`.
fn validate_times(times: &[f64], t0: f64, t_end: f64) -> Result<(), OdeError> {
    let dir = if t_end >= t0 { 1.0 } else { -1.0 };
    let mut previous = None;
    for (index, &value) in times.iter().enumerate() {
        let reason = if !value.is_finite() {
            Some("not finite")
        } else if (value - t0) * dir < 0.0 || (value - t_end) * dir > 0.0 {
            Some("outside the interval of integration")
        } else if previous.is_some_and(|p: f64| (value - p) * dir <= 0.0) {
            Some("not strictly after the previous time in the direction of integration")
        } else {
            None
        };
        if let Some(reason) = reason {
            return Err(OdeError::InvalidOutputTime {
                index,
                value,
                reason,
                t0,
                t_end,
            });
        }
        previous = Some(value);
    }
    Ok(())
}

/// Hairer's initial step-size selection (`hinit` in `dopri5.f`; HNW I, Sec. II.4): one Euler step
/// to estimate the second derivative, then `h = (0.01 / max(|f'|, |f|))^(1/order)` in the
/// weighted norm, capped by `100 h_explicit` and `h_max`. Returns `|h|`.
fn hinit<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    dir: f64,
    h_max: f64,
    order: u32,
    opts: &Options<N>,
) -> f64 {
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for i in 0..N {
        let sk = weight(opts.rtol[i], opts.atol[i], y[i], y[i]);
        dnf += (f0[i] / sk).powi(2);
        dny += (y[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    let mut y1 = [0.0; N];
    for i in 0..N {
        y1[i] = y[i] + dir * h * f0[i];
    }
    let mut f1 = [0.0; N];
    sys.rhs(t + dir * h, &y1, &mut f1);
    let mut der2 = 0.0;
    for i in 0..N {
        let sk = weight(opts.rtol[i], opts.atol[i], y[i], y[i]);
        der2 += ((f1[i] - f0[i]) / sk).powi(2);
    }
    let der2 = der2.sqrt() / h;
    if !der2.is_finite() {
        return h;
    }
    let der12 = der2.max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / order as f64)
    };
    (100.0 * h).min(h1).min(h_max)
}
