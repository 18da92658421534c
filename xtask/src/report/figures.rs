//! What the report says under each figure: what the paper shows or claims there, and what our
//! files give, the numbers side by side (relative errors where the paper or a closed form gives
//! a number). Each comment is computed from the tables the items wrote beside the plot; a
//! figure whose tables are absent gets none.

use std::path::Path;

use super::read::{read, rel, rows};
use crate::paper::rqa::{EPS, PAPER_TABLE1};

/// The paper's escape interval of point '2' (caption of Fig. 7).
const PAPER_ESCAPE_INTERVAL: f64 = 3844.25;

/// The comment under the plot `rel` (a path relative to `dir`), or `None` for a plot the paper
/// makes no claim about, or whose tables are missing.
pub fn commentary(dir: &Path, rel: &str) -> Option<String> {
    let stem = rel.strip_suffix(".svg").or(rel.strip_suffix(".png"))?;
    match stem {
        "fig2/fig2a_potential" => potential(dir),
        "fig2/fig2b_printed_vs_derived" => printed_orbit(dir),
        "fig3/fig3_splitting_below" | "fig3/fig3_splitting_above" => splitting(dir, stem),
        "fig4/fig4b_zoom" => points_against_curve(dir),
        "fig7/fig7_escape_series" => escape_interval(dir),
        "fig9/fig9_point1" | "fig9/fig9_point2" => diagonals(dir, stem),
        "fig10/fig10_rr_vs_eps" => recurrence_rate(dir),
        "fig10/fig10_measures_vs_eps" => measures_against_eps(dir),
        _ => {
            let rest = stem
                .strip_prefix("fig5/fig5_")
                .or(stem.strip_prefix("fig6/fig6_"))?;
            let (point, variant) = rest.split_once('_')?;
            oscillation(dir, point, variant, stem.starts_with("fig6"))
        }
    }
}

/// A side-by-side table of (quantity, paper, ours) rows.
fn table(rows: &[[String; 3]]) -> String {
    let mut t = String::from("| quantity | paper | ours |\n| --- | --- | --- |\n");
    for [q, p, o] in rows {
        t.push_str(&format!("| {q} | {p} | {o} |\n"));
    }
    t.push('\n');
    t
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// Fig. 2a: the maxima of V(y) = y²/2 + A3 y⁴/4 lie at y = ±1/√(−A3) with V = −1/(4 A3); the
/// paper writes ±√(A3⁻¹), which is imaginary for its A3 < 0.
fn potential(dir: &Path) -> Option<String> {
    let t = rows(dir, "fig2/fig2a_potential.csv")?;
    let a3 = read(dir, "fig2/fig2a_potential.json")?["details"]["A3"].clone();
    let a3: Vec<f64> = a3.as_array()?.iter().filter_map(|v| v.as_f64()).collect();
    let mut out = Vec::new();
    for (k, &a) in a3.iter().enumerate() {
        // the grid's highest point right of 0: the saddle on the grid
        let (y, v) = t
            .iter()
            .filter(|r| r[0] > 0.0 && r[k + 1].is_finite())
            .map(|r| (r[0], r[k + 1]))
            .max_by(|p, q| p.1.total_cmp(&q.1))?;
        let (ys, vs) = (1.0 / (-a).sqrt(), -1.0 / (4.0 * a));
        out.push([
            format!("A3 = {a}: saddle y_s, barrier V(y_s)"),
            format!("±√(A3⁻¹) (closed form ±1/√(−A3) = ±{ys:.4}, V = {vs:.5})"),
            format!("{y:.4}, {v:.5} on the grid ({} in V)", rel(v, vs)),
        ]);
    }
    Some(format!(
        "**Paper:** the potential of the restoring force (Eq. 12) for several A3, with maxima (the saddles) at y = ±√(A3⁻¹). **Ours:** the grid's maxima against the closed form.\n\n{}",
        table(&out)
    ))
}

/// Fig. 2b: the heteroclinic orbit as printed after Eq. 12 against the derived one.
fn printed_orbit(dir: &Path) -> Option<String> {
    let t = rows(dir, "fig2/fig2b_printed_vs_derived.csv")?;
    let dy = max_abs(t.iter().map(|r| r[1] - r[3]));
    let dv = max_abs(t.iter().map(|r| r[2] - r[4]));
    let vmax = max_abs(t.iter().map(|r| r[4]));
    Some(format!(
        "**Paper:** y* = −√(A3⁻¹) tanh((t − t0) √(2A3)/2), v* = −(√2/2) sech²(…). **Ours:** that formula solves ÿ + y + A3 y³ = 0 only for A3 = −1 (errata #8); at A3 = −16 it differs from the derived orbit by up to {dy:.4} in y and {dv:.4} in v (the derived |v*| reaches {vmax:.4}: {} of it).\n\n",
        format_args!("{:.0} %", 100.0 * dv / vmax)
    ))
}

/// Fig. 3: the measured splitting of the manifolds against the first-order Melnikov
/// prediction d = M(t0)/|v*(0)| (Eq. 13-18).
fn splitting(dir: &Path, stem: &str) -> Option<String> {
    let t = rows(dir, &format!("{stem}.csv"))?;
    let ratio = read(dir, &format!("{stem}.json"))?["details"]["a_over_a_c"].as_f64()?;
    let scale = max_abs(t.iter().map(|r| r[2]));
    let error = max_abs(t.iter().map(|r| r[1] - r[2])) / scale;
    let sign_changes = |c: usize| t.windows(2).filter(|w| w[0][c] * w[1][c] < 0.0).count();
    let (measured, predicted) = (sign_changes(1), sign_changes(2));
    let claim = if ratio < 1.0 {
        "below the critical amplitude the manifolds stay apart (d ≠ 0)"
    } else {
        "above it they intersect (d = 0 somewhere), the criterion for chaos"
    };
    Some(format!(
        "**Paper:** the distance between the perturbed manifolds is proportional to the Melnikov integral, d ∼ M(t0); {claim}. **Ours** at a = {ratio} a_c ({} values of t0 over one period):\n\n{}",
        t.len(),
        table(&[
            [
                "largest deviation of d from M(t0)/v*(0), relative to the largest M(t0)/v*(0)"
                    .into(),
                "d ∼ M(t0) (first order in a)".into(),
                format!("{:.2} %", 100.0 * error),
            ],
            [
                "sign changes of d over t0".into(),
                if ratio < 1.0 { "0" } else { "≥ 2" }.into(),
                format!("{measured} (first-order prediction: {predicted})"),
            ],
        ])
    ))
}

/// Fig. 4b: the two points against the curve of Eq. 18 as printed.
fn points_against_curve(dir: &Path) -> Option<String> {
    let points = rows(dir, "fig4/fig4b_points.csv")?;
    let zoom = rows(dir, "fig4/fig4b_zoom.csv")?;
    let mut out = Vec::new();
    for (label, p) in ["'1'", "'2'"].iter().zip(&points) {
        let (w, a) = (p[1], p[2]);
        // the curve at the point's ω, linearly between the zoom's grid values
        let i = zoom.windows(2).position(|s| s[0][0] <= w && w <= s[1][0])?;
        let (s0, s1) = (&zoom[i], &zoom[i + 1]);
        let curve = s0[1] + (s1[1] - s0[1]) * (w - s0[0]) / (s1[0] - s0[0]);
        let side = if a < curve { "below" } else { "above" };
        let paper = if *label == "'1'" { "below" } else { "above" };
        out.push([
            format!("point {label}: a = {a} at ω = {w}"),
            format!("{paper} the curve"),
            format!(
                "{side} it (Eq. 18 as printed gives a = {curve:.4}; a / a_curve = {:.3})",
                a / curve
            ),
        ]);
    }
    Some(format!(
        "**Paper:** the curve separates regular solutions (below) from chaotic and escaping ones (above); point '1' lies below it, point '2' above. **Ours** (Eq. 18 as printed, A2 = 1; with the caption's A2 = 1.5 both points lie below its curve, see the table above):\n\n{}",
        table(&out)
    ))
}

/// Figs. 5 and 6: the amplitude of the sprung mass and how much its peaks vary over the window
/// (0 for one closed loop, the paper's "single line"; large for the modulated point '2').
fn oscillation(dir: &Path, point: &str, variant: &str, phase: bool) -> Option<String> {
    let series = |p: &str| rows(dir, &format!("fig5/fig5_{p}_{variant}.csv"));
    let peaks = |t: &[Vec<f64>]| -> Vec<f64> {
        t.windows(3)
            .filter(|w| w[1][1] > w[0][1] && w[1][1] >= w[2][1])
            .map(|w| w[1][1])
            .collect()
    };
    let (this, other) = (
        series(point)?,
        series(if point == "point1" {
            "point2"
        } else {
            "point1"
        })?,
    );
    let describe = |t: &[Vec<f64>]| -> Option<(f64, f64, usize)> {
        let p = peaks(t);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        (!p.is_empty()).then(|| (max_abs(t.iter().map(|r| r[1])), (hi - lo) / hi, p.len()))
    };
    let (amp, spread, n) = describe(&this)?;
    let (amp_other, spread_other, _) = describe(&other)?;
    let (t0, t1) = (this.first()?[0], this.last()?[0]);
    let is_one = point == "point1";
    let claim = match (phase, is_one) {
        (false, true) => "point '1' oscillates at one frequency (Fig. 5a)",
        (false, false) => "point '2' has a larger amplitude and an additional modulation (Fig. 5b)",
        (true, true) => {
            "the portrait of point '1' is a single line (Fig. 6a): every loop retraces the last"
        }
        (true, false) => {
            "the portrait of point '2' splits into a characteristic pattern of three lines (Fig. 6b)"
        }
    };
    let (me, you) = if is_one {
        ("'1'", "'2'")
    } else {
        ("'2'", "'1'")
    };
    // a lightly damped transient from rest decays as exp(−C1 τ / 2)
    let c1 = read(dir, &format!("fig5/fig5_{point}_{variant}.json"))
        .and_then(|d| d["model"]["C1"].as_f64());
    let unsettled = match c1 {
        Some(c1) if is_one && spread > 0.05 => format!(
            " Point '1' has not settled in this window: the transient from rest decays as exp(−C1 τ / 2), over 2 / C1 = {:.0} time units (a longer run shows a later window).",
            2.0 / c1
        ),
        _ => String::new(),
    };
    Some(format!(
        "**Paper:** {claim}. **Ours** (Eq. 8 {}, from rest, τ = {t0:.0}-{t1:.0}, the series of Fig. 5):\n\n{}{unsettled}\n\n",
        variant.replace('_', " "),
        table(&[
            [
                format!("largest displacement x1 of {me} (of {you})"),
                if is_one { "smaller" } else { "larger" }.into(),
                format!("{amp:.4} ({amp_other:.4}): ratio {:.2}", amp / amp_other),
            ],
            [
                format!("spread of the {n} peak heights of {me}, (max − min) / max (of {you})"),
                if is_one { "0 (one loop)" } else { "modulated" }.into(),
                format!("{:.1} % ({:.1} %)", 100.0 * spread, 100.0 * spread_other),
            ],
        ])
    ))
}

/// Fig. 7: the paper's escape interval against ours, and against the distribution of escape
/// times of which it is one draw.
fn escape_interval(dir: &Path) -> Option<String> {
    let d = read(dir, "fig7/fig7_escape_series.json")?;
    let ours = d["details"]["escaped_at_tau"].as_f64();
    let mut out = vec![[
        "escape interval of point '2' from rest (Eq. 8 as printed)".to_string(),
        format!("{PAPER_ESCAPE_INTERVAL}"),
        ours.map_or("no escape in the window".into(), |v| {
            format!("{v:.2} ({})", rel(v, PAPER_ESCAPE_INTERVAL))
        }),
    ]];
    let mut why = String::from(
        "The paper gives no initial condition, and a chaotic transient's length depends on it sensitively: escape from the chaotic saddle is a random event at a constant rate κ, so one escape time is one draw from an exponential distribution.",
    );
    if let Some(s) = read(dir, "extended/escape_survival.json") {
        let s = &s["details"];
        let kappa = s["kappa"].as_f64()?;
        let chance = (-kappa * PAPER_ESCAPE_INTERVAL).exp();
        out.push([
            format!("mean escape time 1/κ over {} initial states", s["of"]),
            "—".into(),
            format!("{:.0}", 1.0 / kappa),
        ]);
        out.push([
            "chance of an escape time ≥ 3844.25, exp(−κ · 3844.25)".into(),
            "—".into(),
            format!("{:.1} %", 100.0 * chance),
        ]);
        why.push_str(&if chance < 0.025 {
            format!(" The paper's interval lies beyond the 97.5 % quantile of ours ({:.0}): its transient lasted longer than ours typically do, so its set-up (initial state, integrator, the variant of Eq. 8) differs from ours by more than the choice of one draw.", -(0.025f64).ln() / kappa)
        } else if chance > 0.975 {
            format!(" The paper's interval lies below the 2.5 % quantile of ours ({:.0}): its transient was shorter than ours typically are.", -(0.975f64).ln() / kappa)
        } else {
            " The paper's interval lies within the central 95 % of ours: it is a typical draw, and so is ours.".to_string()
        });
    }
    Some(format!(
        "**Paper:** point '2' escapes after Δt = 3844.25 (caption of Fig. 7). **Ours:**\n\n{}{why}\n\n",
        table(&out)
    ))
}

/// The title of a plot that draws none (the recurrence plots are images without text).
pub fn title(rel: &str) -> Option<String> {
    let point = rel.strip_prefix("fig9/fig9_point")?.strip_suffix(".png")?;
    Some(format!(
        "Fig. 9: recurrence plot of point '{point}' (ε = {EPS})"
    ))
}

/// A diagonal of the recurrence plot counts as full when this share of its cells recur.
const FULL_DIAGONAL: f64 = 0.9;

/// Fig. 9: how much of the plot lies on full diagonals (the paper: all of 9a, every fifth line
/// of 9b).
fn diagonals(dir: &Path, stem: &str) -> Option<String> {
    let pairs = rows(dir, &format!("{stem}_pairs.csv"))?;
    let n = read(dir, &format!("{stem}_pairs.json"))?["details"]["samples_used"].as_u64()? as usize;
    let mut per_diagonal = std::collections::BTreeMap::<i64, usize>::new();
    for p in &pairs {
        *per_diagonal.entry(p[1] as i64 - p[0] as i64).or_default() += 1;
    }
    let full: Vec<(i64, usize)> = per_diagonal
        .into_iter()
        .filter(|&(k, c)| c as f64 >= FULL_DIAGONAL * (n - k.unsigned_abs() as usize) as f64)
        .collect();
    let on_full: usize = full.iter().map(|&(_, c)| c).sum();
    let off_main = full.iter().filter(|&&(k, _)| k.abs() > 1).count();
    let claim = if stem.ends_with('1') {
        "Fig. 9a is composed of full diagonal lines only"
    } else {
        "in Fig. 9b every fifth line is full, with short pieces and isolated points between"
    };
    Some(format!(
        "**Paper:** {claim}. **Ours** ({n} samples, the Table 1 series; a diagonal is full when {:.0} % of its cells recur):\n\n{}",
        100.0 * FULL_DIAGONAL,
        table(&[
            [
                "recurrent points on full diagonals".into(),
                if stem.ends_with('1') { "all" } else { "part" }.into(),
                format!(
                    "{:.1} % of {}",
                    100.0 * on_full as f64 / pairs.len() as f64,
                    pairs.len()
                ),
            ],
            [
                "full diagonals besides the main one and its neighbours (j − i ≠ 0, ±1)".into(),
                if stem.ends_with('1') {
                    "all lines"
                } else {
                    "every fifth line"
                }
                .into(),
                format!("{off_main}"),
            ],
        ])
    ))
}

/// Fig. 10: RR(ε) at the paper's ε = 0.01, against Table 1's RR.
fn recurrence_rate(dir: &Path) -> Option<String> {
    let t = rows(dir, "fig10/fig10_rr_vs_eps.csv")?;
    let at = t
        .iter()
        .min_by(|p, q| (p[0] - EPS).abs().total_cmp(&(q[0] - EPS).abs()))?;
    let mut out = Vec::new();
    for (k, label) in ["'1'", "'2'"].iter().enumerate() {
        out.push([
            format!("RR of {label} at ε = {}", at[0]),
            format!("{} (Table 1)", PAPER_TABLE1[k][0]),
            format!("{:.4} ({})", at[k + 1], rel(at[k + 1], PAPER_TABLE1[k][0])),
        ]);
    }
    let below = t.iter().filter(|r| r[2] < r[1]).count();
    out.push([
        "ε at which RR('2') < RR('1')".into(),
        "every ε shown".into(),
        format!("{below} of {}", t.len()),
    ]);
    Some(format!(
        "**Paper:** RR grows with ε, that of the regular point '1' above that of '2'. **Ours** (the Table 1 series):\n\n{}",
        table(&out)
    ))
}

/// Table 1's measures at 16 thresholds: the paper's values beside the row at ε = 0.01, the
/// ranges over the grid, and at how many thresholds the regular point '1' stays the more
/// deterministic and laminar, as the paper reads Table 1.
fn measures_against_eps(dir: &Path) -> Option<String> {
    let t = rows(dir, "fig10/fig10_measures_vs_eps.csv")?;
    let at = t
        .iter()
        .min_by(|p, q| (p[0] - EPS).abs().total_cmp(&(q[0] - EPS).abs()))?;
    let mut out = Vec::new();
    for (k, label) in ["'1'", "'2'"].iter().enumerate() {
        for (name, column, paper) in [("DET", 2, 1), ("LAM", 3, 2)] {
            let (value, printed) = (at[4 * k + column], PAPER_TABLE1[k][paper]);
            let range = t.iter().map(|r| r[4 * k + column]);
            let (lo, hi) = range.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            out.push([
                format!("{name} of {label} at ε = {} (range over the grid)", at[0]),
                format!("{printed}"),
                format!("{value:.4} ({}); {lo:.4} to {hi:.4}", rel(value, printed)),
            ]);
        }
    }
    let above = |column: usize| t.iter().filter(|r| r[column] > r[4 + column]).count();
    out.push([
        "thresholds with DET('1') > DET('2'), LAM('1') > LAM('2')".into(),
        "at ε = 0.01".into(),
        format!("{} and {} of {}", above(2), above(3), t.len()),
    ]);
    Some(format!(
        "**Paper:** Table 1 at the one threshold ε = 0.01. **Ours** (the Table 1 series, every measure at {} thresholds from one sweep per point, each equal to its separate run):\n\n{}",
        t.len(),
        table(&out)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(files: &[(&str, &str)]) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        for (rel, text) in files {
            let p = dir.path().join(rel);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        }
        dir
    }

    #[test]
    fn splitting_error_and_sign_changes() {
        // d measured at most 0.05 off the prediction, whose largest |d| is 2; two sign changes each
        let csv = "t0 [time],d_measured [units of a],d_first_order [units of a],M(t0) [1]\n0,2.02,2,1\n1,-0.5,-0.5,-1\n2,0.2,0.25,1\n";
        let dir = folder(&[
            ("fig3/fig3_splitting_above.csv", csv),
            (
                "fig3/fig3_splitting_above.json",
                r#"{"details": {"a_over_a_c": 3.0}}"#,
            ),
        ]);
        let c = commentary(dir.path(), "fig3/fig3_splitting_above.svg").unwrap();
        assert!(c.contains("| 2.50 % |"), "{c}");
        assert!(c.contains("| 2 (first-order prediction: 2) |"), "{c}");
    }

    #[test]
    fn escape_interval_against_the_distribution() {
        let dir = folder(&[
            (
                "fig7/fig7_escape_series.json",
                r#"{"details": {"escaped_at_tau": 1922.0}}"#,
            ),
            (
                "extended/escape_survival.json",
                r#"{"details": {"kappa": 0.001, "of": 64}}"#,
            ),
        ]);
        let c = commentary(dir.path(), "fig7/fig7_escape_series.svg").unwrap();
        // half the paper's interval, and exp(−3.84425) = 2.14 %
        assert!(c.contains("1922.00 (-50.0 %)"), "{c}");
        assert!(c.contains("| 1000 |") && c.contains("| 2.1 % |"), "{c}");
    }

    #[test]
    fn a_single_loop_has_no_spread() {
        // a pure cosine (point '1') against one whose peaks alternate 1 and 0.5 (point '2')
        let series = |f: &dyn Fn(f64) -> f64| {
            let mut s = String::from("tau [A1 t],x1 [units of a]\n");
            for i in 0..4000 {
                let t = i as f64 * 0.01;
                s.push_str(&format!("{t},{}\n", f(t)));
            }
            s
        };
        let one = series(&|t: f64| 0.1 * t.cos());
        let two = series(&|t: f64| 0.2 * t.cos() * (0.75 + 0.25 * (t / 2.0).cos()));
        let dir = folder(&[
            ("fig5/fig5_point1_derived.csv", &one),
            ("fig5/fig5_point2_derived.csv", &two),
        ]);
        let c = commentary(dir.path(), "fig6/fig6_point1_derived.svg").unwrap();
        assert!(c.contains("ratio 0.50"), "{c}");
        assert!(c.contains("| 0.0 % ("), "{c}");
        let c2 = commentary(dir.path(), "fig5/fig5_point2_derived.svg").unwrap();
        assert!(!c2.contains("| 0.0 % ("), "{c2}");
    }
}
