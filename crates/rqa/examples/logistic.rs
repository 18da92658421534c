//! RQA of the logistic map at r = 4 (chaotic) beside a period-7 series, with every convention
//! profile: DET of the chaotic series lies clearly below the periodic one's 1, and the profiles
//! differ from each other on the same data.
//!
//! `cargo run --example logistic -p roadchaos-rqa [-- N]`

use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(3000);
    let mut x = 0.3;
    let chaotic: Vec<f64> = (0..n)
        .map(|_| {
            x = 4.0 * x * (1.0 - x);
            x
        })
        .collect();
    let periodic: Vec<f64> = (0..n).map(|i| (i % 7) as f64 / 7.0).collect();
    println!(
        "{:<20} {:<14} {:>8} {:>8} {:>8} {:>8} {:>8}",
        "profile", "series", "RR", "DET", "L", "LAM", "ENTR"
    );
    for profile in Profile::ALL {
        for (name, series) in [("logistic r=4", &chaotic), ("period 7", &periodic)] {
            let p = Points::delay_embedding(series, 2, 1).expect("embedding");
            let a = rqa(
                &p,
                &Settings::new(Norm::Euclidean, 0.02, profile),
                Engine::MatrixFree,
                &Progress::new(),
            )
            .expect("rqa");
            let m = a.measures;
            println!(
                "{:<20} {:<14} {:8.5} {:8.5} {:8.3} {:8.5} {:8.4}",
                profile.name(),
                name,
                m.rr,
                m.det,
                m.l,
                m.lam,
                m.entr
            );
        }
    }
}
