//! The largest Lyapunov exponent of `L` independent trajectories at once: Benettin's method on a
//! batched tangent system, fixed-step RK4 ([`rk4_batch`]), renormalising every lane's tangent
//! vector at the end of each interval. For sweeps, where thousands of parameter points need an
//! exponent each.

use roadchaos_ode::{BatchSystem, rk4_batch};

use crate::ChaosError;

/// Settings of [`largest_lyapunov_batch`]: `intervals` intervals of `steps_per_interval` RK4
/// steps of size `h`, the first `transient_intervals` of them only aligning the tangent vectors.
/// For a periodically forced system take the forcing period as the interval: the samples handed
/// to the observer are then stroboscopic.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchLyapunovSettings {
    /// RK4 step.
    pub h: f64,
    /// Steps per renormalisation interval.
    pub steps_per_interval: u64,
    /// Intervals before the exponent is accumulated.
    pub transient_intervals: u64,
    /// Intervals in all (transient included).
    pub intervals: u64,
}

/// Per lane: the exponent, or the time at which the lane stopped (escaped or blew up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchLyapunov<const L: usize> {
    /// `λ` of each lane that ran to the end, averaged over the intervals after the transient.
    pub exponent: [Option<f64>; L],
    /// Time at which a lane satisfied the stop predicate or became non-finite.
    pub stopped_at: [Option<f64>; L],
}

/// Largest Lyapunov exponents of the `L` lanes of `z` (state `z[..N]`, tangent `z[N..]`, so `M`
/// must be `2 N`, checked at compile time) of a batched tangent system `sys`
/// (`δ' = J(t, y) δ` in components `N..M`). The tangent vectors start as given in `z` and are
/// renormalised to unit length at the end of each interval; `λ = Σ ln|δ| / (time after the
/// transient)`. `stop(l, state)` ends a lane (an escape, say); `observe(k, z)` sees every lane's
/// state at the end of interval `k` (stopped lanes frozen). The batch ends early once all lanes
/// have stopped.
///
/// ```
/// use roadchaos_chaos::{BatchLyapunovSettings, largest_lyapunov_batch};
/// use roadchaos_ode::BatchSystem;
/// // y' = -c y with a tangent: λ = -c, per lane
/// struct Decay([f64; 4]);
/// impl BatchSystem<2, 4> for Decay {
///     type AtTime = ();
///     fn at_time(&self, _t: f64) {}
///     fn rhs(&self, _: &(), z: &[[f64; 4]; 2], dz: &mut [[f64; 4]; 2]) {
///         for l in 0..4 {
///             dz[0][l] = -self.0[l] * z[0][l];
///             dz[1][l] = -self.0[l] * z[1][l];
///         }
///     }
/// }
/// let settings = BatchLyapunovSettings { h: 0.01, steps_per_interval: 100, transient_intervals: 1, intervals: 20 };
/// let mut z = [[1.0; 4]; 2];
/// let out = largest_lyapunov_batch::<_, 1, 2, 4>(
///     &Decay([0.5, 1.0, 1.5, 2.0]), 0.0, &mut z, &settings, |_, _| false, |_, _| {},
/// ).unwrap();
/// for (l, c) in [0.5, 1.0, 1.5, 2.0].iter().enumerate() {
///     assert!((out.exponent[l].unwrap() + c).abs() < 1e-8);
/// }
/// ```
pub fn largest_lyapunov_batch<S, const N: usize, const M: usize, const L: usize>(
    sys: &S,
    t0: f64,
    z: &mut [[f64; L]; M],
    settings: &BatchLyapunovSettings,
    stop: impl Fn(usize, &[f64; M]) -> bool,
    mut observe: impl FnMut(u64, &[[f64; L]; M]),
) -> Result<BatchLyapunov<L>, ChaosError>
where
    S: BatchSystem<M, L>,
{
    const { assert!(M == 2 * N, "M must be 2 N") };
    let s = settings;
    if !(s.h.is_finite() && s.h > 0.0) {
        return Err(ChaosError::NonPositive {
            name: "h",
            value: s.h,
        });
    }
    if s.steps_per_interval == 0 || s.intervals <= s.transient_intervals {
        return Err(ChaosError::TooShort {
            n: s.intervals.saturating_sub(s.transient_intervals) as usize,
            needed: 1,
        });
    }
    for l in 0..L {
        let norm = (N..M).map(|i| z[i][l] * z[i][l]).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(ChaosError::ZeroTangent);
        }
        for row in z.iter_mut().skip(N) {
            row[l] /= norm;
        }
    }
    let span = s.steps_per_interval as f64 * s.h;
    let mut stopped: [Option<f64>; L] = [None; L];
    let mut sum_log = [0.0; L];
    for k in 0..s.intervals {
        let t = t0 + k as f64 * span;
        let out = rk4_batch(sys, t, z, s.h, s.steps_per_interval, |l, state| {
            stopped[l].is_some() || stop(l, state)
        });
        for l in 0..L {
            if stopped[l].is_none() {
                stopped[l] = out.stopped_at[l];
            }
            if stopped[l].is_some() {
                continue;
            }
            let norm = (N..M).map(|i| z[i][l] * z[i][l]).sum::<f64>().sqrt();
            if !(norm.is_finite() && norm > 0.0) {
                stopped[l] = Some(t + span);
                continue;
            }
            if k >= s.transient_intervals {
                sum_log[l] += norm.ln();
            }
            for row in z.iter_mut().skip(N) {
                row[l] /= norm;
            }
        }
        observe(k, z);
        if stopped.iter().all(Option::is_some) {
            break;
        }
    }
    let averaged = (s.intervals - s.transient_intervals) as f64 * span;
    Ok(BatchLyapunov {
        exponent: std::array::from_fn(|l| stopped[l].is_none().then(|| sum_log[l] / averaged)),
        stopped_at: stopped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lorenz (σ = 10, ρ = 28, β = 8/3) with its tangent, 4 lanes from different starts.
    struct LorenzTangent;
    impl BatchSystem<6, 4> for LorenzTangent {
        type AtTime = ();
        fn at_time(&self, _t: f64) {}
        fn rhs(&self, _: &(), z: &[[f64; 4]; 6], dz: &mut [[f64; 4]; 6]) {
            let (s, r, b) = (10.0, 28.0, 8.0 / 3.0);
            for l in 0..4 {
                let (x, y, w) = (z[0][l], z[1][l], z[2][l]);
                let (dx, dy, dw) = (z[3][l], z[4][l], z[5][l]);
                dz[0][l] = s * (y - x);
                dz[1][l] = x * (r - w) - y;
                dz[2][l] = x * y - b * w;
                dz[3][l] = s * (dy - dx);
                dz[4][l] = (r - w) * dx - dy - x * dw;
                dz[5][l] = y * dx + x * dy - b * dw;
            }
        }
    }

    /// Lorenz: λ ≈ 0.906 (Sprott's 0.9056) within 2 % on every lane.
    #[test]
    fn lorenz_exponent() {
        let mut z = [[0.0; 4]; 6];
        for l in 0..4 {
            z[0][l] = 1.0 + 0.1 * l as f64;
            z[1][l] = 1.0;
            z[2][l] = 1.0;
            z[3][l] = 1.0;
        }
        let settings = BatchLyapunovSettings {
            h: 0.005,
            steps_per_interval: 100,
            transient_intervals: 20,
            intervals: 2020,
        };
        let out = largest_lyapunov_batch::<_, 3, 6, 4>(
            &LorenzTangent,
            0.0,
            &mut z,
            &settings,
            |_, _| false,
            |_, _| {},
        )
        .unwrap();
        for l in 0..4 {
            let e = out.exponent[l].unwrap();
            assert!((e - 0.9056).abs() < 0.02 * 0.9056, "lane {l}: {e}");
        }
    }

    /// A damped, forced linear oscillator x'' + c x' + x = cos t has both exponents −c/2; the
    /// forcing drops out of the tangent. Lanes that escape (stop) report no exponent.
    #[test]
    fn damped_oscillator_and_stopped_lanes() {
        struct Osc([f64; 2]);
        impl BatchSystem<4, 2> for Osc {
            type AtTime = f64;
            fn at_time(&self, t: f64) -> f64 {
                t.cos()
            }
            fn rhs(&self, f: &f64, z: &[[f64; 2]; 4], dz: &mut [[f64; 2]; 4]) {
                for l in 0..2 {
                    let c = self.0[l];
                    dz[0][l] = z[1][l];
                    dz[1][l] = -c * z[1][l] - z[0][l] + f;
                    dz[2][l] = z[3][l];
                    dz[3][l] = -c * z[3][l] - z[2][l];
                }
            }
        }
        let mut z = [[0.0; 2]; 4];
        z[2] = [1.0, 1.0];
        let settings = BatchLyapunovSettings {
            h: std::f64::consts::TAU / 200.0,
            steps_per_interval: 200,
            transient_intervals: 5,
            intervals: 205,
        };
        let mut seen = 0;
        let out = largest_lyapunov_batch::<_, 2, 4, 2>(
            &Osc([0.2, 0.2]),
            0.0,
            &mut z,
            &settings,
            |l, s| l == 1 && s[0].abs() > 1.0,
            |_, _| seen += 1,
        )
        .unwrap();
        // the exponent is exact up to the tangent's phase within the last interval: O(1/T)
        let e = out.exponent[0].unwrap();
        assert!((e + 0.1).abs() < 2e-3, "{e}");
        assert!(out.exponent[1].is_none() && out.stopped_at[1].is_some());
        assert_eq!(seen, 205);
    }

    #[test]
    fn bad_settings_are_refused() {
        let mut z = [[1.0; 4]; 6];
        let mut s = BatchLyapunovSettings {
            h: 0.0,
            steps_per_interval: 10,
            transient_intervals: 1,
            intervals: 5,
        };
        let run = |s: &BatchLyapunovSettings, z: &mut [[f64; 4]; 6]| {
            largest_lyapunov_batch::<_, 3, 6, 4>(&LorenzTangent, 0.0, z, s, |_, _| false, |_, _| {})
        };
        assert!(matches!(
            run(&s, &mut z),
            Err(ChaosError::NonPositive { name: "h", .. })
        ));
        s.h = 0.01;
        s.intervals = 1;
        assert!(matches!(run(&s, &mut z), Err(ChaosError::TooShort { .. })));
        s.intervals = 5;
        let mut zero = [[1.0; 4]; 6];
        zero[3] = [0.0; 4];
        zero[4] = [0.0; 4];
        zero[5] = [0.0; 4];
        assert_eq!(run(&s, &mut zero), Err(ChaosError::ZeroTangent));
    }
}
