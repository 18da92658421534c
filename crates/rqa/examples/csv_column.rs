//! RQA of one column of a CSV file with time-delay embedding: the library used directly on your
//! own data (the `roadchaos rqa` command does the same with every option).
//!
//! `cargo run --example csv_column -p roadchaos-rqa -- FILE COLUMN [M TAU EPS]`
//! (without arguments it analyses a generated sine wave).

use roadchaos_rqa::{Engine, Norm, Points, Profile, Progress, Settings, rqa};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let series: Vec<f64> = match args.first() {
        Some(path) => {
            let col: usize = args.get(1).and_then(|c| c.parse().ok()).unwrap_or(1);
            let text = std::fs::read_to_string(path).expect("readable file");
            text.lines()
                .filter_map(|l| {
                    l.split(|c: char| c == ',' || c.is_whitespace())
                        .filter(|f| !f.is_empty())
                        .nth(col - 1)?
                        .parse()
                        .ok()
                })
                .collect()
        }
        None => (0..2000).map(|i| (0.05 * i as f64).sin()).collect(),
    };
    let m = args.get(2).and_then(|v| v.parse().ok()).unwrap_or(2);
    let tau = args.get(3).and_then(|v| v.parse().ok()).unwrap_or(5);
    let eps = args.get(4).and_then(|v| v.parse().ok()).unwrap_or(0.1);
    let p = match Points::delay_embedding(&series, m, tau) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    };
    let a = rqa(
        &p,
        &Settings::new(Norm::Euclidean, eps, Profile::Paper),
        Engine::MatrixFree,
        &Progress::new(),
    )
    .expect("rqa");
    println!("{} points (m = {m}, tau = {tau}), eps = {eps}", p.len());
    println!("{:#?}", a.measures);
}
