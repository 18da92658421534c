//! Physical parameters in SI units → the paper's dimensionless groups → one simulation of the
//! quarter car on a harmonic road, stopped if it escapes from the potential well.
//!
//! `cargo run --example physical_to_simulation -p roadchaos-model [-- ROAD_AMPLITUDE_M]`

use roadchaos_model::{
    Harmonic, PhysicalParams, QuarterCar, Variant, escape_event, saddle, sprung_mass,
};
use roadchaos_ode::{Dop853, Integrator, Options, Output, Termination};

fn main() {
    let a: f64 = std::env::args()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.05);
    // a 250 kg body on a softening spring over a 50 kg wheel
    let phys = PhysicalParams {
        m1: 250.0,
        m2: 50.0,
        c1: 0.25,
        c2: 125.0,
        alpha1: 250.0,
        alpha2: 250.0,
        beta1: -4000.0,
    };
    let p = phys.to_dimensionless().expect("valid parameters");
    println!(
        "dimensionless: C1 = {}, C2 = {}, A1 = {}, A2 = {}, A3 = {}, M = {}",
        p.c1, p.c2, p.a1, p.a2, p.a3, p.m_ratio
    );
    println!(
        "saddles at y = ±{:.4} m",
        saddle(p.a3).expect("softening spring")
    );
    // road: amplitude a metres, 1.5 rad/s in physical time → ω / A1 in dimensionless time
    let road = Harmonic::new(a, 1.5)
        .expect("finite")
        .to_dimensionless(p.a1);
    let car = QuarterCar::new(p, road, Variant::Derived).expect("model");
    let escape = [escape_event(p.a3, 2.0).expect("escape bound")];
    let mut peak: f64 = 0.0;
    let sol = Integrator::new(Dop853::new(), Options::default().rtol(1e-10).atol(1e-12))
        .solve_with_events(
            &car,
            0.0,
            [0.0; 4],
            500.0,
            Output::Grid { dt: 0.01 },
            &escape,
            &mut |_t, s: &[f64; 4]| peak = peak.max(sprung_mass(s).0.abs()),
        )
        .expect("simulation");
    match sol.termination {
        Termination::Completed => {
            println!("road amplitude {a} m: bounded, peak body displacement {peak:.4} m")
        }
        Termination::Event { .. } => println!("road amplitude {a} m: escaped at τ = {:.2}", sol.t),
    }
}
