//! The sections on what the paper prints: Table 1 and its sensitivity, the critical amplitude
//! of Fig. 4 (Eq. 18), the escape of Fig. 7.

use std::path::Path;

use super::read::{cells, read, rel, rows};
use crate::paper::rqa::PAPER_TABLE1;

/// The model variant of a sidecar (`AsPrinted`, `Derived`) in words.
fn variant_words(variant: &str) -> &str {
    match variant {
        "AsPrinted" => "as printed",
        "Derived" => "as derived",
        other => other,
    }
}

/// Table 1 beside ours, the settings it was computed with, and its sensitivity to them.
pub(super) fn table1(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(t) = read(dir, "table1/table1.json") {
        let h = &t["details"];
        r.push_str("## Table 1\n\n");
        r.push_str(&format!("Settings: embedding {}, ε = {}, {} norm, profile {}; series: Eq. 8 {}, from rest, transient {}, up to N = {} samples (used: {}), every {}th sample of the δt = {} grid. Why: {}.\n\n",
            h["settings"]["embedding"].as_str().unwrap_or("?"), h["settings"]["epsilon"], h["settings"]["norm"].as_str().unwrap_or("?"),
            h["settings"]["profile"].as_str().unwrap_or("?"), variant_words(h["series"]["variant"].as_str().unwrap_or("?")), h["series"]["transient"],
            h["series"]["samples"], h["series"]["samples_used"], h["series"]["stride"], h["series"]["sampling_dt"], h["why_these"].as_str().unwrap_or("?")));
        r.push_str("| point | measure | paper | ours | relative difference |\n| --- | --- | --- | --- | --- |\n");
        if let Some(s) = read(dir, "table1/table1_sensitivity.json") {
            if let Some(head) = s["details"]["headline"].as_array() {
                for (k, row) in head.iter().enumerate() {
                    for (q, name) in ["RR", "DET", "LAM", "L_ENTR"].iter().enumerate() {
                        let ours = row[q].as_f64().unwrap_or(f64::NAN);
                        r.push_str(&format!(
                            "| '{}' | {name} | {:.4} | {ours:.4} | {} |\n",
                            k + 1,
                            PAPER_TABLE1[k][q],
                            rel(ours, PAPER_TABLE1[k][q])
                        ));
                    }
                }
            }
            r.push_str("\n### Sensitivity\n\nThe paper states neither N, nor the transient, the initial condition, the norm, a normalisation or a sampling stride for the RQA series. `table1/table1_sensitivity.csv` sweeps them (N, stride, z-scoring, norm, model variant, initial condition, transient). Closest settings (max relative difference over the four measures):\n\n");
            if let Some(best) = s["details"]["closest_three_per_point"].as_array() {
                for (k, list) in best.iter().enumerate() {
                    for line in list.as_array().into_iter().flatten() {
                        r.push_str(&format!("- '{}': {}\n", k + 1, line.as_str().unwrap_or("")));
                    }
                }
            }
            r.push_str(&robustness(dir));
            if let Some(table) = rows(dir, "table1/table1_det_vs_stride.csv") {
                r.push_str("DET against the stride (transient and N as in the headline; `table1/table1_det_vs_stride.csv`):\n\n| stride | DET('1') | DET('2') | samples of '2' |\n| --- | --- | --- | --- |\n");
                for v in &table {
                    if let [s, d1, d2, n2] = v[..] {
                        r.push_str(&format!("| {s} | {d1:.5} | {d2:.5} | {n2} |\n"));
                    }
                }
                r.push('\n');
            }
        }
    }
    r
}

/// What the sensitivity table says across settings: in how many the ordering of the paper holds
/// (RR, DET, LAM smaller and L_ENTR larger for '2' than for '1'), and how LAM of the raw,
/// unstrided series compares with the paper's.
fn robustness(dir: &Path) -> String {
    let Some(rows) = cells(dir, "table1/table1_sensitivity.csv") else {
        return String::new();
    };
    let num = |r: &[String], c: usize| r[c].parse::<f64>().unwrap_or(f64::NAN);
    // key: N, stride, scaling, norm, variant, initial, transient → (RR, DET, LAM, L_ENTR) per point
    let mut pairs = std::collections::BTreeMap::new();
    for r in &rows {
        let key: Vec<String> = r[1..8].to_vec();
        let point = usize::from(r[0] == "point2");
        pairs.entry(key).or_insert_with(|| [None, None])[point] =
            Some([num(r, 9), num(r, 10), num(r, 11), num(r, 12)]);
    }
    let both: Vec<([f64; 4], [f64; 4])> = pairs
        .values()
        .filter_map(|p| Some((p[0]?, p[1]?)))
        .collect();
    let count =
        |f: &dyn Fn(&[f64; 4], &[f64; 4]) -> bool| both.iter().filter(|(a, b)| f(a, b)).count();
    let best = |point: &str| {
        rows.iter()
            .filter(|r| r[0] == point)
            .map(|r| num(r, 13))
            .fold(f64::INFINITY, f64::min)
    };
    let raw_lam: Vec<f64> = rows
        .iter()
        .filter(|r| r[2] == "1" && r[3] == "raw")
        .map(|r| num(r, 11))
        .collect();
    let min_lam = raw_lam.iter().copied().fold(f64::INFINITY, f64::min);
    format!(
        "\nAcross the {} settings computed for both points: RR('2') < RR('1') in {}, DET('2') < DET('1') in {}, LAM('2') < LAM('1') in {}, L_ENTR('2') > L_ENTR('1') in {}. The raw series sampled at δt (stride 1) give LAM ≥ {:.4} in every setting (paper: 0.6078 and 0.4743): at δt = 0.00418 consecutive samples lie within ε = 0.01 of each other, so nearly every recurrence is part of a vertical line. The closest setting still misses the paper by {:.1} % (point '1') and {:.1} % (point '2') in its worst measure.\n\n",
        both.len(),
        count(&|a, b| b[0] < a[0]),
        count(&|a, b| b[1] < a[1]),
        count(&|a, b| b[2] < a[2]),
        count(&|a, b| b[3] > a[3]),
        min_lam,
        100.0 * best("point1"),
        100.0 * best("point2")
    )
}

/// Eq. 18 at ω = 1.5, as printed and corrected, and the extrema of the critical curves.
pub(super) fn critical_amplitude(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(f4) = read(dir, "fig4/fig4a_critical_curves.json") {
        let d = &f4["details"]["at_omega_1.5"];
        r.push_str("## Critical amplitude (Fig. 4, Eq. 18) at ω = 1.5\n\n| quantity | paper | ours |\n| --- | --- | --- |\n");
        r.push_str(&format!("| Eq. 18 as printed (A2 = 1) | curve between a = 0.08 and 0.12115 (Fig. 4b) | {:.4} |\n", d["eta_printed_A2_1"].as_f64().unwrap_or(f64::NAN)));
        r.push_str(&format!(
            "| Eq. 18 as printed with the caption's A2 = 1.5 | — | {:.4} (above both points) |\n",
            d["eta_printed_A2_1.5"].as_f64().unwrap_or(f64::NAN)
        ));
        r.push_str(&format!(
            "| corrected a_c (printed Eq. 8) | — | {:.3e} |\n",
            d["a_c_corrected_printed_eq8"].as_f64().unwrap_or(f64::NAN)
        ));
        r.push_str(&format!(
            "| corrected a_c (derived Eq. 8) | — | {:.3e} |\n",
            d["a_c_corrected_derived_eq8"].as_f64().unwrap_or(f64::NAN)
        ));
        r.push_str(
            "\nExtrema in [0.1, 5] (paper: maximum near ω ≈ 3.1, minimum near ω ≈ 2.2):\n\n",
        );
        if let Some(ex) = f4["details"]["extrema_in_[0.1,5]"].as_object() {
            for (k, v) in ex {
                if let Some(list) = v.as_array() {
                    let txt: Vec<String> = list
                        .iter()
                        .map(|e| {
                            format!(
                                "{} at ω = {:.3} ({:.4e})",
                                e["kind"].as_str().unwrap_or("?"),
                                e["omega"].as_f64().unwrap_or(f64::NAN),
                                e["value"].as_f64().unwrap_or(f64::NAN)
                            )
                        })
                        .collect();
                    r.push_str(&format!("- {k}: {}\n", txt.join(", ")));
                }
            }
        }
        r.push('\n');
    }
    r
}

/// The escape of point '2' (Fig. 7) and the escape times of its neighbours.
pub(super) fn escape(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(f7) = read(dir, "fig7/fig7_escape_series.json") {
        let d = &f7["details"];
        r.push_str("## Escape (Fig. 7)\n\n| quantity | paper | ours |\n| --- | --- | --- |\n");
        r.push_str(&format!(
            "| escape interval of point '2' | 3844.25 | {} (printed Eq. 8, from rest) |\n",
            d["escaped_at_tau"]
                .as_f64()
                .map_or("no escape".into(), |v| format!("{v:.2}"))
        ));
        if let Some(t) = read(dir, "fig7/fig7_escape_times.json") {
            let e = &t["details"];
            r.push_str(&format!("| escape times over {} initial conditions | one sample | {} of {} escaped before τ = {}; median {}, range {} – {} |\n",
                e["of"], e["escaped"], e["of"], e["horizon"], e["median_escape_tau"], e["min"], e["max"]));
        }
        r.push('\n');
    }
    r
}
