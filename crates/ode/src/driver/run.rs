//! The bookkeeping of one integration shared by both step controls: the accepted step's events
//! (located by Brent's method on the dense output), its outputs, and the solution at the end.

use super::checks::all_finite;
use super::output::OutputState;
use super::solution::{Solution, Stats, Termination};
use crate::event::{EventHit, brent, sign};
use crate::{Event, Method, Observer, OdeError, Output, System};

/// An accepted step: its size and where it ends.
/// Where a terminal event stopped the run: its time, the state there and the event's index.
pub(super) type Stop<const N: usize> = (f64, [f64; N], usize);

pub(super) struct Step<'a, const N: usize> {
    pub(super) h: f64,
    pub(super) t_new: f64,
    pub(super) y_new: &'a [f64; N],
}

/// The one accepted-step path of both step controls: the method's `accept` (the slope at the
/// step end, the dense output), the finiteness check of that slope, events and outputs
/// ([`Run::finish_step`]), and the advance of the current `(t, y, f)`. Returns the stop of a
/// terminal event, if one fired in the step.
pub(super) fn accept_step<M, S, G, O, const N: usize>(
    method: &mut M,
    sys: &S,
    run: &mut Run<'_, G, O, N>,
    stats: &mut Stats,
    (t, y, f): (&mut f64, &mut [f64; N], &mut [f64; N]),
    step: Step<'_, N>,
) -> Result<Option<Stop<N>>, OdeError>
where
    M: Method<N>,
    S: System<N>,
    G: Fn(f64, &[f64; N]) -> f64,
    O: Observer<N> + ?Sized,
{
    let mut f_new = [0.0; N];
    stats.accepted += 1;
    stats.rhs_evals += method.accept(sys, *t, y, step.y_new, step.h, &mut f_new, run.dense);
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
pub(super) struct Run<'a, G, O: ?Sized, const N: usize> {
    events: &'a [Event<G>],
    last_sign: Vec<i8>,
    g_prev: Vec<f64>,
    candidates: Vec<(f64, usize, bool)>,
    hits: Vec<EventHit<N>>,
    out: OutputState<'a>,
    subdivisions: usize,
    observer: &'a mut O,
    jac_evals_per_rhs: u64,
    /// Whether the steps need the method's dense output (outputs on a grid or at given times,
    /// events).
    dense: bool,
}

impl<'a, G, O, const N: usize> Run<'a, G, O, N>
where
    G: Fn(f64, &[f64; N]) -> f64,
    O: Observer<N> + ?Sized,
{
    /// The run's bookkeeping from `(t0, y0)`, the initial output sent to `observer`.
    pub(super) fn new(
        events: &'a [Event<G>],
        (t0, y0): (f64, &[f64; N]),
        (output, t_end): (Output<'a>, f64),
        subdivisions: usize,
        observer: &'a mut O,
        jac_evals_per_rhs: u64,
    ) -> Self {
        let mut run = Run {
            events,
            last_sign: events.iter().map(|e| sign((e.g)(t0, y0))).collect(),
            g_prev: events.iter().map(|e| (e.g)(t0, y0)).collect(),
            candidates: Vec::new(),
            hits: Vec::new(),
            out: OutputState::new(output, t0, t_end),
            subdivisions,
            observer,
            jac_evals_per_rhs,
            dense: matches!(output, Output::Grid { .. } | Output::At(_)) || !events.is_empty(),
        };
        run.out.initial(t0, y0, run.observer);
        run
    }

    pub(super) fn into_solution(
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
    pub(super) fn finish_step<M: Method<N>>(
        &mut self,
        method: &M,
        t: f64,
        h: f64,
        t_new: f64,
        y_new: &[f64; N],
    ) -> Option<Stop<N>> {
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
