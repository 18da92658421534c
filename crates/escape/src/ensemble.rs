//! Escape under random excitation: an ensemble of systems, one realisation of the excitation
//! each (a random road of one seed, say), each integrated from the same state up to a horizon
//! with the escape event; the probability of escape by the horizon with its confidence interval,
//! and the mean time to escape.

use roadchaos_ode::{
    Direction, Dop853, Dopri5, Event, Integrator, Method, Options, Output, Rk4, System, Termination,
};

use crate::error::{finite, positive};
use crate::{ExperimentError, Solver};
use roadchaos_parallel::map_in_order;

/// A proportion with its 95 % Wilson score interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Proportion {
    /// Successes over trials.
    pub estimate: f64,
    /// Lower end of the interval.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Successes.
    pub count: usize,
    /// Trials.
    pub of: usize,
}

impl Proportion {
    /// `count` of `of` with Wilson's interval, `z = 1.96` (it keeps its coverage near 0 and 1,
    /// where the normal interval collapses: 0 of 200 gives [0, 0.019], not [0, 0]).
    pub fn wilson(count: usize, of: usize) -> Self {
        let n = of as f64;
        let p = if of > 0 { count as f64 / n } else { 0.0 };
        let z = 1.96f64;
        let (lower, upper) = if of == 0 {
            (0.0, 1.0)
        } else {
            let d = 1.0 + z * z / n;
            let centre = (p + z * z / (2.0 * n)) / d;
            let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / d;
            ((centre - half).max(0.0), (centre + half).min(1.0))
        };
        Self {
            estimate: p,
            lower,
            upper,
            count,
            of,
        }
    }
}

/// The mean of the escape times of the members that escaped, with its 95 % Student's t
/// interval (`mean ± t₀.₉₇₅(d − 1) s / √d`, `s` the sample standard deviation of the `d`
/// times: 12.7 for `d = 2`, 2.26 for 10, 1.98 for 100, where the normal 1.96 would claim too
/// much for a few escapes; the lower end cut at 0, below which no escape time lies).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanTime {
    /// The mean.
    pub mean: f64,
    /// Lower end of the interval.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Members it is the mean of.
    pub escaped: usize,
}

/// The escape times of an ensemble ([`ensemble_escape`]).
#[derive(Debug, Clone, PartialEq)]
pub struct EnsembleEscape {
    /// Member `i`'s escape time, `None` if it was still in the well at the horizon.
    pub times: Vec<Option<f64>>,
    /// The horizon.
    pub horizon: f64,
}

impl EnsembleEscape {
    /// The probability of escape by `t` (at most the horizon): the fraction of members escaped
    /// by then, with its interval.
    pub fn probability_by(&self, t: f64) -> Proportion {
        let t = t.min(self.horizon);
        let count = self.times.iter().flatten().filter(|&&e| e <= t).count();
        Proportion::wilson(count, self.times.len())
    }

    /// The probability of escape by the horizon.
    pub fn probability(&self) -> Proportion {
        self.probability_by(self.horizon)
    }

    /// The mean time to escape of the members that escaped (`None` when fewer than 2 did): a
    /// mean conditional on escape by the horizon, so shorter than the unconditional mean where
    /// many survive (for that, fit the survival's tail: `roadchaos_chaos::escape_rate`).
    pub fn mean_escape_time(&self) -> Option<MeanTime> {
        let t: Vec<f64> = self.times.iter().flatten().copied().collect();
        let d = t.len();
        if d < 2 {
            return None;
        }
        let mean = t.iter().sum::<f64>() / d as f64;
        let var = t.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (d - 1) as f64;
        let half = t_quantile_975(d - 1) * (var / d as f64).sqrt();
        Some(MeanTime {
            mean,
            lower: (mean - half).max(0.0),
            upper: mean + half,
            escaped: d,
        })
    }
}

/// The 97.5 % quantile of Student's t distribution with `dof >= 1` degrees of freedom.
pub(crate) fn t_quantile_975(dof: usize) -> f64 {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    StudentsT::new(0.0, 1.0, dof as f64)
        .expect("a positive number of degrees of freedom")
        .inverse_cdf(0.975)
}

/// Integrates `members` systems, member `i` being `system(i)`, each from `initial` at time 0 up
/// to `horizon` with `solver` and the terminal escape event `margin` rising through 0, and
/// returns their escape times, in order of `i` (in parallel with the `rayon` feature: the same
/// result on any number of threads, since each member is integrated alone).
///
/// ```
/// use roadchaos_escape::{Solver, ensemble_escape};
/// use roadchaos_ode::System;
/// // x' = c_i: escape at x = 1 after 1 / c_i
/// struct Drift(f64);
/// impl System<1> for Drift {
///     fn rhs(&self, _t: f64, _x: &[f64; 1], dx: &mut [f64; 1]) { dx[0] = self.0; }
/// }
/// let e = ensemble_escape(4, |i| Drift(0.25 * (i + 1) as f64), [0.0], 3.0, |x: &[f64; 1]| x[0] - 1.0,
///     Solver::Dop853 { rtol: 1e-10, atol: 1e-12 }).unwrap();
/// assert_eq!(e.times[0], None); // 1 / 0.25 = 4 > 3
/// assert!((e.times[1].unwrap() - 2.0).abs() < 1e-9);
/// assert_eq!(e.probability().count, 3);
/// ```
pub fn ensemble_escape<S, const N: usize>(
    members: usize,
    system: impl Fn(usize) -> S + Sync + Send,
    initial: [f64; N],
    horizon: f64,
    margin: impl Fn(&[f64; N]) -> f64 + Sync + Send,
    solver: Solver,
) -> Result<EnsembleEscape, ExperimentError>
where
    S: System<N>,
{
    ensemble_escape_from(members, |i| (system(i), initial), horizon, margin, solver)
}

/// [`ensemble_escape`] with a start of each member's own: `member(i)` gives member `i`'s
/// system and its state at time 0 (a car resting on its own road, say). A start that is not
/// finite is refused.
pub fn ensemble_escape_from<S, const N: usize>(
    members: usize,
    member: impl Fn(usize) -> (S, [f64; N]) + Sync + Send,
    horizon: f64,
    margin: impl Fn(&[f64; N]) -> f64 + Sync + Send,
    solver: Solver,
) -> Result<EnsembleEscape, ExperimentError>
where
    S: System<N>,
{
    positive("horizon", horizon)?;
    // checked once, before any member is integrated
    let options = solver.options()?;
    let indices: Vec<usize> = (0..members).collect();
    let one = |i: &usize| -> Result<Option<f64>, ExperimentError> {
        let (sys, initial) = member(*i);
        for v in initial {
            finite("initial state", v)?;
        }
        let opts = options.clone();
        match solver {
            Solver::Dop853 { .. } => {
                escape_of(&sys, initial, horizon, &margin, Dop853::new(), opts)
            }
            Solver::Dopri5 { .. } => {
                escape_of(&sys, initial, horizon, &margin, Dopri5::new(), opts)
            }
            Solver::Rk4 { .. } => escape_of(&sys, initial, horizon, &margin, Rk4::new(), opts),
        }
    };
    let times = map_in_order(&indices, one)
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    Ok(EnsembleEscape { times, horizon })
}

fn escape_of<S: System<N>, M: Method<N>, const N: usize>(
    sys: &S,
    initial: [f64; N],
    horizon: f64,
    margin: &(impl Fn(&[f64; N]) -> f64 + Sync),
    method: M,
    options: Options<N>,
) -> Result<Option<f64>, ExperimentError> {
    let escape = [Event::terminal(
        |_t: f64, s: &[f64; N]| margin(s),
        Direction::Rising,
    )];
    let sol = Integrator::new(method, options).solve_with_events(
        sys,
        0.0,
        initial,
        horizon,
        Output::None,
        &escape,
        &mut |_t: f64, _s: &[f64; N]| {},
    )?;
    Ok(matches!(sol.termination, Termination::Event { .. }).then_some(sol.t))
}

#[cfg(test)]
mod tests {
    use super::t_quantile_975;

    /// Student's t table (two-sided 95 %, e.g. NIST/SEMATECH e-Handbook of Statistical
    /// Methods, Sec. 1.3.6.7.2), to its four decimals.
    #[test]
    fn t_quantiles_are_the_tables() {
        for (dof, t) in [
            (1, 12.706),
            (2, 4.303),
            (5, 2.571),
            (10, 2.228),
            (15, 2.131),
            (30, 2.042),
            (100, 1.984),
        ] {
            let q = t_quantile_975(dof);
            assert!((q - t).abs() < 6e-4, "{dof}: {q}");
        }
    }
}
