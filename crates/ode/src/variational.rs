//! The variational equations of a system: the state beside its fundamental matrix, for
//! monodromy matrices, Floquet multipliers and Lyapunov spectra.

use crate::{Jacobian, System};

/// `y' = f(t, y)` together with `Φ' = J(t, y) Φ` for the `N × N` fundamental matrix `Φ`, as one
/// system of size `A = N (N + 1)`: `z = [y, Φ e_0, Φ e_1, …]` (the columns of `Φ` after the
/// state). Integrated from `Φ(t0) = I` ([`Variational::start`]), `Φ(t1)` is the Jacobian of the
/// flow map `y(t0) ↦ y(t1)`: over one period of a periodic orbit, its monodromy matrix.
///
/// `A` must equal `N (N + 1)` (Rust cannot yet write that in the type); [`Variational::new`]
/// checks it at compile time.
///
/// ```
/// use roadchaos_ode::{Discard, Dop853, Integrator, Jacobian, Options, Output, System, Variational};
/// // y' = a y: the flow's Jacobian over [0, t] is e^{a t}
/// struct Growth;
/// impl System<1> for Growth { fn rhs(&self, _t: f64, y: &[f64; 1], d: &mut [f64; 1]) { d[0] = 0.5 * y[0]; } }
/// impl Jacobian<1> for Growth { fn jacobian(&self, _t: f64, _y: &[f64; 1], j: &mut [[f64; 1]; 1]) { j[0][0] = 0.5; } }
/// let v = Variational::<_, 1, 2>::new(&Growth);
/// let z = Integrator::new(Dop853::new(), Options::default().rtol(1e-12).atol(1e-12))
///     .solve(&v, 0.0, v.start(&[1.0]), 2.0, Output::None, &mut Discard)
///     .unwrap()
///     .y;
/// assert!((Variational::<Growth, 1, 2>::matrix(&z)[0][0] - 1f64.exp()).abs() < 1e-10);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Variational<'a, S, const N: usize, const A: usize>(&'a S);

impl<'a, S: Jacobian<N>, const N: usize, const A: usize> Variational<'a, S, N, A> {
    /// The variational system of `sys`.
    pub fn new(sys: &'a S) -> Self {
        const { assert!(A == N * (N + 1), "A must be N (N + 1)") };
        Self(sys)
    }

    /// The augmented state at the start: `y0` and `Φ = I`.
    pub fn start(&self, y0: &[f64; N]) -> [f64; A] {
        let mut z = [0.0; A];
        z[..N].copy_from_slice(y0);
        for c in 0..N {
            z[N + c * N + c] = 1.0;
        }
        z
    }

    /// The augmented state from `y0` and the columns of `Φ` (`columns[c]` is `Φ e_c`).
    pub fn with_matrix(&self, y0: &[f64; N], columns: &[[f64; N]; N]) -> [f64; A] {
        let mut z = [0.0; A];
        z[..N].copy_from_slice(y0);
        for (c, col) in columns.iter().enumerate() {
            z[N + c * N..N + (c + 1) * N].copy_from_slice(col);
        }
        z
    }

    /// The state part of an augmented state.
    pub fn state(z: &[f64; A]) -> [f64; N] {
        let mut y = [0.0; N];
        y.copy_from_slice(&z[..N]);
        y
    }

    /// `Φ` of an augmented state, row-major: `m[r][c] = Φ_rc`.
    pub fn matrix(z: &[f64; A]) -> [[f64; N]; N] {
        let mut m = [[0.0; N]; N];
        for c in 0..N {
            for r in 0..N {
                m[r][c] = z[N + c * N + r];
            }
        }
        m
    }
}

impl<S: Jacobian<N>, const N: usize, const A: usize> System<A> for Variational<'_, S, N, A> {
    const JACOBIAN_EVALS_PER_RHS: u64 = 1;

    #[inline]
    fn rhs(&self, t: f64, z: &[f64; A], dz: &mut [f64; A]) {
        let mut y = [0.0; N];
        y.copy_from_slice(&z[..N]);
        let mut f = [0.0; N];
        self.0.rhs(t, &y, &mut f);
        dz[..N].copy_from_slice(&f);
        let mut j = [[0.0; N]; N];
        self.0.jacobian(t, &y, &mut j);
        for c in 0..N {
            let col = &z[N + c * N..N + (c + 1) * N];
            for r in 0..N {
                let mut acc = 0.0;
                for k in 0..N {
                    acc += j[r][k] * col[k];
                }
                dz[N + c * N + r] = acc;
            }
        }
    }
}
