//! Classification of the orbit from rest over the forcing plane: the batched full-length run
//! ([`classify_row`]) and the adaptive point-by-point reference ([`classify`]).

use std::f64::consts::TAU;

use roadchaos_chaos::{
    BatchLyapunovSettings, LyapunovSettings, largest_lyapunov, largest_lyapunov_batch,
    zero_one_test,
};
use roadchaos_ode::{Direction, Dop853, Event, Integrator, Options, Output, Termination};

use crate::error::{at_most_steps, check_row};
use crate::{ExperimentError, LANES, Oscillator, Outcome};

/// The fewest forcing periods a classification integrates (more than `time` at low ω), so that
/// the 0-1 test on the second half has the 100 samples it needs.
pub const MIN_PERIODS: u64 = 200;

/// The RK4 step of the batched classification: the largest step ≤ this that divides the forcing
/// period.
pub const MAX_STEP: f64 = 0.025;

/// Frequencies of the 0-1 test (`n_c`).
pub(crate) const ZERO_ONE_FREQUENCIES: usize = 50;

/// The RK4 step and steps per forcing period of the batched classification at `omega`.
pub fn rk4_step(omega: f64) -> (f64, u64) {
    let period = TAU / omega;
    let steps = (period / MAX_STEP).ceil() as u64;
    (period / steps as f64, steps)
}

/// Refuses a row at `omega` for `time` whose RK4 run ([`rk4_step`], [`periods_for`]) would
/// take more than [`MAX_RUN_STEPS`](crate::MAX_RUN_STEPS) steps: counted in floating point,
/// where the periods and the steps per period cannot overflow.
pub(crate) fn check_steps(omega: f64, time: f64) -> Result<(), ExperimentError> {
    let period = TAU / omega;
    let periods = (time / period).floor().max(MIN_PERIODS as f64);
    at_most_steps("omega and time", periods * (period / MAX_STEP).ceil())
}

/// The forcing periods a classification at `omega` integrates for `time`: the whole periods in
/// `time`, at least [`MIN_PERIODS`].
pub fn periods_for(omega: f64, time: f64) -> u64 {
    ((time / (TAU / omega)).floor() as u64).max(MIN_PERIODS)
}

/// Classifies the orbit from rest at `(omega, a)` for every `a` of `amps`, in batches of
/// [`LANES`]: each lane integrates the state and a tangent vector with RK4 ([`rk4_step`]: a
/// whole number of steps per forcing period, at most [`MAX_STEP`]) for [`periods_for`]`(omega,
/// time)` forcing periods, stops at escape ([`Oscillator::escaped`]), renormalises the tangent
/// once per period and averages the largest Lyapunov exponent over the second half, and samples
/// [`Oscillator::sampled_component`] once per period for the 0-1 test on the second half. A
/// batch ends when all its lanes have escaped.
///
/// Every point runs the full length: this is the reference of the early-stopping
/// [`classify_row_settling`](crate::classify_row_settling), and the adaptive [`classify`] is its
/// own reference.
pub fn classify_row<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    amps: &[f64],
    time: f64,
) -> Result<Vec<Outcome>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    check_row(omega, amps, time)?;
    check_steps(omega, time)?;
    Ok(amps
        .chunks(LANES)
        .flat_map(|chunk| classify_batch(osc, omega, chunk, time))
        .collect())
}

fn classify_batch<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    chunk: &[f64],
    time: f64,
) -> Vec<Outcome>
where
    O: Oscillator<N, M>,
{
    let Some(&last) = chunk.last() else {
        return Vec::new();
    };
    let mut a = [last; LANES];
    a[..chunk.len()].copy_from_slice(chunk);
    let (h, steps) = rk4_step(omega);
    let periods = periods_for(omega, time);
    let settings = BatchLyapunovSettings {
        h,
        steps_per_interval: steps,
        transient_intervals: periods / 2,
        intervals: periods,
    };
    let rest = osc.rest();
    let mut z = [[0.0; LANES]; M];
    for i in 0..N {
        z[i] = [rest[i]; LANES];
    }
    z[N] = [1.0; LANES];
    let sampled = osc.sampled_component();
    let mut samples: Vec<[f64; LANES]> = Vec::new();
    let Ok(out) = largest_lyapunov_batch::<_, N, M, LANES>(
        &osc.tangent_batch(omega, a),
        0.0,
        &mut z,
        &settings,
        |_, s| osc.escaped(s),
        |k, z| {
            if k >= settings.transient_intervals {
                samples.push(z[sampled]);
            }
        },
    ) else {
        return vec![Outcome::Undecided; chunk.len()];
    };
    (0..chunk.len())
        .map(|l| match (out.stopped_at[l], out.exponent[l]) {
            (Some(t), _) => Outcome::Escaped(t),
            (None, Some(lyapunov)) => {
                let series: Vec<f64> = samples.iter().map(|s| s[l]).collect();
                Outcome::Bounded {
                    lyapunov,
                    k: zero_one_test(&series, ZERO_ONE_FREQUENCIES).unwrap_or(f64::NAN),
                }
            }
            (None, None) => Outcome::Undecided,
        })
        .collect()
}

/// Classifies one point with the adaptive solver, the reference for [`classify_row`]:
/// integrate from rest with the escape event (DOP853, tolerance 1e-9) for `time` (at least
/// [`MIN_PERIODS`] forcing periods), sampling the sampled component once per forcing period;
/// if bounded, the Lyapunov exponent over the second half of the time (variational equations,
/// DOP853) and the 0-1 test on the samples of the second half.
pub fn classify<O, const N: usize, const M: usize>(
    osc: &O,
    omega: f64,
    a: f64,
    time: f64,
) -> Result<Outcome, ExperimentError>
where
    O: Oscillator<N, M>,
{
    check_row(omega, &[a], time)?;
    let single = osc.single(omega, a);
    let escape = [Event::terminal(
        |_t: f64, s: &[f64; N]| osc.escape_margin(s),
        Direction::Rising,
    )];
    let period = TAU / omega;
    let time = time.max(MIN_PERIODS as f64 * period);
    let sampled = osc.sampled_component();
    let mut samples = Vec::new();
    let run = Integrator::new(Dop853::new(), Options::default().rtol(1e-9).atol(1e-11))
        .solve_with_events(
            &single,
            0.0,
            osc.rest(),
            time,
            Output::Grid { dt: period },
            &escape,
            &mut |_, s: &[f64; N]| samples.push(s[sampled]),
        );
    let Ok(sol) = run else {
        return Ok(Outcome::Undecided);
    };
    if let Termination::Event { .. } = sol.termination {
        return Ok(Outcome::Escaped(sol.t));
    }
    let settings = LyapunovSettings {
        transient: 0.5 * time,
        duration: 0.5 * time,
        renormalise_every: period,
        tolerance: 1e-9,
    };
    let mut tangent = [0.0; N];
    tangent[0] = 1.0;
    let lyapunov = match largest_lyapunov::<_, N, M>(&single, 0.0, osc.rest(), tangent, &settings) {
        Ok((l, _)) => l,
        Err(_) => return Ok(Outcome::Undecided),
    };
    let tail = &samples[samples.len() / 2..];
    let k = zero_one_test(tail, ZERO_ONE_FREQUENCIES).unwrap_or(f64::NAN);
    Ok(Outcome::Bounded { lyapunov, k })
}
