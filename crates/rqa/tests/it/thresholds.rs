//! Every measure for many thresholds in one sweep: each analysis equals the separate run of
//! both engines bit for bit (the dense engine builds each matrix on its own), in every
//! profile and norm, for auto and cross recurrence, over several sweeps, with repeated and
//! relative thresholds, at the matrix's edges and beyond the compact dimensions.

use roadchaos_rqa::{
    Border, Engine, Norm, Points, Profile, Progress, RqaError, Settings, Threshold, cross_rqa,
    cross_rqa_thresholds, rqa, rqa_thresholds, thresholds_memory_estimate,
};

use super::series::{lorenz_x, white_noise};

/// The separate runs of `thresholds`, by `engine`.
fn separately(
    x: &Points,
    y: Option<&Points>,
    norm: Norm,
    conventions: roadchaos_rqa::Conventions,
    thresholds: &[Threshold],
    engine: Engine,
) -> Vec<roadchaos_rqa::Analysis> {
    thresholds
        .iter()
        .map(|&threshold| {
            let s = Settings {
                norm,
                threshold,
                conventions,
            };
            match y {
                None => rqa(x, &s, engine, &Progress::new()),
                Some(y) => cross_rqa(x, y, &s, engine, &Progress::new()),
            }
            .unwrap()
        })
        .collect()
}

fn fixed(eps: &[f64]) -> Vec<Threshold> {
    eps.iter().map(|&e| Threshold::Fixed(e)).collect()
}

/// 20 thresholds (two sweeps), unsorted, one repeated, every profile and norm: each equals the
/// separate runs of both engines.
#[test]
fn every_threshold_is_its_separate_run() {
    // 1000 points: the last squares are partial; 3 dimensions (the compact kernel)
    let p = Points::delay_embedding(&lorenz_x(1006), 3, 3).unwrap();
    let eps: Vec<f64> = (0..19)
        .map(|k| 0.5 + 0.45 * ((k * 7) % 19) as f64)
        .collect();
    let mut grid = fixed(&eps);
    grid.push(Threshold::Fixed(eps[4]));
    for profile in Profile::ALL {
        for norm in [Norm::Euclidean, Norm::Maximum, Norm::Manhattan] {
            let conv = profile.conventions();
            let all = rqa_thresholds(&p, norm, &conv, &grid, &Progress::new()).unwrap();
            assert_eq!(all.len(), grid.len());
            for engine in [Engine::MatrixFree, Engine::Dense] {
                let one = separately(&p, None, norm, conv, &grid, engine);
                for (k, (a, b)) in all.iter().zip(&one).enumerate() {
                    assert_eq!(a, b, "{profile:?} {norm:?} {engine:?} threshold {k}");
                }
            }
            assert!(all[0].measures.det > 0.0 && all[0].recurrences > 0);
        }
    }
}

/// Cross recurrence of two series of different lengths, border lines excluded, and the
/// relative thresholds (a fraction of σ, of the diameter, a target RR) resolved as the
/// separate runs resolve them.
#[test]
fn cross_and_relative_thresholds_are_their_separate_runs() {
    let x = Points::delay_embedding(&lorenz_x(700), 2, 4).unwrap();
    let y = Points::delay_embedding(&lorenz_x(905)[200..], 2, 4).unwrap();
    let mut conv = Profile::Paper.conventions();
    conv.border = Border::Exclude;
    let grid = vec![
        Threshold::Fixed(3.0),
        Threshold::FractionOfStd(0.2),
        Threshold::FractionOfDiameter(0.05),
        Threshold::RecurrenceRate(0.02),
        Threshold::Fixed(1.0),
    ];
    let all = cross_rqa_thresholds(&x, &y, Norm::Euclidean, &conv, &grid, &Progress::new());
    let all = all.unwrap();
    let one = separately(&x, Some(&y), Norm::Euclidean, conv, &grid, Engine::Dense);
    assert_eq!(all, one);
    let auto = rqa_thresholds(&x, Norm::Maximum, &conv, &grid, &Progress::new()).unwrap();
    let one = separately(&x, None, Norm::Maximum, conv, &grid, Engine::MatrixFree);
    assert_eq!(auto, one);
    // five rules, five different ε
    let mut eps: Vec<f64> = all.iter().map(|a| a.epsilon).collect();
    eps.sort_by(f64::total_cmp);
    eps.dedup();
    assert_eq!(eps.len(), grid.len());
}

/// Beyond the compact kernel's 16 dimensions (each square column by column) and on noise
/// (short lines, many squares without recurrences at the smallest ε).
#[test]
fn many_dimensions_and_noise() {
    let noise = white_noise(600, 5);
    let p = Points::delay_embedding(&noise, 18, 1).unwrap();
    let grid = fixed(&[0.6, 0.9, 1.2, 1.5]);
    let conv = Profile::RecurrenceAnalysisJl.conventions();
    let all = rqa_thresholds(&p, Norm::Euclidean, &conv, &grid, &Progress::new()).unwrap();
    assert_eq!(
        all,
        separately(&p, None, Norm::Euclidean, conv, &grid, Engine::Dense)
    );
    let p = Points::delay_embedding(&noise, 2, 1).unwrap();
    let grid = fixed(&[0.001, 0.01, 0.05, 0.2]);
    let all = rqa_thresholds(&p, Norm::Euclidean, &conv, &grid, &Progress::new()).unwrap();
    assert_eq!(
        all,
        separately(&p, None, Norm::Euclidean, conv, &grid, Engine::Dense)
    );
}

#[test]
fn bad_grids_are_refused_and_memory_grows_with_the_sweep() {
    let p = Points::delay_embedding(&white_noise(100, 1), 2, 1).unwrap();
    let conv = Profile::Paper.conventions();
    let run =
        |grid: &[Threshold]| rqa_thresholds(&p, Norm::Euclidean, &conv, grid, &Progress::new());
    assert!(matches!(run(&[]), Err(RqaError::NoThresholds)));
    assert!(matches!(
        run(&[Threshold::Fixed(0.1), Threshold::Fixed(-1.0)]),
        Err(RqaError::BadThreshold { .. })
    ));
    assert!(matches!(
        run(&[Threshold::Fixed(f64::NAN)]),
        Err(RqaError::BadThreshold { .. })
    ));
    let y = Points::from_columns(vec![vec![0.0; 10]]).unwrap();
    assert!(matches!(
        cross_rqa_thresholds(
            &p,
            &y,
            Norm::Euclidean,
            &conv,
            &fixed(&[0.1]),
            &Progress::new()
        ),
        Err(RqaError::DimensionsDiffer { .. })
    ));
    let cancelled = Progress::new();
    cancelled.cancel();
    assert!(matches!(
        rqa_thresholds(&p, Norm::Euclidean, &conv, &fixed(&[0.1]), &cancelled),
        Err(RqaError::Cancelled)
    ));
    // each threshold of a sweep adds the same
    let m = |layers| thresholds_memory_estimate(100_000, layers, 2);
    assert_eq!(m(16) - m(1), 15 * (m(2) - m(1)));
    assert!(m(2) - m(1) > 100 * 100_000);
    // more than a sweep holds: the next sweep reuses the memory
    assert_eq!(
        thresholds_memory_estimate(100_000, 40, 2),
        thresholds_memory_estimate(100_000, 16, 2)
    );
}
