//! The gallery's Melnikov reductions against their closed forms: the Duffing twin well
//! (Guckenheimer & Holmes §4.5), the Helmholtz-Thompson oscillator (Thompson 1989) and the
//! pendulum's heteroclinic pair (Guckenheimer & Holmes §4.5, Thompson & Stewart ch. 14).

use roadchaos_melnikov::{Separatrix, helmholtz_critical_forcing};
use roadchaos_modelfile::{FileMelnikov, ModelFile};
use std::f64::consts::PI;

fn gallery(name: &str, overrides: &[(&str, f64)]) -> FileMelnikov {
    let path = format!("{}/../../models/{name}", env!("CARGO_MANIFEST_DIR"));
    let file = ModelFile::parse(&std::fs::read_to_string(path).unwrap()).unwrap();
    FileMelnikov::new(&file, overrides).unwrap().unwrap()
}

const OMEGAS: [f64; 6] = [0.2, 0.5, 0.8, 1.2, 2.0, 3.5];

#[test]
fn the_duffing_file_meets_the_closed_form_to_1e_8() {
    let m = gallery("duffing-twin-well.toml", &[("delta", 0.3)]);
    assert!(matches!(m.separatrix(), Separatrix::Homoclinic { .. }));
    assert!((m.damping() - 0.3).abs() < 1e-15);
    for w in OMEGAS {
        let closed = 4.0 * 0.3 * (PI * w / 2.0).cosh() / (3.0 * 2f64.sqrt() * PI * w);
        let got = m.critical_amplitude(w).unwrap();
        assert!(
            (got - closed).abs() < 1e-8 * closed,
            "ω = {w}: {got}, {closed}"
        );
    }
}

#[test]
fn the_helmholtz_thompson_file_meets_the_built_in_curve() {
    let m = gallery("helmholtz-thompson.toml", &[]);
    for w in OMEGAS {
        let closed = helmholtz_critical_forcing(0.1, w).unwrap();
        let got = m.critical_amplitude(w).unwrap();
        assert!((got - closed).abs() < 1e-8 * closed, "ω = {w}");
    }
}

#[test]
fn the_pendulums_heteroclinic_pair_meets_the_closed_form() {
    // θ = ±2 arctan(sinh s): ∫ v² = 8, |∫ v e^{iωs}| = 2π sech(πω/2), a_c = 4δ cosh(πω/2)/π
    let m = gallery("pendulum.toml", &[]);
    let Separatrix::Heteroclinic { left, right } = m.separatrix() else {
        panic!("{:?}", m.separatrix())
    };
    assert!((left + PI).abs() < 1e-14 && (right - PI).abs() < 1e-14);
    for w in OMEGAS {
        let closed = 4.0 * 0.1 * (PI * w / 2.0).cosh() / PI;
        let got = m.critical_amplitude(w).unwrap();
        assert!(
            (got - closed).abs() < 1e-8 * closed,
            "ω = {w}: {got}, {closed}"
        );
    }
}

#[test]
fn the_forcings_amplitude_divides_the_curve() {
    // a kinematic excitation: the base's acceleration a ω² forces the well
    let text = std::fs::read_to_string(format!(
        "{}/../../models/duffing-twin-well.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .replace(
        "damping = \"delta\"",
        "damping = \"delta\"\nforcing = \"omega^2\"",
    );
    let file = ModelFile::parse(&text).unwrap();
    let kinematic = FileMelnikov::new(&file, &[]).unwrap().unwrap();
    let plain = gallery("duffing-twin-well.toml", &[]);
    for w in [0.5, 2.0] {
        let ratio = plain.critical_amplitude(w).unwrap() / kinematic.critical_amplitude(w).unwrap();
        assert!((ratio - w * w).abs() < 1e-12 * w * w);
    }
    let none = ModelFile::parse(text.split("[melnikov]").next().unwrap()).unwrap();
    assert!(FileMelnikov::new(&none, &[]).unwrap().is_none());
}
