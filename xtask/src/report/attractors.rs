//! The section on the basins of every attractor at ω = 1.5 and the route from rest to escape
//! told by its attractors (item `attractors`).

use std::path::Path;

use serde_json::Value;

use super::read::{cells, read};

/// The section, empty if the item did not run.
pub(super) fn section(dir: &Path) -> String {
    let Some(route) = read(dir, "attractors/route_to_escape.json") else {
        return String::new();
    };
    let mut r = String::from("## The escape told by its attractors (beyond the paper)\n\n");
    r.push_str(&basins(dir));
    r.push_str(&erosion(dir));
    r.push_str(&route_text(dir, &route["details"]));
    r
}

/// A largest Lyapunov exponent above this (1/time), and above 4/T for the spectrum's time T
/// (the finite-time error of a zero exponent), is a chaotic set's, below it an invariant
/// curve's (the item `bifurcation`'s threshold).
const CHAOTIC_LAMBDA: f64 = 2e-3;

/// Two forcing amplitudes this close are one within the bisections' tolerances (the escape
/// threshold from rest is found to 1e-7).
pub(super) const SAME_A: f64 = 2e-7;

/// What an aperiodic attractor with largest λ₁ `lambda` over a spectrum of `time` time units
/// is, in words.
pub(super) fn kind_words(lambda: f64, time: f64) -> String {
    let chaotic = CHAOTIC_LAMBDA.max(4.0 / time);
    if lambda < chaotic {
        format!("an invariant curve (λ₁ at most {lambda:.1e} /time, below {chaotic:.0e})")
    } else {
        format!("a chaotic set (λ₁ up to {lambda:.1e} /time, above {chaotic:.0e})")
    }
}

/// The spacing of the path's fine part (the full run's), in forcing amplitude.
const FINE: f64 = 2e-5;

/// A number to 10 decimals, or `—`.
fn f10(v: &Value) -> String {
    v.as_f64().map_or("—".to_string(), |x| format!("{x:.10}"))
}

/// A number to 7 decimals, or `—`.
fn f7(v: &Value) -> String {
    v.as_f64().map_or("—".to_string(), |x| format!("{x:.7}"))
}

/// The two basins: their attractors, shares and where the rest state goes.
fn basins(dir: &Path) -> String {
    let mut r = String::new();
    for name in ["basin_a0p08", "basin_a0p1208"] {
        let Some(b) = read(dir, &format!("attractors/{name}.json")) else {
            continue;
        };
        let d = &b["details"];
        let list: Vec<String> = d["attractors"]
            .as_object()
            .into_iter()
            .flatten()
            .map(|(k, at)| {
                let lambda = at["lyapunov"]
                    .as_f64()
                    .map_or(String::new(), |l| format!(", λ₁ = {l:.1e} /time"));
                let rotation = at["rotation_number"]
                    .as_f64()
                    .map_or(String::new(), |x| format!(", rotation number {x:.4}"));
                format!(
                    "{k} ({}{lambda}{rotation}) {:.2} % of the cells",
                    at["kind"].as_str().unwrap_or("?"),
                    100.0 * at["fraction"].as_f64().unwrap_or(f64::NAN)
                )
            })
            .collect();
        r.push_str(&format!(
            "At a = {} (`attractors/{name}.csv`, {}×{} initial (y, v) across the unforced well, x2 on its steady state; attractors in `{name}_attractors.csv`, the map in `{name}.svg`): {}; the rest escapes. The state from rest goes to {}.\n\n",
            d["a"],
            d["grid"][0],
            d["grid"][1],
            if list.is_empty() { "no attractor".to_string() } else { list.join("; ") },
            d["from_rest"].as_str().unwrap_or("?"),
        ));
    }
    r
}

/// The shares along a: where each track is born and dies.
fn erosion(dir: &Path) -> String {
    let Some(s) = read(dir, "attractors/shares_along_a.json") else {
        return String::new();
    };
    let d = &s["details"];
    // tracks that last at least three forcings; the others are cells still settling
    let all: Vec<(&String, &Value)> = d["tracks"].as_object().into_iter().flatten().collect();
    let lasting = |t: &Value| {
        let born = t["born_at_a"].as_f64().unwrap_or(f64::NEG_INFINITY);
        let died = t["died_at_a"].as_f64().unwrap_or(f64::INFINITY);
        died - born > 2.5 * FINE
    };
    let tracks: Vec<String> = all
        .iter()
        .filter(|(_, t)| lasting(t))
        .map(|(k, t)| {
            format!(
                "{k} {} {} (largest share {:.2} %)",
                t["born_at_a"]
                    .as_f64()
                    .map_or("from the path's start".into(), |x| format!("from a = {x}")),
                t["died_at_a"]
                    .as_f64()
                    .map_or("to the path's end".into(), |x| format!("to {x}")),
                100.0 * t["largest_fraction"].as_f64().unwrap_or(f64::NAN)
            )
        })
        .collect();
    let brief = all.len() - tracks.len();
    let escaped: Vec<String> = cells(dir, "attractors/shares_along_a.csv")
        .into_iter()
        .flatten()
        .filter(|c| c.get(2).is_some_and(|l| l == "escaped"))
        .filter_map(|c| {
            let a: f64 = c.get(1)?.parse().ok()?;
            let share: f64 = c.get(5)?.parse().ok()?;
            [0.01, 0.05, 0.09, 0.12, 0.1209]
                .iter()
                .any(|x| (a - x).abs() < 1e-9)
                .then(|| format!("{:.1} % at a = {a}", 100.0 * share))
        })
        .collect();
    format!(
        "Every basin's share along a (`attractors/shares_along_a.csv`, {} cells per value; the tracks' strobe points in `tracks_along_a.csv`): {}; {brief} more tracks last under three forcings (cells still settling after the map's most periods, near a birth). The escaping share: {}.\n\n",
        d["grid"],
        tracks.join("; "),
        escaped.join(", ")
    )
}

/// Which attractor the state from rest settles on, its birth, what it is, and its loss beside
/// the escape threshold from rest.
fn route_text(dir: &Path, d: &Value) -> String {
    let rows = cells(dir, "attractors/route_to_escape.csv").unwrap_or_default();
    // the rows where the state from rest goes there
    let col = |k: usize| -> Vec<f64> {
        rows.iter()
            .filter(|r| r.get(4).is_some_and(|x| x == "true"))
            .filter_map(|r| r.get(k)?.parse().ok())
            .collect()
    };
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if v.is_empty() {
            "—".to_string()
        } else {
            format!("{lo:.4} to {hi:.4}")
        }
    };
    let lambda = col(6);
    let lost = &d["lost"];
    let threshold = &d["escape_threshold_from_rest"];
    let verdict = match (
        lost["last_bounded_a"].as_f64(),
        lost["first_lost_a"].as_f64(),
        threshold["a"].as_f64(),
    ) {
        (Some(lo), Some(hi), Some(x)) => {
            let apart = (x - 0.5 * (lo + hi)).abs();
            format!(
                "the escape threshold from rest, a = {x:.10} (horizon {}, bisection to 1e-7), lies {apart:.1e} from that loss: {}",
                threshold["horizon"],
                if apart <= SAME_A {
                    "escape from rest is the loss of this attractor (a crisis), not a crossing of the resonant orbit's basin boundary"
                } else {
                    "escape from rest is not where this attractor is lost"
                }
            )
        }
        _ => format!("the loss or the escape threshold was not found ({lost}, {threshold})"),
    };
    format!(
        "**The route to escape.** The state from rest leaves the resonant orbit ({}) for the attractor {} from a = {} on (the fine path's spacing): {} around the orbit, its section spread in y by {} a units, rotation number {} turns per period, λ₁ = {} /time (at each a where the state from rest goes there; spectrum from its last strobe point, `attractors/route_to_escape.csv`), while the resonant orbit is still stable (its Neimark-Sacker point lies higher) and keeps a basin of its own beside it. The grid first finds the set at a = {} (not at {}); followed down a it is kept to a = {} and spirals onto the orbit at {}: it is born apart from the orbit, with a basin of its own (the two coexist). Followed up a it is last bounded at a = {} and lost at {} (bisection to 1e-9); {verdict}.\n\n",
        d["resonant_orbit"].as_str().unwrap_or("?"),
        d["attractor_from_rest"].as_str().unwrap_or("?"),
        d["from_rest_reaches_it_from_a"],
        kind_words(
            d["largest_lambda_1"].as_f64().unwrap_or(f64::NAN),
            d["spectrum_time"].as_f64().unwrap_or(f64::NAN),
        ),
        range(&col(10)),
        range(&col(5)),
        range(&lambda),
        d["born"]["first_on_grid_a"],
        d["born"]["previous_grid_a"],
        f7(&d["born"]["followed_down_last_kept_a"]),
        f7(&d["born"]["followed_down_gone_a"]),
        f10(&lost["last_bounded_a"]),
        f10(&lost["first_lost_a"]),
    )
}
