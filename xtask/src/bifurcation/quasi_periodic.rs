//! `--extended` item `quasi_periodic`: what the sweep's quasi-periodic points are. The default
//! sweep classes a few dozen points quasi-periodic (|λ| ≤ thresholds, K < 0.5) and none chaotic;
//! with a damping as light as C1 = 0.001 one may suspect slowly decaying transients of periodic
//! orbits. The evidence at each such point: the resonant orbit's Floquet multipliers there
//! (continued in a from a = 0.005 at the point's ω: has it passed a Neimark-Sacker point, is it
//! unstable?), and the largest Lyapunov exponent of the orbit from rest at T = 10³ and 10⁴ (and
//! 10⁵ at a few points): a torus has λ → 0, a decaying transient λ → the Floquet exponent.

use std::f64::consts::TAU;
use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{
    Branch, ForcingParameter, PeriodicOrbits, Settings, Special, ZeroProblem, continuation, correct,
};
use roadchaos_escape::{
    Axis, CHAOTIC_K, CHAOTIC_LYAPUNOV, Class, Outcome, PERIODIC_LYAPUNOV, RunLength, Settling,
    classify_row, sweep,
};
use roadchaos_model::{QuarterCarOscillator, Variant, presets};
use serde_json::json;

use crate::context::{Context, SHOOTING_SEGMENTS, quarter_car_family};
use crate::error::Result;
use crate::output::{Cell, Csv};
use roadchaos_parallel::Progress;

/// The item (see the module's documentation).
pub fn quasi_periodic(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let car = QuarterCarOscillator::new(presets::PAPER, Variant::AsPrinted)?;
    let (omegas, amps) = sweep_axes(ctx.quick)?;
    let points = sweep(
        &car,
        &omegas,
        &amps,
        1000.0,
        RunLength::Settling(Settling::default()),
        &Progress::new(),
    )?;
    let qp: Vec<(f64, f64, f64, Option<f64>)> = points
        .iter()
        .filter(|p| p.outcome.class() == Class::QuasiPeriodic)
        .map(|p| {
            (
                p.omega,
                p.a,
                p.outcome.lyapunov().unwrap_or(f64::NAN),
                p.outcome.zero_one_k(),
            )
        })
        .collect();
    let mut csv = Csv::new(&COLUMNS);
    let (mut unstable, mut past_ns, mut max_long) = (0usize, 0usize, 0.0f64);
    let mut tally = std::collections::BTreeMap::<&str, usize>::new();
    let mut weak_exponents = Vec::new();
    let long_points = if ctx.quick { 1 } else { 3 };
    let branches = branches(&qp)?;
    for (k, &(w, a, l1000, kk)) in qp.iter().enumerate() {
        // the longer runs' outcomes: a λ where the motion stayed bounded, else its class
        let long = |time: f64| -> Result<Outcome> { Ok(classify_row(&car, w, &[a], time)?[0]) };
        let o10k = long(LONG_TIME)?;
        let o100k = if k < long_points {
            Some(long(LONGER_TIME)?)
        } else {
            None
        };
        let l10k = o10k.lyapunov();
        let l100k = o100k.as_ref().and_then(Outcome::lyapunov);
        max_long = max_long.max(l10k.map_or(0.0, f64::abs));
        let (mu, first) = orbit_at(&branches, w, a)?;
        let stable = mu.map(|m| m < 1.0);
        if stable == Some(false) {
            unstable += 1;
        }
        let beyond_ns = first.is_some_and(|s| {
            s.kind == roadchaos_bifurcation::Kind::NeimarkSacker && s.point.lambda <= a
        });
        past_ns += usize::from(beyond_ns);
        let evidence = match stable {
            None => "no-orbit",
            Some(true) => "weakly-stable-orbit",
            Some(false) if beyond_ns && l10k.is_some_and(|l| l.abs() < TORUS_LYAPUNOV) => "torus",
            Some(false) if beyond_ns && l10k.is_some() => "torus-lambda-positive",
            Some(false) if beyond_ns => "torus-escapes-later",
            Some(false) => "unstable-no-ns",
        };
        *tally.entry(evidence).or_default() += 1;
        if evidence == "weakly-stable-orbit"
            && let Some(m) = mu
        {
            weak_exponents.push(m.ln() / (TAU / w));
        }
        csv.cells(&[
            Cell::Float(w),
            Cell::Float(a),
            kk.into(),
            Cell::Float(l1000),
            l10k.into(),
            l100k.into(),
            Cell::Label(o10k.class().label()),
            o100k
                .as_ref()
                .map_or(Cell::Missing, |o| Cell::Label(o.class().label())),
            stable.map_or(Cell::Missing, |st| {
                Cell::Label(if st { "stable" } else { "unstable" })
            }),
            mu.into(),
            mu.map(|m| m.ln() / (TAU / w)).into(),
            first.map_or(Cell::Missing, |s| Cell::Label(s.kind.label())),
            first.map(|s| s.point.lambda).into(),
            Cell::Label(evidence),
        ]);
    }
    let n = qp.len();
    let details = json!({
        "sweep": { "omega": [omegas[0], omegas[omegas.len() - 1], omegas.len()], "a": [amps[0], amps[amps.len() - 1], amps.len()], "time": 1000.0 },
        "quasi_periodic_points": n,
        "orbit_unstable_at": unstable,
        "orbit_past_a_neimark_sacker_point_at": past_ns,
        "largest_abs_lyapunov_T10000": max_long,
        "thresholds": { "chaotic": format!("lambda > {CHAOTIC_LYAPUNOV} and K > {CHAOTIC_K}"), "periodic": format!("lambda < {PERIODIC_LYAPUNOV:e}") },
        "evidence": tally,
        "columns": {
            "evidence": format!("torus: the orbit is unstable past a Neimark-Sacker point and |lambda| < {TORUS_LYAPUNOV:e} at T = {LONG_TIME:e}; torus-lambda-positive: past it, lambda > {TORUS_LYAPUNOV:e} at T = {LONG_TIME:e}; torus-escapes-later: past it, and the run to T = {LONG_TIME:e} escapes; weakly-stable-orbit: the orbit is still stable (a slowly decaying transient); unstable-no-ns: unstable without a Neimark-Sacker point on the way; no-orbit: the continuation did not reach the point"),
            "orbit_floquet_exponent [1/time]": "ln(largest multiplier modulus) / T of the resonant orbit at the point",
            "lyapunov_T10000 [1/time]": format!("empty where the run from rest to T = {LONG_TIME:e} did not stay bounded: class_T10000 says what it did"),
            "lyapunov_T100000 [1/time]": "computed for the first points only (class_T100000 empty for the others); empty where the run escaped",
        },
        "finding": finding(n, past_ns, unstable, max_long, &tally, &weak_exponents),
    });
    ctx.write_table(
        "quasi_periodic",
        "quasi_periodic_evidence",
        &csv,
        t,
        details,
    )
}

/// The default sweep of `roadchaos sweep` (quick: a patch of it where such points lie): its ω
/// and a.
fn sweep_axes(quick: bool) -> Result<(Vec<f64>, Vec<f64>)> {
    Ok(if quick {
        (
            Axis::linear(1.75, 1.95, 8)?.values(),
            Axis::logarithmic(0.08, 0.095, 8)?.values(),
        )
    } else {
        (
            Axis::linear(0.5, 4.0, 200)?.values(),
            Axis::logarithmic(1e-4, 0.5, 200)?.values(),
        )
    })
}

/// The table's columns.
/// The longer runs of each quasi-periodic point: to this time, and for the first points to
/// the second.
const LONG_TIME: f64 = 1e4;
const LONGER_TIME: f64 = 1e5;
/// `|λ|` at [`LONG_TIME`] below which an unstable orbit past a Neimark-Sacker point counts as a
/// torus.
const TORUS_LYAPUNOV: f64 = 1e-3;

const COLUMNS: [&str; 14] = [
    "omega [rad/time]",
    "a [forcing amplitude]",
    "zero_one_K [1]",
    "lyapunov_T1000 [1/time]",
    "lyapunov_T10000 [1/time]",
    "lyapunov_T100000 [1/time]",
    "class_T10000",
    "class_T100000",
    "orbit_stability",
    "orbit_max_abs_multiplier [1]",
    "orbit_floquet_exponent [1/time]",
    "orbit_first_bifurcation",
    "orbit_first_bifurcation_a [forcing amplitude]",
    "evidence",
];

/// One branch per frequency of the points `qp` (ω, a, …): the resonant orbit continued in a
/// from 0.005 to the largest a of that frequency's points (`None` where the continuation
/// failed).
#[allow(clippy::type_complexity)]
fn branches(qp: &[(f64, f64, f64, Option<f64>)]) -> Result<Vec<(f64, Option<Branch>)>> {
    let mut branches: Vec<(f64, Option<Branch>)> = Vec::new();
    for &(w, ..) in qp {
        if branches.iter().any(|(bw, _)| bw.to_bits() == w.to_bits()) {
            continue;
        }
        let a_max = qp
            .iter()
            .filter(|q| q.0.to_bits() == w.to_bits())
            .map(|q| q.1)
            .fold(0.0, f64::max);
        let fam = quarter_car_family(ForcingParameter::Amplitude { omega: w });
        let orbits = PeriodicOrbits::<_, 4, 20>::new(&fam, SHOOTING_SEGMENTS, 0.005)?;
        let guess = orbits.guess([0.0; 4], 0.005, None)?;
        let settings = Settings {
            lambda_max: a_max,
            ds: 0.005,
            ds_max: 0.01,
            max_points: 600,
            ..Settings::default()
        };
        branches.push((w, continuation(&orbits, &guess, 0.005, 1.0, &settings).ok()));
    }
    Ok(branches)
}

/// The resonant orbit at (`w`, `a`), corrected from the last point below a of its frequency's
/// branch: its largest multiplier modulus, and the branch's first special point.
fn orbit_at(
    branches: &[(f64, Option<Branch>)],
    w: f64,
    a: f64,
) -> Result<(Option<f64>, Option<&Special>)> {
    // the resonant orbit at a, corrected from the last point of its ω's branch below a
    let fam = quarter_car_family(ForcingParameter::Amplitude { omega: w });
    let orbits = PeriodicOrbits::<_, 4, 20>::new(&fam, SHOOTING_SEGMENTS, a)?;
    let branch = branches
        .iter()
        .find(|(bw, _)| bw.to_bits() == w.to_bits())
        .and_then(|(_, b)| b.as_ref());
    let below = branch.and_then(|b| b.points.iter().take_while(|p| p.lambda <= a).last());
    let orbit = below.and_then(|p| correct(&orbits, &p.x, a, &Settings::default()).ok());
    let multipliers = orbit.as_ref().and_then(|x| orbits.multipliers(x, a).ok());
    let mu = multipliers
        .as_ref()
        .map(|m| m.iter().map(|z| z.norm()).fold(0.0, f64::max));
    let first = branch.and_then(|b| b.special.first());
    Ok((mu, first))
}

/// What the evidence says, from the numbers (not asserted in advance).
fn finding(
    n: usize,
    past_ns: usize,
    unstable: usize,
    max_long: f64,
    tally: &std::collections::BTreeMap<&str, usize>,
    weak_exponents: &[f64],
) -> String {
    if n == 0 {
        return "no quasi-periodic point in this sweep".into();
    }
    let counts: Vec<String> = tally.iter().map(|(k, v)| format!("{v} {k}")).collect();
    let weak = weak_exponents.len();
    let slowest = weak_exponents
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let fastest = weak_exponents.iter().copied().fold(f64::INFINITY, f64::min);
    format!(
        "of the {n} quasi-periodic points, {past_ns} lie past the resonant orbit's Neimark-Sacker point ({unstable} with the orbit unstable); largest |lambda| at T = 1e4: {max_long:.2e}. By kind: {}. {}",
        counts.join(", "),
        if weak > 0 {
            format!(
                "The {weak} still stable orbits have Floquet exponents from {fastest:.2e} to {slowest:.2e} (multipliers just inside the unit circle): transients that decay over 1/|exponent| time units, longer than the sweep's T = 1000, so lambda at T = 1000 cannot separate them from the tori; the multipliers do. The thresholds are kept (moving the periodic one would not separate exponents this close to 0 either); the table gives each point's multipliers."
            )
        } else {
            "Every point is explained by the torus born at the Neimark-Sacker point; the thresholds are kept.".to_string()
        }
    )
}
