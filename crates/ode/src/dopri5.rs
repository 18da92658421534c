//! Dormand-Prince 5(4) with FSAL, Hairer's PI controller and 4th-order dense output.

use crate::System;
use crate::method::explicit_stages;
use crate::method::{Controller, Method, combine, hermite_head, horner_alternating, stage, weight};

/// Nodes `c_i` of DOPRI5 (Dormand & Prince 1980; HNW I, Table II.5.2).
pub(crate) const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// Coupling coefficients `a_ij` (row `i` is stage `i`, 0-based); row 6 holds the weights `b_j`
/// (FSAL: the 7th stage is `f(t + h, y_new)`).
pub(crate) const A: [[f64; 7]; 7] = [
    [0.0; 7],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
        0.0,
    ],
];

/// Error coefficients `e_j = b_j - b̂_j` (Hairer's `e1..e7`).
pub(crate) const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Dense-output coefficients `d_j` of Hairer's `dopri5.f` (Shampine's 4th-order interpolant).
pub(crate) const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// The Dormand-Prince 5(4) pair "DOPRI5" as in Hairer's `dopri5.f`: order 5 propagated, order 4
/// embedded for the error estimate, 6 evaluations per step (the 7th stage is reused as the next
/// step's first: FSAL), PI control with `beta = 0.04`, and a 4th-order dense output that needs
/// no extra evaluation.
///
/// Reference: Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
/// Springer 1993, Sec. II.4-II.6.
#[derive(Debug, Clone)]
pub struct Dopri5<const N: usize> {
    k: [[f64; N]; 7],
    ys: [f64; N],
    y0: [f64; N],
    dense: [[f64; N]; 4],
}

impl<const N: usize> Dopri5<N> {
    /// A new stepper with zeroed stage buffers.
    pub fn new() -> Self {
        Self {
            k: [[0.0; N]; 7],
            ys: [0.0; N],
            y0: [0.0; N],
            dense: [[0.0; N]; 4],
        }
    }
}

impl<const N: usize> Default for Dopri5<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Method<N> for Dopri5<N> {
    const NAME: &'static str = "DOPRI5";
    const ORDER: u32 = 5;
    const DENSE_ORDER: u32 = 4;
    const HAS_ERROR_ESTIMATE: bool = true;
    const ATTEMPT_EVALS: u64 = 6;

    fn controller(&self) -> Controller {
        let beta = 0.04;
        Controller {
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
            beta,
            expo1: 0.2 - beta * 0.75,
        }
    }

    #[inline]
    fn attempt<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        f0: &[f64; N],
        h: f64,
        rtol: &[f64; N],
        atol: &[f64; N],
        y_new: &mut [f64; N],
    ) -> f64 {
        self.k[0] = *f0;
        explicit_stages!(self, sys, t, y, h; 1 2 3 4 5);
        stage(y, h, &self.k, &A[6], 6, y_new);
        sys.rhs(t + h, y_new, &mut self.k[6]);
        let mut sum = 0.0;
        for i in 0..N {
            let e = h * combine(&self.k, &E, 7, i);
            let sk = weight(rtol[i], atol[i], y[i], y_new[i]);
            sum += (e / sk) * (e / sk);
        }
        (sum / N as f64).sqrt()
    }

    #[inline]
    fn accept<S: System<N>>(
        &mut self,
        _sys: &S,
        _t: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        h: f64,
        f_new: &mut [f64; N],
        dense: bool,
    ) -> u64 {
        *f_new = self.k[6];
        if dense {
            self.y0 = *y;
            hermite_head(y, y_new, &self.k[0], &self.k[6], h, &mut self.dense);
            for i in 0..N {
                self.dense[3][i] = h * combine(&self.k, &D, 7, i);
            }
        }
        0
    }

    #[inline]
    fn interpolate(&self, theta: f64, out: &mut [f64; N]) {
        horner_alternating(&self.y0, &self.dense, theta, out);
    }
}
