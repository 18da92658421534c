//! Fixed-step RK4 for a batch of `L` trajectories at once, in structure-of-arrays layout
//! (`y[i][l]` is component `i` of trajectory `l`), so that every arithmetic operation of a stage
//! runs over the `L` lanes and vectorises. For sweeps over parameters or initial conditions, where
//! the trajectories are independent.

/// A system evaluated for `L` trajectories at once: `dy[i][l] = f_i(t, y[·][l])` for each lane
/// `l`. Implementations loop over lanes innermost (and may share lane-independent work, such as a
/// forcing term, across the lanes).
///
/// What depends on the time alone (the sine and cosine of a forcing phase, say) is computed once
/// per distinct stage time by [`at_time`](Self::at_time) and handed to every lane: RK4's two
/// midpoint stages share one value, and a step's last stage is the next step's first, so each
/// step needs two instead of four.
pub trait BatchSystem<const N: usize, const L: usize> {
    /// The lane-independent values at one time; the time itself (`f64`) when nothing is shared.
    type AtTime: Copy;
    /// The lane-independent values at time `t`.
    fn at_time(&self, t: f64) -> Self::AtTime;
    /// Writes the derivatives of all lanes at the time whose values are `at`.
    fn rhs(&self, at: &Self::AtTime, y: &[[f64; L]; N], dy: &mut [[f64; L]; N]);
}

/// What happened to each lane of a batch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchOutcome<const L: usize> {
    /// Time at which each lane first satisfied the stop predicate (escaped), or `None`.
    pub stopped_at: [Option<f64>; L],
    /// Steps taken by the batch (it ends early once every lane has stopped).
    pub steps: u64,
}

/// Integrates the `L` lanes of `y` with classical RK4 from `t0` for `n_steps` steps of size `h`
/// (time `t0 + k h` by multiplication). After each step, `stop(l, state_l)` is asked for every
/// running lane; a lane that stops (escapes, say) is frozen at its state at that step and keeps
/// its stop time; the batch ends when all lanes have stopped. A lane whose state becomes
/// non-finite is stopped at that step as well.
///
/// Each step costs four evaluations of the batch right-hand side and two of
/// [`BatchSystem::at_time`] (at `t + h/2` and at `t0 + (k + 1) h`, the next step's start);
/// compiled for AVX-512, AVX2+FMA and the baseline, chosen at run time.
pub fn rk4_batch<S, const N: usize, const L: usize>(
    sys: &S,
    t0: f64,
    y: &mut [[f64; L]; N],
    h: f64,
    n_steps: u64,
    stop: impl Fn(usize, &[f64; N]) -> bool,
) -> BatchOutcome<L>
where
    S: BatchSystem<N, L>,
{
    rk4_batch_impl(sys, t0, y, h, n_steps, stop)
}

#[multiversion::multiversion(targets(
    "x86_64+avx512f+avx512bw+avx512vl+avx512dq+avx2+fma",
    "x86_64+avx2+fma"
))]
fn rk4_batch_impl<S, F, const N: usize, const L: usize>(
    sys: &S,
    t0: f64,
    y: &mut [[f64; L]; N],
    h: f64,
    n_steps: u64,
    stop: F,
) -> BatchOutcome<L>
where
    S: BatchSystem<N, L>,
    F: Fn(usize, &[f64; N]) -> bool,
{
    let mut k1 = [[0.0; L]; N];
    let mut k2 = [[0.0; L]; N];
    let mut k3 = [[0.0; L]; N];
    let mut k4 = [[0.0; L]; N];
    let mut ys = [[0.0; L]; N];
    let mut stopped: [Option<f64>; L] = [None; L];
    let mut frozen = [[0.0; L]; N];
    let mut running = L;
    let mut steps = 0;
    let half = 0.5 * h;
    let sixth = h / 6.0;
    let mut at_start = sys.at_time(t0);
    while steps < n_steps && running > 0 {
        let t = t0 + steps as f64 * h;
        let t_new = t0 + (steps + 1) as f64 * h;
        let at_half = sys.at_time(t + half);
        let at_end = sys.at_time(t_new);
        sys.rhs(&at_start, y, &mut k1);
        for i in 0..N {
            for l in 0..L {
                ys[i][l] = y[i][l] + half * k1[i][l];
            }
        }
        sys.rhs(&at_half, &ys, &mut k2);
        for i in 0..N {
            for l in 0..L {
                ys[i][l] = y[i][l] + half * k2[i][l];
            }
        }
        sys.rhs(&at_half, &ys, &mut k3);
        for i in 0..N {
            for l in 0..L {
                ys[i][l] = y[i][l] + h * k3[i][l];
            }
        }
        sys.rhs(&at_end, &ys, &mut k4);
        for i in 0..N {
            for l in 0..L {
                y[i][l] += sixth * (k1[i][l] + 2.0 * (k2[i][l] + k3[i][l]) + k4[i][l]);
            }
        }
        steps += 1;
        at_start = at_end;
        for l in 0..L {
            if stopped[l].is_some() {
                // keep a stopped lane at its frozen state (it never overflows)
                for i in 0..N {
                    y[i][l] = frozen[i][l];
                }
                continue;
            }
            let mut state = [0.0; N];
            for i in 0..N {
                state[i] = y[i][l];
            }
            if !state.iter().all(|v| v.is_finite()) || stop(l, &state) {
                stopped[l] = Some(t_new);
                running -= 1;
                for i in 0..N {
                    frozen[i][l] = if state[i].is_finite() { state[i] } else { 0.0 };
                    y[i][l] = frozen[i][l];
                }
            }
        }
    }
    BatchOutcome {
        stopped_at: stopped,
        steps,
    }
}

/// Any [`System`](crate::System) is a batch system of one lane per call, for tests and fallbacks.
pub struct Lanes<'a, S>(pub &'a S);

impl<S: crate::System<N>, const N: usize, const L: usize> BatchSystem<N, L> for Lanes<'_, S> {
    type AtTime = f64;
    fn at_time(&self, t: f64) -> f64 {
        t
    }
    fn rhs(&self, &t: &f64, y: &[[f64; L]; N], dy: &mut [[f64; L]; N]) {
        for l in 0..L {
            let mut s = [0.0; N];
            for i in 0..N {
                s[i] = y[i][l];
            }
            let mut d = [0.0; N];
            self.0.rhs(t, &s, &mut d);
            for i in 0..N {
                dy[i][l] = d[i];
            }
        }
    }
}
