//! The curves of the item `bifurcation`: where in (ω, a) the resonant orbit folds or loses
//! stability to a torus, continued from the first bifurcations the branches in a found
//! (`roadchaos_bifurcation::Curve`), checked against them, and drawn beside the escape from rest
//! and both Melnikov curves.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_bifurcation::{
    BifurcationError, Curve, ForcingParameter, Kind, PeriodicOrbits, Point, Settings, correct,
    curve_through,
};
use roadchaos_escape::SweepPoint;
use serde_json::{Value, json};

use crate::bifurcation::boundary::{A_MAX, BOUNDARY_OMEGAS, Frequency, VARIANT};
use crate::context::{Context, quarter_car_family};
use crate::error::Result;
use crate::output::{Cell, Csv};
use crate::plot::{Axes, Series, plot};

/// The columns of the bifurcation curves' table.
const CURVE_COLUMNS: [&str; 6] = [
    "curve",
    "kind",
    "omega [rad/time]",
    "a [forcing amplitude]",
    "critical_multiplier_modulus [1]",
    "critical_multiplier_angle [rad]",
];

/// The curve's a at `omega` nearest `a`: Newton on the extended system at `omega` from each
/// point of `points` after which the curve crosses `omega`; `None` if it never does there.
fn a_on_curve<S, P>(
    curve: &Curve<S>,
    points: &[Point],
    omega: f64,
    a: f64,
    settings: &Settings,
) -> Option<f64>
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: roadchaos_bifurcation::Stability,
{
    points
        .windows(2)
        .filter(|w| (w[0].lambda - omega) * (w[1].lambda - omega) <= 0.0)
        .filter_map(|w| correct(curve, &w[0].x, omega, settings).ok())
        .map(|z| z[z.len() - 1])
        .min_by(|x, y| (x - a).abs().total_cmp(&(y - a).abs()))
}

/// For each run of consecutive frequencies whose first bifurcation is of one kind, the curve of
/// that kind through the run's middle frequency, continued both ways in ω over [0.5, 4] while
/// 0 < a ≤ 0.5; each frequency's located point compared with the curve's a at that ω (Newton on
/// the extended system from the curve's nearest point). Writes `bifurcation_curves` and the
/// stability boundary's plot.
pub fn curves(ctx: &Context, frequencies: &[Frequency], t: Instant) -> Result<Vec<PathBuf>> {
    let slices = |a: f64| {
        PeriodicOrbits::<_, 4, 20>::new(
            quarter_car_family(ForcingParameter::Frequency { a }),
            1,
            1.0,
        )
    };
    let settings = Settings {
        lambda_min: BOUNDARY_OMEGAS.0,
        lambda_max: BOUNDARY_OMEGAS.1,
        ds: 0.01,
        ds_min: 1e-5,
        ds_max: if ctx.quick { 0.1 } else { 0.05 },
        max_points: if ctx.quick { 120 } else { 300 },
        tolerance: 1e-9,
        ..Settings::default()
    };
    let mut csv = Csv::new(&CURVE_COLUMNS);
    let mut traced: Vec<(Kind, Vec<Point>)> = Vec::new();
    let mut summary = Vec::new();
    let mut checks = Vec::new();
    let mut start = 0;
    while start < frequencies.len() {
        let Some((kind, ..)) = frequencies[start].first else {
            start += 1;
            continue;
        };
        let end = (start..frequencies.len())
            .find(|&i| frequencies[i].first.map(|f| f.0) != Some(kind))
            .unwrap_or(frequencies.len());
        let seed = &frequencies[(start + end - 1) / 2];
        let (_, a0, y0) = seed.first.expect("in the run");
        start = end;
        let curve = Curve::new(kind, slices, a0)?;
        if let Some((id, _)) = traced.iter().enumerate().find(|(_, (k, pts))| {
            *k == kind
                && a_on_curve(&curve, pts, seed.omega, a0, &settings)
                    .is_some_and(|c| (c - a0).abs() < 1e-8)
        }) {
            summary.push(json!({ "kind": kind.label(), "seed_omega": seed.omega, "seed_a": a0, "on_curve": id + 1 }));
            continue;
        }
        let stretch = curve_through(&curve, &y0, seed.omega, a0, &settings, |a| {
            a > 0.0 && a <= A_MAX
        });
        let (points, notes) = (&stretch.points[..], stretch.notes);
        if points.is_empty() {
            summary.push(json!({ "kind": kind.label(), "seed_omega": seed.omega, "points": 0, "notes": notes }));
            continue;
        }
        let id = traced.len() as i64 + 1;
        for p in points {
            let mu = p.crossing_multiplier(kind);
            csv.cells(&[
                Cell::Int(id),
                Cell::Label(kind.label()),
                Cell::Float(p.lambda),
                Cell::Float(curve.second_parameter(p)),
                mu.map(|m| m.norm()).into(),
                mu.map(|m| m.im.atan2(m.re).abs()).into(),
            ]);
        }
        let (w_lo, w_hi) = check_against_branches(
            &curve,
            kind,
            id,
            points,
            frequencies,
            &settings,
            &mut checks,
        );
        summary.push(json!({
            "curve": id,
            "kind": kind.label(),
            "seed_omega": seed.omega,
            "seed_a": a0,
            "points": points.len(),
            "omega_range": [w_lo, w_hi],
            "notes": notes,
        }));
        traced.push((kind, points.to_vec()));
    }
    let worst = checks
        .iter()
        .filter_map(|c| c["difference"].as_f64())
        .fold(0.0f64, f64::max);
    let mut files = ctx.write_table(
        "bifurcation",
        "bifurcation_curves",
        &csv,
        t,
        json!({
            "method": format!("each run of frequencies with the same first bifurcation seeds the curve of that kind through its middle frequency: the orbit (single shooting) with the test function det(M - I) (fold, branch point), det(M + I) (period doubling) or det(M (.) M - I) (Neimark-Sacker, bialternate product) as one more equation in the unknown a, continued in omega both ways over [{}, {}] while 0 < a <= {A_MAX}", BOUNDARY_OMEGAS.0, BOUNDARY_OMEGAS.1),
            "curves": summary,
            "checks_against_the_branches_in_a": checks,
            "largest_difference": worst,
            "columns": {
                "curve": "the curve's number (1, 2, ...); rows of one curve in continuation order",
                "critical_multiplier_angle [rad]": "|arg| of the multiplier on the unit circle: 0 at a fold, pi at a period doubling, the torus's rotation angle per forcing period at a Neimark-Sacker point",
            },
        }),
    )?;
    files.push(boundary_plot(ctx, frequencies, &traced)?);
    if let Some(points) = ctx.classes_from_rest.get() {
        files.push(curves_over_classes(ctx, &traced, points)?);
    }
    Ok(files)
}

/// Every located point of `kind` within the curve's ω range against the curve there (one
/// entry of `checks` each); returns the range.
fn check_against_branches<S, P>(
    curve: &Curve<S>,
    kind: Kind,
    id: i64,
    points: &[Point],
    frequencies: &[Frequency],
    settings: &Settings,
    checks: &mut Vec<Value>,
) -> (f64, f64)
where
    S: Fn(f64) -> Result<P, BifurcationError> + Sync,
    P: roadchaos_bifurcation::Stability,
{
    // every located point of this kind within the curve's ω range, against the curve there
    let (w_lo, w_hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.lambda), h.max(p.lambda))
        });
    for f in frequencies {
        let Some((k, a, _)) = f.first else { continue };
        if k != kind || f.omega < w_lo || f.omega > w_hi {
            continue;
        }
        let on_curve = a_on_curve(curve, points, f.omega, a, settings);
        checks.push(json!({
            "curve": id,
            "omega": f.omega,
            "a_branch": a,
            "a_curve": on_curve,
            "difference": on_curve.map(|c| (c - a).abs()),
        }));
    }
    (w_lo, w_hi)
}

/// The continued curves and both Melnikov curves over the classes from rest of the item
/// `boundary` (when it ran in the same reproduction): where the resonant orbit loses stability
/// against where the orbit from rest turns chaotic or escapes, on one raster.
fn curves_over_classes(
    ctx: &Context,
    traced: &[(Kind, Vec<Point>)],
    points: &[SweepPoint],
) -> Result<PathBuf> {
    let (a_lo, a_hi) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.a), hi.max(p.a))
    });
    // keep what falls on the map (with the margin of its outer cells): the raster fixes the
    // axes and clips the lines, and points off it would only mislead the legend's placement
    let inside = |a: f64| (0.8 * a_lo..=1.25 * a_hi).contains(&a);
    let labels = curve_labels(traced, "");
    let mut overlay = curve_series(traced, &labels, inside);
    overlay.extend(crate::grid_figures::melnikov_overlay(VARIANT, points)?);
    crate::grid_figures::class_map(
        &ctx.out.join("bifurcation"),
        "bifurcation_curves_over_classes",
        &Axes {
            title: "Bifurcation curves over the classes from rest",
            x: "forcing frequency ω",
            y: "road amplitude a",
            log_x: false,
            log_y: true,
        },
        points,
        &overlay,
    )
}

/// The legend labels of the continued curves: kind, number, then `suffix`.
fn curve_labels(traced: &[(Kind, Vec<Point>)], suffix: &str) -> Vec<String> {
    traced
        .iter()
        .enumerate()
        .map(|(i, (k, _))| format!("{} curve {}{suffix}", k.label(), i + 1))
        .collect()
}

/// The continued curves as (ω, a) lines, keeping the points whose a passes `keep`.
fn curve_series<'a>(
    traced: &[(Kind, Vec<Point>)],
    labels: &'a [String],
    keep: impl Fn(f64) -> bool,
) -> Vec<Series<'a>> {
    traced
        .iter()
        .zip(labels)
        .map(|((_, pts), label)| Series {
            label,
            // the curve's unknowns end with a
            points: pts
                .iter()
                .map(|p| (p.lambda, p.x[p.x.len() - 1]))
                .filter(|&(_, a)| keep(a))
                .collect(),
            dots: false,
        })
        .collect()
}

/// The stability boundary's plot: the continued curves, each frequency's first bifurcation,
/// the escape from rest, and both Melnikov curves.
fn boundary_plot(
    ctx: &Context,
    frequencies: &[Frequency],
    traced: &[(Kind, Vec<Point>)],
) -> Result<PathBuf> {
    let labels = curve_labels(traced, " (continued)");
    let mut series = curve_series(traced, &labels, |_| true);
    let column = |f: &dyn Fn(&Frequency) -> Option<f64>| -> Vec<(f64, f64)> {
        frequencies
            .iter()
            .filter_map(|q| f(q).map(|v| (q.omega, v)))
            .collect()
    };
    series.extend([
        Series {
            label: "first bifurcation on the branch in a",
            points: column(&|f| f.first.map(|x| x.1)),
            dots: true,
        },
        Series {
            label: "escape from rest (simulated)",
            points: column(&|f| f.escape),
            dots: true,
        },
        Series {
            label: "Eq. 18 as printed",
            points: column(&|f| Some(f.eq18)),
            dots: false,
        },
        Series {
            label: "corrected a_c",
            points: column(&|f| Some(f.corrected)),
            dots: false,
        },
    ]);
    let path = ctx
        .out
        .join("bifurcation")
        .join("bifurcation_stability_boundary.svg");
    plot(
        &path,
        &Axes {
            title: "Bifurcation curves of the resonant orbit beside escape from rest",
            x: "forcing frequency ω",
            y: "road amplitude a",
            log_x: false,
            log_y: true,
        },
        &series,
    )?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use roadchaos_escape::Outcome;

    use super::*;

    fn point(omega: f64, a: f64) -> Point {
        Point {
            lambda: omega,
            x: vec![0.0, 0.0, 0.0, 0.0, a],
            multipliers: Vec::new(),
            stable: true,
            arclength: 0.0,
            tangent: Vec::new(),
        }
    }

    /// The map over the classes draws each continued curve (labelled by kind and number) and
    /// both Melnikov curves over the classes the sweep found.
    #[test]
    fn curves_are_drawn_over_the_classes_and_cut_to_the_map() {
        let out = std::env::temp_dir().join(format!("xtask-over-classes-{}", std::process::id()));
        std::fs::create_dir_all(out.join("bifurcation")).unwrap();
        let ctx = Context {
            out: out.clone(),
            quick: true,
            full_length: false,
            revision: "test".into(),
            classes_from_rest: std::cell::OnceCell::new(),
        };
        let mut points = Vec::new();
        for omega in [1.0, 2.0, 3.0] {
            for a in [0.01, 0.05, 0.2] {
                let outcome = if a > 0.1 {
                    Outcome::Escaped(10.0)
                } else {
                    Outcome::Periodic {
                        period: 1,
                        lyapunov: -0.1,
                        settled_at: 5.0,
                    }
                };
                points.push(SweepPoint { omega, a, outcome });
            }
        }
        let traced = vec![
            (Kind::Fold, vec![point(1.2, 0.03), point(1.6, 0.04)]),
            (
                Kind::NeimarkSacker,
                vec![point(2.0, 0.1), point(2.5, 0.12), point(2.6, 0.15)],
            ),
        ];
        let path = curves_over_classes(&ctx, &traced, &points).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for label in [
            "fold curve 1",
            "neimark-sacker curve 2",
            "Eq. 18 as printed",
            "corrected a_c",
            "periodic",
            "escaped",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        assert!(!svg.contains("quasi-periodic"), "a class the map lacks");
        let _ = std::fs::remove_dir_all(out);
    }
}
