//! Recurrence networks of three sets under the maximum norm, with the transitivity dimension
//! `ln T / ln(3/4)` of each (Donner et al. 2011): a circle (dimension 1), a flat 2-torus
//! (dimension 2) and the Hénon attractor, a fractal whose single-scale D_T depends on ε (near 1
//! at this link density: locally it is a bundle of lines; Donner et al. read the dimension from
//! the extremes of D_T over ε).
//!
//! `cargo run --example recurrence_network -p roadchaos-rqa [-- N]`

use roadchaos_rqa::{
    Norm, Points, Profile, Progress, Settings, Threshold, recurrence_network,
    transitivity_dimension,
};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(4000);
    // golden-ratio angles: spread evenly, no generator needed
    let angle = |i: usize, k: f64| (i as f64 * k).fract() * std::f64::consts::TAU;
    let circle = Points::from_columns(vec![
        (0..n).map(|i| angle(i, 0.618_033_988_75).cos()).collect(),
        (0..n).map(|i| angle(i, 0.618_033_988_75).sin()).collect(),
    ])
    .expect("circle");
    let (u, v): (Vec<f64>, Vec<f64>) = (0..n)
        .map(|i| (angle(i, 0.754_877_666), angle(i, 0.569_840_29)))
        .unzip();
    let torus = Points::from_columns(vec![
        u.iter().map(|a| a.cos()).collect(),
        u.iter().map(|a| a.sin()).collect(),
        v.iter().map(|a| a.cos()).collect(),
        v.iter().map(|a| a.sin()).collect(),
    ])
    .expect("torus");
    let (mut x, mut y) = (0.1, 0.1);
    let henon: Vec<f64> = (0..n + 100)
        .map(|_| {
            (x, y) = (1.0 - 1.4 * x * x + y, 0.3 * x);
            x
        })
        .skip(100)
        .collect();
    let henon = Points::delay_embedding(&henon, 2, 1).expect("Hénon");
    println!(
        "{:<14} {:>6} {:>9} {:>12} {:>8} {:>8} {:>14}",
        "set", "N", "links", "transitivity", "D_T", "C", "assortativity"
    );
    for (name, points) in [("circle", &circle), ("2-torus", &torus), ("Hénon", &henon)] {
        // the same link density for all three: 2 % of the pairs
        let settings = Settings {
            threshold: Threshold::RecurrenceRate(0.02),
            ..Settings::new(Norm::Maximum, 1.0, Profile::Pyunicorn)
        };
        let net = recurrence_network(points, &settings, None, &Progress::new()).expect("network");
        let g = &net.graph;
        let c = g.clustering();
        let t = c.transitivity.expect("triangles");
        println!(
            "{:<14} {:>6} {:>9} {:>12.4} {:>8.3} {:>8.4} {:>14.4}",
            name,
            g.len(),
            g.link_count(),
            t,
            transitivity_dimension(t).expect("T in (0, 1]"),
            c.global.expect("nodes"),
            g.assortativity().expect("degrees differ"),
        );
    }
}
