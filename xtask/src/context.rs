//! What every item shares: the run's [`Context`] (output folder, quick mode, provenance and
//! the table writer), the paper's points and variants, and the simulated windows. Items depend
//! on this module; the registry in `reproduce.rs` depends on the items, never the reverse.

use roadchaos_bifurcation::{Forced, ForcingParameter, forced_family};
use std::path::PathBuf;
use std::time::Instant;

use roadchaos_escape::{Sampling, Simulation, Solver, SweepPoint, simulate};
use roadchaos_model::{Harmonic, QuarterCar, QuarterCarOscillator, Variant, presets};
use serde_json::{Value, json};

pub use roadchaos_files::write_json;

use crate::error::{Error, Result};
use crate::output::Csv;

/// Settings shared by the items of one run.
pub struct Context {
    /// Output folder.
    pub out: PathBuf,
    /// Reduced sizes.
    pub quick: bool,
    /// Sweeps without early stopping (`--full-length`).
    pub full_length: bool,
    /// The git revision, for the sidecars.
    pub revision: String,
    /// The classes from rest over (ω, a) of the printed model, once the item `boundary` has
    /// swept them: the item `bifurcation` draws its curves over them.
    pub classes_from_rest: std::cell::OnceCell<Vec<SweepPoint>>,
}

impl Context {
    /// Writes `csv` as `<out>/<item>/<name>.csv` with a sidecar holding the common provenance
    /// fields and `details`; returns both paths.
    pub fn write_table(
        &self,
        item: &str,
        name: &str,
        csv: &Csv,
        started: Instant,
        details: Value,
    ) -> Result<Vec<PathBuf>> {
        let base = self.out.join(item).join(name);
        let csv_path = base.with_extension("csv");
        csv.write(&csv_path)?;
        let json_path = base.with_extension("json");
        let sidecar = json!({
            "generated_by": "cargo xtask reproduce",
            "item": item,
            "git_revision": self.revision,
            "wall_time_s": started.elapsed().as_secs_f64(),
            "quick": self.quick,
            "rows": csv.rows(),
            "details": details,
        });
        write_json(&json_path, &sidecar)?;
        let mut files = vec![csv_path, json_path];
        files.extend(crate::plot::draw(&self.out.join(item), name, &csv.values)?);
        Ok(files)
    }
}

/// The paper's two points of Fig. 4 with their file labels.
pub const POINTS: [(&str, Harmonic); 2] =
    [("point1", presets::POINT_1), ("point2", presets::POINT_2)];
pub const VARIANTS: [(&str, Variant); 2] = [
    ("as_printed", Variant::AsPrinted),
    ("derived", Variant::Derived),
];

/// Tolerances of the reproduction runs (DOP853).
pub const RTOL: f64 = 1e-10;
/// Absolute tolerance of the reproduction runs.
pub const ATOL: f64 = 1e-12;

/// The simulated windows of Figs 5-6: from rest, transient discarded, then sampled every δt.
pub struct Window {
    /// Transient left out (dimensionless time).
    pub discard: f64,
    /// Length recorded after it.
    pub record: f64,
}

impl Context {
    /// The simulated window of Figs 5-6.
    pub fn window(&self) -> Window {
        if self.quick {
            Window {
                discard: 100.0,
                record: 50.0,
            }
        } else {
            Window {
                discard: 100.0,
                record: 200.0,
            }
        }
    }
}

/// A sampled run of the quarter car: `(τ, [y, v, x2, ẋ2])` on the δt grid inside the window,
/// and whether and when it escaped.
pub type Sampled = Simulation<4>;

/// The paper's model from rest (`[0; 4]` at τ = 0), sampled every δt inside `window`.
pub fn simulate_rest(road: Harmonic, variant: Variant, window: &Window) -> Result<Sampled> {
    simulate_from(road, variant, [0.0; 4], window)
}

/// A `k × k` grid of initial sprung-mass states `(y0, v0)` in `[−half, half]²`, the unsprung mass
/// at rest: `[y0, v0, 0, 0]`, `y0` outer.
pub fn sprung_grid(k: usize, half: f64) -> Vec<[f64; 4]> {
    let at = |i: usize| -half + 2.0 * half * i as f64 / (k - 1) as f64;
    (0..k)
        .flat_map(|i| (0..k).map(move |j| [at(i), at(j), 0.0, 0.0]))
        .collect()
}

/// As [`simulate_rest`] from the state `initial` at τ = 0: DOP853 at [`RTOL`], [`ATOL`] with the
/// escape event, through `roadchaos_escape::simulate`.
pub fn simulate_from(
    road: Harmonic,
    variant: Variant,
    initial: [f64; 4],
    window: &Window,
) -> Result<Sampled> {
    let car = QuarterCarOscillator::new(presets::PAPER, variant)?;
    simulate(
        &car,
        road.omega,
        road.a,
        initial,
        &Sampling {
            discard: window.discard,
            record: window.record,
            dt: presets::SAMPLING_DT,
        },
        Solver::Dop853 {
            rtol: RTOL,
            atol: ATOL,
        },
    )
    .map_err(|e| format!("{variant:?}, a = {}: {e}", road.a))
    .map_err(Error::from)
}

/// Shooting segments per forcing period of the quarter car's periodic orbits (the items
/// `bifurcation` and `quasi_periodic`).
pub const SHOOTING_SEGMENTS: usize = 4;

/// The quarter car, Eq. 8 as printed, on the road `a cos(ω τ)`: the system the continuations
/// of the items follow.
pub fn quarter_car(a: f64, omega: f64) -> QuarterCar<Harmonic> {
    QuarterCar::new(presets::PAPER, Harmonic { a, omega }, Variant::AsPrinted)
        .expect("the paper's parameters")
}

/// The quarter car of [`quarter_car`] as a forced family in one forcing parameter.
pub fn quarter_car_family(
    parameter: ForcingParameter,
) -> Forced<impl Fn(f64) -> QuarterCar<Harmonic> + Sync, impl Fn(f64) -> f64 + Sync> {
    forced_family(parameter, |omega, a| quarter_car(a, omega))
}
