//! The critical forcing curve F_c(ω) of a user's own potential — the softening Duffing oscillator
//! ẍ + c ẋ + α x − β x³ = F cos ωt — through the quadrature path (`critical_forcing` along the
//! orbit given as a closure), beside the textbook closed form
//! F_c = 2 c α^{3/2} sinh(π ω/√(2α)) / (3 π ω √β). F_c/c = 0.5745 at α = β = 1, ω = 0.5.
//!
//! `cargo run --example duffing_critical -p roadchaos-melnikov`

use roadchaos_melnikov::{Heteroclinic, critical_forcing};

fn main() {
    let (alpha, beta, c) = (1.0f64, 1.0f64, 0.1);
    let orbit = Heteroclinic::new(alpha, beta).expect("orbit");
    println!(
        "{:>6} {:>16} {:>16}",
        "omega", "F_c quadrature", "F_c closed form"
    );
    for k in 1..=10 {
        let w = 0.25 * k as f64;
        let q = critical_forcing(|s| orbit.v(s), c, w, 1.0 / orbit.rate()).expect("quadrature");
        let closed =
            2.0 * c * alpha.powf(1.5) * (std::f64::consts::PI * w / (2.0 * alpha).sqrt()).sinh()
                / (3.0 * std::f64::consts::PI * w * beta.sqrt());
        println!("{w:6.2} {q:16.10} {closed:16.10}");
    }
}
