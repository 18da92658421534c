//! The sections beyond the paper: escape statistics and basin erosion, the chaos and escape
//! boundary beside the Melnikov curves, the Helmholtz-Thompson oscillator, Table 1 against
//! surrogates, the sweep's quasi-periodic points.

use std::path::Path;

use super::read::{cells, read, rows};

/// The escape rate of point '2', the basins' erosion and the windowed RQA of the transient.
pub(super) fn escape_statistics(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(e) = read(dir, "extended/escape_survival.json") {
        let d = &e["details"];
        r.push_str("## Beyond the paper\n\n");
        r.push_str(&format!(
            "- Escape of point '2' from {} initial states near the well bottom ({}): {} escaped before τ = {}; escape rate κ = {:.3e} (95 %: {:.3e} – {:.3e}), mean escape time 1/κ = {:.0} — the paper's 3844.25 is one draw of this distribution.\n",
            d["of"], d["initial_states"].as_str().unwrap_or(""), d["escaped"], d["horizon"], d["kappa"].as_f64().unwrap_or(f64::NAN),
            d["kappa_95"][0].as_f64().unwrap_or(f64::NAN), d["kappa_95"][1].as_f64().unwrap_or(f64::NAN), d["mean_escape_time_1_over_kappa"].as_f64().unwrap_or(f64::NAN)
        ));
        if let Some(table) = rows(dir, "extended/integrity.csv") {
            let lines: Vec<String> = table
                .iter()
                .filter_map(|v| match v[..] {
                    [a, gim, lim, factor] => Some(format!(
                        "a = {a:.4}: GIM {gim:.3}, LIM {lim:.3}, IF {factor:.3}"
                    )),
                    _ => None,
                })
                .collect();
            r.push_str(&format!(
                "- Basin erosion at ω = 1.5 (`extended/integrity.csv`; GIM: safe fraction of the well, LIM / IF: largest safe disc around the origin / anywhere, over the unforced well's): {}.\n",
                lines.join("; ")
            ));
        }
        r.push_str(&windowed_summary(dir));
    }
    r
}

/// Table 1 against surrogates: per point and measure the observed value, where it lies among
/// the IAAFT surrogates (more than a linear process gives?) and among the twin surrogates (is it
/// typical of the same dynamics?).
/// The windowed RQA of the escape transient against its confidence band: how many windows
/// leave it, and where.
fn windowed_summary(dir: &Path) -> String {
    let Some(table) = rows(dir, "extended/windowed_rqa.csv") else {
        return "- Windowed RQA along the escape transient: `extended/windowed_rqa.csv`.\n\n"
            .into();
    };
    let outside: Vec<f64> = table
        .iter()
        .filter(|r| r.len() == 11 && r[9] <= 0.01)
        .map(|r| r[0])
        .collect();
    let band = table.first().filter(|r| r.len() == 11);
    let (Some(b), Some(first), Some(last)) = (band, outside.first(), outside.last()) else {
        return format!(
            "- Windowed RQA along the escape transient (`extended/windowed_rqa.csv`): all {} windows' DET inside the 1 % two-sided band of the bootstrap (Marwan et al. 2013).\n\n",
            table.len()
        );
    };
    format!(
        "- Windowed RQA along the escape transient (`extended/windowed_rqa.csv`): the bootstrap of the windows' pooled line lengths (Marwan et al. 2013) puts DET of a window without change between {:.4} and {:.4} (5–95 %); {} of {} windows leave it at the 1 % level (two-sided), the first starting at τ = {first:.0}, the last at τ = {last:.0}.\n\n",
        b[5],
        b[6],
        outside.len(),
        table.len()
    )
}

/// The chaos and escape boundary over ω beside the Melnikov curves, per variant of Eq. 8.
pub(super) fn boundaries(dir: &Path) -> String {
    let mut r = String::new();
    for (suffix, label) in [("", "printed Eq. 8"), ("_derived", "derived Eq. 8")] {
        let Some(table) = rows(dir, &format!("extended/chaos_boundary{suffix}.csv")) else {
            continue;
        };
        r.push_str(&format!("### Chaos and escape boundary beside the Melnikov curves ({label})\n\nFrom `extended/chaos_map{suffix}.csv` (every grid point classified from rest as `roadchaos sweep` does): per ω the smallest amplitude whose orbit is chaotic or escapes, and its ratio to each critical curve (the corrected one for the same variant). A ratio above 1 means the simulation needs more than the curve predicts: the curves mark the onset of the homoclinic tangle, which precedes chaos and escape from rest.\n\n| ω | boundary a | escape a | Eq. 18 as printed | corrected a_c | boundary / printed | boundary / corrected |\n| --- | --- | --- | --- | --- | --- | --- |\n"));
        let fmt = |v: f64| {
            if v > 0.0 {
                format!("{v:.3e}")
            } else {
                "none".into()
            }
        };
        for v in &table {
            if let [w, either, esc, _, printed, corr, rp, rc] = v[..] {
                r.push_str(&format!(
                    "| {w:.3} | {} | {} | {printed:.3e} | {corr:.3e} | {rp:.2} | {rc:.0} |\n",
                    fmt(either),
                    fmt(esc)
                ));
            }
        }
        r.push('\n');
    }
    r
}

/// The Helmholtz-Thompson oscillator's escape boundary beside its Melnikov curve.
pub(super) fn helmholtz(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(table) = rows(dir, "extended/helmholtz_boundary.csv") {
        r.push_str("### The Helmholtz-Thompson oscillator through the same code\n\nFrom `extended/helmholtz_map.csv` (x'' + 0.1 x' + x − x² = F sin ωt, every point classified from rest as `roadchaos sweep --model helmholtz` does): per ω the smallest forcing that escapes, beside the Melnikov curve F_c = β sinh(πω)/(5πω²).\n\n| ω | escaping F | Melnikov F_c | escape / F_c |\n| --- | --- | --- | --- |\n");
        for v in &table {
            if let [w, esc, _, fc, ratio] = v[..] {
                let esc = if esc.is_nan() {
                    "none".into()
                } else {
                    format!("{esc:.3e}")
                };
                r.push_str(&format!("| {w:.3} | {esc} | {fc:.3e} | {ratio:.2} |\n"));
            }
        }
        r.push('\n');
    }
    r
}

pub(super) fn significance(dir: &Path) -> String {
    let (Some(table), Some(meta)) = (
        cells(dir, "significance/significance_table1.csv"),
        read(dir, "significance/significance_table1.json"),
    ) else {
        return String::new();
    };
    let d = &meta["details"];
    let count = &d["surrogates"]["count"];
    let mut r = format!(
        "### Are Table 1's numbers significant?\n\nThe headline series of Table 1 ({} samples of [y, x2], ε = {}) against {count} multivariate IAAFT surrogates (the same values and spectra, the two coordinates kept together: a linear Gaussian process seen through a static function) and {count} twin surrogates (other walks through the same attractor), seed {}. `p_greater` is the rank p-value (k + 1)/({count} + 1) of a measure at least as large among the surrogates; the smallest possible is {:.3}. A small IAAFT p-value says the measure exceeds what linear correlations give; a twin p-value near 1/2 says the value is typical of the dynamics. `transitivity` is that of the recurrence network (the recurrence matrix without its main diagonal as adjacency matrix, Donner et al. 2010): the fraction of a point's neighbour pairs that are neighbours themselves, high where the attractor is locally low-dimensional. TREND (not in the paper) is the change of the diagonals' recurrence rate with their distance from the line of identity, in recurrence rate per 1000 samples: negative where recurrences fade with time, as on a drift or a transient (`significance/significance_table1.csv`).\n\n| point | measure | observed | IAAFT mean ± std | IAAFT p_greater | IAAFT z | twin mean ± std | twin p_two_sided |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n",
        d["series"]["samples"],
        d["settings"]["epsilon"],
        d["surrogates"]["seed"],
        1.0 / (count.as_f64().unwrap_or(f64::NAN) + 1.0)
    );
    let num = |c: &str| c.parse::<f64>().unwrap_or(f64::NAN);
    let find = |point: &str, kind: &str, measure: &str| {
        table
            .iter()
            .find(|row| row.len() == 12 && row[0] == point && row[1] == kind && row[2] == measure)
    };
    for point in ["point1", "point2"] {
        for measure in ["RR", "DET", "LAM", "L_ENTR", "TREND", "transitivity"] {
            let (Some(i), Some(t)) = (find(point, "iaaft", measure), find(point, "twin", measure))
            else {
                continue;
            };
            let z = if i[11].is_empty() {
                "—".to_owned()
            } else {
                format!("{:.1}", num(&i[11]))
            };
            r.push_str(&format!(
                "| '{}' | {measure} | {:.4} | {:.4} ± {:.1e} | {:.3} | {z} | {:.4} ± {:.1e} | {:.3} |\n",
                &point[5..],
                num(&i[3]),
                num(&i[4]),
                num(&i[5]),
                num(&i[8]),
                num(&t[4]),
                num(&t[5]),
                num(&t[10]),
            ));
        }
    }
    r.push('\n');
    r
}

/// What the quasi-periodic points of the sweep are.
pub(super) fn quasi_periodic(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(q) = read(dir, "quasi_periodic/quasi_periodic_evidence.json") {
        r.push_str(&format!(
            "### The sweep's quasi-periodic points\n\n{} (`quasi_periodic/quasi_periodic_evidence.csv`: each point's λ at T = 10³, 10⁴ and 10⁵, the resonant orbit's multipliers and first bifurcation there.)\n\n",
            q["details"]["finding"].as_str().unwrap_or("—")
        ));
    }
    r
}
