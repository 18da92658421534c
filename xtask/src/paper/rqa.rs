//! Figs 7-10 and Table 1: the escape transient, the recurrence analysis of points '1' and '2'.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_files::plot::recurrence_svg;
use roadchaos_files::recurrence_png;
use roadchaos_model::{Variant, presets, sprung_mass};
use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Settings, Threshold, recurrence_matrix, recurrence_rates, rqa,
    rqa_thresholds,
};
use serde_json::json;

use crate::context::{Context, POINTS, Window, simulate_from, sprung_grid};
use crate::error::{Error, Result};
use crate::output::{Cell, Csv, write_atomic};
use crate::plot::{Axes, Series, plot};
use roadchaos_parallel::Progress;

/// Table 1 of the paper: RR, DET, LAM, L_ENTR for '1' and '2'.
pub const PAPER_TABLE1: [[f64; 4]; 2] = [
    [0.0348, 1.0000, 0.6078, 1.3135],
    [0.0080, 0.9578, 0.4743, 1.7928],
];

/// The paper's RQA settings: m = 2 with the embedding [y, x2], ε = 0.01, w = 0, l_min = v_min = 2.
pub const EPS: f64 = 0.01;

/// How the RQA series is taken from the simulation: the transient discarded and the stride (every
/// `stride`-th sample of the δt = 0.00418 grid).
#[derive(Clone, Copy, Debug)]
pub struct Sampling {
    /// Transient discarded before the first sample (dimensionless time).
    pub transient: f64,
    /// Samples of the δt grid per RQA sample.
    pub stride: usize,
}

/// The headline sampling (documented in `docs/reproduction.md`): transient 200, by which point '1'
/// has settled on its periodic orbit (its RR moves by < 0.3 % between transients 200 and 400, by
/// 47 % between 100 and 200), and stride 5 (Δτ = 0.0209, 200 samples per forcing period): at
/// stride 1 consecutive samples lie 15-27 times closer than ε, every recurrence continues a line
/// and DET > 0.9997 for any dynamics. The stride is fitted: of strides 1-8 it is the one at which
/// DET('2') comes nearest to the printed 0.9578 (`table1_det_vs_stride.csv` shows all eight).
pub const HEADLINE_SAMPLING: Sampling = Sampling {
    transient: 200.0,
    stride: 5,
};

/// `[y, x2]` points of the first `n` samples after the transient, every `stride`-th sample of the
/// δt grid (fewer if the run escapes); `None` when the run escaped before the transient ended.
pub(crate) fn series_if_any(
    road: roadchaos_model::Harmonic,
    variant: Variant,
    initial: [f64; 4],
    n: usize,
    sampling: Sampling,
) -> Result<Option<Points>> {
    let w = Window {
        discard: sampling.transient,
        record: (n * sampling.stride) as f64 * presets::SAMPLING_DT,
    };
    let run = simulate_from(road, variant, initial, &w)?;
    if run.samples.is_empty() {
        return Ok(None);
    }
    let rows: Vec<&[f64; 4]> = run
        .samples
        .iter()
        .step_by(sampling.stride)
        .take(n)
        .map(|r| &r.1)
        .collect();
    Points::from_columns(vec![
        rows.iter().map(|r| r[0]).collect(),
        rows.iter().map(|r| r[2]).collect(),
    ])
    .map(Some)
    .map_err(Error::from)
}

/// As [`series_if_any`] with the headline sampling, an error when the run escaped during the
/// transient.
pub(crate) fn series(
    road: roadchaos_model::Harmonic,
    variant: Variant,
    initial: [f64; 4],
    n: usize,
) -> Result<Points> {
    series_if_any(road, variant, initial, n, HEADLINE_SAMPLING)?
        .ok_or_else(|| {
            format!(
                "a = {}, {variant:?}: escaped before the transient of {} ended",
                road.a, HEADLINE_SAMPLING.transient
            )
        })
        .map_err(Error::from)
}

pub(crate) fn measures(p: &Points, norm: Norm) -> Result<[f64; 4]> {
    let a = rqa(
        p,
        &Settings::new(norm, EPS, Profile::Paper),
        Engine::MatrixFree,
        &Progress::new(),
    )?;
    Ok([
        a.measures.rr,
        a.measures.det,
        a.measures.lam,
        a.measures.entr,
    ])
}

/// The headline settings of Table 1 (documented in `docs/reproduction.md`): printed Eq. 8, from
/// rest, [`HEADLINE_SAMPLING`], up to N = 10⁴ samples (209 time units, fifty forcing periods;
/// point '2' escapes at τ ≈ 279.85 and gives fewer), Euclidean norm.
pub struct Headline {
    /// Samples.
    pub n: usize,
    /// Model variant.
    pub variant: Variant,
    /// Norm.
    pub norm: Norm,
}

/// The headline configuration (`--quick`: N = 3000).
pub fn headline(ctx: &Context) -> Headline {
    headline_for(ctx.quick)
}

/// The headline configuration for a full (`quick = false`) or quick run.
pub fn headline_for(quick: bool) -> Headline {
    Headline {
        n: if quick { 3000 } else { 10_000 },
        variant: Variant::AsPrinted,
        norm: Norm::Euclidean,
    }
}

/// The headline Table 1: the CSV, the Markdown (also shown in the README) and the numbers.
pub fn table1_headline(h: &Headline) -> Result<(Csv, String, Vec<[f64; 4]>)> {
    let mut csv = Csv::new(&[
        "point",
        "samples",
        "RR [1]",
        "DET [1]",
        "LAM [1]",
        "L_ENTR [1]",
        "RR_paper [1]",
        "DET_paper [1]",
        "LAM_paper [1]",
        "L_ENTR_paper [1]",
    ]);
    let mut md = String::from(
        "| point | samples | RR | DET | LAM | L_ENTR |\n| --- | --- | --- | --- | --- | --- |\n",
    );
    let mut ours = Vec::new();
    for (k, (label, road)) in POINTS.iter().enumerate() {
        let p = series(*road, h.variant, [0.0; 4], h.n)?;
        let m = measures(&p, h.norm)?;
        let paper = PAPER_TABLE1[k];
        csv.cells(&[
            Cell::Label(label),
            Cell::Int(p.len() as i64),
            Cell::Float(m[0]),
            Cell::Float(m[1]),
            Cell::Float(m[2]),
            Cell::Float(m[3]),
            Cell::Float(paper[0]),
            Cell::Float(paper[1]),
            Cell::Float(paper[2]),
            Cell::Float(paper[3]),
        ]);
        md.push_str(&format!(
            "| '{}' ({label}) | {} | {:.4} (paper {:.4}) | {:.4} (paper {:.4}) | {:.4} (paper {:.4}) | {:.4} (paper {:.4}) |\n",
            k + 1, p.len(), m[0], paper[0], m[1], paper[1], m[2], paper[2], m[3], paper[3]
        ));
        ours.push(m);
    }
    Ok((csv, md, ours))
}

/// Fig. 7: the long transient of point '2' that ends in escape, from rest, up to the escape event;
/// and the distribution of escape times over a grid of initial conditions near the well bottom.
pub fn fig7(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let road = presets::POINT_2;
    let horizon = if ctx.quick { 2000.0 } else { 20_000.0 };
    let run = simulate_from(
        road,
        Variant::AsPrinted,
        [0.0; 4],
        &Window {
            discard: 0.0,
            record: horizon,
        },
    )?;
    let mut ts = Csv::new(&["tau [A1 t]", "x1 [units of a]", "dx1/dtau [units of a]"]);
    let mut portrait = Vec::with_capacity(run.samples.len());
    for (tau, s) in &run.samples {
        let (x1, v1) = sprung_mass(s);
        ts.row(&[*tau, x1, v1]);
        portrait.push((x1, v1));
    }
    let mut files = ctx.write_table("fig7", "fig7_escape_series", &ts, t, json!({
        "variant": "AsPrinted", "road": { "a": road.a, "omega": road.omega }, "initial_condition": [0.0, 0.0, 0.0, 0.0],
        "escape_event": "|y| rises through 2 y_s", "escaped_at_tau": run.escaped_at, "paper_interval": 3844.25,
        "note": "the paper's 3844.25 is one draw of the escape-time distribution (fig7_escape_times)",
    }))?;
    // Fig. 7b: the phase portrait of the same transient
    let path = ctx.out.join("fig7").join("fig7_escape_phase.svg");
    plot(
        &path,
        &Axes {
            title: "Fig. 7b: phase portrait of point '2' up to escape",
            x: "x₁ [units of a]",
            y: "dx₁/dτ [units of a]",
            log_x: false,
            log_y: false,
        },
        &[Series {
            label: "",
            points: crate::plot::thin(portrait, 20_000),
            dots: false,
        }],
    )?;
    files.push(path);
    // escape times over initial displacements and velocities of the sprung mass
    let t = Instant::now();
    let k = if ctx.quick { 3 } else { 8 };
    let grid = sprung_grid(k, 0.1);
    let mut csv = Csv::new(&["y0 [units of a]", "v0 [units of a]", "escape_time [A1 t]"]);
    let mut escaped = Vec::new();
    for ic in &grid {
        let r = simulate_from(
            road,
            Variant::AsPrinted,
            *ic,
            &Window {
                discard: horizon,
                record: 0.0,
            },
        )?;
        escaped.extend(r.escaped_at);
        csv.cells(&[Cell::Float(ic[0]), Cell::Float(ic[1]), r.escaped_at.into()]);
    }
    escaped.sort_by(f64::total_cmp);
    let median = escaped.get(escaped.len() / 2).copied();
    // their distribution: the fraction of the grid escaped by each time
    let path = ctx.out.join("fig7").join("fig7_escape_times.svg");
    let cdf: Vec<(f64, f64)> = escaped
        .iter()
        .enumerate()
        .map(|(i, &te)| (te, (i + 1) as f64 / grid.len() as f64))
        .collect();
    plot(
        &path,
        &Axes {
            title: "Escape times of point '2' from a grid of initial states",
            x: "escape time τ",
            y: "fraction escaped",
            log_x: true,
            log_y: false,
        },
        &[
            Series {
                label: "fraction of the grid escaped by τ",
                points: cdf,
                dots: true,
            },
            Series {
                label: "the paper's interval 3844.25",
                points: vec![(3844.25, 0.0), (3844.25, 1.0)],
                dots: false,
            },
        ],
    )?;
    files.push(path);
    files.extend(ctx.write_table("fig7", "fig7_escape_times", &csv, t, json!({
        "grid": format!("{k}×{k} initial (y0, v0) in [-0.1, 0.1]², x2 = dx2 = 0"), "horizon": horizon,
        "escaped": escaped.len(), "of": grid.len(), "median_escape_tau": median,
        "min": escaped.first(), "max": escaped.last(), "paper_interval": 3844.25,
    }))?);
    Ok(files)
}

/// Fig. 8: the ε-neighbourhood of one reference point on the embedded trajectory of point '1'.
pub fn fig8(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let n = 2000;
    let p = series(presets::POINT_1, Variant::AsPrinted, [0.0; 4], n)?;
    let r = n / 2;
    let reference = p.point(r);
    // neighbours as the RQA counts them: column r of the recurrence matrix
    let (m, _) = recurrence_matrix(&p, &Settings::new(Norm::Euclidean, EPS, Profile::Paper))?;
    let mut csv = Csv::new(&[
        "i",
        "y [units of a]",
        "x2 [units of a]",
        "distance_to_reference [units of a]",
        "point",
    ]);
    let mut neighbours = 0;
    let mut groups: [Vec<(f64, f64)>; 3] = Default::default();
    for i in 0..p.len() {
        let d = Norm::Euclidean.distance(&p.point(i), &reference);
        let nb = m.get(i, r);
        neighbours += usize::from(nb && i != r);
        let (kind, group) = match (i == r, nb) {
            (true, _) => ("reference", 2),
            (false, true) => ("neighbour", 1),
            (false, false) => ("trajectory", 0),
        };
        groups[group].push((p.coord(0)[i], p.coord(1)[i]));
        csv.cells(&[
            Cell::Int(i as i64),
            Cell::Float(p.coord(0)[i]),
            Cell::Float(p.coord(1)[i]),
            Cell::Float(d),
            Cell::Label(kind),
        ]);
    }
    let mut files = ctx.write_table("fig8", "fig8_neighbourhood", &csv, t, json!({ "reference_index": r, "epsilon": EPS, "neighbours": neighbours, "embedding": "[y, x2]", "series": "point '1', printed Eq. 8, from rest", "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "columns": { "point": "reference (the point whose neighbourhood is drawn), neighbour (within eps of it: column reference_index of the recurrence matrix), trajectory (the rest)" } }))?;
    // the ε circle around the reference point
    let (cy, cx2) = (p.coord(0)[r], p.coord(1)[r]);
    let circle: Vec<(f64, f64)> = (0..=256)
        .map(|k| {
            let th = std::f64::consts::TAU * k as f64 / 256.0;
            (cy + EPS * th.cos(), cx2 + EPS * th.sin())
        })
        .collect();
    let path = ctx.out.join("fig8").join("fig8_neighbourhood.svg");
    let [trajectory, near, centre] = groups;
    plot(
        &path,
        &Axes {
            title: "Fig. 8: ε-neighbourhood on the embedded trajectory",
            x: "y [units of a]",
            y: "x₂ [units of a]",
            log_x: false,
            log_y: false,
        },
        &[
            Series {
                label: "trajectory of point '1'",
                points: trajectory,
                dots: true,
            },
            Series {
                label: "within ε of the reference",
                points: near,
                dots: true,
            },
            Series {
                label: "reference point",
                points: centre,
                dots: true,
            },
            Series {
                label: &format!("ε = {EPS} around it"),
                points: circle,
                dots: false,
            },
        ],
    )?;
    files.push(path);
    Ok(files)
}

/// Fig. 9: recurrence plots of '1' and '2' at ε = 0.01 (PNG at one pixel per cell, SVG with
/// axes, and the recurrent pairs).
pub fn fig9(ctx: &Context) -> Result<Vec<PathBuf>> {
    let n = if ctx.quick { 1000 } else { 3000 };
    let mut files = Vec::new();
    for (label, road) in POINTS {
        let t = Instant::now();
        let p = series(road, Variant::AsPrinted, [0.0; 4], n)?;
        let s = Settings::new(Norm::Euclidean, EPS, Profile::Paper);
        let (m, _) = recurrence_matrix(&p, &s)?;
        let png = ctx.out.join("fig9").join(format!("fig9_{label}.png"));
        write_atomic(&png, &recurrence_png(&m, p.len())?)?;
        files.push(png);
        // the same plot with axes and title, reduced by density to at most 600 pixels a side
        let title = format!(
            "Fig. 9: point '{}', ε = {EPS}, N = {}",
            &label[label.len() - 1..],
            p.len()
        );
        let axes = Axes {
            title: &title,
            x: "sample j (every 5th of δt = 0.00418)",
            y: "sample i",
            log_x: false,
            log_y: false,
        };
        let svg = ctx.out.join("fig9").join(format!("fig9_{label}.svg"));
        write_atomic(&svg, recurrence_svg(&m, 600, &axes)?.as_bytes())?;
        files.push(svg);
        let mut csv = Csv::new(&["i", "j"]);
        for j in 0..m.cols() {
            for i in 0..m.rows() {
                if m.get(i, j) {
                    csv.cells(&[Cell::Int(i as i64), Cell::Int(j as i64)]);
                }
            }
        }
        files.extend(ctx.write_table("fig9", &format!("fig9_{label}_pairs"), &csv, t, json!({ "samples": n, "samples_used": p.len(), "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "epsilon": EPS, "embedding": "[y, x2]", "recurrent_pairs": m.count() }))?);
    }
    Ok(files)
}

/// Fig. 10: RR versus ε for '1' and '2', one pass each over the pair distances.
pub fn fig10(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let h = headline(ctx);
    let eps: Vec<f64> = (0..=40)
        .map(|k| 1e-4 * 10f64.powf(k as f64 / 20.0))
        .collect();
    let mut curves = Vec::new();
    for (_, road) in POINTS {
        let p = series(road, h.variant, [0.0; 4], h.n)?;
        curves.push(recurrence_rates(
            &p,
            h.norm,
            &eps,
            &Profile::Paper.conventions(),
            &Progress::new(),
        )?);
    }
    let mut csv = Csv::new(&["epsilon [units of a]", "RR_point1 [1]", "RR_point2 [1]"]);
    for (i, e) in eps.iter().enumerate() {
        csv.row(&[*e, curves[0][i], curves[1][i]]);
    }
    let mut files = ctx.write_table("fig10", "fig10_rr_vs_eps", &csv, t, json!({ "samples": h.n, "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "norm": format!("{:?}", h.norm), "profile": "paper", "eps_range": [1e-4, 1e-2] }))?;
    files.extend(measures_vs_eps(ctx, &h)?);
    Ok(files)
}

/// Table 1's measures of '1' and '2' at 16 thresholds `ε = 10^(k/10) · 0.01`, `k = −7, …, 8`
/// (the paper's ε the eighth), from one sweep over the pairs per point.
fn measures_vs_eps(ctx: &Context, h: &Headline) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let eps: Vec<f64> = (-7..=8)
        .map(|k| 10f64.powf(f64::from(k) / 10.0) * EPS)
        .collect();
    let grid: Vec<Threshold> = eps.iter().map(|&e| Threshold::Fixed(e)).collect();
    let mut per_point = Vec::new();
    for (_, road) in POINTS {
        let p = series(road, h.variant, [0.0; 4], h.n)?;
        let conv = Profile::Paper.conventions();
        per_point.push(rqa_thresholds(&p, h.norm, &conv, &grid, &Progress::new())?);
    }
    let mut csv = Csv::new(&[
        "epsilon [units of a]",
        "RR_point1 [1]",
        "DET_point1 [1]",
        "LAM_point1 [1]",
        "L_ENTR_point1 [1]",
        "RR_point2 [1]",
        "DET_point2 [1]",
        "LAM_point2 [1]",
        "L_ENTR_point2 [1]",
    ]);
    for (k, &e) in eps.iter().enumerate() {
        let mut row = vec![e];
        for analyses in &per_point {
            let m = &analyses[k].measures;
            row.extend([m.rr, m.det, m.lam, m.entr]);
        }
        csv.row(&row);
    }
    ctx.write_table("fig10", "fig10_measures_vs_eps", &csv, t, json!({ "samples": h.n, "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "norm": format!("{:?}", h.norm), "profile": "paper", "thresholds": eps.len(), "eps_range": [eps[0], eps[eps.len() - 1]], "one_sweep_per_point": true }))
}
