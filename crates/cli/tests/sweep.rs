//! The sweep: a tiled sweep merged equals the untiled one, reruns skip finished tiles, merges
//! refuse missing tiles, and the classes make sense at the extremes.

use roadchaos_cli::sweep::{
    Outcome, SweepArgs, VariantArg, classify, classify_row, merge, run, tile_path,
};
use roadchaos_model::Variant;

fn args(out: &std::path::Path, tile: &str) -> SweepArgs {
    SweepArgs {
        out: out.to_path_buf(),
        omega: "1:2:4".into(),
        a: "0.001:0.5:3".into(),
        variant: VariantArg::Printed,
        time: 200.0,
        tile: tile.into(),
    }
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("roadchaos-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn tiled_equals_untiled_and_reruns_resume() {
    let (whole, tiled) = (tmp("whole"), tmp("tiled"));
    run(&args(&whole, "0/1")).unwrap();
    let one = std::fs::read_to_string(merge(&whole, 1).unwrap()).unwrap();
    for i in 0..3 {
        run(&args(&tiled, &format!("{i}/3"))).unwrap();
    }
    let three = std::fs::read_to_string(merge(&tiled, 3).unwrap()).unwrap();
    assert_eq!(one, three);
    assert_eq!(one.lines().count(), 2 + 4 * 3); // comment, header, 4 × 3 points
    // a rerun leaves a whole tile alone; a damaged one is recomputed
    let p = tile_path(&tiled, 1, 3);
    let before = std::fs::metadata(&p).unwrap().modified().unwrap();
    run(&args(&tiled, "1/3")).unwrap();
    assert_eq!(std::fs::metadata(&p).unwrap().modified().unwrap(), before);
    std::fs::write(&p, "omega,a\n1,").unwrap();
    run(&args(&tiled, "1/3")).unwrap();
    assert_eq!(
        std::fs::read_to_string(merge(&tiled, 3).unwrap()).unwrap(),
        one
    );
    // a missing tile is an error naming it
    std::fs::remove_file(&p).unwrap();
    let e = merge(&tiled, 3).unwrap_err();
    assert!(e.contains("tile 1 of 3 missing"), "{e}");
    for d in [whole, tiled] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn classes_at_the_extremes() {
    assert!(
        matches!(classify(Variant::AsPrinted, 1.5, 0.5, 300.0), Outcome::Escaped(t) if t > 0.0 && t < 10.0)
    );
    match classify(Variant::Derived, 1.5, 0.001, 1000.0) {
        o @ Outcome::Bounded { lyapunov, k } => {
            assert!(lyapunov < 0.0, "λ = {lyapunov}");
            assert!(k < 0.5, "K = {k}");
            assert_eq!(o.class(), 0);
        }
        other => panic!("expected bounded, got {other:?}"),
    }
    assert!(
        run(&SweepArgs {
            tile: "3/3".into(),
            ..args(&tmp("bad"), "0/1")
        })
        .unwrap_err()
        .contains("0 <= i < n")
    );
}

/// The batched classification (RK4 with tangents, 8 lanes) agrees with the adaptive reference
/// (DOP853 at 1e-9, variational equations) point by point: the same class, escape within a
/// forcing period where the escape is quick, and the Lyapunov exponents of bounded points within
/// 2e-3 (the RK4 step error and the different renormalisation grids).
#[test]
fn batched_classification_equals_the_adaptive_reference() {
    let amps = [1e-3, 0.01, 0.03, 0.05, 0.08, 0.3, 0.4, 0.5, 0.002];
    for (variant, omega) in [(Variant::AsPrinted, 1.5), (Variant::Derived, 2.5)] {
        let batch = classify_row(variant, omega, &amps, 600.0);
        assert_eq!(batch.len(), amps.len());
        let mut bounded = 0;
        for (&a, b) in amps.iter().zip(&batch) {
            let r = classify(variant, omega, a, 600.0);
            assert_eq!(
                b.class(),
                r.class(),
                "{variant:?} ω = {omega}, a = {a}: {b:?} vs {r:?}"
            );
            match (*b, r) {
                (Outcome::Escaped(tb), Outcome::Escaped(tr)) if tr < 50.0 => {
                    assert!(
                        (tb - tr).abs() < std::f64::consts::TAU / omega,
                        "{tb} vs {tr}"
                    );
                }
                (Outcome::Bounded { lyapunov: lb, .. }, Outcome::Bounded { lyapunov: lr, .. }) => {
                    assert!((lb - lr).abs() < 2e-3, "a = {a}: λ {lb} vs {lr}");
                    bounded += 1;
                }
                _ => {}
            }
        }
        assert!(
            bounded >= 3,
            "{variant:?}: only {bounded} bounded points compared"
        );
    }
}
