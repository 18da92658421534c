//! A split analysis merges into the single run's, bit for bit: every profile (Theiler windows,
//! LOI, border rules, white lines), auto and cross recurrence, any number of parts, parts in
//! any order; and merges of parts that do not fit together are refused.

use roadchaos_rqa::{
    Border, Engine, Norm, PartMerger, Points, Profile, Progress, RqaError, Settings, cross_rqa,
    merge_partials, partial_cross_rqa, partial_rqa, rqa,
};

use super::passes::logistic;

/// A series with long diagonal lines (a period-7 cycle with noise-free repeats) and stretches
/// of chaos, so that lines cross every band border.
fn mixed(n: usize) -> Vec<f64> {
    let chaos = logistic(n, 0.37);
    (0..n)
        .map(|i| {
            if (i / 90) % 2 == 0 {
                f64::from((i % 7) as u32) / 7.0
            } else {
                chaos[i]
            }
        })
        .collect()
}

#[test]
fn merged_parts_equal_the_single_run_for_every_profile() {
    let x = Points::delay_embedding(&mixed(611), 2, 1).unwrap();
    for profile in Profile::ALL {
        for eps in [0.05, 0.3] {
            let mut s = Settings::new(Norm::Euclidean, eps, profile);
            for border in [Border::Include, Border::Exclude] {
                s.conventions.border = border;
                let whole = rqa(&x, &s, Engine::MatrixFree, &Progress::new()).unwrap();
                assert_eq!(whole, rqa(&x, &s, Engine::Dense, &Progress::new()).unwrap());
                for parts in [1, 2, 3, 7, 64] {
                    let mut split: Vec<_> = (0..parts)
                        .map(|p| partial_rqa(&x, &s, p, parts).unwrap())
                        .collect();
                    split.reverse();
                    let merged = merge_partials(&split).unwrap();
                    assert_eq!(
                        merged, whole,
                        "{profile:?} ε = {eps} {border:?}, {parts} parts"
                    );
                }
            }
        }
    }
}

#[test]
fn merged_cross_parts_equal_the_single_run() {
    let x = Points::delay_embedding(&mixed(400), 2, 1).unwrap();
    let y = Points::delay_embedding(&mixed(530)[60..], 2, 1).unwrap();
    for profile in [
        Profile::Paper,
        Profile::RecurrenceAnalysisJl,
        Profile::Pyunicorn,
    ] {
        let mut s = Settings::new(Norm::Maximum, 0.1, profile);
        s.conventions.theiler_diagonal = 0;
        let whole = cross_rqa(&x, &y, &s, Engine::Dense, &Progress::new()).unwrap();
        assert_eq!(
            whole,
            cross_rqa(&x, &y, &s, Engine::MatrixFree, &Progress::new()).unwrap()
        );
        for parts in [1, 4, 5, 33] {
            let split: Vec<_> = (0..parts)
                .map(|p| partial_cross_rqa(&x, &y, &s, p, parts).unwrap())
                .collect();
            assert_eq!(
                merge_partials(&split).unwrap(),
                whole,
                "{profile:?}, {parts} parts"
            );
        }
    }
}

/// Large enough for the engine's parallel wavefronts and super-squares of several squares inside a
/// band (5000 points: 79 squares a side), parts whose bands are not multiples of a super-square.
#[test]
fn merged_parts_of_a_long_series_equal_the_single_run() {
    let x = Points::delay_embedding(&mixed(5000), 2, 1).unwrap();
    for profile in [Profile::Paper, Profile::RecurrenceAnalysisJl] {
        let s = Settings::new(Norm::Euclidean, 0.05, profile);
        let whole = rqa(&x, &s, Engine::MatrixFree, &Progress::new()).unwrap();
        for parts in [2, 5] {
            let split: Vec<_> = (0..parts)
                .map(|p| partial_rqa(&x, &s, p, parts).unwrap())
                .collect();
            assert_eq!(
                merge_partials(&split).unwrap(),
                whole,
                "{profile:?}, {parts} parts"
            );
        }
    }
}

#[test]
fn lines_crossing_every_border_are_joined() {
    // a constant series: every cell recurs, every diagonal is one line through all parts
    let x = Points::from_columns(vec![vec![1.0; 150]]).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    let split: Vec<_> = (0..10)
        .map(|p| partial_rqa(&x, &s, p, 10).unwrap())
        .collect();
    let merged = merge_partials(&split).unwrap();
    assert_eq!(
        merged,
        rqa(&x, &s, Engine::Dense, &Progress::new()).unwrap()
    );
    // one line of each length 1..149 on each side of the LOI, and the LOI
    for l in 1..150 {
        assert_eq!(merged.histograms.diagonal[l], 2, "length {l}");
    }
    assert_eq!(merged.histograms.diagonal[150], 1);
}

#[test]
fn merges_that_do_not_fit_are_refused() {
    let x = Points::delay_embedding(&logistic(300, 0.3), 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    let parts: Vec<_> = (0..3).map(|p| partial_rqa(&x, &s, p, 3).unwrap()).collect();
    assert_eq!(
        merge_partials(&parts[..2]).unwrap_err(),
        RqaError::MissingPart { part: 2, parts: 3 }
    );
    let twice = [parts[0].clone(), parts[1].clone(), parts[1].clone()];
    assert_eq!(
        merge_partials(&twice).unwrap_err(),
        RqaError::DuplicatePart { part: 1 }
    );
    let other = partial_rqa(
        &x,
        &Settings::new(Norm::Euclidean, 0.2, Profile::Paper),
        2,
        3,
    )
    .unwrap();
    assert_eq!(
        merge_partials(&[parts[0].clone(), parts[1].clone(), other]).unwrap_err(),
        RqaError::PartsDiffer { part: 2 }
    );
    // damaged content: a list of the wrong length, more recurrences on a diagonal than it
    // has cells, a histogram sum that would wrap
    let damaged = |edit: &dyn Fn(&mut roadchaos_rqa::Partial)| {
        let mut p = parts[1].clone();
        edit(&mut p);
        merge_partials(&[parts[0].clone(), p, parts[2].clone()]).unwrap_err()
    };
    assert!(matches!(
        damaged(&|p| {
            p.diagonal_counts.pop();
        }),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| p.diagonal_counts[5] = u64::MAX),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| p.diagonal_counts[298] += 300),
        RqaError::DamagedPart { part: 1, .. }
    ));
    let mut wraps = [parts[0].clone(), parts[1].clone(), parts[2].clone()];
    wraps[0].histograms.vertical[1] = u64::MAX - 1;
    wraps[1].histograms.vertical[1] = 2;
    assert!(matches!(
        merge_partials(&wraps).unwrap_err(),
        RqaError::DamagedPart { part: 0, .. }
    ));
    // lines that would cover more cells than the matrix's 299²
    assert!(matches!(
        damaged(&|p| p.histograms.vertical[299] += 300),
        RqaError::DamagedPart { part: 1, .. }
    ));
    // segments that are not the band's: a stretch moved, a column left out, runs longer than
    // their stretch, a diagonal beyond the matrix
    assert!(matches!(
        damaged(&|p| p.segments[0].start += 1),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| p.segments[0].head = p.segments[0].len + 1),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| p.segments.last_mut().unwrap().diagonal = 10_000),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| {
            p.column_segments.remove(3);
        }),
        RqaError::DamagedPart { part: 1, .. }
    ));
    assert!(matches!(
        damaged(&|p| p.column_segments[3].tail = p.column_segments[3].len + 1),
        RqaError::DamagedPart { part: 1, .. }
    ));
    // a part whose columns are not its band's
    let mut moved = parts[1].clone();
    moved.columns.1 += 1;
    assert_eq!(
        merge_partials(&[parts[0].clone(), moved, parts[2].clone()]).unwrap_err(),
        RqaError::PartsDiffer { part: 1 }
    );
    assert!(matches!(
        partial_rqa(&x, &s, 3, 3),
        Err(RqaError::BadPart {
            part: 3,
            parts: 3,
            ..
        })
    ));
    assert!(matches!(
        partial_rqa(&x, &s, 0, 0),
        Err(RqaError::BadPart { .. })
    ));
    assert!(matches!(
        partial_rqa(&x, &s, 0, 300),
        Err(RqaError::BadPart { .. })
    ));
    assert!(merge_partials(&[]).is_err());
}

#[test]
fn a_streamed_merge_takes_the_parts_in_band_order_only() {
    let x = Points::delay_embedding(&logistic(400, 0.3), 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    let parts: Vec<_> = (0..4).map(|p| partial_rqa(&x, &s, p, 4).unwrap()).collect();
    assert_eq!(
        PartMerger::new(&parts[1]).unwrap_err(),
        RqaError::MissingPart { part: 0, parts: 4 }
    );
    let mut merger = PartMerger::new(&parts[0]).unwrap();
    assert_eq!(
        merger.add(&parts[0]).unwrap_err(),
        RqaError::DuplicatePart { part: 0 }
    );
    assert_eq!(
        merger.add(&parts[2]).unwrap_err(),
        RqaError::MissingPart { part: 1, parts: 4 }
    );
    merger.add(&parts[1]).unwrap();
    assert_eq!(
        merger.clone().finish().unwrap_err(),
        RqaError::MissingPart { part: 2, parts: 4 }
    );
    merger.add(&parts[2]).unwrap();
    merger.add(&parts[3]).unwrap();
    assert_eq!(
        merger.finish().unwrap(),
        rqa(&x, &s, Engine::MatrixFree, &Progress::new()).unwrap()
    );
}
