//! `cargo xtask reproduce`: each item regenerates one figure or table of the paper as CSV files
//! with JSON sidecars (parameters, solver, initial conditions, git revision, wall time).

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::context::Context;
use crate::error::Result;

/// What `reproduce` was asked to do.
pub struct Config {
    /// Reduced sizes.
    pub quick: bool,
    /// Sweeps without early stopping.
    pub full_length: bool,
    /// Output folder.
    pub out: PathBuf,
    /// Only these items.
    pub only: Option<Vec<String>>,
    /// Also the items beyond the paper.
    pub extended: bool,
}

/// One reproducible item of the paper.
pub struct Item {
    /// Name used by `--only`.
    pub name: &'static str,
    /// Beyond the paper: run with `--extended` (or when named in `--only`).
    pub extended: bool,
    /// One line on what it makes.
    pub what: &'static str,
    run: fn(&Context) -> Result<Vec<PathBuf>>,
}

/// Every item, in the paper's order.
pub const ITEMS: &[Item] = &[
    Item {
        name: "fig2",
        extended: false,
        what: "potential V(y) for several A3 and the heteroclinic orbits (derived and as printed)",
        run: crate::paper::melnikov::fig2,
    },
    Item {
        name: "fig3",
        extended: false,
        what: "computed stable/unstable manifolds and their splitting vs the Melnikov prediction",
        run: crate::paper::melnikov::fig3,
    },
    Item {
        name: "fig4",
        extended: false,
        what: "critical amplitude curves: Eq. 18 as printed and corrected, omega in (0, 5], zoom",
        run: crate::paper::melnikov::fig4,
    },
    Item {
        name: "fig5",
        extended: false,
        what: "time series of the sprung-mass displacement x1 for points '1' and '2', δt = 0.00418",
        run: crate::paper::series::fig5,
    },
    Item {
        name: "fig6",
        extended: false,
        what: "phase portraits (x1, dx1/dτ) for points '1' and '2'",
        run: crate::paper::series::fig6,
    },
    Item {
        name: "fig7",
        extended: false,
        what: "the transient of point '2' up to escape, and escape times over initial conditions",
        run: crate::paper::rqa::fig7,
    },
    Item {
        name: "fig8",
        extended: false,
        what: "the ε-neighbourhood of a reference point on the embedded trajectory [y, x2]",
        run: crate::paper::rqa::fig8,
    },
    Item {
        name: "fig9",
        extended: false,
        what: "recurrence plots of '1' and '2' at ε = 0.01 (PNG and recurrent pairs)",
        run: crate::paper::rqa::fig9,
    },
    Item {
        name: "fig10",
        extended: false,
        what: "recurrence rate versus ε for '1' and '2'",
        run: crate::paper::rqa::fig10,
    },
    Item {
        name: "table1",
        extended: false,
        what: "RR, DET, LAM, L_ENTR of '1' and '2' beside the paper's, and their sensitivity",
        run: crate::paper::table1::table1,
    },
    Item {
        name: "escape_stats",
        extended: true,
        what: "beyond: escape-time survival and escape rate of point '2' over initial states",
        run: crate::beyond::extended::escape_stats,
    },
    Item {
        name: "basin",
        extended: true,
        what: "beyond: basin erosion at omega = 1.5, the global integrity measure versus a",
        run: crate::beyond::extended::basin,
    },
    Item {
        name: "windowed",
        extended: true,
        what: "beyond: windowed RQA along the escape transient of point '2'",
        run: crate::beyond::extended::windowed,
    },
    Item {
        name: "boundary",
        extended: true,
        what: "beyond: chaos map over (omega, a) and the simulated chaos/escape boundary beside the Melnikov curves",
        run: crate::beyond::extended::boundary,
    },
    Item {
        name: "helmholtz",
        extended: true,
        what: "beyond: the Helmholtz-Thompson oscillator through the same experiments, its escape boundary beside its Melnikov curve",
        run: crate::beyond::extended::helmholtz,
    },
    Item {
        name: "bifurcation",
        extended: true,
        what: "beyond: the resonant orbit at omega = 1.5 continued in a (where it loses stability), the frequency response at a = 0.08, the stroboscopic diagram up and down a, the Lyapunov spectra of '1' and '2'",
        run: crate::bifurcation::bifurcation,
    },
    Item {
        name: "attractors",
        extended: true,
        what: "beyond: the basins of every attractor at omega = 1.5 (point '1' and a = 0.1208), every basin's share along a, and the route from rest to escape told by its attractors",
        run: crate::bifurcation::route::attractors,
    },
    Item {
        name: "significance",
        extended: true,
        what: "beyond: Table 1's RR, DET, LAM, L_ENTR of '1' and '2' against IAAFT and twin surrogates (rank p-values, z-scores)",
        run: crate::beyond::significance::significance,
    },
    Item {
        name: "quasi_periodic",
        extended: true,
        what: "beyond: the sweep's quasi-periodic points against the resonant orbit's multipliers and lambda at T up to 1e5",
        run: crate::bifurcation::quasi_periodic::quasi_periodic,
    },
    Item {
        name: "random_roads",
        extended: true,
        what: "beyond: the paper's car on ISO 8608 random roads (1 Hz body, 0.4 m length unit): one drive, ISO 2631-1 comfort per class and speed, the escape probability over (G_d(n0), speed) beside the harmonic road's escape threshold at the same RMS road velocity",
        run: crate::beyond::random_roads::random_roads,
    },
];

/// Removes the hidden temporary files a killed run left in `out` and its item folders (the
/// writer's `.<name>.<random>.tmp` and `.roadchaos-probe*`: a SIGKILL gives it no chance to),
/// so that a rerun leaves the folder as an uninterrupted run does.
fn remove_leftovers(out: &std::path::Path) -> Result<()> {
    let Ok(top) = std::fs::read_dir(out) else {
        return Ok(());
    };
    let mut folders = vec![out.to_path_buf()];
    folders.extend(top.flatten().map(|e| e.path()).filter(|p| p.is_dir()));
    for folder in folders {
        let Ok(entries) = std::fs::read_dir(&folder) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let ours = name.starts_with('.')
                && (name.ends_with(".tmp") || name.starts_with(".roadchaos-probe"));
            if ours && e.path().is_file() {
                std::fs::remove_file(e.path())
                    .map_err(|err| format!("{}: {err}", e.path().display()))?;
            }
        }
    }
    Ok(())
}

pub fn run(cfg: &Config) -> Result<()> {
    if let Some(only) = &cfg.only {
        for name in only {
            if !ITEMS.iter().any(|i| i.name == name) {
                let known: Vec<_> = ITEMS.iter().map(|i| i.name).collect();
                return Err(format!("unknown item {name:?}; known: {}", known.join(", ")).into());
            }
        }
    }
    if cfg.out.as_os_str().is_empty() {
        return Err("--out: the path is empty".into());
    }
    if cfg.out.exists() && !cfg.out.is_dir() {
        return Err(format!("--out {}: is not a folder", cfg.out.display()).into());
    }
    // a rerun into a used folder invalidates the old manifest first: until this run writes its
    // own at the very end, the folder cannot verify
    match std::fs::remove_file(cfg.out.join(crate::manifest::MANIFEST)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(format!(
                "--out {}: cannot invalidate its old manifest: {e}",
                cfg.out.display()
            )
            .into());
        }
        _ => {}
    }
    remove_leftovers(&cfg.out)?;
    let ctx = Context {
        out: cfg.out.clone(),
        quick: cfg.quick,
        full_length: cfg.full_length,
        revision: git_revision(),
        classes_from_rest: std::cell::OnceCell::new(),
    };
    let start = Instant::now();
    let mut summary = Vec::new();
    for item in ITEMS {
        if cfg.only.is_none() && item.extended && !cfg.extended {
            continue;
        }
        if cfg
            .only
            .as_ref()
            .is_some_and(|o| !o.iter().any(|n| n == item.name))
        {
            continue;
        }
        let t = Instant::now();
        let spinner = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
            let s = indicatif::ProgressBar::new_spinner();
            s.set_message(format!("{:<6} {}", item.name, item.what));
            s.enable_steady_tick(std::time::Duration::from_millis(120));
            s
        });
        if spinner.is_none() {
            eprintln!("{:<6} {} ...", item.name, item.what);
        }
        let files = (item.run)(&ctx)?;
        if let Some(s) = spinner {
            s.finish_with_message(format!(
                "{:<6} done in {:.2} s",
                item.name,
                t.elapsed().as_secs_f64()
            ));
        }
        summary.push((item.name, t.elapsed().as_secs_f64(), files));
    }
    let mut listed: Vec<(String, PathBuf)> = summary
        .iter()
        .flat_map(|(name, _, files)| files.iter().map(move |f| (name.to_string(), f.clone())))
        .collect();
    let out = ctx.out.as_path();
    let rels: Vec<String> = listed
        .iter()
        .map(|(_, f)| {
            f.strip_prefix(out)
                .unwrap_or(f)
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    listed.extend(
        crate::report::write(out, &rels)?
            .into_iter()
            .map(|p| ("report".to_string(), p)),
    );
    crate::manifest::write(out, &listed)?;
    // the summary: a reader that stops early (`| head`) is not an error, the files are written
    let mut text = format!(
        "\nwrote to {} (report: {}):\n",
        ctx.out.display(),
        ctx.out.join("REPORT.md").display()
    );
    for (name, secs, files) in &summary {
        text.push_str(&format!("  {name:<6} {secs:>7.2} s\n"));
        for f in files {
            text.push_str(&format!("         {}\n", f.display()));
        }
    }
    text.push_str(&format!(
        "total {:.2} s{}\n",
        start.elapsed().as_secs_f64(),
        if cfg.quick { " (--quick)" } else { "" }
    ));
    let _ = std::io::Write::write_all(&mut std::io::stdout().lock(), text.as_bytes());
    Ok(())
}

fn git_revision() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_else(|| "unknown".into())
}

/// Checks a reproduction folder ([`crate::manifest::verify`]) and says how many files it holds.
pub fn verify(dir: &Path) -> Result<()> {
    let n = crate::manifest::verify(dir)?;
    let _ = std::io::Write::write_all(
        &mut std::io::stdout().lock(),
        format!(
            "{}: {n} files verified (sizes, SHA-256, tables, sidecars, images)\n",
            dir.display()
        )
        .as_bytes(),
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::{POINTS, Window, simulate_from};
    use crate::paper::rqa::{EPS, HEADLINE_SAMPLING, PAPER_TABLE1, headline_for, table1_headline};
    use roadchaos_model::presets;
    use roadchaos_rqa::{Engine, Points, Profile, Progress, Settings, rqa};
    use serde_json::Value;

    fn tmp(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("roadchaos-xtask-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    /// Two quick runs write byte-identical CSV files, and the folder verifies.
    #[test]
    fn quick_reproduction_is_deterministic_and_verifies() {
        let (a, b) = (tmp("a"), tmp("b"));
        for out in [&a, &b] {
            run(&Config {
                quick: true,
                full_length: false,
                out: out.clone(),
                only: None,
                extended: false,
            })
            .unwrap();
        }
        verify(&a).unwrap();
        let manifest: Value =
            serde_json::from_str(&std::fs::read_to_string(a.join("manifest.json")).unwrap())
                .unwrap();
        let mut csvs = 0;
        for entry in manifest["files"].as_array().unwrap() {
            let rel = entry["file"].as_str().unwrap();
            if rel.ends_with(".csv") {
                assert_eq!(
                    std::fs::read(a.join(rel)).unwrap(),
                    std::fs::read(b.join(rel)).unwrap(),
                    "{rel}"
                );
                csvs += 1;
            }
        }
        // fig5 and fig6, fig2, fig3, fig4, fig7, fig8, fig9, fig10, table1
        assert_eq!(csvs, 8 + 3 + 4 + 3 + 2 + 1 + 2 + 2 + 3);
        for d in [a, b] {
            let _ = std::fs::remove_dir_all(d);
        }
    }

    /// The README's Table 1 and the committed Fig. 4a are what the code computes now.
    #[test]
    fn committed_outputs_are_current() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        let (_, md, _) =
            crate::paper::rqa::table1_headline(&crate::paper::rqa::headline_for(false)).unwrap();
        assert!(
            readme.contains(&format!("<!-- table1 -->\n{md}<!-- /table1 -->")),
            "README Table 1 is stale:\n{md}"
        );
        let out = tmp("fig4");
        run(&Config {
            quick: false,
            full_length: false,
            out: out.clone(),
            only: Some(vec!["fig4".into(), "fig10".into()]),
            extended: false,
        })
        .unwrap();
        for (made, committed) in [
            (
                "fig4/fig4a_critical_curves.svg",
                "fig4a_critical_curves.svg",
            ),
            (
                "fig10/fig10_measures_vs_eps.svg",
                "table1_measures_vs_eps.svg",
            ),
        ] {
            let fresh = std::fs::read(out.join(made)).unwrap();
            let kept = std::fs::read(root.join("docs/figures").join(committed)).unwrap();
            assert!(
                fresh == kept,
                "docs/figures/{committed} is stale: copy it from {}",
                out.join(made).display()
            );
        }
        let _ = std::fs::remove_dir_all(out);
    }

    #[test]
    fn unknown_items_are_refused() {
        let err = run(&Config {
            quick: true,
            full_length: false,
            out: tmp("c"),
            only: Some(vec!["fig99".into()]),
            extended: false,
        })
        .unwrap_err()
        .to_string();
        assert!(err.contains("fig99") && err.contains("fig5"), "{err}");
    }

    /// The regular solution '1' has DET ≥ 0.99995 (the paper's 1.0000), and the report's Table 1
    /// shows exactly what the RQA crate gives when called directly on the same series.
    #[test]
    fn table1_det_and_report_match_direct_rqa() {
        let out = std::env::temp_dir().join(format!("roadchaos-table1-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        run(&Config {
            quick: true,
            full_length: false,
            out: out.clone(),
            only: Some(vec!["table1".into()]),
            extended: false,
        })
        .unwrap();
        let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
        let h = headline_for(true);
        for (k, (_, road)) in POINTS.iter().enumerate() {
            let w = Window {
                discard: HEADLINE_SAMPLING.transient,
                record: (h.n * HEADLINE_SAMPLING.stride) as f64 * presets::SAMPLING_DT,
            };
            let run = simulate_from(*road, h.variant, [0.0; 4], &w).unwrap();
            let rows: Vec<_> = run
                .samples
                .iter()
                .step_by(HEADLINE_SAMPLING.stride)
                .take(h.n)
                .collect();
            let p = Points::from_columns(vec![
                rows.iter().map(|r| r.1[0]).collect(),
                rows.iter().map(|r| r.1[2]).collect(),
            ])
            .unwrap();
            let a = rqa(
                &p,
                &Settings::new(h.norm, EPS, Profile::Paper),
                Engine::Dense,
                &Progress::new(),
            )
            .unwrap();
            let m = a.measures;
            for (q, (name, value)) in [
                ("RR", m.rr),
                ("DET", m.det),
                ("LAM", m.lam),
                ("L_ENTR", m.entr),
            ]
            .iter()
            .enumerate()
            {
                let row = format!(
                    "| '{}' | {name} | {:.4} | {value:.4} |",
                    k + 1,
                    PAPER_TABLE1[k][q]
                );
                assert!(report.contains(&row), "REPORT.md lacks {row}");
            }
        }
        let _ = std::fs::remove_dir_all(out);
        // the headline series (N = 10^4): DET('1') rounds to the paper's 1.0000, and the chaotic
        // transient '2' gives a clearly smaller DET: at least one percentage point below, 200
        // times the gap the band edges leave between '1' and 1 (paper: 0.9578)
        let (_, _, full) = table1_headline(&headline_for(false)).unwrap();
        assert!(full[0][1] >= 0.99995, "DET('1') = {}", full[0][1]);
        assert!(
            full[1][1] <= full[0][1] - 0.01,
            "DET('2') = {} is not clearly below DET('1') = {}",
            full[1][1],
            full[0][1]
        );
    }
}
