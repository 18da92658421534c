//! The section on the paper's car on random roads (ISO 8608).

use std::path::Path;

use super::read::{cells, read};

/// The REPORT's section on random roads, empty if the item did not run.
pub(super) fn section(dir: &Path) -> String {
    let (Some(comfort), Some(map), Some(harmonic)) = (
        cells(dir, "random_roads/comfort.csv"),
        cells(dir, "random_roads/escape_map.csv"),
        read(dir, "random_roads/harmonic_threshold.json"),
    ) else {
        return String::new();
    };
    let num = |c: &str| c.parse::<f64>().unwrap_or(f64::NAN);
    let mut r = String::from(
        "### The paper's car on random roads (ISO 8608)\n\nThe paper's dimensionless car given a body frequency of 1 Hz (τ = 2π t/s) and a length unit of 0.4 m, which puts the saddle of its well at 10 cm of suspension travel (neither is in the paper; `docs/model.md`), Eq. 8 as derived, started resting on the road, driven over ISO 8608 profiles (w = 2, 0.011–2.83 cycles/m, random phases).\n\nRide numbers of one drive per class and speed (`random_roads/comfort.csv`; the body acceleration weighted by ISO 2631-1's W_k; an escaped drive's numbers cover it up to its escape):\n\n| class | speed [m/s] | a_w [m/s²] | VDV [m/s^1.75] | crest factor | travel RMS [cm] | tyre load RMS [1] | escape after [s] |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for c in &comfort {
        if c.len() == 11 {
            let escape = if c[10].is_empty() {
                "—".to_string()
            } else {
                format!("{:.2}", num(&c[10]))
            };
            r.push_str(&format!(
                "| {} | {:.0} | {:.3} | {:.3} | {:.2} | {:.2} | {:.3} | {escape} |\n",
                c[0],
                num(&c[1]),
                num(&c[2]),
                num(&c[3]),
                num(&c[4]),
                100.0 * num(&c[5]),
                num(&c[7])
            ));
        }
    }
    let lowest = &harmonic["details"]["lowest"];
    let v_harmonic = lowest["road velocity rms [m/s]"].as_f64();
    r.push_str(&format!(
        "\nEscape (`random_roads/escape_map.csv`, `escape_map.svg`, `escape_vs_road_velocity.svg`): per cell of (G_d(n₀), speed), {} drives over roads of {} m. On the harmonic road from rest (`random_roads/harmonic_threshold.csv`, {} s), the lowest RMS road velocity that lifts the car out of the well is {} (at ω = {}, a = {}). Per speed, the first cell up the PSDs whose escape probability reaches 1/2:\n\n| speed [m/s] | G_d(n₀) [m³] | class | RMS road velocity [m/s] | escape probability | over the harmonic threshold |\n| --- | --- | --- | --- | --- | --- |\n",
        map.first().map_or("?".into(), |c| c[4].clone()),
        read(dir, "random_roads/escape_map.json")
            .map_or("?".into(), |m| m["details"]["road"]["length [m]"].to_string()),
        harmonic["details"]["horizon [s]"],
        v_harmonic.map_or("— (none escaped)".into(), |v| format!("{v:.3} m/s")),
        lowest["omega"].as_f64().map_or("—".into(), |w| format!("{w:.2}")),
        lowest["a"].as_f64().map_or("—".into(), |a| format!("{a:.3}")),
    ));
    let mut speeds: Vec<String> = Vec::new();
    for c in &map {
        if !speeds.contains(&c[2]) {
            speeds.push(c[2].clone());
        }
    }
    for v in &speeds {
        let first = map
            .iter()
            .filter(|c| &c[2] == v)
            .find(|c| num(&c[6]) >= 0.5);
        match first {
            Some(c) => r.push_str(&format!(
                "| {:.0} | {:.3e} | {} | {:.3} | {:.2} | {} |\n",
                num(v),
                num(&c[1]),
                c[0],
                num(&c[3]),
                num(&c[6]),
                v_harmonic.map_or("—".into(), |h| format!("{:.1}×", num(&c[3]) / h)),
            )),
            None => r.push_str(&format!(
                "| {:.0} | — | — | — | below 1/2 everywhere | — |\n",
                num(v)
            )),
        }
    }
    r.push_str("\nA random road spreads its velocity over the whole band (for w = 2 its velocity spectrum is white up to v n_max), so only the part near the car's resonances drives it; the last column says how many times the RMS road velocity of the most dangerous harmonic road a random road needs to lift the car out of the well as often as not.\n\n");
    r
}
