//! Recurrence networks: the links against the dense matrix, and the transitivity dimension of
//! sets of known dimension.

use crate::series::{henon_x, white_noise};
use roadchaos_rqa::{
    Conventions, Norm, Points, Profile, Progress, RqaError, Settings, Threshold, network_bytes,
    recurrence_matrix, recurrence_network, transitivity_dimension,
};

#[test]
fn links_are_the_off_diagonal_recurrences_of_the_dense_matrix() {
    let x = henon_x(700);
    let p = Points::delay_embedding(&x, 2, 1).unwrap();
    let window = Conventions {
        theiler_diagonal: 3,
        ..Profile::Paper.conventions()
    };
    for (norm, threshold, conventions) in [
        (
            Norm::Euclidean,
            Threshold::Fixed(0.2),
            Profile::Pyunicorn.conventions(),
        ),
        (
            Norm::Maximum,
            Threshold::RecurrenceRate(0.05),
            Profile::Paper.conventions(),
        ),
        (Norm::Manhattan, Threshold::FractionOfStd(0.3), window),
    ] {
        let s = Settings {
            norm,
            threshold,
            conventions,
        };
        let net = recurrence_network(&p, &s, None, &Progress::new()).unwrap();
        let (matrix, eps) = recurrence_matrix(&p, &s).unwrap();
        assert_eq!(net.epsilon.to_bits(), eps.to_bits());
        let w = conventions.theiler_diagonal.max(1);
        assert_eq!(net.theiler, w);
        let g = &net.graph;
        assert_eq!(g.len(), p.len());
        for i in 0..p.len() {
            let want: Vec<u32> = (0..p.len())
                .filter(|&j| i.abs_diff(j) >= w && matrix.get(i, j))
                .map(|j| j as u32)
                .collect();
            assert_eq!(g.neighbours(i), want.as_slice(), "{norm:?}, node {i}");
        }
        assert!(g.link_count() > 1000, "{norm:?}: {} links", g.link_count());
    }
}

#[test]
fn the_memory_limit_is_checked_before_the_lists_are_stored() {
    let p = Points::from_columns(vec![white_noise(300, 3)]).unwrap();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Pyunicorn);
    let net = recurrence_network(&p, &s, None, &Progress::new()).unwrap();
    let bytes = network_bytes(p.len(), net.graph.link_count());
    assert!(bytes >= net.graph.memory_bytes());
    assert!(recurrence_network(&p, &s, Some(bytes), &Progress::new()).is_ok());
    assert_eq!(
        recurrence_network(&p, &s, Some(bytes - 1), &Progress::new()),
        Err(RqaError::NetworkTooLarge {
            links: net.graph.link_count(),
            bytes,
            max_bytes: bytes - 1
        })
    );
}

/// `n` points spread uniformly over the flat `d`-torus `(cos u_k, sin u_k)_{k<d}` in `2d`
/// dimensions: a set of dimension `d` without a border.
fn torus(n: usize, d: usize, seed: u64) -> Points {
    let angles: Vec<Vec<f64>> = (0..d)
        .map(|k| {
            white_noise(n, seed + k as u64)
                .iter()
                .map(|u| u * std::f64::consts::TAU)
                .collect()
        })
        .collect();
    let columns = angles
        .iter()
        .flat_map(|u| {
            [
                u.iter().map(|a| a.cos()).collect(),
                u.iter().map(|a| a.sin()).collect(),
            ]
        })
        .collect();
    Points::from_columns(columns).unwrap()
}

#[test]
fn transitivity_dimension_of_tori() {
    // under the maximum norm a d-dimensional set has T → (3/4)^d as ε → 0 (measured here:
    // D_T = 1.003, 1.982, 2.947; the bias grows with the curvature ε brings in)
    for (d, n, eps, tolerance) in [
        (1, 3000, 0.05, 0.05),
        (2, 12000, 0.12, 0.05),
        (3, 12000, 0.3, 0.1),
    ] {
        let s = Settings::new(Norm::Maximum, eps, Profile::Pyunicorn);
        let net = recurrence_network(&torus(n, d, 11), &s, None, &Progress::new()).unwrap();
        let t = net.graph.transitivity().unwrap();
        let dim = transitivity_dimension(t).unwrap();
        let mean_degree = 2.0 * net.graph.link_count() as f64 / n as f64;
        assert!(mean_degree > 10.0, "d = {d}: mean degree {mean_degree}");
        assert!(
            (dim - d as f64).abs() < tolerance,
            "d = {d}: T = {t}, D_T = {dim} (mean degree {mean_degree})"
        );
    }
    assert_eq!(transitivity_dimension(0.75), Some(1.0));
    assert_eq!(transitivity_dimension(1.0), Some(0.0));
    assert_eq!(transitivity_dimension(0.0), None);
}
