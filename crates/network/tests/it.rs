//! The network measures against closed forms, pyunicorn's documented values and brute force.

use approx::assert_relative_eq;
use proptest::prelude::*;
use roadchaos_network::{Graph, NetworkError};

/// pyunicorn's `Network.SmallTestNetwork()`.
fn small_test_network() -> Graph {
    Graph::from_links(6, &[(0, 3), (0, 4), (0, 5), (1, 2), (1, 3), (1, 4), (2, 4)]).unwrap()
}

#[test]
fn pyunicorn_small_test_network() {
    // the values of pyunicorn's docstrings (printed to 4 digits there; exact fractions here)
    let g = small_test_network();
    assert_eq!(g.degrees(), vec![3, 3, 2, 2, 3, 1]);
    let c = g.clustering();
    assert_eq!(c.triangles, 1);
    let expected = [0.0, 1.0 / 3.0, 1.0, 0.0, 1.0 / 3.0, 0.0];
    for (a, b) in c.local.iter().zip(expected) {
        assert_relative_eq!(*a, b, max_relative = 1e-15);
    }
    assert_relative_eq!(c.global.unwrap(), 5.0 / 18.0, max_relative = 1e-15); // 0.2778
    assert_relative_eq!(c.transitivity.unwrap(), 3.0 / 11.0, max_relative = 1e-15); // 0.2727
    assert_relative_eq!(
        g.assortativity().unwrap(),
        -9.0 / 19.0,
        max_relative = 1e-14
    ); // -0.4737
    let p = g.shortest_paths();
    assert_eq!(p.betweenness, vec![4.5, 1.5, 0.0, 1.0, 3.0, 0.0]);
    assert_relative_eq!(
        p.average_path_length().unwrap(),
        5.0 / 3.0,
        max_relative = 1e-15
    );
    assert_eq!(p.diameter, 3);
    assert_relative_eq!(g.link_density().unwrap(), 7.0 / 15.0, max_relative = 1e-15);
}

#[test]
fn complete_star_and_path_closed_forms() {
    let n = 9;
    let complete: Vec<_> = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .collect();
    let k = Graph::from_links(n, &complete).unwrap();
    assert_eq!(k.transitivity(), Some(1.0));
    assert_eq!(k.global_clustering(), Some(1.0));
    assert_eq!(k.average_path_length(), Some(1.0));
    assert!(k.betweenness().iter().all(|&b| b == 0.0));
    assert_eq!(k.assortativity(), None, "every degree equal: 0/0");

    let star = Graph::from_links(n, &(1..n).map(|j| (0, j)).collect::<Vec<_>>()).unwrap();
    let leaves = (n - 1) as f64;
    assert_eq!(star.transitivity(), Some(0.0));
    assert_relative_eq!(star.assortativity().unwrap(), -1.0, max_relative = 1e-15);
    let p = star.shortest_paths();
    assert_eq!(
        p.betweenness[0].to_bits(),
        (leaves * (leaves - 1.0) / 2.0).to_bits()
    );
    assert!(p.betweenness[1..].iter().all(|&b| b == 0.0));
    let (pairs, length) = (
        2.0 * leaves + leaves * (leaves - 1.0),
        2.0 * leaves * leaves,
    );
    assert_relative_eq!(
        p.average_path_length().unwrap(),
        length / pairs,
        max_relative = 1e-15
    );

    let path = Graph::from_links(n, &(1..n).map(|j| (j - 1, j)).collect::<Vec<_>>()).unwrap();
    let p = path.shortest_paths();
    for (i, &b) in p.betweenness.iter().enumerate() {
        assert_eq!(
            b.to_bits(),
            ((i * (n - 1 - i)) as f64).to_bits(),
            "node {i} of a path"
        );
    }
    assert_relative_eq!(
        p.average_path_length().unwrap(),
        (n + 1) as f64 / 3.0,
        max_relative = 1e-15
    );
    assert_eq!(p.diameter, n - 1);
    assert_eq!(path.transitivity(), Some(0.0));
}

#[test]
fn undefined_values_are_none() {
    let empty = Graph::from_links(0, &[]).unwrap();
    assert_eq!(empty.global_clustering(), None);
    assert_eq!(empty.link_density(), None);
    let isolated = Graph::from_links(4, &[]).unwrap();
    assert_eq!(isolated.transitivity(), None);
    assert_eq!(isolated.assortativity(), None);
    assert_eq!(isolated.average_path_length(), None);
    assert_eq!(isolated.global_clustering(), Some(0.0));
    // two components: pairs across them are left out of the average
    let two = Graph::from_links(4, &[(0, 1), (2, 3)]).unwrap();
    assert_eq!(two.average_path_length(), Some(1.0));
}

#[test]
fn bad_links_are_refused_with_their_values() {
    assert_eq!(
        Graph::from_links(3, &[(0, 3)]),
        Err(NetworkError::NodeOutOfRange {
            i: 0,
            j: 3,
            nodes: 3
        })
    );
    assert_eq!(
        Graph::from_links(3, &[(1, 1)]),
        Err(NetworkError::SelfLoop { i: 1 })
    );
    assert_eq!(
        Graph::from_links(3, &[(0, 2), (2, 0)]),
        Err(NetworkError::DuplicateLink { i: 0, j: 2 })
    );
    // node 1 lists 0, node 0 lists nothing
    assert_eq!(
        Graph::from_neighbour_lists(vec![0, 0, 1], vec![0]),
        Err(NetworkError::Asymmetric { i: 0, j: 1 })
    );
    assert_eq!(
        Graph::from_neighbour_lists(vec![0, 2, 3, 4], vec![2, 1, 0, 0]),
        Err(NetworkError::Unsorted {
            i: 0,
            previous: 2,
            next: 1
        })
    );
    assert!(matches!(
        Graph::from_neighbour_lists(vec![0, 1], vec![]),
        Err(NetworkError::BadOffsets { .. })
    ));
    let e = Graph::from_neighbour_lists(vec![0, 1, 2], vec![1, 0]).unwrap();
    assert_eq!(e.link_count(), 1);
    assert_eq!(e.neighbours(0), &[1]);
}

/// Distances and shortest-path counts between all pairs (Floyd-Warshall with counting).
fn all_pairs(n: usize, adj: &[Vec<bool>]) -> (Vec<Vec<u32>>, Vec<Vec<f64>>) {
    const INF: u32 = u32::MAX / 4;
    let mut d = vec![vec![INF; n]; n];
    for i in 0..n {
        d[i][i] = 0;
        for j in 0..n {
            if adj[i][j] {
                d[i][j] = 1;
            }
        }
    }
    for k in 0..n {
        for i in 0..n {
            for j in 0..n {
                d[i][j] = d[i][j].min(d[i][k] + d[k][j]);
            }
        }
    }
    // σ_st by increasing distance: the paths to t's neighbours one step closer to s
    let mut sigma = vec![vec![0.0; n]; n];
    for s in 0..n {
        sigma[s][s] = 1.0;
        let mut by_distance: Vec<usize> = (0..n).filter(|&t| d[s][t] < INF).collect();
        by_distance.sort_by_key(|&t| d[s][t]);
        for &t in by_distance.iter().skip(1) {
            sigma[s][t] = (0..n)
                .filter(|&u| adj[u][t] && d[s][u] + 1 == d[s][t])
                .map(|u| sigma[s][u])
                .sum();
        }
    }
    (d, sigma)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Every measure against its definition, evaluated the slow way on a random network.
    #[test]
    fn measures_equal_their_definitions(n in 1usize..14, bits in proptest::collection::vec(any::<bool>(), 91)) {
        let mut adj = vec![vec![false; n]; n];
        let mut links = Vec::new();
        let mut b = bits.iter();
        for i in 0..n {
            for j in i + 1..n {
                if *b.next().unwrap() {
                    adj[i][j] = true;
                    adj[j][i] = true;
                    links.push((j, i));
                }
            }
        }
        let g = Graph::from_links(n, &links).unwrap();
        let k: Vec<usize> = (0..n).map(|i| adj[i].iter().filter(|&&a| a).count()).collect();
        prop_assert_eq!(g.degrees(), k.clone());
        // triangles by triples
        let mut t = vec![0u64; n];
        for i in 0..n { for j in i + 1..n { for l in j + 1..n {
            if adj[i][j] && adj[j][l] && adj[i][l] { t[i] += 1; t[j] += 1; t[l] += 1; }
        }}}
        prop_assert_eq!(g.triangles(), t.clone());
        let c = g.clustering();
        for i in 0..n {
            let pairs = k[i] * k[i].saturating_sub(1) / 2;
            let want = if pairs == 0 { 0.0 } else { t[i] as f64 / pairs as f64 };
            prop_assert!((c.local[i] - want).abs() < 1e-15);
        }
        let triples: usize = k.iter().map(|&k| k * k.saturating_sub(1) / 2).sum();
        match c.transitivity {
            None => prop_assert_eq!(triples, 0),
            Some(tr) => prop_assert!((tr - t.iter().sum::<u64>() as f64 / triples as f64).abs() < 1e-15),
        }
        // assortativity: the Pearson correlation over both ends of every link
        let ends: Vec<(f64, f64)> = links.iter()
            .flat_map(|&(i, j)| [(k[i] as f64, k[j] as f64), (k[j] as f64, k[i] as f64)])
            .collect();
        let m = ends.len() as f64;
        let mean = ends.iter().map(|e| e.0).sum::<f64>() / m;
        let cov = ends.iter().map(|e| (e.0 - mean) * (e.1 - mean)).sum::<f64>() / m;
        let var = ends.iter().map(|e| (e.0 - mean).powi(2)).sum::<f64>() / m;
        match g.assortativity() {
            None => prop_assert!(ends.is_empty() || var < 1e-12),
            Some(r) => prop_assert!((r - cov / var).abs() < 1e-9, "{} against {}", r, cov / var),
        }
        // paths: σ_st(v) = σ_sv σ_vt when v lies on a shortest s-t path
        let (d, sigma) = all_pairs(n, &adj);
        let p = g.shortest_paths();
        let (mut pairs, mut total) = (0u64, 0u64);
        for s in 0..n { for t in 0..n {
            if s != t && sigma[s][t] > 0.0 { pairs += 1; total += u64::from(d[s][t]); }
        }}
        prop_assert_eq!(p.connected_pairs, pairs);
        prop_assert_eq!(p.total_length, total);
        for v in 0..n {
            let mut b = 0.0;
            for s in 0..n { for t in s + 1..n {
                if s != v && t != v && sigma[s][t] > 0.0 && d[s][v] + d[v][t] == d[s][t] {
                    b += sigma[s][v] * sigma[v][t] / sigma[s][t];
                }
            }}
            prop_assert!((p.betweenness[v] - b).abs() <= 1e-12 * b.max(1.0), "node {}: {} against {}", v, p.betweenness[v], b);
        }
    }
}

#[test]
fn the_same_numbers_on_one_and_two_threads() {
    // a random geometric network of 1500 points on a circle with jitter
    let n = 1500;
    let angle = |i: usize| (i as f64 * 0.618_033_988_75).fract() * std::f64::consts::TAU;
    let mut links = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let d = (angle(i) - angle(j)).abs();
            if d.min(std::f64::consts::TAU - d) < 0.02 + 0.01 * ((i * j) % 7) as f64 / 7.0 {
                links.push((i, j));
            }
        }
    }
    let g = Graph::from_links(n, &links).unwrap();
    let on = |threads| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| (g.clustering(), g.shortest_paths()))
    };
    let (one, two) = (on(1), on(2));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one.1.betweenness), bits(&two.1.betweenness));
    assert_eq!(bits(&one.0.local), bits(&two.0.local));
    assert_eq!(
        one.0.global.map(f64::to_bits),
        two.0.global.map(f64::to_bits)
    );
    assert!(one.1.betweenness.iter().any(|&b| b > 0.0));
}

proptest! {
    /// Neighbour lists are accepted exactly when they are symmetric: a network's own lists pass,
    /// and the same lists with one entry dropped are refused, naming the missing link.
    #[test]
    fn neighbour_lists_are_checked_for_symmetry(n in 2usize..30, bits in proptest::collection::vec(any::<bool>(), 435), drop in any::<proptest::sample::Index>()) {
        let mut b = bits.iter();
        let links: Vec<(usize, usize)> = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|_| *b.next().unwrap())
            .collect();
        let g = Graph::from_links(n, &links).unwrap();
        let offsets: Vec<usize> = std::iter::once(0)
            .chain((0..n).scan(0, |t, i| { *t += g.degree(i); Some(*t) }))
            .collect();
        let lists: Vec<u32> = (0..n).flat_map(|i| g.neighbours(i).to_vec()).collect();
        prop_assert_eq!(Graph::from_neighbour_lists(offsets.clone(), lists.clone()), Ok(g.clone()));
        if !lists.is_empty() {
            let at = drop.index(lists.len());
            let owner = offsets.partition_point(|&o| o <= at) - 1;
            let (mut o, mut l) = (offsets, lists);
            let gone = l.remove(at) as usize;
            for x in &mut o[owner + 1..] { *x -= 1; }
            prop_assert_eq!(
                Graph::from_neighbour_lists(o, l),
                Err(NetworkError::Asymmetric { i: owner, j: gone })
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Sparse networks (their triangles counted from the lists, dense ones from bit rows):
    /// the triangles against the triples, and a sparse network against the same links with
    /// enough added to make it dense.
    #[test]
    fn triangles_of_sparse_networks(n in 130usize..260, pairs in proptest::collection::vec((0usize..260, 0usize..260), 0..200)) {
        let mut adj = vec![vec![false; n]; n];
        let mut links = Vec::new();
        for (a, b) in pairs {
            let (i, j) = (a % n, b % n);
            if i != j && !adj[i][j] {
                adj[i][j] = true;
                adj[j][i] = true;
                links.push((i, j));
            }
        }
        let g = Graph::from_links(n, &links).unwrap();
        prop_assert!(Graph::triangle_scratch_bytes(n, g.link_count()) == 4 * n as u64, "counted from the lists");
        let mut t = vec![0u64; n];
        for i in 0..n { for j in i + 1..n { if adj[i][j] { for l in j + 1..n {
            if adj[j][l] && adj[i][l] { t[i] += 1; t[j] += 1; t[l] += 1; }
        }}}}
        prop_assert_eq!(g.triangles(), t);
        // a clique on the first 60 nodes makes it dense enough for the bit rows
        let mut dense = links.clone();
        for i in 0..60 { for j in i + 1..60 { if !adj[i][j] { dense.push((i, j)); adj[i][j] = true; adj[j][i] = true; } } }
        let d = Graph::from_links(n, &dense).unwrap();
        prop_assert!(Graph::triangle_scratch_bytes(n, d.link_count()) > 4 * n as u64, "counted from bit rows");
        let mut t = vec![0u64; n];
        for i in 0..n { for j in i + 1..n { if adj[i][j] { for l in j + 1..n {
            if adj[j][l] && adj[i][l] { t[i] += 1; t[j] += 1; t[l] += 1; }
        }}}}
        prop_assert_eq!(d.triangles(), t);
    }
}
