//! One timed run per size of the full matrix-free RQA on the Rössler benchmark (m = 3, τ = 6,
//! ε = 1.2, Euclidean, l_min = 2): N = 50 000 and N ≈ 475 000 (set `RQA_SCALE_MAX` to stop
//! earlier; `RQA_SCALE_SIZES=a,b` picks the sizes). Prints wall times and measures. With
//! `RQA_SCALE_CROSS=1`, also the cross-recurrence of the series with the following stretch of
//! the same trajectory (the streamed engine). With `RQA_SCALE_PARTS=k`, also the split
//! analysis: the k parts of `partial_rqa` one after the other (each on all threads) and their
//! merge, checked equal to the single run. Run:
//! `cargo bench -p roadchaos-benches --bench rqa_scale`.

mod rossler;

use std::time::Instant;

use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Progress, Settings, cross_rqa, memory_estimate, merge_partials,
    partial_rqa, rqa,
};

fn main() {
    let max: usize = std::env::var("RQA_SCALE_MAX")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(475_000);
    let settings = Settings::new(Norm::Euclidean, 1.2, Profile::RecurrenceAnalysisJl);
    let cross = std::env::var("RQA_SCALE_CROSS").is_ok_and(|v| v == "1");
    let x = rossler::rossler_x(if cross { 2 * max + 24 } else { max + 12 });
    let sizes: Vec<usize> = std::env::var("RQA_SCALE_SIZES")
        .ok()
        .map(|v| v.split(',').filter_map(|s| s.parse().ok()).collect())
        .unwrap_or_else(|| vec![50_000, 475_000]);
    for n in sizes {
        if n > max {
            break;
        }
        let p = Points::delay_embedding(&x[..n + 12], 3, 6).unwrap();
        let t = Instant::now();
        let a = rqa(&p, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
        let secs = t.elapsed().as_secs_f64();
        let m = a.measures;
        println!(
            "N = {n}: {secs:.2} s ({:.2} ns per matrix cell), memory estimate {:.1} MB; RR = {:.6}, DET = {:.6}, L = {:.4}, LAM = {:.6}, TT = {:.4}, ENTR = {:.4}",
            secs * 1e9 / (n as f64 * n as f64),
            memory_estimate(n, Engine::MatrixFree) as f64 / 1e6,
            m.rr,
            m.det,
            m.l,
            m.lam,
            m.tt,
            m.entr
        );
        let parts: usize = std::env::var("RQA_SCALE_PARTS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(0);
        if parts > 0 {
            let t = Instant::now();
            let split: Vec<_> = (0..parts)
                .map(|k| partial_rqa(&p, &settings, k, parts).unwrap())
                .collect();
            let computed = t.elapsed().as_secs_f64();
            let segments: usize = split
                .iter()
                .map(|s| s.segments.len() + s.column_segments.len())
                .sum();
            let t = Instant::now();
            let merged = merge_partials(&split).unwrap();
            let merging = t.elapsed().as_secs_f64();
            assert!(merged == a, "the merged parts differ from the single run");
            println!(
                "split N = {n} into {parts} parts: {computed:.2} s for all parts ({:.2}x the single run), merge {:.3} s, {segments} open segments; equal to the single run",
                computed / secs,
                merging
            );
        }
        if cross {
            let q = Points::delay_embedding(&x[n + 12..2 * n + 24], 3, 6).unwrap();
            let t = Instant::now();
            let c = cross_rqa(&p, &q, &settings, Engine::MatrixFree, &Progress::new()).unwrap();
            let secs = t.elapsed().as_secs_f64();
            println!(
                "cross N = {n}: {secs:.2} s ({:.2} ns per matrix cell); RR = {:.6}, DET = {:.6}, LAM = {:.6}",
                secs * 1e9 / (n as f64 * n as f64),
                c.measures.rr,
                c.measures.det,
                c.measures.lam
            );
        }
    }
}
