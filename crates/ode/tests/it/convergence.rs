//! Observed orders of the propagated solutions and of the dense outputs, and exactness on
//! polynomials (which a wrong node c_i breaks on non-autonomous problems).

use crate::common;

use common::{dist, fitted_order, fixed};
use roadchaos_ode::problems::{ForcedOscillator, Monomial};
use roadchaos_ode::{Dop853, Dopri5, Method, Rk4, System};

const Y0: [f64; 2] = [0.3, -0.2];

fn global_order<M: Method<2> + Clone>(method: M, steps: &[f64]) -> (f64, Vec<f64>) {
    let sys = ForcedOscillator::STANDARD;
    let t1 = 10.0;
    let exact = sys.exact(Y0, t1);
    let errs: Vec<f64> = steps
        .iter()
        .map(|&h| {
            dist(
                &fixed(method.clone(), &sys, 0.0, Y0, t1, h).unwrap().y,
                &exact,
            )
        })
        .collect();
    (fitted_order(steps, &errs), errs)
}

#[test]
fn rk4_is_fourth_order() {
    let (p, errs) = global_order(Rk4::new(), &[0.2, 0.1, 0.05, 0.025]);
    assert!((p - 4.0).abs() < 0.2, "order {p}, errors {errs:?}");
}

#[test]
fn dopri5_is_fifth_order() {
    let (p, errs) = global_order(Dopri5::new(), &[0.1, 0.05, 0.025, 0.0125]);
    assert!((p - 5.0).abs() < 0.2, "order {p}, errors {errs:?}");
}

#[test]
fn dop853_is_eighth_order() {
    let (p, errs) = global_order(Dop853::new(), &[0.5, 0.35, 0.25, 0.18, 0.125]);
    assert!((p - 8.0).abs() < 0.2, "order {p}, errors {errs:?}");
}

/// One step from the exact state, the interpolant at an off-centre theta: its local error is
/// O(h^(q+1)) for a dense output of order q.
fn dense_local_order<M: Method<2>>(mut method: M) -> (f64, Vec<f64>) {
    let sys = ForcedOscillator::STANDARD;
    let t = 0.7;
    let y = sys.exact(Y0, t);
    let mut f0 = [0.0; 2];
    sys.rhs(t, &y, &mut f0);
    let theta = 0.37;
    let steps = [0.4, 0.2, 0.1, 0.05];
    let mut errs = Vec::new();
    for &h in &steps {
        let mut y_new = [0.0; 2];
        let mut f_new = [0.0; 2];
        method.attempt(&sys, t, &y, &f0, h, &[1e-6; 2], &[1e-6; 2], &mut y_new);
        method.accept(&sys, t, &y, &y_new, h, &mut f_new, true);
        let mut yi = [0.0; 2];
        method.interpolate(theta, &mut yi);
        errs.push(dist(&yi, &sys.exact(Y0, t + theta * h)));
    }
    (fitted_order(&steps, &errs), errs)
}

#[test]
fn dense_output_orders() {
    let (p, e) = dense_local_order(Rk4::new());
    assert!((p - 4.0).abs() < 0.2, "RK4 Hermite: local order {p}, {e:?}");
    let (p, e) = dense_local_order(Dopri5::new());
    assert!(
        (p - 5.0).abs() < 0.2,
        "DOPRI5 dense: local order {p}, {e:?}"
    );
    let (p, e) = dense_local_order(Dop853::new());
    assert!(
        (p - 8.0).abs() < 0.25,
        "DOP853 dense: local order {p}, {e:?}"
    );
}

/// y' = p t^(p-1) is integrated exactly by a method of order >= p, whatever the step (its
/// quadrature is exact only if every stage is evaluated at its true node t + c_i h). Some higher
/// degree must fail, or the check would say nothing.
fn polynomial_exactness<M: Method<1> + Clone>(method: M) {
    let (t1, h) = (2.0, 0.3);
    let is_exact = |deg: i32| {
        let y = fixed(method.clone(), &Monomial { degree: deg }, 0.0, [0.0], t1, h)
            .unwrap()
            .y[0];
        (y - 2f64.powi(deg)).abs() <= 1e-13 * 2f64.powi(deg)
    };
    let p = M::ORDER as i32;
    for deg in 1..=p {
        assert!(
            is_exact(deg),
            "{}: degree {deg} not integrated exactly",
            M::NAME
        );
    }
    let first_inexact = (p + 1..=p + 4).find(|&d| !is_exact(d));
    assert!(
        first_inexact.is_some(),
        "{}: no inexact degree up to {}",
        M::NAME,
        p + 4
    );
}

#[test]
fn each_method_integrates_its_degree_exactly() {
    polynomial_exactness(Rk4::new());
    polynomial_exactness(Dopri5::new());
    polynomial_exactness(Dop853::new());
}
