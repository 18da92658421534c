//! The Helmholtz-Thompson oscillator `x'' + β x' + x − x² = F sin ωt` through the same
//! experiments as the quarter car: per frequency, the smallest forcing that escapes from rest.
//!
//! Run: `cargo run --example helmholtz -p roadchaos-model`

use roadchaos_escape::{Axis, Class, Progress, RunLength, Settling, sweep};
use roadchaos_model::HelmholtzThompson;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ht = HelmholtzThompson::new(0.1)?;
    let omegas = Axis::linear(0.5, 1.2, 8)?.values();
    let amps = Axis::logarithmic(1e-3, 0.3, 40)?.values();
    let points = sweep(
        &ht,
        &omegas,
        &amps,
        500.0,
        RunLength::Settling(Settling::default()),
        &Progress::new(),
    )?;
    println!("omega  smallest escaping F (from rest, beta = 0.1)");
    for (i, w) in omegas.iter().enumerate() {
        let row = &points[i * amps.len()..(i + 1) * amps.len()];
        match row.iter().find(|p| p.outcome.class() == Class::Escaped) {
            Some(p) => println!("{w:.3}  {:.4}", p.a),
            None => println!("{w:.3}  none up to {}", amps[amps.len() - 1]),
        }
    }
    Ok(())
}
