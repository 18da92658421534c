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

/// Eq. 18 as printed against the corrected critical amplitude at ω = 1.5, and where the points
/// lie against each.
fn melnikov(dir: &Path) -> Option<String> {
    let f4 = read(dir, "fig4/fig4a_critical_curves.json")?;
    let d = &f4["details"]["at_omega_1.5"];
    let (eta, corrected) = (
        num(&d["eta_printed_A2_1"]),
        num(&d["a_c_corrected_printed_eq8"]),
    );
    let (a1, a2) = (num(&d["point_1_a"]), num(&d["point_2_a"]));
    let side = |a_c: f64| match (a1 > a_c, a2 > a_c) {
        (true, true) => "both points lie above it",
        (false, true) => "it separates point '1' (below) from point '2' (above)",
        (false, false) => "both points lie below it",
        (true, false) => "point '1' lies above it and point '2' below",
    };
    Some(format!(
        "**Eq. 18 against its correction.** As printed it gives η = {eta:.3} at ω = 1.5, the curve Fig. 4 draws: {}. Derived again with the correct heteroclinic orbit, the critical amplitude is a_c = {corrected:.2e} (Eq. 8 as printed; {:.2e} as derived), {:.0} times lower: {} (`docs/errata.md`, `docs/melnikov.md`).",
        side(eta),
        num(&d["a_c_corrected_derived_eq8"]),
        eta / corrected,
        side(corrected),
    ))
}

/// Where the orbit from rest escapes, where the resonant orbit loses stability and where the
/// attractor followed up a is lost, beside point '2''s escape time.
fn escape(dir: &Path) -> Option<String> {
    let f7 = read(dir, "fig7/fig7_escape_series.json");
    let at = f7.as_ref().map(|v| {
        let d = &v["details"];
        format!(
            "Point '2' escapes from rest at τ = {:.2}; the paper gives {} (Fig. 7: the escape times from neighbouring initial states).",
            num(&d["escaped_at_tau"]),
            d["paper_interval"]
        )
    });
    let Some(b) = read(dir, "bifurcation/bifurcation_branch_a.json") else {
        return at;
    };
    let d = &b["details"];
    let threshold = num(&d["escape_threshold_from_rest"]["a"]);
    let lost = num(&d["stability_lost"]["a"]);
    let mut text = format!(
        "**Escape at ω = 1.5.** The orbit from rest escapes (within τ = {}) near a = {threshold:.7}{}; the resonant orbit loses stability at a {} point at a = {lost:.7}, {}",
        d["escape_threshold_from_rest"]["horizon"],
        crossings(dir),
        kind_words(d["stability_lost"]["kind"].as_str().unwrap_or("special")),
        if threshold < lost {
            "above that threshold"
        } else {
            "below that threshold"
        },
    );
    if let Some(f) = read(dir, "bifurcation/bifurcation_attractor_omega1p5.json") {
        let f = &f["details"];
        let gone = num(&f["first_lost_a"]);
        text.push_str(&format!(
            "; followed up a from that orbit, the attractor is lost at a = {gone:.9}{}.",
            if threshold < gone {
                ": between the two the attractor exists, and escape from rest is a crossing of its basin's boundary, not its loss"
            } else {
                ""
            },
        ));
    } else {
        text.push('.');
    }
    if let Some(r) = read(dir, "attractors/route_to_escape.json") {
        let r = &r["details"];
        let lost = num(&r["lost"]["first_lost_a"]);
        let apart = (lost - num(&r["escape_threshold_from_rest"]["a"])).abs();
        text.push_str(&format!(
            " The state from rest does not stay on that orbit: from a = {} it settles on another attractor, {} around the orbit with a basin of its own (born at a ≈ {:.6}), lost at a = {lost:.9}{}.",
            r["from_rest_reaches_it_from_a"],
            super::attractors::kind_words(num(&r["largest_lambda_1"]), num(&r["spectrum_time"])),
            num(&r["born"]["followed_down_last_kept_a"]),
            if apart <= super::attractors::SAME_A {
                ": escape from rest is its loss"
            } else {
                ", not where the state from rest escapes"
            },
        ));
    }
    if let Some(at) = at {
        text.push(' ');
        text.push_str(&at);
    }
    Some(text)
}

/// How the outcome from rest changes around the threshold, on the run's fine grid.
fn crossings(dir: &Path) -> String {
    let Some(e) = read(
        dir,
        "bifurcation/bifurcation_escape_from_rest_omega1p5.json",
    ) else {
        return String::new();
    };
    let (rows, spacing) = (&e["rows"], num(&e["details"]["spacing"]));
    match e["details"]["outcome_changes"].as_u64() {
        Some(0 | 1) => format!(
            " (by bisection; a single crossing at {rows} values {spacing:.0e} apart around it)"
        ),
        Some(n) => format!(
            " (by bisection; at {rows} values {spacing:.0e} apart around it the outcome changes {n} times: narrow windows of bounded motion lie beside it)"
        ),
        None => String::new(),
    }
}

/// A special point's label (`neimark-sacker`) in words.
fn kind_words(label: &str) -> &str {
    match label {
        "neimark-sacker" => "Neimark-Sacker",
        "branch-point" => "branch",
        other => other,
    }
}

/// A measure of Table 1 counts as reproduced when both points lie within this relative
/// difference of the printed values.
const REPRODUCED: f64 = 0.02;

/// What Table 1 does and does not reproduce at the headline setting.
fn table1(dir: &Path) -> Option<String> {
    let s = read(dir, "table1/table1_sensitivity.json")?;
    let ours = s["details"]["headline"].as_array()?;
    let m = |k: usize, q: usize| ours.get(k).map_or(f64::NAN, |row| num(&row[q]));
    let rel = |k: usize, q: usize| (m(k, q) - PAPER_TABLE1[k][q]).abs() / PAPER_TABLE1[k][q];
    let names = ["RR", "DET", "LAM", "L_ENTR"];
    let describe = |q: usize| {
        format!(
            "{} {:.4} and {:.4} against {:.4} and {:.4}",
            names[q],
            m(0, q),
            m(1, q),
            PAPER_TABLE1[0][q],
            PAPER_TABLE1[1][q]
        )
    };
    let (hit, miss): (Vec<usize>, Vec<usize>) =
        (0..4).partition(|&q| rel(0, q) <= REPRODUCED && rel(1, q) <= REPRODUCED);
    let list = |qs: &[usize]| {
        qs.iter()
            .map(|&q| describe(q))
            .collect::<Vec<_>>()
            .join("; ")
    };
    let hits = if hit.is_empty() {
        "No measure is within 2 % of the printed values at both points".to_string()
    } else {
        let fitted = if hit.contains(&1) {
            " (the sampling stride is fitted to DET('2'))"
        } else {
            ""
        };
        format!("Within 2 % at both points: {}{fitted}", list(&hit))
    };
    let misses = if miss.is_empty() {
        String::new()
    } else {
        format!("; further off: {}", list(&miss))
    };
    Some(format!(
        "**Table 1 at the headline setting.** {hits}{misses}. The sensitivity below sweeps the settings the paper leaves open."
    ))
}
