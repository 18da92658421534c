//! Known answers: the Lorenz exponent, the 0-1 test on regular and chaotic signals, escape rates
//! of exponential samples.

use roadchaos_chaos::{
    ChaosError, LyapunovSettings, escape_rate, kaplan_yorke, largest_lyapunov, lyapunov_spectrum,
    survival, zero_one_test,
};
use roadchaos_ode::{Jacobian, System};

struct Lorenz;

impl System<3> for Lorenz {
    fn rhs(&self, _t: f64, s: &[f64; 3], d: &mut [f64; 3]) {
        d[0] = 10.0 * (s[1] - s[0]);
        d[1] = s[0] * (28.0 - s[2]) - s[1];
        d[2] = s[0] * s[1] - 8.0 / 3.0 * s[2];
    }
}

impl Jacobian<3> for Lorenz {
    fn jacobian(&self, _t: f64, s: &[f64; 3], j: &mut [[f64; 3]; 3]) {
        *j = [
            [-10.0, 10.0, 0.0],
            [28.0 - s[2], -1.0, -s[0]],
            [s[1], s[0], -8.0 / 3.0],
        ];
    }
}

/// A stable focus `x'' + 0.2 x' + x = 0` beside a node `z' = -z`: exponents -0.1, -0.1 (the
/// focus's pair, equal in the limit, apart over a finite time) and -1, reported largest first.
struct FocusAndNode;

impl System<3> for FocusAndNode {
    fn rhs(&self, _t: f64, s: &[f64; 3], d: &mut [f64; 3]) {
        d[0] = s[1];
        d[1] = -s[0] - 0.2 * s[1];
        d[2] = -s[2];
    }
}

impl Jacobian<3> for FocusAndNode {
    fn jacobian(&self, _t: f64, _s: &[f64; 3], j: &mut [[f64; 3]; 3]) {
        *j = [[0.0, 1.0, 0.0], [-1.0, -0.2, 0.0], [0.0, 0.0, -1.0]];
    }
}

#[test]
fn spectrum_sorted_largest_first_where_the_columns_swap() {
    // run lengths that end at different phases of the focus's rotation: over some of them the
    // first QR column has stretched less than the second
    for duration in [20.0, 31.7, 45.2, 58.9, 73.3] {
        let s = LyapunovSettings {
            transient: 0.0,
            duration,
            renormalise_every: 1.3,
            tolerance: 1e-10,
        };
        let sp = lyapunov_spectrum::<_, 3, 12>(&FocusAndNode, 0.0, [1.0, 0.0, 1.0], &s).unwrap();
        let l = &sp.exponents;
        assert!(l.windows(2).all(|w| w[0] >= w[1]), "T = {duration}: {l:?}");
        assert!(
            (l[0] + 0.1).abs() < 0.05 && (l[1] + 0.1).abs() < 0.05,
            "{l:?}"
        );
        assert!((l[2] + 1.0).abs() < 0.05, "{l:?}");
        assert!((sp.sum() + 1.2).abs() < 1e-6, "{}", sp.sum());
    }
}

/// The Lorenz system's largest exponent is 0.9056 (Sprott's tabulated value); within 2 %.
#[test]
fn lorenz_exponent() {
    let s = LyapunovSettings {
        transient: 50.0,
        duration: 2000.0,
        renormalise_every: 1.0,
        tolerance: 1e-10,
    };
    let (l, _) =
        largest_lyapunov::<_, 3, 6>(&Lorenz, 0.0, [1.0, 1.0, 20.0], [1.0, 0.0, 0.0], &s).unwrap();
    assert!((l - 0.9056).abs() < 0.02 * 0.9056, "λ = {l}");
}

/// The Lorenz spectrum is (0.9056, 0, −14.5723) (Sprott), its sum −(σ + 1 + β) exactly (the
/// trace of the Jacobian is constant), its Kaplan-Yorke dimension 2.062; the largest exponent
/// equals the single-vector estimate of the same run length.
#[test]
fn lorenz_spectrum() {
    let s = LyapunovSettings {
        transient: 50.0,
        duration: 2000.0,
        renormalise_every: 0.5,
        tolerance: 1e-10,
    };
    let sp = lyapunov_spectrum::<_, 3, 12>(&Lorenz, 0.0, [1.0, 1.0, 20.0], &s).unwrap();
    let l = &sp.exponents;
    assert!((l[0] - 0.9056).abs() < 0.02 * 0.9056, "{l:?}");
    assert!(l[1].abs() < 0.01, "{l:?}");
    assert!((l[2] + 14.5723).abs() < 0.02, "{l:?}");
    assert!(
        (sp.sum() + (10.0 + 1.0 + 8.0 / 3.0)).abs() < 1e-6,
        "sum {}",
        sp.sum()
    );
    assert!(
        (sp.kaplan_yorke - 2.062).abs() < 0.005,
        "D_KY = {}",
        sp.kaplan_yorke
    );
    assert!((sp.time - 2000.0).abs() < 1e-9);
    // Kaplan-Yorke of simple spectra
    assert_eq!(kaplan_yorke(&[-1.0, -2.0]).to_bits(), 0.0f64.to_bits());
    assert_eq!(kaplan_yorke(&[1.0, 0.5]).to_bits(), 2.0f64.to_bits());
    assert!((kaplan_yorke(&[1.0, -2.0]) - 1.5).abs() < 1e-15);
}

/// A damped linear oscillator x'' + 0.2 x' + x = 0 has λ = −0.1 (the real part of its eigenvalues).
#[test]
fn damped_oscillator_exponent() {
    struct Osc;
    impl System<2> for Osc {
        fn rhs(&self, _t: f64, s: &[f64; 2], d: &mut [f64; 2]) {
            d[0] = s[1];
            d[1] = -s[0] - 0.2 * s[1];
        }
    }
    impl Jacobian<2> for Osc {
        fn jacobian(&self, _t: f64, _s: &[f64; 2], j: &mut [[f64; 2]; 2]) {
            *j = [[0.0, 1.0], [-1.0, -0.2]];
        }
    }
    let s = LyapunovSettings {
        transient: 0.0,
        duration: 500.0,
        renormalise_every: 2.0,
        tolerance: 1e-11,
    };
    let (l, _) = largest_lyapunov::<_, 2, 4>(&Osc, 0.0, [1.0, 0.0], [1.0, 0.0], &s).unwrap();
    assert!((l + 0.1).abs() < 2e-3, "λ = {l}");
    assert_eq!(
        largest_lyapunov::<_, 2, 4>(&Osc, 0.0, [1.0, 0.0], [0.0, 0.0], &s),
        Err(ChaosError::ZeroTangent)
    );
}

/// K ≈ 0 for periodic and quasi-periodic signals, K ≈ 1 for the logistic map at r = 4.
#[test]
fn zero_one_test_separates_regular_from_chaotic() {
    let periodic: Vec<f64> = (0..3000).map(|n| (0.9 * n as f64).sin()).collect();
    let quasi: Vec<f64> = (0..3000)
        .map(|n| (0.9 * n as f64).sin() + 0.5 * (0.9 * 2f64.sqrt() * n as f64).cos())
        .collect();
    let mut x = 0.31;
    let chaotic: Vec<f64> = (0..3000)
        .map(|_| {
            x = 4.0 * x * (1.0 - x);
            x
        })
        .collect();
    let (kp, kq, kc) = (
        zero_one_test(&periodic, 100).unwrap(),
        zero_one_test(&quasi, 100).unwrap(),
        zero_one_test(&chaotic, 100).unwrap(),
    );
    assert!(kp < 0.1, "periodic K = {kp}");
    assert!(kq < 0.15, "quasi-periodic K = {kq}");
    assert!(kc > 0.9, "chaotic K = {kc}");
    assert_eq!(
        zero_one_test(&chaotic[..50], 10),
        Err(ChaosError::TooShort { n: 50, needed: 100 })
    );
}

/// Exponential escape times with κ = 0.01 (inverse transform of a fixed quasi-random sequence):
/// the estimate's interval contains κ, also with censoring.
#[test]
fn escape_rate_of_exponential_times() {
    let kappa = 0.01;
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    let times: Vec<f64> = (0..2000)
        .map(|k| -(1.0 - (0.5 + k as f64 * golden).fract()).ln() / kappa)
        .collect();
    let horizon = 200.0;
    let censored: Vec<Option<f64>> = times.iter().map(|&t| (t <= horizon).then_some(t)).collect();
    for t_min in [0.0, 20.0] {
        let r = escape_rate(&censored, t_min, horizon).unwrap();
        assert!(r.lower < kappa && kappa < r.upper, "{r:?}");
        assert!((r.kappa - kappa).abs() < 0.1 * kappa, "{r:?}");
    }
    let s = survival(&censored, horizon);
    // P(T > t) = e^{−κ t} at t = 100: 0.368
    let at100 = s.iter().find(|(t, _)| *t >= 100.0).unwrap().1;
    assert!((at100 - (-1.0f64).exp()).abs() < 0.01, "{at100}");
    assert!(matches!(
        escape_rate(&censored, 300.0, 200.0),
        Err(ChaosError::NonPositive { .. })
    ));
}

/// A disc of radius 1 sampled on a grid: the area fraction is π/4 of the square [-1, 1]², the
/// local radius at the centre and the integrity factor are the disc's radius (to the grid step);
/// a hole at the centre zeroes the local measure but not the factor.
#[test]
fn integrity_of_a_disc() {
    use roadchaos_chaos::integrity;
    let n = 201;
    let xs: Vec<f64> = (0..n)
        .map(|i| -1.0 + 2.0 * i as f64 / (n - 1) as f64)
        .collect();
    let disc: Vec<bool> = xs
        .iter()
        .flat_map(|&x| xs.iter().map(move |&y| x * x + y * y <= 1.0))
        .collect();
    let m = integrity(&xs, &xs, &disc, (0.0, 0.0)).unwrap();
    assert!(
        (m.area_fraction - std::f64::consts::PI / 4.0).abs() < 0.01,
        "{m:?}"
    );
    let step = 2.0 / (n - 1) as f64;
    assert!(
        (m.local_radius - 1.0).abs() <= step && (m.factor_radius - 1.0).abs() <= step,
        "{m:?}"
    );
    let holed: Vec<bool> = xs
        .iter()
        .flat_map(|&x| {
            xs.iter()
                .map(move |&y| x * x + y * y <= 1.0 && x * x + y * y > 0.04)
        })
        .collect();
    let h = integrity(&xs, &xs, &holed, (0.0, 0.0)).unwrap();
    assert_eq!(
        integrity(&xs, &xs, &holed[1..], (0.0, 0.0)),
        Err(ChaosError::GridMismatch {
            expected: n * n,
            found: n * n - 1
        })
    );
    assert_eq!(h.local_radius.to_bits(), 0f64.to_bits());
    assert!(h.factor_radius > 0.35 && h.factor_radius < 0.45, "{h:?}");
}
