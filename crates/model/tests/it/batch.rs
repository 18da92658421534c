//! The batched quarter car: equal to the scalar model lane by lane, bit for bit, and integrated
//! by the batch RK4 to the scalar RK4's result; escaped lanes stop.

use roadchaos_model::{Harmonic, QuarterCar, QuarterCarBatch, Variant, presets, saddle};
use roadchaos_ode::{
    BatchSystem, Discard, Integrator, Lanes, Options, Output, Rk4, System, rk4_batch,
};

const A: [f64; 8] = [0.02, 0.05, 0.08, 0.1, 0.12115, 0.2, 0.3, 0.5];

/// The scalar model of one lane: road amplitude `a`, ω = 1.5.
fn scalar(a: f64, variant: Variant) -> QuarterCar<Harmonic> {
    QuarterCar::new(presets::PAPER, Harmonic { a, omega: 1.5 }, variant).unwrap()
}

#[test]
fn batch_rhs_equals_scalar_rhs_bit_for_bit() {
    for variant in [Variant::AsPrinted, Variant::Derived] {
        let batch = QuarterCarBatch::new(presets::PAPER, 1.5, A, variant).unwrap();
        let mut s = [[0.0; 8]; 4];
        for l in 0..8 {
            s[0][l] = 0.01 * l as f64 - 0.03;
            s[1][l] = 0.02 - 0.003 * l as f64;
            s[2][l] = 0.001 * l as f64;
            s[3][l] = -0.01;
        }
        let mut ds = [[0.0; 8]; 4];
        batch.rhs(&batch.at_time(0.77), &s, &mut ds);
        for l in 0..8 {
            let car = scalar(A[l], variant);
            let mut d = [0.0; 4];
            car.rhs(0.77, &[s[0][l], s[1][l], s[2][l], s[3][l]], &mut d);
            for i in 0..4 {
                assert_eq!(
                    ds[i][l].to_bits(),
                    d[i].to_bits(),
                    "{variant:?} lane {l} component {i}"
                );
            }
        }
    }
}

/// The batch RK4 equals the same integrator driven lane by lane through the scalar model (bit for
/// bit), and the scalar adaptive-free RK4 of the driver to 1e-12.
#[test]
fn batch_rk4_equals_scalar() {
    let batch = QuarterCarBatch::new(presets::PAPER, 1.5, A, Variant::Derived).unwrap();
    let h = 0.01;
    let mut y = [[0.0; 8]; 4];
    let out = rk4_batch(&batch, 0.0, &mut y, h, 2000, |_, _| false);
    for l in 0..8 {
        let car = scalar(A[l], Variant::Derived);
        let mut one = [[0.0; 1]; 4];
        rk4_batch(&Lanes(&car), 0.0, &mut one, h, 2000, |_, _| false);
        for i in 0..4 {
            assert_eq!(y[i][l].to_bits(), one[i][0].to_bits(), "lane {l}");
        }
        if A[l] > 0.15 {
            // these lanes escape and blow up: the batch stopped them (non-finite), see below
            assert!(out.stopped_at[l].is_some());
            continue;
        }
        let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(h))
            .solve(&car, 0.0, [0.0; 4], 20.0, Output::None, &mut Discard)
            .unwrap();
        for i in 0..4 {
            assert!(
                (y[i][l] - sol.y[i]).abs() < 1e-12 * sol.y[i].abs().max(1.0),
                "lane {l}: {} vs {}",
                y[i][l],
                sol.y[i]
            );
        }
    }
}

/// Large amplitudes escape; their lanes stop at the first step past |y| = 2 y_s and the others run
/// on; no lane ends non-finite.
#[test]
fn escaped_lanes_stop() {
    let ys = saddle(presets::PAPER.a3).unwrap();
    let batch = QuarterCarBatch::new(presets::PAPER, 1.5, A, Variant::Derived).unwrap();
    let mut y = [[0.0; 8]; 4];
    let out = rk4_batch(&batch, 0.0, &mut y, 0.01, 20_000, |_, s| {
        s[0].abs() > 2.0 * ys
    });
    assert!(
        out.stopped_at[7].is_some() && out.stopped_at[6].is_some(),
        "{:?}",
        out.stopped_at
    );
    assert!(out.stopped_at[0].is_none() && out.stopped_at[2].is_none());
    assert!(y.iter().flatten().all(|v| v.is_finite()));
    assert_eq!(out.steps, 20_000);
    // the escape time agrees with the scalar model's escape event to within a step
    let car = scalar(0.5, Variant::Derived);
    let ev = [roadchaos_model::escape_event(presets::PAPER.a3, 2.0).unwrap()];
    let sol = Integrator::new(Rk4::new(), Options::default().fixed_step(0.01))
        .solve_with_events(&car, 0.0, [0.0; 4], 50.0, Output::None, &ev, &mut Discard)
        .unwrap();
    let tb = out.stopped_at[7].unwrap();
    assert!(
        tb >= sol.t && tb - sol.t <= 0.01 + 1e-12,
        "{tb} vs {}",
        sol.t
    );
}

/// The tangent batch: its state part is the batch model bit for bit, its tangent part the
/// analytic Jacobian times the tangent vector (to rounding).
#[test]
fn tangent_batch_is_the_jacobian_times_the_tangent() {
    use roadchaos_model::QuarterCarTangentBatch;
    for variant in [Variant::AsPrinted, Variant::Derived] {
        let batch = QuarterCarBatch::new(presets::PAPER, 1.5, A, variant).unwrap();
        let tangent = QuarterCarTangentBatch(batch);
        let mut z = [[0.0; 8]; 8];
        for l in 0..8 {
            let f = l as f64;
            z[0][l] = 0.03 * f - 0.1;
            z[1][l] = 0.02 - 0.01 * f;
            z[2][l] = 0.004 * f;
            z[3][l] = -0.01;
            z[4][l] = 1.0 - 0.1 * f;
            z[5][l] = 0.3;
            z[6][l] = -0.2 + 0.05 * f;
            z[7][l] = 0.7;
        }
        let mut dz = [[0.0; 8]; 8];
        tangent.rhs(&tangent.at_time(0.77), &z, &mut dz);
        let state: [[f64; 8]; 4] = [z[0], z[1], z[2], z[3]];
        let mut ds = [[0.0; 8]; 4];
        batch.rhs(&batch.at_time(0.77), &state, &mut ds);
        for l in 0..8 {
            let car = scalar(A[l], variant);
            let s = [z[0][l], z[1][l], z[2][l], z[3][l]];
            let j = car.jacobian(0.77, &s);
            for i in 0..4 {
                assert_eq!(dz[i][l].to_bits(), ds[i][l].to_bits());
                let jd: f64 = (0..4).map(|k| j[(i, k)] * z[4 + k][l]).sum();
                assert!(
                    (dz[4 + i][l] - jd).abs() <= 1e-14 * jd.abs().max(1.0),
                    "{variant:?} lane {l} row {i}: {} vs {jd}",
                    dz[4 + i][l]
                );
            }
        }
    }
}
