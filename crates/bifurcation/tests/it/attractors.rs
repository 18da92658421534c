//! Following an attractor up the parameter: `follow` is one sweep of the diagram, and
//! `attractor_lost` finds where the forced linear oscillator's steady response leaves a band
//! |x| ≤ Y on the section, against the closed form of that response.

use std::f64::consts::TAU;

use roadchaos_bifurcation::{
    DiagramSettings, Forced, Progress, attractor_lost, follow, stroboscopic,
};
use roadchaos_ode::{Jacobian, System};

const C: f64 = 0.2;
const OMEGA: f64 = 1.3;
/// The band the section points must stay in.
const Y: f64 = 1.0;

/// x'' + c x' + x = λ cos ωt.
struct Linear(f64);
impl System<2> for Linear {
    fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) {
        d[0] = y[1];
        d[1] = -C * y[1] - y[0] + self.0 * (OMEGA * t).cos();
    }
}
impl Jacobian<2> for Linear {
    fn jacobian(&self, _t: f64, _y: &[f64; 2], j: &mut [[f64; 2]; 2]) {
        *j = [[0.0, 1.0], [-1.0, -C]];
    }
}

fn family() -> Forced<impl Fn(f64) -> Linear + Sync, impl Fn(f64) -> f64 + Sync> {
    Forced {
        system: Linear,
        period: |_l: f64| TAU / OMEGA,
    }
}

/// The steady response's section point x(2πk/ω) = λ R cos φ per unit λ.
fn section_gain() -> f64 {
    let (re, im) = (1.0 - OMEGA * OMEGA, C * OMEGA);
    // x = λ (re cos ωt + im sin ωt) / (re² + im²): at t = 0, λ re / (re² + im²)
    re / (re * re + im * im)
}

const SETTINGS: DiagramSettings = DiagramSettings {
    transient_periods: 150,
    strobe_points: 20,
    steps_per_period: 400,
};

#[test]
fn follow_is_the_diagrams_up_sweep() {
    let f = family();
    let values: Vec<f64> = (0..12).map(|i| 0.1 + 0.05 * i as f64).collect();
    let out = |y: &[f64; 2]| y[0].abs() > Y;
    let sweep = follow(&f, &values, [0.0; 2], &SETTINGS, &out).unwrap();
    let diagram = stroboscopic(&f, &values, [0.0; 2], &SETTINGS, &out, &Progress::new()).unwrap();
    assert_eq!(sweep, diagram.up);
}

/// A `Progress` counts each value of both sweeps, and a cancelled one stops the diagram with
/// `Cancelled`.
#[test]
fn progress_counts_both_sweeps_and_cancel_stops_the_diagram() {
    use roadchaos_bifurcation::BifurcationError;
    let f = family();
    let values: Vec<f64> = (0..7).map(|i| 0.1 + 0.05 * i as f64).collect();
    let out = |y: &[f64; 2]| y[0].abs() > Y;
    let p = Progress::new();
    stroboscopic(&f, &values, [0.0; 2], &SETTINGS, &out, &p).unwrap();
    assert_eq!(p.get(), (14, 14));
    p.cancel();
    let e = stroboscopic(&f, &values, [0.0; 2], &SETTINGS, &out, &p).unwrap_err();
    assert_eq!(e, BifurcationError::Cancelled);
}

#[test]
fn loss_of_the_steady_response_at_its_closed_form() {
    let f = family();
    let gain = section_gain().abs();
    let critical = Y / gain;
    let out = |y: &[f64; 2]| y[0].abs() > Y;
    let lo = 0.9 * critical;
    // the steady response at lo: x = λ (re cos ωt + im sin ωt) / (re² + im²)
    let (re, im) = (1.0 - OMEGA * OMEGA, C * OMEGA);
    let d = re * re + im * im;
    let state = [lo * re / d, lo * OMEGA * im / d];
    let loss = attractor_lost(&f, lo, state, 1.1 * critical, 1e-9, &SETTINGS, &out).unwrap();
    assert!(loss.last_bounded < loss.first_lost);
    assert!(loss.first_lost - loss.last_bounded <= 1e-9);
    // the bisection's bracket (1e-9) and RK4's error: the transient from the previous trial's
    // state has died out within the 150 transient periods (decay e^{-c t / 2})
    assert!(
        (loss.last_bounded - critical).abs() < 2e-9,
        "{} vs {critical}",
        loss.last_bounded
    );
    // every trial recorded; the bounded ones climb
    assert_eq!(loss.trials.lambda.len(), loss.trials.strobe.len());
    let bounded: Vec<f64> = loss
        .trials
        .lambda
        .iter()
        .zip(&loss.trials.strobe)
        .filter(|(_, s)| s.is_some())
        .map(|(l, _)| *l)
        .collect();
    assert!(bounded.windows(2).all(|w| w[0] < w[1]));
    assert_eq!(bounded.last().copied(), Some(loss.last_bounded));
}

#[test]
fn loss_needs_a_bracket() {
    let f = family();
    let out = |y: &[f64; 2]| y[0].abs() > Y;
    let critical = Y / section_gain().abs();
    // both ends bounded: nothing is lost
    let err = attractor_lost(&f, 0.1, [0.0; 2], 0.5 * critical, 1e-6, &SETTINGS, &out).unwrap_err();
    assert!(err.to_string().contains("no loss bracketed"), "{err}");
}
