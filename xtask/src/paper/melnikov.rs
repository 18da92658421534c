//! Figs 2-4: the potential and orbits, the computed manifolds, the critical curves.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_melnikov::{
    Heteroclinic, QuarterCarMelnikov, ReducedOscillator, corrected, eq18_as_printed, extrema,
};
use roadchaos_model::{Variant, potential, presets};
use serde_json::{Value, json};

use crate::context::Context;
use crate::error::Result;
use crate::output::{Cell, Csv};
use crate::plot::{Axes, Series, plot};

/// The A3 values of Fig. 2 (the paper's −16 among them).
const A3_SET: [f64; 4] = [-4.0, -9.0, -16.0, -25.0];

/// Fig. 2a: V(y) for several A3; Fig. 2b: both heteroclinic orbits for each A3, and the paper's
/// printed orbit for A3 = −16.
pub fn fig2(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let mut files = Vec::new();
    let header: Vec<String> = std::iter::once("y [units of a]".to_string())
        .chain(A3_SET.iter().map(|a3| format!("V(y; A3={a3}) [1]")))
        .collect();
    let mut csv = Csv::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    let n = 700;
    for i in 0..=n {
        let y = -0.7 + 1.4 * i as f64 / n as f64;
        let mut row = vec![y];
        row.extend(A3_SET.iter().map(|&a3| potential(y, a3)));
        csv.row(&row);
    }
    files.extend(ctx.write_table(
        "fig2",
        "fig2a_potential",
        &csv,
        t,
        json!({
            "formula": "V(y) = y^2/2 + A3 y^4/4 (Eq. 12)", "A3": A3_SET,
        }),
    )?);

    let t = Instant::now();
    let mut csv = Csv::new(&[
        "A3",
        "branch",
        "t [time]",
        "y* [units of a]",
        "v* [units of a]",
    ]);
    for &a3 in &A3_SET {
        let o = Heteroclinic::quarter_car(a3)?;
        for (label, branch) in [("rising", 1.0), ("falling", -1.0)] {
            for i in 0..=400 {
                let s = -10.0 + 20.0 * i as f64 / 400.0;
                csv.cells(&[
                    Cell::Int(a3 as i64),
                    Cell::Label(label),
                    Cell::Float(s),
                    Cell::Float(branch * o.y(s)),
                    Cell::Float(branch * o.v(s)),
                ]);
            }
        }
    }
    files.extend(ctx.write_table("fig2", "fig2b_orbits", &csv, t, json!({
        "formula": "y* = ±ys tanh(t/√2), v* = ±(ys/√2) sech²(t/√2), ys = 1/√(−A3) (derived; see docs/melnikov.md)",
        "columns": { "branch": "rising: from -ys to +ys (the + sign); falling: from +ys to -ys" },
    }))?);

    let t = Instant::now();
    let mut csv = Csv::new(&[
        "t [time]",
        "y_as_printed [units of a]",
        "v_as_printed [units of a]",
        "y*_derived [units of a]",
        "v*_derived [units of a]",
    ]);
    let o = Heteroclinic::quarter_car(-16.0)?;
    for i in 0..=400 {
        let s = -10.0 + 20.0 * i as f64 / 400.0;
        let (yp, vp) = Heteroclinic::as_printed(-16.0, s);
        // the printed orbit runs from +ys to −ys: compare with the derived lower branch
        csv.row(&[s, yp, vp, -o.y(s), -o.v(s)]);
    }
    files.extend(ctx.write_table("fig2", "fig2b_printed_vs_derived", &csv, t, json!({
        "A3": -16.0,
        "printed": "y = −√(1/|A3|) tanh(t √(2|A3|)/2), v = −(√2/2) sech²(t √(2|A3|)/2) (after Eq. 12, |A3| under the roots)",
        "note": "the printed orbit solves ÿ + y + A3 y³ = 0 only for A3 = −1; errata #8",
    }))?);
    Ok(files)
}

/// Fig. 3: manifolds of the reduced equation at the paper's C1, A3, ω, for two forcing
/// amplitudes (below and above the corrected critical amplitude), and the splitting distance
/// over the forcing phase against the first-order Melnikov prediction.
pub fn fig3(ctx: &Context) -> Result<Vec<PathBuf>> {
    let p = presets::PAPER;
    let omega = presets::POINT_1.omega;
    let a_c = corrected(&p, Variant::AsPrinted, omega)?;
    let (points, segments, phases) = if ctx.quick { (60, 3, 8) } else { (400, 4, 48) };
    let mut files = Vec::new();
    for (label, factor) in [("below", 0.5), ("above", 3.0)] {
        let t = Instant::now();
        let a = factor * a_c;
        let m = QuarterCarMelnikov::new(&p, Variant::AsPrinted, a, omega)?;
        let osc = ReducedOscillator {
            damping: m.damping,
            a3: p.a3,
            force: m.force,
            omega,
            phase: m.phase,
        };
        let mut csv = Csv::new(&[
            "saddle",
            "manifold",
            "manifold_code",
            "y [units of a]",
            "v [units of a]",
        ]);
        for (side, sign) in [("left", -1.0), ("right", 1.0)] {
            let orbit = osc.saddle_orbit(sign, 0.0)?;
            for unstable in [true, false] {
                for pt in osc.manifold(&orbit, unstable, 1e-7, points, segments, 0.45)? {
                    csv.cells(&[
                        Cell::Label(side),
                        Cell::Label(if unstable { "unstable" } else { "stable" }),
                        Cell::Int(i64::from(unstable)),
                        Cell::Float(pt[0]),
                        Cell::Float(pt[1]),
                    ]);
                }
            }
        }
        files.extend(ctx.write_table("fig3", &format!("fig3_manifolds_{label}"), &csv, t, json!({
            "system": "reduced equation y'' + C1 y' + y + A3 y^3 = A ω² cos(ω t + φ − ψ)",
            "C1": m.damping, "A3": p.a3, "omega": omega, "road_a": a, "a_over_a_c": factor,
            "a_c": a_c, "forcing_A_omega2": m.force, "phase": m.phase,
            "section": "Poincaré section at t0 = 0 (mod 2π/ω)",
            "construction": "fundamental segment p + s e, s geometric in [1e-7, 1e-7 λ], iterated by the period map",
            "points_per_segment": points, "segments": segments, "bound_|y|": 0.45,
            "columns": { "manifold_code": "1 unstable, 0 stable (the manifold column as a number, for plots)" },
        }))?);

        let t = Instant::now();
        let mut csv = Csv::new(&[
            "t0 [time]",
            "d_measured [units of a]",
            "d_first_order [units of a]",
            "M(t0) [1]",
        ]);
        for k in 0..phases {
            let t0 = k as f64 * osc.period() / phases as f64;
            let s = osc.splitting(t0)?;
            csv.row(&[t0, s.distance, s.predicted(), s.melnikov]);
        }
        files.extend(ctx.write_table("fig3", &format!("fig3_splitting_{label}"), &csv, t, json!({
            "measured_on": "the line y = 0 at time t0; upper connection, left saddle (unstable) to right saddle (stable)",
        "columns": { "d_measured [units of a]": "d = v_u - v_s, the unstable manifold's v minus the stable one's on y = 0", "d_first_order [units of a]": "M(t0) / v*(0), the first-order Melnikov prediction" },
            "road_a": a, "a_over_a_c": factor,
        }))?);
    }
    Ok(files)
}

/// Fig. 4a: the critical curves over ω ∈ (0, 5]; Fig. 4b: the zoom around ω = 1.5 with the two
/// points; the extrema and the values at ω = 1.5 in the sidecar.
pub fn fig4(ctx: &Context) -> Result<Vec<PathBuf>> {
    let p = presets::PAPER;
    let p15 = presets::FIG4_CAPTION;
    let header = [
        "omega [rad/time]",
        "eta_eq18_as_printed_A2=1 [forcing amplitude]",
        "eta_eq18_as_printed_A2=1.5 [forcing amplitude]",
        "a_c_corrected_printed_eq8 [forcing amplitude]",
        "a_c_corrected_derived_eq8 [forcing amplitude]",
        "C1*eta_A2=1 [forcing amplitude]",
    ];
    let row = |w: f64| -> Result<Vec<f64>> {
        let eta = eq18_as_printed(&p, w)?;
        Ok(vec![
            w,
            eta,
            eq18_as_printed(&p15, w)?,
            corrected(&p, Variant::AsPrinted, w)?,
            corrected(&p, Variant::Derived, w)?,
            p.c1 * eta,
        ])
    };
    let mut files = Vec::new();
    let t = Instant::now();
    let mut csv = Csv::new(&header);
    let n = if ctx.quick { 100 } else { 1000 };
    for i in 1..=n {
        csv.row(&row(5.0 * i as f64 / n as f64)?);
    }
    let ex = |f: &dyn Fn(f64) -> Result<f64, roadchaos_melnikov::MelnikovError>| -> Result<Value> {
        Ok(extrema(f, 0.1, 5.0, 500)
            ?
            .iter()
            .map(|e| json!({ "omega": e.omega, "value": e.value, "kind": if e.maximum { "max" } else { "min" } }))
            .collect())
    };
    let at = row(1.5)?;
    let details = json!({
        "columns": {
            "eta Eq18 as printed": "Eq. 18 exactly as printed; Fig. 4 plots it on the a axis (errata #9)",
            "a_c corrected": "a_c = c 2 sinh(πω/√2)/(3π√(−A3) ω³) / gain(ω) (docs/melnikov.md)",
            "C1*eta": "the caption's reading a = η C1",
        },
        "parameters_A2_1": { "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio },
        "at_omega_1.5": {
            "eta_printed_A2_1": at[1], "eta_printed_A2_1.5": at[2],
            "a_c_corrected_printed_eq8": at[3], "a_c_corrected_derived_eq8": at[4], "C1_eta": at[5],
            "point_1_a": presets::POINT_1.a, "point_2_a": presets::POINT_2.a,
        },
        "extrema_in_[0.1,5]": {
            "eta_printed_A2_1": ex(&|w| eq18_as_printed(&p, w))?,
            "eta_printed_A2_1.5": ex(&|w| eq18_as_printed(&p15, w))?,
            "a_c_corrected_printed_eq8": ex(&|w| corrected(&p, Variant::AsPrinted, w))?,
            "a_c_corrected_derived_eq8": ex(&|w| corrected(&p, Variant::Derived, w))?,
            "paper": "maximum near ω ≈ 3.1, minimum near ω ≈ 2.2 (Sec. 4)",
        },
    });
    files.extend(ctx.write_table("fig4", "fig4a_critical_curves", &csv, t, details)?);

    let t = Instant::now();
    let mut csv = Csv::new(&header);
    for i in 0..=200 {
        csv.row(&row(1.3 + 0.4 * i as f64 / 200.0)?);
    }
    files.extend(ctx.write_table(
        "fig4",
        "fig4b_zoom",
        &csv,
        t,
        json!({ "omega_range": [1.3, 1.7] }),
    )?);

    files.extend(fig4b_points(ctx, &csv)?);
    Ok(files)
}

/// Fig. 4b as the paper draws it: the two points, and the curve of `zoom` near ω = 1.5 with
/// the points against it.
fn fig4b_points(ctx: &Context, zoom: &Csv) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let t = Instant::now();
    let mut points = Csv::new(&["point", "omega [rad/time]", "a [forcing amplitude]"]);
    for (label, road) in crate::context::POINTS {
        points.cells(&[
            Cell::Label(label),
            Cell::Float(road.omega),
            Cell::Float(road.a),
        ]);
    }
    files.extend(ctx.write_table(
        "fig4",
        "fig4b_points",
        &points,
        t,
        json!({ "source": "caption of Fig. 4" }),
    )?);
    // Fig. 4b as the paper draws it: the curve near ω = 1.5 and the two points against it
    let curve: Vec<(f64, f64)> = zoom.values.iter().map(|r| (r[0], r[1])).collect();
    let path = ctx.out.join("fig4").join("fig4b_zoom.svg");
    plot(
        &path,
        &Axes {
            title: "Fig. 4b: Eq. 18 as printed near ω = 1.5",
            x: "forcing frequency ω",
            y: "critical amplitude a_c",
            log_x: false,
            log_y: false,
        },
        &[
            Series {
                label: "Eq. 18 as printed (A₂ = 1)",
                points: curve,
                dots: false,
            },
            Series {
                label: "point '1' (a = 0.08)",
                points: vec![(presets::POINT_1.omega, presets::POINT_1.a)],
                dots: true,
            },
            Series {
                label: "point '2' (a = 0.12115)",
                points: vec![(presets::POINT_2.omega, presets::POINT_2.a)],
                dots: true,
            },
        ],
    )?;
    files.push(path);
    Ok(files)
}
