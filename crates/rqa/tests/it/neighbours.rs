//! A fixed amount of nearest neighbours against its definition, cell by cell: each column's
//! threshold from a full sort of its distances, the matrix, its lines counted naively (both
//! triangles, or pyunicorn's upper triangle doubled), for every norm and both comparisons;
//! exactly `k` recurrences per column; the refusals.

use roadchaos_rqa::{
    Border, Comparison, Conventions, Diagonals, Norm, Points, Profile, Progress, RqaError, fan_rqa,
};

use super::series::{lorenz_x, white_noise};

/// The distance as the engines accumulate it, coordinate by coordinate.
fn dist(a: &[f64], b: &[f64], norm: Norm) -> f64 {
    let mut acc = 0.0f64;
    for (x, y) in a.iter().zip(b) {
        let d = x - y;
        acc = match norm {
            Norm::Euclidean => acc + d * d,
            Norm::Maximum => acc.max(d.abs()),
            Norm::Manhattan => acc + d.abs(),
        };
    }
    if norm == Norm::Euclidean {
        acc.sqrt()
    } else {
        acc
    }
}

/// Run lengths of `cells` into `hist` (black) and `white`, border lines kept.
fn runs(cells: &[bool], hist: &mut [u64], white: Option<&mut [u64]>) {
    let mut white = white;
    let mut i = 0;
    while i < cells.len() {
        let (v, start) = (cells[i], i);
        while i < cells.len() && cells[i] == v {
            i += 1;
        }
        match (v, white.as_mut()) {
            (true, _) => hist[i - start] += 1,
            (false, Some(w)) => w[i - start] += 1,
            (false, None) => {}
        }
    }
}

/// The matrix by its definition and its histograms: (recurrences, diagonal, vertical, white).
fn by_definition(
    p: &Points,
    norm: Norm,
    k: usize,
    c: &Conventions,
    diagonals: Diagonals,
) -> (u64, Vec<u64>, Vec<u64>, Vec<u64>) {
    let n = p.len();
    let pts: Vec<Vec<f64>> = (0..n).map(|i| p.point(i)).collect();
    let mut m = vec![vec![false; n]; n];
    for j in 0..n {
        let mut d: Vec<f64> = (0..n).map(|i| dist(&pts[i], &pts[j], norm)).collect();
        let column = d.clone();
        d.sort_by(f64::total_cmp);
        for i in 0..n {
            m[i][j] = match c.comparison {
                Comparison::LessEqual => column[i] <= d[k - 1],
                Comparison::Less => column[i] < d[k],
            };
        }
    }
    let recurrences = m.iter().flatten().filter(|&&b| b).count() as u64;
    let mut diag = vec![0u64; n + 1];
    for kk in -(n as isize - 1)..n as isize {
        let skip = match diagonals {
            Diagonals::BothTriangles => kk.unsigned_abs() < c.theiler_diagonal,
            Diagonals::UpperDoubled => kk < 1 || kk.unsigned_abs() < c.theiler_diagonal,
        };
        if skip {
            continue;
        }
        let cells: Vec<bool> = (0..n)
            .filter_map(|i| {
                let j = i as isize + kk;
                (j >= 0 && (j as usize) < n).then(|| m[i][j as usize])
            })
            .collect();
        runs(&cells, &mut diag, None);
    }
    if diagonals == Diagonals::UpperDoubled {
        diag.iter_mut().for_each(|v| *v *= 2);
    }
    let (mut vert, mut white) = (vec![0u64; n + 1], vec![0u64; n + 1]);
    for j in 0..n {
        let col: Vec<bool> = (0..n)
            .map(|i| m[i][j] && i.abs_diff(j) >= c.theiler_vertical)
            .collect();
        runs(&col, &mut vert, Some(&mut white));
    }
    (recurrences, diag, vert, white)
}

#[test]
fn the_matrix_and_its_lines_are_the_definitions() {
    // 700 points: squares cut at the matrix's edge; chaos and noise
    let series = [
        Points::delay_embedding(&lorenz_x(704), 3, 2).unwrap(),
        Points::delay_embedding(&white_noise(701, 3), 2, 1).unwrap(),
    ];
    for p in &series {
        for norm in [Norm::Euclidean, Norm::Maximum, Norm::Manhattan] {
            for (profile, diagonals) in [
                (Profile::Paper, Diagonals::BothTriangles),
                (Profile::Pyunicorn, Diagonals::UpperDoubled),
                (Profile::RecurrenceAnalysisJl, Diagonals::BothTriangles),
            ] {
                let c = profile.conventions();
                for k in [1, 7, 40] {
                    let a = fan_rqa(p, norm, k, &c, diagonals, &Progress::new()).unwrap();
                    let (rec, diag, vert, white) = by_definition(p, norm, k, &c, diagonals);
                    let at = format!("{profile:?} {norm:?} k = {k}");
                    assert_eq!(a.histograms.diagonal, diag, "{at}");
                    assert_eq!(a.histograms.vertical, vert, "{at}");
                    assert_eq!(a.histograms.white, white, "{at}");
                    if c.theiler_rr == 0 {
                        assert_eq!(a.recurrences, rec, "{at}");
                    }
                    // distinct distances: exactly k per column
                    assert_eq!(rec, (k * p.len()) as u64, "{at}");
                }
            }
        }
    }
}

#[test]
fn bad_neighbour_counts_are_refused() {
    let p = Points::delay_embedding(&white_noise(50, 1), 2, 1).unwrap();
    let c = Profile::Paper.conventions();
    for k in [0, 49, 1000] {
        assert!(matches!(
            fan_rqa(
                &p,
                Norm::Euclidean,
                k,
                &c,
                Diagonals::BothTriangles,
                &Progress::new()
            ),
            Err(RqaError::BadNeighbours { .. })
        ));
    }
    let stop = Progress::new();
    stop.cancel();
    assert!(matches!(
        fan_rqa(&p, Norm::Euclidean, 3, &c, Diagonals::BothTriangles, &stop),
        Err(RqaError::Cancelled)
    ));
    let mut border = c;
    border.border = Border::Exclude;
    assert!(
        fan_rqa(
            &p,
            Norm::Euclidean,
            3,
            &border,
            Diagonals::UpperDoubled,
            &Progress::new()
        )
        .is_ok()
    );
}

/// The adaptive neighbourhood size by its definition: the full distance matrix, each point's
/// others sorted (ties by index), `k` rounds of linking each point in order to its nearest
/// point not linked yet, the lines counted cell by cell.
fn adaptive_by_definition(p: &Points, k: usize, c: &Conventions) -> (u64, Vec<u64>, Vec<u64>) {
    let n = p.len();
    let pts: Vec<Vec<f64>> = (0..n).map(|i| p.point(i)).collect();
    let order: Vec<Vec<usize>> = (0..n)
        .map(|l| {
            let mut o: Vec<usize> = (0..n).filter(|&i| i != l).collect();
            o.sort_by(|&a, &b| {
                let (da, db) = (
                    dist(&pts[a], &pts[l], Norm::Euclidean),
                    dist(&pts[b], &pts[l], Norm::Euclidean),
                );
                da.total_cmp(&db).then(a.cmp(&b))
            });
            o
        })
        .collect();
    let mut m = vec![vec![false; n]; n];
    for round in 0..k {
        for l in 0..n {
            if let Some(&j) = order[l][round..].iter().find(|&&j| !m[l][j]) {
                m[l][j] = true;
                m[j][l] = true;
            }
        }
    }
    let recurrences = m.iter().flatten().filter(|&&b| b).count() as u64;
    let mut diag = vec![0u64; n + 1];
    for kk in -(n as isize - 1)..n as isize {
        if kk.unsigned_abs() < c.theiler_diagonal {
            continue;
        }
        let cells: Vec<bool> = (0..n)
            .filter_map(|i| {
                let j = i as isize + kk;
                (j >= 0 && (j as usize) < n).then(|| m[i][j as usize])
            })
            .collect();
        runs(&cells, &mut diag, None);
    }
    let mut vert = vec![0u64; n + 1];
    for j in 0..n {
        let col: Vec<bool> = (0..n)
            .map(|i| m[i][j] && i.abs_diff(j) >= c.theiler_vertical)
            .collect();
        runs(&col, &mut vert, None);
    }
    (recurrences, diag, vert)
}

#[test]
fn the_adaptive_neighbourhood_is_its_definition() {
    let p = Points::delay_embedding(&lorenz_x(500), 3, 2).unwrap();
    for profile in [Profile::Pyunicorn, Profile::Paper] {
        let c = profile.conventions();
        for k in [1, 4, 15] {
            let a = roadchaos_rqa::adaptive_rqa(
                &p,
                Norm::Euclidean,
                k,
                &c,
                Diagonals::BothTriangles,
                &Progress::new(),
            )
            .unwrap();
            let (rec, diag, vert) = adaptive_by_definition(&p, k, &c);
            assert_eq!(a.recurrences, rec, "{profile:?} k = {k}");
            assert_eq!(a.histograms.diagonal, diag, "{profile:?} k = {k}");
            assert_eq!(a.histograms.vertical, vert, "{profile:?} k = {k}");
            // each point linked to at least k others, symmetric, no LOI
            assert!(rec >= (k * p.len()) as u64 && rec % 2 == 0);
            let upper = roadchaos_rqa::adaptive_rqa(
                &p,
                Norm::Euclidean,
                k,
                &c,
                Diagonals::UpperDoubled,
                &Progress::new(),
            )
            .unwrap();
            if c.theiler_diagonal >= 1 {
                assert_eq!(
                    upper.histograms.diagonal, a.histograms.diagonal,
                    "symmetric"
                );
            }
        }
    }
    assert!(matches!(
        roadchaos_rqa::adaptive_rqa(
            &p,
            Norm::Euclidean,
            p.len(),
            &Profile::Paper.conventions(),
            Diagonals::BothTriangles,
            &Progress::new()
        ),
        Err(RqaError::BadNeighbours { .. })
    ));
}
