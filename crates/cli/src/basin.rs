//! `roadchaos basin`: the safe basin of the quarter car at one road (ω, a) — a grid of initial
//! sprung-mass states (y0, v0), the unsprung mass at its steady state, each labelled by its
//! escape time — and its integrity measures (GIM, LIM, IF). Also the batched escape-time
//! computation that the extended reproduction reuses.

use std::path::PathBuf;

use clap::Args;
use rayon::prelude::*;
use roadchaos_chaos::{Integrity, integrity};
use roadchaos_melnikov::UnsprungResponse;
use roadchaos_model::{QuarterCarBatch, Variant, barrier_energy, potential, presets, saddle};
use roadchaos_ode::rk4_batch;
use serde_json::json;

use crate::io::write_atomic;
use crate::sweep::{Axis, VariantArg};

/// Trajectories per SIMD batch (structure of arrays; the batched RK4 bench's best width).
pub const LANES: usize = 8;

/// The unsprung mass's steady state `[x2, dx2/dτ]` at τ = 0 for the road (ω, a), with the
/// sprung mass at rest in the well bottom: `x2 = A cos(ωτ + φ − ψ)` of
/// [`UnsprungResponse`] (the paper's Eq. 9), so a basin's initial states start without the
/// unsprung mass's own transient.
pub fn unsprung_steady_state(variant: Variant, omega: f64, a: f64) -> Result<[f64; 2], String> {
    let r = UnsprungResponse::new(&presets::PAPER, variant, omega).map_err(|e| e.to_string())?;
    let amp = r.gain * a;
    Ok([
        amp * (r.phi - r.psi).cos(),
        -amp * omega * (r.phi - r.psi).sin(),
    ])
}

/// Escape times of many initial states `[y, v, x2, dx2/dτ]` at one road (ω, a), with the
/// paper's parameters, by the batched RK4 (step `h`, [`LANES`] states per batch, batches spread
/// over the cores) up to `horizon`: `Some(τ)` when `|y|` rose through twice the saddle, `None`
/// when the state was still in the well. A batch ends as soon as all its lanes have escaped.
pub fn escape_times(
    omega: f64,
    a: f64,
    variant: Variant,
    initial: &[[f64; 4]],
    h: f64,
    horizon: f64,
) -> Result<Vec<Option<f64>>, String> {
    if !(h.is_finite() && h > 0.0 && horizon.is_finite() && horizon > 0.0) {
        return Err(format!(
            "step {h} and horizon {horizon} must be finite and > 0"
        ));
    }
    let ys = saddle(presets::PAPER.a3).map_err(|e| e.to_string())?;
    let sys = QuarterCarBatch::new(presets::PAPER, omega, [a; LANES], variant)
        .map_err(|e| e.to_string())?;
    let steps = (horizon / h).round() as u64;
    let out: Vec<Vec<Option<f64>>> = initial
        .par_chunks(LANES)
        .map(|chunk| {
            let mut y = [[0.0; LANES]; 4];
            for (l, s) in chunk.iter().enumerate() {
                for i in 0..4 {
                    y[i][l] = s[i];
                }
            }
            let o = rk4_batch(&sys, 0.0, &mut y, h, steps, |_, s| s[0].abs() > 2.0 * ys);
            o.stopped_at[..chunk.len()].to_vec()
        })
        .collect();
    Ok(out.into_iter().flatten().collect())
}

/// A safe basin on a grid of initial `(y0, v0)`.
#[derive(Debug, Clone)]
pub struct Basin {
    /// The y0 values (grid rows).
    pub y0: Vec<f64>,
    /// The v0 values (grid columns).
    pub v0: Vec<f64>,
    /// The unsprung mass's initial `[x2, dx2/dτ]` shared by all points.
    pub unsprung: [f64; 2],
    /// Escape time of point `i * v0.len() + j`, `None` if still in the well at the horizon.
    pub escape: Vec<Option<f64>>,
    /// Whether the point starts inside the potential well (energy below the barrier, between the
    /// saddles): the unforced safe basin.
    pub inside: Vec<bool>,
    /// Integrity of the safe set (inside the well and not escaped), around the origin.
    pub forced: Integrity,
    /// Integrity of the unforced well on the same grid, the reference for normalising.
    pub unforced: Integrity,
}

impl Basin {
    /// Global integrity measure: safe points over points of the well.
    pub fn gim(&self) -> f64 {
        let safe = self
            .escape
            .iter()
            .zip(&self.inside)
            .filter(|(t, inn)| **inn && t.is_none())
            .count();
        let well = self.inside.iter().filter(|&&b| b).count();
        safe as f64 / well.max(1) as f64
    }
    /// Local integrity measure: the largest safe disc around the origin over the unforced one.
    pub fn lim(&self) -> f64 {
        self.forced.local_radius / self.unforced.local_radius
    }
    /// Integrity factor: the largest safe disc anywhere over the unforced one.
    pub fn integrity_factor(&self) -> f64 {
        self.forced.factor_radius / self.unforced.factor_radius
    }
}

/// Computes the safe basin at road (ω, a) on the grid `y0 × v0`, integrating each state with
/// the batched RK4 (step `h`) up to `horizon`.
pub fn basin(
    omega: f64,
    a: f64,
    variant: Variant,
    y0: &[f64],
    v0: &[f64],
    h: f64,
    horizon: f64,
) -> Result<Basin, String> {
    if y0.is_empty() || v0.is_empty() {
        return Err("the basin grid is empty".into());
    }
    let a3 = presets::PAPER.a3;
    let e = |x: roadchaos_model::ModelError| x.to_string();
    let (ys, eb) = (saddle(a3).map_err(e)?, barrier_energy(a3).map_err(e)?);
    let unsprung = unsprung_steady_state(variant, omega, a)?;
    let states: Vec<[f64; 4]> = y0
        .iter()
        .flat_map(|&y| v0.iter().map(move |&v| [y, v, unsprung[0], unsprung[1]]))
        .collect();
    let inside: Vec<bool> = states
        .iter()
        .map(|s| s[0].abs() < ys && 0.5 * s[1] * s[1] + potential(s[0], a3) < eb)
        .collect();
    if !inside.iter().any(|&b| b) {
        return Err("no grid point lies inside the potential well".into());
    }
    let escape = escape_times(omega, a, variant, &states, h, horizon)?;
    let safe: Vec<bool> = escape
        .iter()
        .zip(&inside)
        .map(|(t, inn)| *inn && t.is_none())
        .collect();
    let ce = |x: roadchaos_chaos::ChaosError| x.to_string();
    Ok(Basin {
        forced: integrity(y0, v0, &safe, (0.0, 0.0)).map_err(ce)?,
        unforced: integrity(y0, v0, &inside, (0.0, 0.0)).map_err(ce)?,
        y0: y0.to_vec(),
        v0: v0.to_vec(),
        unsprung,
        escape,
        inside,
    })
}

/// The options of `roadchaos basin` (the manual is on the subcommand in `main.rs`).
#[derive(Debug, Clone, Args)]
pub struct BasinArgs {
    /// Road frequency ω.
    #[arg(long, default_value_t = 1.5)]
    pub omega: f64,
    /// Road amplitude a.
    #[arg(long, default_value_t = 0.08)]
    pub a: f64,
    /// Initial sprung-mass displacements: `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub y0: String,
    /// Initial sprung-mass velocities: `from:to:count`.
    #[arg(long, default_value = "-0.3:0.3:64", allow_hyphen_values = true)]
    pub v0: String,
    /// Model variant.
    #[arg(long, value_enum, default_value_t = VariantArg::Printed)]
    pub variant: VariantArg,
    /// Integration time per initial state.
    #[arg(long, default_value_t = 200.0)]
    pub time: f64,
    /// RK4 step.
    #[arg(long, default_value_t = 0.01)]
    pub step: f64,
    /// CSV file for the grid (y0, v0, escape time, inside the well).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `roadchaos basin`: writes the grid CSV and prints the integrity measures as JSON.
pub fn run(args: &BasinArgs) -> Result<(), String> {
    let (ya, va) = (Axis::parse(&args.y0)?, Axis::parse(&args.v0)?);
    let y0: Vec<f64> = (0..ya.count).map(|k| ya.value(k, false)).collect();
    let v0: Vec<f64> = (0..va.count).map(|k| va.value(k, false)).collect();
    let variant = args.variant.into();
    let b = basin(args.omega, args.a, variant, &y0, &v0, args.step, args.time)?;
    let mut body = format!(
        "# basin of the quarter car at omega = {}, a = {}, {variant:?} Eq. 8, x2 = {:.10e}, dx2 = {:.10e} (steady state), RK4 h = {}, horizon {}\ny0,v0,escape_time (-1 none),inside_well (1 yes)\n",
        args.omega, args.a, b.unsprung[0], b.unsprung[1], args.step, args.time
    );
    for (k, (t, inn)) in b.escape.iter().zip(&b.inside).enumerate() {
        let (i, j) = (k / v0.len(), k % v0.len());
        body.push_str(&format!(
            "{:.10e},{:.10e},{:.10e},{}\n",
            y0[i],
            v0[j],
            t.unwrap_or(-1.0),
            u8::from(*inn)
        ));
    }
    write_atomic(&args.out, body.as_bytes())?;
    let summary = json!({
        "omega": args.omega, "a": args.a, "variant": format!("{variant:?}"),
        "unsprung_initial": b.unsprung, "grid": [ya.count, va.count], "horizon": args.time, "step": args.step,
        "GIM": b.gim(), "LIM": b.lim(), "IF": b.integrity_factor(),
        "escaped": b.escape.iter().flatten().count(), "well_points": b.inside.iter().filter(|&&x| x).count(),
        "file": args.out.display().to_string(),
    });
    println!(
        "{}",
        serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With no road the well is safe (GIM = LIM = IF = 1), and the steady state is zero.
    #[test]
    fn unforced_basin_is_the_well() {
        let g: Vec<f64> = (0..12).map(|k| -0.3 + 0.6 * k as f64 / 11.0).collect();
        let b = basin(1.5, 0.0, Variant::AsPrinted, &g, &g, 0.01, 50.0).unwrap();
        assert!(b.unsprung.iter().all(|x| x.abs() < 1e-300));
        assert!((b.gim() - 1.0).abs() < 1e-15 && (b.lim() - 1.0).abs() < 1e-15);
        // outside the well the unforced (damped) motion leaves: the states escape
        assert!(
            b.escape
                .iter()
                .zip(&b.inside)
                .any(|(t, inn)| !inn && t.is_some())
        );
    }

    /// The steady state solves the unsprung equation with y frozen: x2'' + k2 x2' + A2 M x2
    /// equals the road forcing at τ = 0 (checked by a finite difference of the closed form).
    #[test]
    fn steady_state_solves_the_frozen_unsprung_equation() {
        let (omega, a) = (1.5, 0.1);
        let p = presets::PAPER;
        let at = |tau: f64| {
            let r = UnsprungResponse::new(&p, Variant::AsPrinted, omega).unwrap();
            r.gain * a * (omega * tau + r.phi - r.psi).cos()
        };
        let [x, dx] = unsprung_steady_state(Variant::AsPrinted, omega, a).unwrap();
        let d = 1e-4;
        assert!((x - at(0.0)).abs() < 1e-15);
        assert!((dx - (at(d) - at(-d)) / (2.0 * d)).abs() < 1e-7);
        let ddx = (at(d) - 2.0 * at(0.0) + at(-d)) / (d * d);
        // printed Eq. 8: k2 = k0 = C2; road x0 = a cos ωτ, dx0 = −aω sin ωτ
        let lhs = ddx + p.c2 * dx + p.a2 * p.m_ratio * x;
        let rhs = p.m_ratio * a * p.a2; // at τ = 0 the sin term vanishes
        assert!((lhs - rhs).abs() < 1e-5, "{lhs} vs {rhs}");
    }

    /// Each lane of the batch escapes when the scalar RK4 (same step, escape event located on
    /// its dense output) does: within the step that contains the scalar crossing.
    #[test]
    fn batched_escape_times_match_scalar_rk4() {
        use roadchaos_model::{Harmonic, QuarterCar, escape_event};
        use roadchaos_ode::{Integrator, Options, Output, Rk4, Termination};
        let (omega, a, h) = (1.5, 0.12115, 0.01);
        let states: Vec<[f64; 4]> = (0..11)
            .map(|k| [-0.2 + 0.04 * k as f64, 0.05, 0.01, 0.0])
            .collect();
        let batch = escape_times(omega, a, Variant::AsPrinted, &states, h, 300.0).unwrap();
        let car =
            QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted).unwrap();
        let event = [escape_event(presets::PAPER.a3, 2.0).unwrap()];
        let mut escaped = 0;
        for (s, b) in states.iter().zip(&batch) {
            let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(h))
                .solve_with_events(
                    &car,
                    0.0,
                    *s,
                    300.0,
                    Output::None,
                    &event,
                    &mut |_: f64, _: &[f64; 4]| {},
                )
                .unwrap();
            match (sol.termination, b) {
                (Termination::Event { .. }, Some(tb)) => {
                    assert!(
                        sol.t <= *tb + 1e-9 && sol.t > tb - h - 1e-9,
                        "{} vs {tb}",
                        sol.t
                    );
                    escaped += 1;
                }
                (Termination::Event { .. }, None) => panic!("scalar escaped at {}", sol.t),
                (_, Some(tb)) => panic!("batch escaped at {tb}, scalar not"),
                _ => {}
            }
        }
        assert!(escaped > 0, "no state escaped: the test checks nothing");
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(escape_times(1.5, 0.1, Variant::AsPrinted, &[[0.0; 4]], 0.0, 10.0).is_err());
        assert!(basin(1.5, 0.1, Variant::AsPrinted, &[], &[0.0], 0.01, 10.0).is_err());
        assert!(basin(1.5, 0.1, Variant::AsPrinted, &[2.0], &[2.0], 0.01, 10.0).is_err());
    }
}
