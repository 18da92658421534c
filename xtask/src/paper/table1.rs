//! Table 1: RR, DET, LAM and L_ENTR of points '1' and '2' at the headline settings beside the
//! paper's, DET against the sampling stride, and the sensitivity to every setting the paper
//! leaves open.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_model::{Variant, presets};
use roadchaos_rqa::{Norm, Points};
use serde_json::{Value, json};

use crate::context::{Context, POINTS};
use crate::error::Result;
use crate::output::{Cell, Csv, write_atomic};
use crate::paper::rqa::{
    EPS, HEADLINE_SAMPLING, Headline, PAPER_TABLE1, Sampling, headline, measures, series_if_any,
    table1_headline,
};

/// The columns of the sensitivity table.
const SENSITIVITY_COLUMNS: [&str; 14] = [
    "point",
    "N",
    "stride [samples]",
    "scaling",
    "norm",
    "variant",
    "initial",
    "transient [A1 t]",
    "samples_used",
    "RR [1]",
    "DET [1]",
    "LAM [1]",
    "L_ENTR [1]",
    "max_relative_difference_to_paper [1]",
];

/// Table 1 and its sensitivity to the unstated N, norm, model variant and initial condition.
pub fn table1(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let h = headline(ctx);
    let mut files = Vec::new();
    let (csv, md, ours) = table1_headline(&h)?;
    let used: Vec<usize> = csv.values.iter().map(|r| r[1] as usize).collect();
    let details = json!({
        "settings": { "embedding": "[y, x2] (m = 2)", "epsilon": EPS, "norm": format!("{:?}", h.norm), "profile": "paper (w = 0, l_min = v_min = 2, RR = ΣR/N², ≤)" },
        "series": { "variant": format!("{:?}", h.variant), "initial_condition": [0.0, 0.0, 0.0, 0.0], "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "samples": h.n, "samples_used": used, "sampling_dt": presets::SAMPLING_DT },
        "why_these": "the paper states neither N, nor the transient, nor the RQA sampling, nor initial conditions, nor the norm; transient 200: point '1' has settled (RR moves < 0.3 % to transient 400); stride 5: at stride 1 consecutive samples lie 15-27 times closer than eps and DET > 0.9997 for both points; stride 5 is fitted, the one of strides 1-8 at which DET('2') comes nearest to the printed 0.9578 (table1_det_vs_stride.csv), so that agreement confirms nothing; the sweep reports every other setting",
    });
    files.extend(ctx.write_table("table1", "table1", &csv, t, details)?);
    let md_path = ctx.out.join("table1").join("table1.md");
    write_atomic(&md_path, md.as_bytes())?;
    files.push(md_path);

    files.extend(det_vs_stride(ctx, &h)?);
    files.extend(sensitivity(ctx, &ours)?);
    Ok(files)
}

/// DET against the stride at the headline transient, N and norm: the choice of the stride.
fn det_vs_stride(ctx: &Context, h: &Headline) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let mut csv = Csv::new(&[
        "stride [samples]",
        "DET_point1 [1]",
        "DET_point2 [1]",
        "samples_point2",
    ]);
    for stride in 1..=8 {
        let sampling = Sampling {
            transient: HEADLINE_SAMPLING.transient,
            stride,
        };
        let mut row = vec![Cell::Int(stride as i64)];
        let mut used = 0;
        for (road, variant) in POINTS.iter().map(|(_, r)| (*r, h.variant)) {
            let p = series_if_any(road, variant, [0.0; 4], h.n, sampling)?
                .ok_or("escaped during the transient")?;
            row.push(Cell::Float(measures(&p, h.norm)?[1]));
            used = p.len();
        }
        row.push(Cell::Int(used as i64));
        csv.cells(&row);
    }
    ctx.write_table("table1", "table1_det_vs_stride", &csv, t, json!({
        "transient": HEADLINE_SAMPLING.transient, "samples": h.n, "norm": format!("{:?}", h.norm), "epsilon": EPS,
        "headline_stride": HEADLINE_SAMPLING.stride,
        "why": "the headline stride is the one of 1-8 at which DET('2') comes nearest to the printed 0.9578 (a one-parameter fit to one printed number)",
    }))
}

/// Every combination of the settings the paper leaves open, each row's distance to the paper the
/// largest relative difference of its four measures; `ours` the headline's measures.
fn sensitivity(ctx: &Context, ours: &[[f64; 4]]) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let sizes: &[usize] = if ctx.quick {
        &[1000]
    } else {
        &[1000, 3000, 10_000]
    };
    let strides: &[usize] = if ctx.quick { &[1, 5] } else { &[1, 5, 10, 50] };
    let transients: &[f64] = if ctx.quick { &[200.0] } else { &[100.0, 200.0] };
    let ics: [(&str, [f64; 4]); 3] = [
        ("rest", [0.0; 4]),
        ("y0=+0.05", [0.05, 0.0, 0.0, 0.0]),
        ("y0=-0.05", [-0.05, 0.0, 0.0, 0.0]),
    ];
    let mut csv = Csv::new(&SENSITIVITY_COLUMNS);
    let mut best: Vec<Vec<(f64, String)>> = vec![Vec::new(), Vec::new()];
    let max_n = sizes.iter().max().copied().unwrap_or(1000);
    let max_stride = strides.iter().max().copied().unwrap_or(1);
    for (k, (point, road)) in POINTS.iter().enumerate() {
        for (variant_label, variant) in [
            ("as-printed", Variant::AsPrinted),
            ("derived", Variant::Derived),
        ] {
            for ((_, (ic_name, ic)), &transient) in ics
                .iter()
                .enumerate()
                .flat_map(|c| transients.iter().map(move |t| (c, t)))
            {
                let sampling = Sampling {
                    transient,
                    stride: 1,
                };
                let Some(full) = series_if_any(*road, variant, *ic, max_n * max_stride, sampling)?
                else {
                    continue; // escaped during the transient
                };
                for &stride in strides {
                    for &n in sizes {
                        let idx: Vec<usize> = (0..n)
                            .map(|q| q * stride)
                            .take_while(|&q| q < full.len())
                            .collect();
                        if idx.len() < 100 {
                            continue; // escaped before the series was long enough
                        }
                        for z in [false, true] {
                            let raw = Points::from_columns(
                                (0..2)
                                    .map(|d| idx.iter().map(|&q| full.coord(d)[q]).collect())
                                    .collect(),
                            )?;
                            let p = if z { raw.standardized() } else { raw };
                            for (norm_label, norm) in
                                [("euclidean", Norm::Euclidean), ("maximum", Norm::Maximum)]
                            {
                                let m = measures(&p, norm)?;
                                let paper = PAPER_TABLE1[k];
                                let dist = (0..4)
                                    .map(|q| ((m[q] - paper[q]) / paper[q]).abs())
                                    .fold(0.0, f64::max);
                                csv.cells(&[
                                    Cell::Label(point),
                                    Cell::Int(n as i64),
                                    Cell::Int(stride as i64),
                                    Cell::Label(if z { "z-scored" } else { "raw" }),
                                    Cell::Label(norm_label),
                                    Cell::Label(variant_label),
                                    Cell::Label(ic_name),
                                    Cell::Float(transient),
                                    Cell::Int(idx.len() as i64),
                                    Cell::Float(m[0]),
                                    Cell::Float(m[1]),
                                    Cell::Float(m[2]),
                                    Cell::Float(m[3]),
                                    Cell::Float(dist),
                                ]);
                                best[k].push((
                                    dist,
                                    format!(
                                        "N = {n}, stride {stride}, transient {transient}, {}, {norm_label}, Eq. 8 {variant_label}, {ic_name}: RR {:.4}, DET {:.4}, LAM {:.4}, L_ENTR {:.4} (max rel. diff {:.1} %)",
                                        if z { "z-scored" } else { "raw" }, m[0], m[1], m[2], m[3], 100.0 * dist
                                    ),
                                ));
                            }
                        }
                    }
                }
            }
        }
    }
    for b in &mut best {
        b.sort_by(|x, y| x.0.total_cmp(&y.0));
    }
    let closest: Value = best
        .iter()
        .map(|b| b.iter().take(3).map(|x| x.1.clone()).collect::<Vec<_>>())
        .collect::<Vec<_>>()
        .into();
    ctx.write_table(
        "table1",
        "table1_sensitivity",
        &csv,
        t,
        json!({ "closest_three_per_point": closest, "headline": ours }),
    )
}
