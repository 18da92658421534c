//! `roadchaos rqa … --network` end to end: the numbers are the library's, bit for bit; the
//! memory limit refuses before anything is written.

use std::path::{Path, PathBuf};

use roadchaos_rqa::{
    Norm, Points, Profile, Settings, Threshold, recurrence_network, resolve_epsilon,
    transitivity_dimension,
};
use serde_json::Value;

use crate::common::{ok, refused, run, s, tmp};
use roadchaos_parallel::Progress;

/// The logistic map's orbit as a one-column table; returns the path and the values.
fn table(dir: &Path, n: usize) -> (PathBuf, Vec<f64>) {
    let mut z = 0.41;
    let x: Vec<f64> = (0..n)
        .map(|_| {
            z = 3.95 * z * (1.0 - z);
            z
        })
        .collect();
    let csv: String = std::iter::once("x\n".to_owned())
        .chain(x.iter().map(|v| format!("{v}\n")))
        .collect();
    let path = dir.join("x.csv");
    std::fs::write(&path, csv).unwrap();
    (path, x)
}

fn bits(v: &Value) -> Option<u64> {
    v.as_f64().map(f64::to_bits)
}

#[test]
fn network_section_and_nodes_are_the_librarys() {
    let dir = tmp("rqa-network", "library");
    let (path, x) = table(&dir, 900);
    let nodes = dir.join("nodes.csv");
    let out = run(&[
        "rqa",
        s(&path),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "1",
        "--rr",
        "0.03",
        "--profile",
        "pyunicorn",
        "--norm",
        "maximum",
        "--network",
        "--network-paths",
        "--network-nodes",
        s(&nodes),
    ]);
    let v: Value = serde_json::from_str(&ok(&out)).unwrap();
    let net = &v["network"];
    let p = Points::delay_embedding(&x, 2, 1).unwrap();
    let settings = Settings {
        threshold: Threshold::RecurrenceRate(0.03),
        ..Settings::new(Norm::Maximum, 1.0, Profile::Pyunicorn)
    };
    let eps = resolve_epsilon(&p, &settings, &Progress::new()).unwrap();
    assert_eq!(v["epsilon"].as_f64().map(f64::to_bits), Some(eps.to_bits()));
    let lib = recurrence_network(&p, &settings, None, &Progress::new()).unwrap();
    let g = &lib.graph;
    let c = g.clustering();
    let paths = g.shortest_paths();
    assert_eq!(net["links"].as_u64(), Some(g.link_count()));
    assert_eq!(net["triangles"].as_u64(), Some(c.triangles));
    assert_eq!(net["network_theiler"].as_u64(), Some(1));
    assert_eq!(bits(&net["transitivity"]), c.transitivity.map(f64::to_bits));
    assert_eq!(
        bits(&net["transitivity_dimension"]),
        c.transitivity
            .and_then(transitivity_dimension)
            .map(f64::to_bits)
    );
    assert_eq!(bits(&net["global_clustering"]), c.global.map(f64::to_bits));
    assert_eq!(
        bits(&net["assortativity"]),
        g.assortativity().map(f64::to_bits)
    );
    assert_eq!(
        bits(&net["average_path_length"]),
        paths.average_path_length().map(f64::to_bits)
    );
    assert_eq!(net["diameter"].as_u64(), Some(paths.diameter as u64));
    assert!(
        c.transitivity.unwrap() > 0.3,
        "a chaotic orbit's network has triangles"
    );

    // one row per point, integers as integers
    let text = std::fs::read_to_string(&nodes).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("point,degree,local_clustering,betweenness")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), p.len());
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string());
        assert_eq!(r[1], g.degree(i).to_string());
        assert_eq!(r[2].parse::<f64>().unwrap().to_bits(), c.local[i].to_bits());
        assert_eq!(
            r[3].parse::<f64>().unwrap().to_bits(),
            paths.betweenness[i].to_bits()
        );
    }
}

#[test]
fn csv_gains_the_network_columns_with_empty_cells_for_undefined_values() {
    let dir = tmp("rqa-network", "csv");
    // points 1 apart recur with no one at ε = 0.5: no links, no triples
    let path = dir.join("steps.csv");
    std::fs::write(&path, (0..50).map(|i| format!("{i}\n")).collect::<String>()).unwrap();
    let out = ok(&run(&[
        "rqa",
        s(&path),
        "--eps",
        "0.5",
        "--network",
        "--format",
        "csv",
    ]));
    let mut lines = out.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(head.len(), row.len());
    let cell = |name: &str| row[head.iter().position(|h| *h == name).unwrap()];
    assert_eq!(cell("links"), "0");
    assert_eq!(cell("triangles"), "0");
    assert_eq!(cell("transitivity"), "");
    assert_eq!(cell("assortativity"), "");
    assert_eq!(cell("link_density"), "0.0");
    assert!(
        !head.contains(&"average_path_length"),
        "paths only with --network-paths"
    );
}

#[test]
fn refusals_leave_nothing_behind() {
    let dir = tmp("rqa-network", "refusals");
    let (path, _) = table(&dir, 3000);
    let (out, nodes) = (dir.join("out.json"), dir.join("nodes.csv"));
    // 3000 points at RR 0.2: about 900 000 links, 7 MB of lists, with the rest over a 5 MB limit
    let e = refused(&[
        "rqa",
        s(&path),
        "--rr",
        "0.2",
        "--network",
        "--network-nodes",
        s(&nodes),
        "-o",
        s(&out),
        "--max-memory",
        "5",
    ]);
    assert!(e.contains("links") && e.contains("bytes"), "{e}");
    assert!(!out.exists() && !nodes.exists());
    let e = refused(&["rqa", s(&path), "--eps", "0.1", "--network-paths"]);
    assert!(e.contains("--network"), "{e}");
    let e = refused(&[
        "rqa",
        s(&path),
        "--eps",
        "0.1",
        "--network",
        "--cross",
        s(&path),
    ]);
    assert!(e.contains("--cross"), "{e}");
}

#[test]
fn network_statistics_are_tested_against_the_surrogates_as_the_library_does() {
    use roadchaos_rqa::surrogates::Kind;
    use roadchaos_rqa::{
        Engine, NETWORK_STATISTICS, Progress, Statistics, SurrogateInput, SurrogateMethod,
        network_statistics, surrogate_test_with,
    };
    let dir = tmp("rqa-network", "surrogates");
    let (path, x) = table(&dir, 500);
    let values = dir.join("values.csv");
    let v: Value = serde_json::from_str(&ok(&run(&[
        "rqa",
        s(&path),
        "--column",
        "1",
        "--dim",
        "2",
        "--delay",
        "1",
        "--eps-std",
        "0.2",
        "--profile",
        "pyunicorn",
        "--network",
        "--surrogates",
        "9",
        "--surrogate-kind",
        "shuffle",
        "--seed",
        "5",
        "--surrogate-values",
        s(&values),
    ])))
    .unwrap();
    let settings = Settings {
        threshold: Threshold::FractionOfStd(0.2),
        ..Settings::new(Norm::Euclidean, 1.0, Profile::Pyunicorn)
    };
    let network = |p: &Points, s: &Settings| network_statistics(p, s, None);
    let test = surrogate_test_with(
        SurrogateInput::Series {
            x: &x,
            dim: 2,
            delay: 1,
        },
        SurrogateMethod::Series(Kind::Shuffle),
        9,
        5,
        &settings,
        Engine::MatrixFree,
        Some(Statistics {
            names: &NETWORK_STATISTICS,
            of: &network,
        }),
        &Progress::new(),
    )
    .unwrap();
    let section = &v["surrogates"]["network"];
    for (k, (name, sig)) in test.statistic_significance().into_iter().enumerate() {
        let entry = &section[name];
        let sig = sig.unwrap();
        assert_eq!(
            bits(&entry["observed"]),
            test.observed_statistics[k].map(f64::to_bits)
        );
        assert_eq!(
            bits(&v["network"][name]),
            test.observed_statistics[k].map(f64::to_bits)
        );
        assert_eq!(bits(&entry["mean"]), Some(sig.mean.to_bits()), "{name}");
        assert_eq!(
            bits(&entry["p_greater"]),
            Some(sig.p_greater.to_bits()),
            "{name}"
        );
        assert_eq!(entry["surrogates_defined"].as_u64(), Some(9));
    }
    // the values file: one column per statistic after the measures
    let text = std::fs::read_to_string(&values).unwrap();
    let head: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(&head[head.len() - 4..], &NETWORK_STATISTICS);
    for (line, run) in text.lines().skip(1).zip(&test.surrogates) {
        let cells: Vec<&str> = line.split(',').collect();
        let tail = &cells[cells.len() - 4..];
        for (cell, value) in tail.iter().zip(&run.statistics) {
            assert_eq!(
                cell.parse::<f64>().ok().map(f64::to_bits),
                value.map(f64::to_bits)
            );
        }
    }
}
