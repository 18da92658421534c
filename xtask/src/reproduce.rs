//! `cargo xtask reproduce`: each item regenerates one figure or table of the paper as CSV files
//! with JSON sidecars (parameters, solver, initial conditions, git revision, wall time).

use std::path::{Path, PathBuf};
use std::time::Instant;

use roadchaos_model::{Harmonic, QuarterCar, Variant, escape_event, presets, sprung_mass};
use roadchaos_ode::{Dop853, Integrator, Options, Output, Termination};
use serde_json::{Value, json};

use crate::output::{Csv, write_atomic};

/// What `reproduce` was asked to do.
pub struct Config {
    /// Reduced sizes.
    pub quick: bool,
    /// Output folder.
    pub out: PathBuf,
    /// Only these items.
    pub only: Option<Vec<String>>,
    /// Also the items beyond the paper.
    pub extended: bool,
}

/// One reproducible item of the paper.
pub struct Item {
    /// Name used by `--only`.
    pub name: &'static str,
    /// Beyond the paper: run with `--extended` (or when named in `--only`).
    pub extended: bool,
    /// One line on what it makes.
    pub what: &'static str,
    run: fn(&Context) -> Result<Vec<PathBuf>, String>,
}

/// Every item, in the paper's order.
pub const ITEMS: &[Item] = &[
    Item {
        name: "fig2",
        extended: false,
        what: "potential V(y) for several A3 and the heteroclinic orbits (derived and as printed)",
        run: crate::melnikov_items::fig2,
    },
    Item {
        name: "fig3",
        extended: false,
        what: "computed stable/unstable manifolds and their splitting vs the Melnikov prediction",
        run: crate::melnikov_items::fig3,
    },
    Item {
        name: "fig4",
        extended: false,
        what: "critical amplitude curves: Eq. 18 as printed and corrected, omega in (0, 5], zoom",
        run: crate::melnikov_items::fig4,
    },
    Item {
        name: "fig5",
        extended: false,
        what: "time series of the sprung-mass displacement x1 for points '1' and '2', δt = 0.00418",
        run: fig5,
    },
    Item {
        name: "fig6",
        extended: false,
        what: "phase portraits (x1, dx1/dτ) for points '1' and '2'",
        run: fig6,
    },
    Item {
        name: "fig7",
        extended: false,
        what: "the transient of point '2' up to escape, and escape times over initial conditions",
        run: crate::rqa_items::fig7,
    },
    Item {
        name: "fig8",
        extended: false,
        what: "the ε-neighbourhood of a reference point on the embedded trajectory [y, x2]",
        run: crate::rqa_items::fig8,
    },
    Item {
        name: "fig9",
        extended: false,
        what: "recurrence plots of '1' and '2' at ε = 0.01 (PNG and recurrent pairs)",
        run: crate::rqa_items::fig9,
    },
    Item {
        name: "fig10",
        extended: false,
        what: "recurrence rate versus ε for '1' and '2'",
        run: crate::rqa_items::fig10,
    },
    Item {
        name: "table1",
        extended: false,
        what: "RR, DET, LAM, L_ENTR of '1' and '2' beside the paper's, and their sensitivity",
        run: crate::rqa_items::table1,
    },
    Item {
        name: "escape_stats",
        extended: true,
        what: "beyond: escape-time survival and escape rate of point '2' over initial states",
        run: crate::extended::escape_stats,
    },
    Item {
        name: "basin",
        extended: true,
        what: "beyond: basin erosion at omega = 1.5, the global integrity measure versus a",
        run: crate::extended::basin,
    },
    Item {
        name: "windowed",
        extended: true,
        what: "beyond: windowed RQA along the escape transient of point '2'",
        run: crate::extended::windowed,
    },
    Item {
        name: "boundary",
        extended: true,
        what: "beyond: chaos map over (omega, a) and the simulated chaos/escape boundary beside the Melnikov curves",
        run: crate::extended::boundary,
    },
];

/// Settings shared by the items of one run.
pub struct Context {
    /// Output folder.
    pub out: PathBuf,
    /// Reduced sizes.
    pub quick: bool,
    revision: String,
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
    ) -> Result<Vec<PathBuf>, String> {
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

pub fn run(cfg: &Config) -> Result<(), String> {
    if let Some(only) = &cfg.only {
        for name in only {
            if !ITEMS.iter().any(|i| i.name == name) {
                let known: Vec<_> = ITEMS.iter().map(|i| i.name).collect();
                return Err(format!(
                    "unknown item {name:?}; known: {}",
                    known.join(", ")
                ));
            }
        }
    }
    let ctx = Context {
        out: cfg.out.clone(),
        quick: cfg.quick,
        revision: git_revision(),
    };
    let start = Instant::now();
    let mut summary = Vec::new();
    for item in ITEMS {
        if cfg.only.is_none() && item.extended && !cfg.extended {
            continue;
        }
        if cfg
            .only
            .as_ref()
            .is_some_and(|o| !o.iter().any(|n| n == item.name))
        {
            continue;
        }
        let t = Instant::now();
        let spinner = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
            let s = indicatif::ProgressBar::new_spinner();
            s.set_message(format!("{:<6} {}", item.name, item.what));
            s.enable_steady_tick(std::time::Duration::from_millis(120));
            s
        });
        if spinner.is_none() {
            eprintln!("{:<6} {} ...", item.name, item.what);
        }
        let files = (item.run)(&ctx)?;
        if let Some(s) = spinner {
            s.finish_with_message(format!(
                "{:<6} done in {:.2} s",
                item.name,
                t.elapsed().as_secs_f64()
            ));
        }
        summary.push((item.name, t.elapsed().as_secs_f64(), files));
    }
    let out = ctx.out.as_path();
    let manifest: Vec<Value> = summary
        .iter()
        .flat_map(|(name, _, files)| {
            files.iter().map(move |f| {
                json!({ "item": name, "file": f.strip_prefix(out).unwrap_or(f).to_string_lossy() })
            })
        })
        .collect();
    write_json(
        &ctx.out.join("manifest.json"),
        &json!({ "generated_by": "cargo xtask reproduce", "files": manifest }),
    )?;
    crate::report::write(&ctx.out)?;
    println!(
        "\nwrote to {} (report: {}):",
        ctx.out.display(),
        ctx.out.join("REPORT.md").display()
    );
    for (name, secs, files) in &summary {
        println!("  {name:<6} {secs:>7.2} s");
        for f in files {
            println!("         {}", f.display());
        }
    }
    println!(
        "total {:.2} s{}",
        start.elapsed().as_secs_f64(),
        if cfg.quick { " (--quick)" } else { "" }
    );
    Ok(())
}

fn git_revision() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_else(|| "unknown".into())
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
    fn window(&self) -> Window {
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

/// A sampled run of the quarter car: `[τ, state]` rows on the δt grid inside the window, and
/// whether and when it escaped.
pub struct Sampled {
    /// `(τ, [y, v, x2, ẋ2])` on the δt grid inside the window.
    pub rows: Vec<(f64, [f64; 4])>,
    /// Escape time, if the run escaped.
    pub escaped_at: Option<f64>,
    /// Accepted steps.
    pub steps: u64,
}

/// The paper's model from rest (`[0; 4]` at τ = 0), sampled every δt inside `window`.
pub fn simulate(road: Harmonic, variant: Variant, window: &Window) -> Result<Sampled, String> {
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

/// As [`simulate`] from the state `initial` at τ = 0.
pub fn simulate_from(
    road: Harmonic,
    variant: Variant,
    initial: [f64; 4],
    window: &Window,
) -> Result<Sampled, String> {
    let car = QuarterCar::new(presets::PAPER, road, variant).map_err(|e| e.to_string())?;
    let escape = [escape_event(presets::PAPER.a3, 2.0).map_err(|e| e.to_string())?];
    let mut rows = Vec::new();
    let discard = window.discard;
    let sol = Integrator::new(Dop853::new(), Options::default().rtol(RTOL).atol(ATOL))
        .solve_with_events(
            &car,
            0.0,
            initial,
            window.discard + window.record,
            Output::Grid {
                dt: presets::SAMPLING_DT,
            },
            &escape,
            &mut |t: f64, s: &[f64; 4]| {
                if t >= discard {
                    rows.push((t, *s));
                }
            },
        )
        .map_err(|e| format!("{variant:?}, a = {}: {e}", road.a))?;
    Ok(Sampled {
        rows,
        escaped_at: matches!(sol.termination, Termination::Event { .. }).then_some(sol.t),
        steps: sol.stats.accepted,
    })
}

fn sidecar(
    ctx: &Context,
    item: &str,
    road: Harmonic,
    variant: Variant,
    run: &Sampled,
    wall: f64,
    columns: Value,
) -> Value {
    let p = presets::PAPER;
    let w = ctx.window();
    json!({
        "generated_by": "cargo xtask reproduce",
        "item": item,
        "git_revision": ctx.revision,
        "wall_time_s": wall,
        "quick": ctx.quick,
        "model": {
            "equations": "Eqs 7-8 with epsilon = 1, state [y, v, x2, dx2/dtau], time tau = A1 t",
            "variant": format!("{variant:?}"),
            "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio,
            "road": { "profile": "x0 = a cos(omega tau)", "a": road.a, "omega": road.omega },
        },
        "initial_condition": { "tau0": 0.0, "state": [0.0, 0.0, 0.0, 0.0], "note": "at rest at the well bottom; the paper gives none" },
        "window": { "discarded_transient": w.discard, "recorded": w.record, "sampling_dt": presets::SAMPLING_DT },
        "solver": { "method": "DOP853", "rtol": RTOL, "atol": ATOL, "accepted_steps": run.steps, "output": "dense output on the sampling grid" },
        "escape": { "event": "|y| rises through 2 y_s, y_s = 1/sqrt(-A3)", "escaped_at_tau": run.escaped_at },
        "samples": run.rows.len(),
        "columns": columns,
    })
}

fn write_json(path: &Path, value: &Value) -> Result<(), String> {
    let mut text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    text.push('\n');
    write_atomic(path, text.as_bytes())
}

/// Shared body of Figs 5 and 6: one CSV per point and variant with the columns `columns`,
/// filled by `row` from `(τ, state)`.
fn sampled_figure(
    ctx: &Context,
    item: &str,
    header: &[&str],
    columns: Value,
    row: fn(f64, &[f64; 4]) -> Vec<f64>,
) -> Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    for (label, road) in POINTS {
        for (vlabel, variant) in VARIANTS {
            let t = Instant::now();
            let run = simulate(road, variant, &ctx.window())?;
            let mut csv = Csv::new(header);
            for (tau, s) in &run.rows {
                csv.row(&row(*tau, s));
            }
            let base = ctx.out.join(item).join(format!("{item}_{label}_{vlabel}"));
            let csv_path = base.with_extension("csv");
            csv.write(&csv_path)?;
            let json_path = base.with_extension("json");
            write_json(
                &json_path,
                &sidecar(
                    ctx,
                    item,
                    road,
                    variant,
                    &run,
                    t.elapsed().as_secs_f64(),
                    columns.clone(),
                ),
            )?;
            if let Some(te) = run.escaped_at {
                eprintln!(
                    "       {label} {vlabel}: escaped at τ = {te:.2} ({} samples)",
                    csv.rows()
                );
            }
            files.push(csv_path);
            files.push(json_path);
            let name = format!("{item}_{label}_{vlabel}");
            files.extend(crate::plot::draw(&ctx.out.join(item), &name, &csv.values)?);
        }
    }
    Ok(files)
}

fn fig5(ctx: &Context) -> Result<Vec<PathBuf>, String> {
    sampled_figure(
        ctx,
        "fig5",
        &["tau [A1 t]", "x1 [units of a]"],
        json!({ "tau [A1 t]": "dimensionless time", "x1 [units of a]": "sprung-mass displacement x1 = y + x2, in the length unit of the road amplitude a" }),
        |tau, s| vec![tau, sprung_mass(s).0],
    )
}

fn fig6(ctx: &Context) -> Result<Vec<PathBuf>, String> {
    sampled_figure(
        ctx,
        "fig6",
        &["x1 [units of a]", "dx1/dtau [units of a]"],
        json!({ "x1 [units of a]": "sprung-mass displacement", "dx1/dtau [units of a]": "sprung-mass velocity dx1/dtau = v + dx2/dtau" }),
        |_, s| {
            let (x1, v1) = sprung_mass(s);
            vec![x1, v1]
        },
    )
}

/// Checks a reproduction folder: every file named in `manifest.json` exists; each CSV has a
/// header and at least one row, every row with the header's number of fields, all numbers;
/// each JSON file parses.
pub fn verify(dir: &Path) -> Result<(), String> {
    let read = |p: &Path| std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()));
    let manifest: Value = serde_json::from_str(&read(&dir.join("manifest.json"))?)
        .map_err(|e| format!("manifest.json: {e}"))?;
    let files = manifest["files"]
        .as_array()
        .ok_or("manifest.json has no file list")?;
    if files.is_empty() {
        return Err("manifest.json lists no files".into());
    }
    for entry in files {
        let rel = entry["file"]
            .as_str()
            .ok_or("manifest entry without a file")?;
        let path = dir.join(rel);
        let ext = path.extension().and_then(|e| e.to_str());
        if !matches!(ext, Some("csv") | Some("json")) {
            std::fs::metadata(&path).map_err(|e| format!("{rel}: {e}"))?;
            continue;
        }
        let text = read(&path)?;
        match ext {
            Some("csv") => {
                let mut lines = text.lines();
                let header = lines.next().ok_or_else(|| format!("{rel}: empty"))?;
                let width = header.split(',').count();
                let mut rows = 0usize;
                for (i, line) in lines.enumerate() {
                    let fields: Vec<&str> = line.split(',').collect();
                    if fields.len() != width {
                        return Err(format!(
                            "{rel}: row {} has {} fields, header {width}",
                            i + 1,
                            fields.len()
                        ));
                    }
                    if let Some(bad) = fields.iter().find(|f| f.parse::<f64>().is_err()) {
                        return Err(format!("{rel}: row {}: {bad:?} is not a number", i + 1));
                    }
                    rows += 1;
                }
                if rows == 0 {
                    return Err(format!("{rel}: no data rows"));
                }
            }
            Some("json") => {
                serde_json::from_str::<Value>(&text).map_err(|e| format!("{rel}: {e}"))?;
            }
            _ => {}
        }
    }
    println!("{}: {} files verified", dir.display(), files.len());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("roadchaos-xtask-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    /// Two quick runs write byte-identical CSV files, and the folder verifies.
    #[test]
    fn quick_reproduction_is_deterministic_and_verifies() {
        let (a, b) = (tmp("a"), tmp("b"));
        for out in [&a, &b] {
            run(&Config {
                quick: true,
                out: out.clone(),
                only: None,
                extended: false,
            })
            .unwrap();
        }
        verify(&a).unwrap();
        let manifest: Value =
            serde_json::from_str(&std::fs::read_to_string(a.join("manifest.json")).unwrap())
                .unwrap();
        let mut csvs = 0;
        for entry in manifest["files"].as_array().unwrap() {
            let rel = entry["file"].as_str().unwrap();
            if rel.ends_with(".csv") {
                assert_eq!(
                    std::fs::read(a.join(rel)).unwrap(),
                    std::fs::read(b.join(rel)).unwrap(),
                    "{rel}"
                );
                csvs += 1;
            }
        }
        assert_eq!(csvs, 8 + 3 + 4 + 3 + 2 + 1 + 2 + 1 + 3);
        for d in [a, b] {
            let _ = std::fs::remove_dir_all(d);
        }
    }

    /// The README's Table 1 and the committed Fig. 4a are what the code computes now.
    #[test]
    fn committed_outputs_are_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        let (_, md, _) =
            crate::rqa_items::table1_headline(&crate::rqa_items::headline_for(false)).unwrap();
        assert!(
            readme.contains(&format!("<!-- table1 -->\n{md}<!-- /table1 -->")),
            "README Table 1 is stale:\n{md}"
        );
        let out = tmp("fig4");
        run(&Config {
            quick: false,
            out: out.clone(),
            only: Some(vec!["fig4".into()]),
            extended: false,
        })
        .unwrap();
        let fresh = std::fs::read(out.join("fig4/fig4a_critical_curves.svg")).unwrap();
        let committed = std::fs::read(root.join("docs/figures/fig4a_critical_curves.svg")).unwrap();
        assert!(
            fresh == committed,
            "docs/figures/fig4a_critical_curves.svg is stale: copy it from {}",
            out.display()
        );
        let _ = std::fs::remove_dir_all(out);
    }

    #[test]
    fn unknown_items_are_refused() {
        let err = run(&Config {
            quick: true,
            out: tmp("c"),
            only: Some(vec!["fig99".into()]),
            extended: false,
        })
        .unwrap_err();
        assert!(err.contains("fig99") && err.contains("fig5"), "{err}");
    }
}
