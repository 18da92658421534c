//! What the run found, first: Eq. 18's misprint and the corrected critical amplitude, the
//! escape threshold from rest and how the attractor is lost, what Table 1 does and does not
//! reproduce, and the headline figure — each from the files this run wrote, each skipped when
//! its item did not run.

use std::path::Path;

use serde_json::Value;

use super::read::read;
use crate::paper::rqa::PAPER_TABLE1;

/// The findings as the report's opening paragraphs (before its table of contents).
pub(super) fn findings(dir: &Path) -> String {
    let mut items = Vec::new();
    items.extend(melnikov(dir));
    items.extend(escape(dir));
    items.extend(table1(dir));
    if items.is_empty() {
        return String::new();
    }
    let mut r = String::from("**What this run finds.**\n\n");
    for item in items {
        r.push_str(&format!("- {item}\n"));
    }
    r.push('\n');
    if dir.join("fig4/fig4a_critical_curves.svg").exists() {
        r.push_str("![Fig. 4a: Eq. 18 as printed and the corrected critical amplitude](fig4/fig4a_critical_curves.svg)\n\n");
    }
    r
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// Eq. 18 as printed against the corrected critical amplitude at ω = 1.5.
fn melnikov(dir: &Path) -> Option<String> {
    let f4 = read(dir, "fig4/fig4a_critical_curves.json")?;
    let d = &f4["details"]["at_omega_1.5"];
    Some(format!(
        "**Eq. 18 is misprinted.** As printed it gives η = {:.3} at ω = 1.5, the curve Fig. 4 draws between the points '1' (a = {}) and '2' (a = {}); derived again with the correct heteroclinic orbit, the critical amplitude is a_c = {:.2e} (Eq. 8 as printed; {:.2e} as derived), so both points lie far above the Melnikov threshold and it does not separate them (`docs/errata.md`, `docs/melnikov.md`).",
        num(&d["eta_printed_A2_1"]),
        d["point_1_a"],
        d["point_2_a"],
        num(&d["a_c_corrected_printed_eq8"]),
        num(&d["a_c_corrected_derived_eq8"]),
    ))
}

/// Where the orbit from rest escapes, where the resonant orbit loses stability and where the
/// attractor followed up a is lost, beside point '2''s escape time.
fn escape(dir: &Path) -> Option<String> {
    let f7 = read(dir, "fig7/fig7_escape_series.json");
    let escaped = f7.as_ref().map(|v| &v["details"]);
    let at = escaped.map(|d| {
        format!(
            "Point '2' escapes from rest at τ = {:.2}; the paper's interval, {}, is one draw of a broad distribution of escape times (Fig. 7).",
            num(&d["escaped_at_tau"]),
            d["paper_interval"]
        )
    });
    let Some(b) = read(dir, "bifurcation/bifurcation_branch_a.json") else {
        return at;
    };
    let d = &b["details"];
    // the outcome from rest near the threshold, resolved far below any sweep's grid
    let crossings = read(
        dir,
        "bifurcation/bifurcation_escape_from_rest_omega1p5.json",
    )
    .and_then(|e| {
        Some((
            e["rows"].as_u64()?,
            e["details"]["outcome_changes"].as_u64()?,
        ))
    })
    .map_or(String::new(), |(rows, n)| match n {
        0 | 1 => format!(" (by bisection; a single crossing at {rows} values 2·10⁻⁸ apart around it)"),
        n => format!(
            " (by bisection; at {rows} values 2·10⁻⁸ apart around it the outcome changes {n} times: narrow windows of bounded motion lie beside it)"
        ),
    });
    let mut text = format!(
        "**Escape at ω = 1.5.** The orbit from rest escapes (within τ = {}) near a = {:.7}{crossings}, while the resonant orbit is still stable: it loses stability at a {} point only at a = {:.7}",
        d["escape_threshold_from_rest"]["horizon"],
        num(&d["escape_threshold_from_rest"]["a"]),
        kind_words(d["stability_lost"]["kind"].as_str().unwrap_or("special")),
        num(&d["stability_lost"]["a"]),
    );
    if let Some(f) = read(dir, "bifurcation/bifurcation_attractor_omega1p5.json") {
        let f = &f["details"];
        text.push_str(&format!(
            "; followed up a from that orbit, the attractor becomes an invariant curve (from a = {:.7}) and is lost at a = {:.9}. Escape from rest is a crossing of the basin's boundary, not the loss of the attractor.",
            num(&f["invariant_curve_onset"]["a"]),
            num(&f["first_lost_a"]),
        ));
    } else {
        text.push('.');
    }
    if let Some(at) = at {
        text.push(' ');
        text.push_str(&at);
    }
    Some(text)
}

/// A special point's label (`neimark-sacker`) in words.
fn kind_words(label: &str) -> &str {
    match label {
        "neimark-sacker" => "Neimark-Sacker",
        "branch-point" => "branch",
        other => other,
    }
}

/// What Table 1 does and does not reproduce at the headline setting.
fn table1(dir: &Path) -> Option<String> {
    let s = read(dir, "table1/table1_sensitivity.json")?;
    let ours = s["details"]["headline"].as_array()?;
    let m = |k: usize, q: usize| ours.get(k).map_or(f64::NAN, |row| num(&row[q]));
    let rel =
        |k: usize, q: usize| 100.0 * (m(k, q) - PAPER_TABLE1[k][q]).abs() / PAPER_TABLE1[k][q];
    Some(format!(
        "**Table 1 in part.** DET reproduces (DET('1') = {:.4} against {:.4}, DET('2') = {:.4} against {:.4}, {:.1} % off — the sampling stride is fitted to it); RR, LAM and L_ENTR do not (LAM = {:.2} and {:.2} against {:.2} and {:.2}): at the paper's δt consecutive samples lie within ε, so nearly every recurrence continues a line, and no setting of the parameters the paper leaves open reproduces every printed value (the sensitivity below).",
        m(0, 1),
        PAPER_TABLE1[0][1],
        m(1, 1),
        PAPER_TABLE1[1][1],
        rel(1, 1),
        m(0, 2),
        m(1, 2),
        PAPER_TABLE1[0][2],
        PAPER_TABLE1[1][2],
    ))
}
