//! The separatrix of a potential found and integrated numerically ([`WellOrbit`]) against the
//! closed forms of three wells: a homoclinic orbit to a saddle at the origin (Duffing's twin
//! well), one with a wall on its other side (Helmholtz-Thompson), and a heteroclinic pair (the
//! quarter car's softening potential).

use roadchaos_melnikov::{
    Heteroclinic, MelnikovError, Potential, Separatrix, WellOrbit, critical_forcing,
    helmholtz_critical_forcing,
};
use std::f64::consts::PI;

/// `V = k2 q²/2 + k3 q³/3 + k4 q⁴/4`.
struct Polynomial {
    k2: f64,
    k3: f64,
    k4: f64,
}

impl Potential for Polynomial {
    fn value(&self, q: f64) -> f64 {
        q * q * (self.k2 / 2.0 + q * (self.k3 / 3.0 + q * self.k4 / 4.0))
    }
    fn slope(&self, q: f64) -> f64 {
        q * (self.k2 + q * (self.k3 + q * self.k4))
    }
    fn curvature(&self, q: f64) -> f64 {
        self.k2 + q * (2.0 * self.k3 + 3.0 * q * self.k4)
    }
}

const DUFFING: Polynomial = Polynomial {
    k2: -1.0,
    k3: 0.0,
    k4: 1.0,
};

#[test]
fn duffing_twin_well_meets_its_closed_form_over_frequency() {
    // q'' + c q' − q + q³ = a sin ωt: a_c = 4c cosh(πω/2) / (3√2 πω)
    for bottom in [1.0, -1.0, 0.7] {
        let orbit = WellOrbit::new(DUFFING, bottom).unwrap();
        let want = bottom.signum();
        assert!((orbit.bottom() - want).abs() < 1e-15);
        let Separatrix::Homoclinic { saddle, turning } = orbit.separatrix() else {
            panic!("{:?}", orbit.separatrix())
        };
        assert!(saddle.abs() < 1e-15);
        assert!((turning - want * 2f64.sqrt()).abs() < 1e-14);
        for omega in [0.2, 0.5, 1.0, 1.5, 2.5, 4.0] {
            let c = 0.1;
            let closed = 4.0 * c * (PI * omega / 2.0).cosh() / (3.0 * 2f64.sqrt() * PI * omega);
            let got = orbit.critical_forcing(c, omega).unwrap();
            assert!(
                (got - closed).abs() < 1e-8 * closed,
                "ω = {omega}: {got} against {closed}"
            );
            let i = orbit.integrals(omega).unwrap();
            assert!((i.v_squared - 4.0 / 3.0).abs() < 1e-10);
            // v is odd about the turning point: its cosine transform vanishes
            assert!(i.cosine.abs() < 1e-10, "{}", i.cosine);
        }
    }
}

#[test]
fn helmholtz_thompson_meets_thompsons_closed_form() {
    // V = q²/2 − q³/3: the saddle at 1, a wall on the other side, turning at −1/2
    let ht = Polynomial {
        k2: 1.0,
        k3: -1.0,
        k4: 0.0,
    };
    let orbit = WellOrbit::new(ht, 0.0).unwrap();
    assert_eq!(
        orbit.separatrix(),
        Separatrix::Homoclinic {
            saddle: 1.0,
            turning: -0.5
        }
    );
    assert!((orbit.energy() - 1.0 / 6.0).abs() < 1e-16);
    for omega in [0.3, 0.8, 1.0, 2.0] {
        let closed = helmholtz_critical_forcing(0.1, omega).unwrap();
        let got = orbit.critical_forcing(0.1, omega).unwrap();
        assert!((got - closed).abs() < 1e-8 * closed, "ω = {omega}");
    }
}

#[test]
fn the_quarter_cars_heteroclinic_pair_meets_its_closed_form() {
    // V = q²/2 + A3 q⁴/4 with A3 < 0: saddles ±1/√(−A3) of equal height
    let a3 = -0.5;
    let orbit = WellOrbit::new(
        Polynomial {
            k2: 1.0,
            k3: 0.0,
            k4: a3,
        },
        0.0,
    )
    .unwrap();
    let Separatrix::Heteroclinic { left, right } = orbit.separatrix() else {
        panic!()
    };
    let ys = 1.0 / (-a3).sqrt();
    assert!((left + ys).abs() < 1e-14 && (right - ys).abs() < 1e-14);
    let closed = Heteroclinic::quarter_car(a3).unwrap();
    for omega in [0.5, 1.5, 3.0] {
        let want = critical_forcing(|s| closed.v(s), 0.2, omega, 1.0 / closed.rate()).unwrap();
        let got = orbit.critical_forcing(0.2, omega).unwrap();
        assert!(
            (got - want).abs() < 1e-8 * want,
            "ω = {omega}: {got}, {want}"
        );
        let i = orbit.integrals(omega).unwrap();
        assert!((i.v_squared - closed.v_squared_integral()).abs() < 1e-10);
        // v is even about the bottom: its sine transform vanishes
        assert!(i.sine.abs() < 1e-10);
    }
}

#[test]
fn wells_without_a_separatrix_are_refused() {
    // a harmonic well has no barrier
    let harmonic = Polynomial {
        k2: 1.0,
        k3: 0.0,
        k4: 0.0,
    };
    assert!(matches!(
        WellOrbit::new(harmonic, 0.3),
        Err(MelnikovError::NoBarrier { .. })
    ));
    // the top of a hill is no well
    assert!(matches!(
        WellOrbit::new(DUFFING, 0.0),
        Err(MelnikovError::NoWell { .. })
    ));
    // the saddle at 1 of height 1/6, and on the left a plateau at 0.1: the orbit at the
    // barrier's energy runs off to the left for ever
    #[derive(Debug)]
    struct Plateau;
    impl Potential for Plateau {
        fn value(&self, q: f64) -> f64 {
            if q < 0.0 {
                0.1 * (1.0 - (-5.0 * q * q).exp())
            } else {
                q * q / 2.0 - q.powi(3) / 3.0
            }
        }
        fn slope(&self, q: f64) -> f64 {
            if q < 0.0 {
                q * (-5.0 * q * q).exp()
            } else {
                q - q * q
            }
        }
        fn curvature(&self, q: f64) -> f64 {
            if q < 0.0 {
                (1.0 - 10.0 * q * q) * (-5.0 * q * q).exp()
            } else {
                1.0 - 2.0 * q
            }
        }
    }
    assert_eq!(
        WellOrbit::new(Plateau, 0.0).unwrap_err(),
        MelnikovError::Unbounded { saddle: 1.0 }
    );
    let orbit = WellOrbit::new(DUFFING, 1.0).unwrap();
    assert!(matches!(
        orbit.critical_forcing(0.1, -1.0),
        Err(MelnikovError::NonPositiveOmega { .. })
    ));
}
