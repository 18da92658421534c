//! Skeletonized recurrence plots on their definition: the skeleton equals an independent
//! construction (a flood fill over the close-returns map's cells, 8-neighbourhood, the longest
//! run of each component kept), is contained in the matrix, symmetric, holds the LOI, is its
//! own skeleton, leaves isolated lines alone; its RQA is the dense RQA of the skeleton.

use proptest::prelude::*;
use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Progress, RecurrenceMatrix, RqaError, Settings,
    cross_recurrence_matrix, joint_recurrence_matrix, joint_rqa, recurrence_matrix, rqa,
    skeleton_joint_rqa, skeleton_rqa, skeletonize,
};

use super::passes::logistic;

/// The skeleton by its definition, cell by cell: the upper triangle's recurrent cells at
/// `(k, p)` (diagonal `k = j − i`, position `p = j`), their components under the
/// 8-neighbourhood of that grid, each component's longest run along `p` kept (ties: larger `k`,
/// then smaller `p`), mirrored.
fn by_definition(m: &RecurrenceMatrix) -> Vec<Vec<bool>> {
    let n = m.rows();
    let on = |k: usize, p: usize| p >= k && p < n && m.get(p - k, p);
    let mut label = vec![vec![usize::MAX; n]; n];
    let mut components = 0;
    for k in 0..n {
        for p in k..n {
            if !on(k, p) || label[k][p] != usize::MAX {
                continue;
            }
            let mut stack = vec![(k, p)];
            label[k][p] = components;
            while let Some((a, b)) = stack.pop() {
                for da in -1i64..=1 {
                    for db in -1i64..=1 {
                        let (c, d) = (a as i64 + da, b as i64 + db);
                        if c < 0 || d < 0 {
                            continue;
                        }
                        let (c, d) = (c as usize, d as usize);
                        if c < n && on(c, d) && label[c][d] == usize::MAX {
                            label[c][d] = components;
                            stack.push((c, d));
                        }
                    }
                }
            }
            components += 1;
        }
    }
    // runs: (component, length, k, first position)
    let mut best: Vec<Option<(usize, usize, usize)>> = vec![None; components];
    for k in (0..n).rev() {
        let mut p = k;
        while p < n {
            if !on(k, p) {
                p += 1;
                continue;
            }
            let start = p;
            while p < n && on(k, p) {
                p += 1;
            }
            let c = label[k][start];
            if best[c].is_none_or(|(len, _, _)| p - start > len) {
                best[c] = Some((p - start, k, start));
            }
        }
    }
    let mut s = vec![vec![false; n]; n];
    for (len, k, start) in best.into_iter().flatten() {
        for p in start..start + len {
            s[p - k][p] = true;
            s[p][p - k] = true;
        }
    }
    s
}

fn cells(m: &RecurrenceMatrix) -> Vec<Vec<bool>> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j)).collect())
        .collect()
}

fn matrix(x: &[f64], dim: usize, delay: usize, eps: f64) -> RecurrenceMatrix {
    let p = Points::delay_embedding(x, dim, delay).unwrap();
    recurrence_matrix(&p, &Settings::new(Norm::Euclidean, eps, Profile::Paper))
        .unwrap()
        .0
}

fn check(m: &RecurrenceMatrix) {
    let s = skeletonize(m, None).unwrap();
    let (grid, full) = (cells(&s), cells(m));
    assert_eq!(grid, by_definition(m));
    let n = m.rows();
    for i in 0..n {
        assert!(grid[i][i], "the LOI");
        for j in 0..n {
            assert_eq!(grid[i][j], grid[j][i]);
            assert!(!grid[i][j] || full[i][j], "({i}, {j}) is no recurrence");
        }
    }
    assert_eq!(skeletonize(&s, None).unwrap(), s, "its own skeleton");
}

#[test]
fn skeletons_follow_their_definition() {
    // tangential motion: a slowly sampled sine, thick bands along every period
    let sine: Vec<f64> = (0..260).map(|i| (0.07 * i as f64).sin()).collect();
    for eps in [0.05, 0.2, 0.5] {
        let m = matrix(&sine, 2, 10, eps);
        check(&m);
        assert!(skeletonize(&m, None).unwrap().count() < m.count());
    }
    // chaos: short lines, some touching
    check(&matrix(&logistic(240, 0.3), 2, 1, 0.1));
    check(&matrix(&logistic(240, 0.3), 1, 1, 0.3));
}

/// Exact repeats with a small ε: every line stands alone (period 7: the diagonals k = 7m,
/// whole), so the skeleton is the matrix.
#[test]
fn isolated_lines_are_kept() {
    let x: Vec<f64> = (0..200).map(|i| f64::from((i % 7) as u32)).collect();
    let m = matrix(&x, 1, 1, 0.5);
    assert_eq!(skeletonize(&m, None).unwrap(), m);
}

#[test]
fn a_skeletons_rqa_is_the_rqa_of_the_skeleton() {
    let sine: Vec<f64> = (0..400).map(|i| (0.07 * i as f64).sin()).collect();
    let p = Points::delay_embedding(&sine, 2, 10).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.2, Profile::RecurrenceAnalysisJl);
    let skeleton = skeleton_rqa(&p, &s, None, &Progress::new()).unwrap();
    let whole = rqa(&p, &s, Engine::Dense, &Progress::new()).unwrap();
    let m = skeletonize(&recurrence_matrix(&p, &s).unwrap().0, None).unwrap();
    assert_eq!(skeleton.recurrences, m.count() - p.len() as u64);
    assert!(skeleton.recurrences < whole.recurrences);
    // the bands are gone: fewer diagonal lines, so the mean line is longer
    let lines = |a: &roadchaos_rqa::Analysis| a.histograms.diagonal.iter().sum::<u64>();
    assert!(lines(&skeleton) < lines(&whole));
    assert!(skeleton.measures.l > whole.measures.l);
}

/// Joint recurrence: the skeleton of the joint matrix, which follows the definition too.
#[test]
fn a_joint_skeleton_is_the_skeleton_of_the_joint_matrix() {
    let a: Vec<f64> = (0..300).map(|i| (0.07 * i as f64).sin()).collect();
    let b: Vec<f64> = (0..300)
        .map(|i| 0.5 * (0.07 * i as f64 + 0.4).cos())
        .collect();
    let (x, y) = (
        Points::delay_embedding(&a, 2, 10).unwrap(),
        Points::delay_embedding(&b, 2, 10).unwrap(),
    );
    let s = Settings::new(Norm::Euclidean, 0.15, Profile::RecurrenceAnalysisJl);
    let joint = joint_recurrence_matrix(&x, &s, &y, &s).unwrap().0;
    check(&joint);
    let skeleton = skeletonize(&joint, None).unwrap();
    assert!(
        skeleton.count() > x.len() as u64,
        "more than the LOI's cluster"
    );
    let a = skeleton_joint_rqa(&x, &s, &y, &s, None, &Progress::new()).unwrap();
    let whole = joint_rqa(&x, &s, &y, &s, Engine::Dense, &Progress::new()).unwrap();
    assert_eq!(a.recurrences, skeleton.count() - x.len() as u64);
    assert!(a.recurrences < whole.recurrences);
    assert_eq!(
        skeleton_joint_rqa(&x, &s, &y.slice(0, 200), &s, None, &Progress::new()).unwrap_err(),
        RqaError::LengthMismatch { a: 290, b: 200 }
    );
}

#[test]
fn skeletons_refuse_what_they_cannot_do() {
    let x = Points::delay_embedding(&logistic(100, 0.3), 2, 1).unwrap();
    let y = Points::delay_embedding(&logistic(90, 0.6), 2, 1).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.2, Profile::Paper);
    let cross = cross_recurrence_matrix(&x, &y, &s).unwrap().0;
    assert!(matches!(
        skeletonize(&cross, None),
        Err(RqaError::NotSymmetric { rows: 99, cols: 89 })
    ));
    let m = recurrence_matrix(&x, &s).unwrap().0;
    assert!(matches!(
        skeletonize(&m, Some(100)),
        Err(RqaError::TooManyLines { max_bytes: 100, .. })
    ));
    let progress = Progress::new();
    progress.cancel();
    assert_eq!(
        skeleton_rqa(&x, &s, None, &progress).unwrap_err(),
        RqaError::Cancelled
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// Any series, any ε: the skeleton is the definition's.
    #[test]
    fn any_skeleton_follows_the_definition(
        x in prop::collection::vec(-1.0f64..1.0, 20..90),
        eps in 0.05f64..0.8,
    ) {
        check(&matrix(&x, 2, 1, eps));
    }
}
