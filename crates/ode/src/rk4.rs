//! The classical fourth-order Runge-Kutta method, fixed step, with cubic Hermite dense output.

use crate::System;
use crate::method::{Controller, Method, hermite_head, horner_alternating};

/// Classical RK4 (Kutta 1901; HNW I, Table II.1.2): order 4, four evaluations per step, no error
/// estimate, so it runs only with [`StepControl::Fixed`](crate::StepControl::Fixed).
///
/// Dense output is the cubic Hermite interpolant through the step's end values and slopes
/// (order 3, local error `O(h^4)`); the slope at the step end is the next step's first stage, so
/// dense output costs no extra evaluation.
#[derive(Debug, Clone)]
pub struct Rk4<const N: usize> {
    k: [[f64; N]; 4],
    ys: [f64; N],
    y0: [f64; N],
    dense: [[f64; N]; 3],
}

impl<const N: usize> Rk4<N> {
    /// A new stepper with zeroed stage buffers.
    pub fn new() -> Self {
        Self {
            k: [[0.0; N]; 4],
            ys: [0.0; N],
            y0: [0.0; N],
            dense: [[0.0; N]; 3],
        }
    }
}

impl<const N: usize> Default for Rk4<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Method<N> for Rk4<N> {
    const NAME: &'static str = "RK4";
    const ORDER: u32 = 4;
    const DENSE_ORDER: u32 = 3;
    const HAS_ERROR_ESTIMATE: bool = false;
    const ATTEMPT_EVALS: u64 = 3;

    fn controller(&self) -> Controller {
        // Unused: RK4 is never adaptive. Values of a plain I controller for completeness.
        Controller {
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 5.0,
            beta: 0.0,
            expo1: 0.25,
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
        _rtol: &[f64; N],
        _atol: &[f64; N],
        y_new: &mut [f64; N],
    ) -> f64 {
        let half = 0.5 * h;
        for i in 0..N {
            self.ys[i] = y[i] + half * f0[i];
        }
        sys.rhs(t + half, &self.ys, &mut self.k[1]);
        for i in 0..N {
            self.ys[i] = y[i] + half * self.k[1][i];
        }
        sys.rhs(t + half, &self.ys, &mut self.k[2]);
        for i in 0..N {
            self.ys[i] = y[i] + h * self.k[2][i];
        }
        sys.rhs(t + h, &self.ys, &mut self.k[3]);
        let h6 = h / 6.0;
        for i in 0..N {
            y_new[i] = y[i] + h6 * (f0[i] + 2.0 * (self.k[1][i] + self.k[2][i]) + self.k[3][i]);
        }
        self.k[0] = *f0;
        0.0
    }

    #[inline]
    fn accept<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        h: f64,
        f_new: &mut [f64; N],
        dense: bool,
    ) -> u64 {
        sys.rhs(t + h, y_new, f_new);
        if dense {
            self.y0 = *y;
            hermite_head(y, y_new, &self.k[0], f_new, h, &mut self.dense);
        }
        1
    }

    #[inline]
    fn interpolate(&self, theta: f64, out: &mut [f64; N]) {
        horner_alternating(&self.y0, &self.dense, theta, out);
    }
}
