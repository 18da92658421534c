//! The section on the bifurcations of the periodic orbits: the branch in a and its special
//! points, the frequency responses, the stroboscopic diagram and the attractors along it, the
//! escape from rest, the curves in (ω, a) and the Lyapunov spectra.

use std::path::Path;

use serde_json::Value;

use super::read::{read, rows};

/// The section, empty if the bifurcation items did not run.
pub(super) fn section(dir: &Path) -> String {
    let Some(b) = read(dir, "bifurcation/bifurcation_branch_a.json") else {
        return String::new();
    };
    let d = &b["details"];
    let mut r = String::from("## Bifurcations of the periodic orbits (beyond the paper)\n\n");
    let f = |v: &Value| v.as_f64().map_or("—".to_string(), |x| format!("{x:.7}"));
    r.push_str(&format!(
        "The resonant orbit at ω = 1.5, continued in a from a = 0.005 (multiple shooting, pseudo-arclength continuation, `bifurcation/bifurcation_branch_a.csv`), loses stability at a **{}** point, a = {} (critical multiplier modulus {}, angle {} rad). Beside it: the orbit from rest escapes from a = {} (bisection, horizon {}); the paper's point '2' is a = {}; Eq. 18 as printed gives a_c = {} and the corrected Melnikov curve {} at ω = 1.5.\n\n",
        d["stability_lost"]["kind"].as_str().unwrap_or("—"),
        f(&d["stability_lost"]["a"]),
        f(&d["special_points"][0]["critical_multiplier"]["modulus"]),
        f(&d["special_points"][0]["critical_multiplier"]["angle_rad"]),
        f(&d["escape_threshold_from_rest"]["a"]),
        d["escape_threshold_from_rest"]["horizon"],
        f(&d["point_2_a"]),
        f(&d["eq18_as_printed_a"]),
        f(&d["corrected_melnikov_a"]),
    ));
    for tag in ["0p04", "0p08", "0p12115"] {
        let Some(resp) = read(
            dir,
            &format!("bifurcation/bifurcation_response_a{tag}.json"),
        ) else {
            continue;
        };
        let list: Vec<String> = resp["details"]["special_points"]
            .as_array()
            .into_iter()
            .flatten()
            .map(|s| {
                format!(
                    "{} at ω = {:.5}",
                    s["kind"].as_str().unwrap_or("?"),
                    s["parameter"].as_f64().unwrap_or(f64::NAN)
                )
            })
            .collect();
        r.push_str(&format!(
            "The frequency response at a = {} (`bifurcation/bifurcation_response_a{tag}.csv`), continued down ω from 4: {}.\n\n",
            resp["details"]["a"],
            list.join(", ")
        ));
    }
    r.push_str(&diagrams(dir, d));
    r.push_str(&curves_and_spectra(dir));
    r
}

/// The stroboscopic diagram, the attractors along it and from rest, beside the branch `d`.
fn diagrams(dir: &Path, d: &Value) -> String {
    let mut r = String::new();
    if let Some(dg) = read(dir, "bifurcation/bifurcation_diagram_omega1p5.json") {
        let e = &dg["details"]["escaped_values"];
        let last = dg["details"]["up_sweep_last_bounded"]["a"].as_f64();
        let spread = dg["details"]["up_sweep_last_bounded"]["section_spread_y"].as_f64();
        r.push_str(&format!(
            "The stroboscopic diagram up and down a at ω = 1.5 (`bifurcation/bifurcation_diagram_omega1p5.csv`): the state escaped at {} of the values going up and {} going down. Going up, each value starting from the attractor the previous one left, the state stays bounded up to a = {} (its section's spread in y there {}){}.\n\n",
            e["up"],
            e["down"],
            last.map_or("—".into(), |a| format!("{a:.5}")),
            spread.map_or("—".into(), |s| format!("{s:.2e}")),
            match (last, spread, d["stability_lost"]["a"].as_f64(), d["escape_threshold_from_rest"]["a"].as_f64()) {
                (Some(l), Some(sp), Some(ns), Some(esc)) if l > ns && sp > 1e-4 && ns > esc =>
                    ", past the Neimark-Sacker point and the escape threshold from rest: the section spreads on the invariant curve born at the Neimark-Sacker point",
                (Some(l), _, _, Some(esc)) if l > esc => ", past the escape threshold from rest",
                _ => "",
            }
        ));
    }
    if let Some(at) = read(dir, "bifurcation/bifurcation_attractors_omega1p5.json") {
        let d = &at["details"];
        let counts: Vec<String> = d["counts"]
            .as_object()
            .into_iter()
            .flatten()
            .map(|(k, v)| format!("{k}: {v}"))
            .collect();
        r.push_str(&format!(
            "Each value's attractor beside the branch (`bifurcation/bifurcation_attractors_omega1p5.csv`: the periodic orbit, or another set, or an escape): {}; going up, the last run of values off the periodic orbit is a in {}.\n\n",
            counts.join(", "),
            match d["up_sweep_last_run_off_the_orbit"].as_array() {
                Some(r) if r.len() == 2 => format!(
                    "[{:.6}, {:.6}]",
                    r[0].as_f64().unwrap_or(f64::NAN),
                    r[1].as_f64().unwrap_or(f64::NAN)
                ),
                _ => "no value".into(),
            }
        ));
    }
    if let Some(e) = read(
        dir,
        "bifurcation/bifurcation_escape_from_rest_omega1p5.json",
    ) {
        let d = &e["details"];
        r.push_str(&format!(
            "From rest, around the escape threshold a = {:.8} (`bifurcation/bifurcation_escape_from_rest_omega1p5.csv`, {} values {:.0e} apart): the outcome changes {} times — {}.\n\n",
            d["threshold"].as_f64().unwrap_or(f64::NAN),
            e["rows"],
            d["spacing"].as_f64().unwrap_or(f64::NAN),
            d["outcome_changes"],
            if d["outcome_changes"].as_u64().unwrap_or(0) > 1 {
                "the threshold is not a single crossing: windows of bounded motion far narrower than any sweep's grid lie beside it"
            } else {
                "a single crossing at this resolution"
            }
        ));
    }
    if let Some(at) = read(dir, "bifurcation/bifurcation_attractor_omega1p5.json") {
        let d = &at["details"];
        let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        let onset = &d["invariant_curve_onset"];
        let counts: Vec<String> = d["counts"]
            .as_object()
            .into_iter()
            .flatten()
            .map(|(k, v)| format!("{v} {k}"))
            .collect();
        r.push_str(&format!(
            "The attractor followed up a from the periodic orbit just below the Neimark-Sacker point (`bifurcation/bifurcation_attractor_omega1p5.csv`: each value's section classified, with its rotation number and Lyapunov spectrum): {}; the largest λ1 of a bounded value {:.1e} /time. An invariant curve first at a = {:.7}, with rotation number {:.6} where the orbit's critical multipliers give {:.6} (|arg μ|/2π); the followed state is last bounded at a = {:.10} and lost at {:.10} (bisection, {} trials).\n\n",
            counts.join(", "),
            rows(dir, "bifurcation/bifurcation_attractor_omega1p5.csv")
                .map_or(f64::NAN, |r| r.iter().map(|x| x[9]).filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max)),
            f(&onset["a"]),
            f(&onset["rotation_number"]),
            f(&onset["orbit_rotation_number"]),
            f(&d["last_bounded_a"]),
            f(&d["first_lost_a"]),
            d["bisection_trials"],
        ));
    }
    r
}

/// Where the orbit loses stability against where it escapes, the bifurcation curves in (ω, a)
/// and the Lyapunov spectra.
fn curves_and_spectra(dir: &Path) -> String {
    let mut r = String::new();
    if let Some(rows) = rows(dir, "bifurcation/bifurcation_stability_boundary.csv") {
        let both: Vec<&Vec<f64>> = rows
            .iter()
            .filter(|r| r[2].is_finite() && r[3].is_finite())
            .collect();
        let close = both
            .iter()
            .filter(|r| (r[2] - r[3]).abs() <= 0.1 * r[3])
            .count();
        let earlier = both.iter().filter(|r| r[3] < r[2]).count();
        r.push_str(&format!(
            "Over ω (`bifurcation/bifurcation_stability_boundary.csv`, {} frequencies in [0.5, 4]): the orbit from rest escapes before the resonant orbit first bifurcates at {} of the {} frequencies where both are found, and within 10 % of it at {}: where they agree, escape follows the loss of stability of the orbit (a fold or a Neimark-Sacker point); where escape comes far earlier, the transient from rest leaves the basin while a stable orbit still exists.\n\n",
            rows.len(),
            earlier,
            both.len(),
            close
        ));
    }
    if let Some(c) = read(dir, "bifurcation/bifurcation_curves.json") {
        let d = &c["details"];
        let curves: Vec<String> = d["curves"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|c| {
                let range = c["omega_range"].as_array()?;
                Some(format!(
                    "{} curve {} over ω in [{:.3}, {:.3}] ({} points)",
                    c["kind"].as_str()?,
                    c["curve"],
                    range.first()?.as_f64()?,
                    range.get(1)?.as_f64()?,
                    c["points"]
                ))
            })
            .collect();
        let checks = d["checks_against_the_branches_in_a"].as_array();
        let compared = checks.map_or(0, |c| c.iter().filter(|x| x["difference"].is_f64()).count());
        let unmatched = checks.map_or(0, |c| {
            c.iter().filter(|x| !x["difference"].is_f64()).count()
        });
        let failed = d["curves"]
            .as_array()
            .into_iter()
            .flatten()
            .filter(|c| c["points"] == 0)
            .filter_map(|c| {
                Some(format!(
                    "{} at ω = {}",
                    c["kind"].as_str()?,
                    c["seed_omega"]
                ))
            })
            .collect::<Vec<_>>();
        r.push_str(&format!(
            "The curves of those bifurcations in (ω, a) (`bifurcation/bifurcation_curves.csv`, continued from them with the test function of the monodromy matrix as one more equation): {}. At the {} frequencies where a curve crosses a first bifurcation of its kind, Newton on the extended system at that ω and the bisection along the branch in a agree to {:.1e} in a{}{}.\n\n",
            curves.join("; "),
            compared,
            d["largest_difference"].as_f64().unwrap_or(f64::NAN),
            if unmatched > 0 { format!(" ({unmatched} more in a curve's ω range are not on it but on another curve of the kind)") } else { String::new() },
            if failed.is_empty() { String::new() } else { format!("; not continued: {}", failed.join(", ")) },
        ));
    }
    if let Some(rows) = rows(dir, "bifurcation/bifurcation_spectrum.csv") {
        r.push_str("Lyapunov spectra from rest (`bifurcation/bifurcation_spectrum.csv`):\n\n| point | λ1 | λ2 | λ3 | λ4 | sum | trace of the Jacobian | D_KY | time |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for row in &rows {
            r.push_str(&format!(
                "| '{}' | {:.5} | {:.5} | {:.5} | {:.5} | {:.6} | {:.6} | {:.3} | {:.1} |\n",
                row[0], row[1], row[2], row[3], row[4], row[5], row[6], row[7], row[8]
            ));
        }
        r.push('\n');
        for row in rows
            .iter()
            .filter(|row| row.len() == 11 && row[10].is_finite())
        {
            r.push_str(&format!(
                "Point '{}' settles on the resonant orbit: averaged after a transient of {:.0}, its exponents equal the orbit's Floquet exponents ln|μ|/T (multiple shooting) to {:.1e}.\n\n",
                row[0], row[9], row[10]
            ));
        }
    }
    r
}
