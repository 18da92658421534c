//! The simulation equations (Eqs 7-8 with ε = 1), as printed and as derived from Eqs 1-2.

use nalgebra::SMatrix;
use roadchaos_ode::{Jacobian, System};

use crate::error::ModelError;
use crate::{DimensionlessParams, RoadProfile};

/// Which form of the unsprung-mass equation (Eq. 8) to integrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variant {
    /// Eqs 7-8 exactly as printed (ε = 1):
    /// `ẍ2 = −C2 ẋ2 − A2 M x2 + M (C1 v + y + A3 y³ − C2 ω a sin ωt + A2 a cos ωt)`,
    /// `v̇ = −C1 v − y − A3 y³ − ẍ2`. A1 does not appear (the paper has A1 = 1).
    AsPrinted,
    /// What Eqs 1-2 give in the time `τ = A1 t`:
    /// `ẍ2 = −C2 A1 M ẋ2 − A2 M x2 + M (C1 A1 v + y + A3 y³) + M (A2 x0 + C2 A1 ẋ0)`,
    /// `v̇ = −C1 A1 v − y − A3 y³ − ẍ2`. It differs from the printed Eq. 8 by the factor M on the
    /// tyre damping `C2 ẋ2` (and by A1 factors, which are 1 in the paper).
    Derived,
}

/// The dimensionless quarter car, state `[y, v, x2, ẋ2]` with `y = x1 − x2` the suspension
/// deflection, `v = dy/dτ`, and `x2` the unsprung displacement, in the time `τ = A1 t`.
///
/// The sprung-mass displacement of Figs 5-7 is `x1 = y + x2` ([`sprung_mass`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar<R> {
    /// Parameter groups.
    pub params: DimensionlessParams,
    /// Road profile in dimensionless time.
    pub road: R,
    /// Which Eq. 8.
    pub variant: Variant,
}

impl<R: RoadProfile> QuarterCar<R> {
    /// The model, with validated parameters.
    ///
    /// ```
    /// use roadchaos_model::{QuarterCar, Variant, presets};
    /// use roadchaos_ode::{Jacobian, System};
    /// let car = QuarterCar::new(presets::PAPER, presets::POINT_1, Variant::Derived).unwrap();
    /// let mut ds = [0.0; 4];
    /// car.rhs(0.0, &[0.0; 4], &mut ds);
    /// // at rest on the road crest the tyre spring pushes the wheel up: M A2 a = 5 · 0.08
    /// assert!((ds[3] - 0.4).abs() < 1e-15);
    /// ```
    pub fn new(params: DimensionlessParams, road: R, variant: Variant) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self {
            params,
            road,
            variant,
        })
    }

    /// Damping factors `(C1 · k, C2 · k)` and the tyre-damping factor of the variant.
    #[inline(always)]
    fn coefficients(&self) -> (f64, f64, f64) {
        variant_coefficients(&self.params, self.variant)
    }

    /// Jacobian `∂f/∂s` of the right-hand side at `(t, s)` (for variational equations,
    /// Lyapunov exponents and monodromy matrices).
    pub fn jacobian(&self, _t: f64, s: &[f64; 4]) -> SMatrix<f64, 4, 4> {
        let p = &self.params;
        let m = p.m_ratio;
        let (k1, k2, _) = self.coefficients();
        let y = s[0];
        let dspring = 1.0 + 3.0 * p.a3 * y * y;
        // row of ẍ2 = −k2 x2' − A2 M x2 + M (k1 v + y + A3 y³) + forcing(t)
        let r3 = [m * dspring, m * k1, -p.a2 * m, -k2];
        // row of v̇ = −k1 v − (y + A3 y³) − ẍ2
        let r1 = [-dspring - r3[0], -k1 - r3[1], -r3[2], -r3[3]];
        SMatrix::<f64, 4, 4>::from_row_slice(&[
            0.0, 1.0, 0.0, 0.0, //
            r1[0], r1[1], r1[2], r1[3], //
            0.0, 0.0, 0.0, 1.0, //
            r3[0], r3[1], r3[2], r3[3],
        ])
    }
}

impl<R: RoadProfile> System<4> for QuarterCar<R> {
    #[inline]
    fn rhs(&self, t: f64, s: &[f64; 4], ds: &mut [f64; 4]) {
        let p = &self.params;
        let m = p.m_ratio;
        let (k1, k2, k0) = self.coefficients();
        let [y, v, x2, w] = *s;
        let spring = y + p.a3 * y * y * y;
        let (x0, dx0) = self.road.x0_dx0(t);
        let forcing = m * (p.a2 * x0 + k0 * dx0);
        let x2dd = -k2 * w - p.a2 * m * x2 + m * (k1 * v + spring) + forcing;
        ds[0] = v;
        ds[1] = -k1 * v - spring - x2dd;
        ds[2] = w;
        ds[3] = x2dd;
    }
}

impl<R: RoadProfile> Jacobian<4> for QuarterCar<R> {
    fn jacobian(&self, t: f64, y: &[f64; 4], jac: &mut [[f64; 4]; 4]) {
        let m = QuarterCar::jacobian(self, t, y);
        for (i, row) in jac.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = m[(i, j)];
            }
        }
    }
}

/// The damping coefficients of `v`, `ẋ2` and `ẋ0` in the variant's Eq. 8.
#[inline(always)]
fn variant_coefficients(p: &DimensionlessParams, variant: Variant) -> (f64, f64, f64) {
    match variant {
        // c1 v, c2 x2', c2 x0'
        Variant::AsPrinted => (p.c1, p.c2, p.c2),
        Variant::Derived => (p.c1 * p.a1, p.c2 * p.a1 * p.m_ratio, p.c2 * p.a1),
    }
}

/// Converts a physical state `[x1, ẋ1, x2, ẋ2]` to the dimensionless `[y, v, x2, dx2/dτ]`
/// (velocities divide by `A1`, since `d/dτ = (1/A1) d/dt`).
pub fn state_to_dimensionless(physical: &[f64; 4], a1: f64) -> [f64; 4] {
    let [x1, v1, x2, v2] = *physical;
    [x1 - x2, (v1 - v2) / a1, x2, v2 / a1]
}

/// Converts a dimensionless state `[y, v, x2, dx2/dτ]` to the physical `[x1, ẋ1, x2, ẋ2]`.
pub fn state_to_physical(s: &[f64; 4], a1: f64) -> [f64; 4] {
    let [y, v, x2, w] = *s;
    [y + x2, (v + w) * a1, x2, w * a1]
}

/// Sprung-mass displacement and velocity `(x1, dx1/dτ) = (y + x2, v + ẋ2)` from a state
/// `[y, v, x2, ẋ2]` (what Figs 5-7 of the paper plot).
#[inline]
pub fn sprung_mass(state: &[f64; 4]) -> (f64, f64) {
    (state[0] + state[2], state[1] + state[3])
}

/// `L` quarter cars on harmonic roads of one frequency and `L` amplitudes, as one batch system
/// for [`rk4_batch`](roadchaos_ode::rk4_batch): the road's `sincos` is computed once per stage
/// for all lanes (the forcing is linear in the amplitude), the rest lane by lane in structure of
/// arrays. Lane `l` equals [`QuarterCar`] with `Harmonic { a: a[l], omega }` bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarBatch<const L: usize> {
    /// Parameter groups (shared).
    pub params: DimensionlessParams,
    /// Road frequency (shared).
    pub omega: f64,
    /// Road amplitude per lane.
    pub a: [f64; L],
    /// Which Eq. 8.
    pub variant: Variant,
}

impl<const L: usize> QuarterCarBatch<L> {
    /// The batch, with validated parameters.
    pub fn new(
        params: DimensionlessParams,
        omega: f64,
        a: [f64; L],
        variant: Variant,
    ) -> Result<Self, ModelError> {
        params.validate()?;
        crate::error::finite("omega", omega)?;
        for v in a {
            crate::error::finite("a", v)?;
        }
        Ok(Self {
            params,
            omega,
            a,
            variant,
        })
    }
}

impl<const L: usize> roadchaos_ode::BatchSystem<4, L> for QuarterCarBatch<L> {
    // always inlined, so that it is compiled inside the AVX builds of `rk4_batch` (measured: as a
    // separate function it ran in the baseline SSE2 build and took a third of the time)
    /// `(sin ωt, cos ωt)` of the road, shared by the lanes.
    type AtTime = (f64, f64);
    #[inline(always)]
    fn at_time(&self, t: f64) -> (f64, f64) {
        libm::sincos(self.omega * t)
    }
    #[inline(always)]
    fn rhs(&self, &(sn, cs): &(f64, f64), s: &[[f64; L]; 4], ds: &mut [[f64; L]; 4]) {
        let p = &self.params;
        let m = p.m_ratio;
        let (k1, k2, k0) = variant_coefficients(p, self.variant);
        for l in 0..L {
            let (y, v, x2, w) = (s[0][l], s[1][l], s[2][l], s[3][l]);
            let spring = y + p.a3 * y * y * y;
            let x0 = self.a[l] * cs;
            let dx0 = -self.a[l] * self.omega * sn;
            let forcing = m * (p.a2 * x0 + k0 * dx0);
            let x2dd = -k2 * w - p.a2 * m * x2 + m * (k1 * v + spring) + forcing;
            ds[0][l] = v;
            ds[1][l] = -k1 * v - spring - x2dd;
            ds[2][l] = w;
            ds[3][l] = x2dd;
        }
    }
}

/// [`QuarterCarBatch`] with its tangent dynamics, for batched Lyapunov exponents
/// (`roadchaos_chaos::largest_lyapunov_batch`): components 0-3 of each lane are the state
/// `[y, v, x2, dx2/dτ]` (bit for bit as [`QuarterCarBatch`]), components 4-7 a tangent vector `δ`
/// with `δ' = J δ`, `J` the Jacobian of [`QuarterCar::jacobian`] (the road drops out of it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCarTangentBatch<const L: usize>(pub QuarterCarBatch<L>);

impl<const L: usize> roadchaos_ode::BatchSystem<8, L> for QuarterCarTangentBatch<L> {
    type AtTime = (f64, f64);
    #[inline(always)]
    fn at_time(&self, t: f64) -> (f64, f64) {
        roadchaos_ode::BatchSystem::<4, L>::at_time(&self.0, t)
    }
    #[inline(always)]
    fn rhs(&self, at: &(f64, f64), z: &[[f64; L]; 8], dz: &mut [[f64; L]; 8]) {
        let (state, tangent) = z.split_at(4);
        let (dstate, dtangent) = dz.split_at_mut(4);
        let state: &[[f64; L]; 4] = state.try_into().expect("4 rows");
        let dstate: &mut [[f64; L]; 4] = dstate.try_into().expect("4 rows");
        roadchaos_ode::BatchSystem::<4, L>::rhs(&self.0, at, state, dstate);
        let p = &self.0.params;
        let m = p.m_ratio;
        let (k1, k2, _) = variant_coefficients(p, self.0.variant);
        for l in 0..L {
            let y = state[0][l];
            let (dy, dv, dx2, dw) = (tangent[0][l], tangent[1][l], tangent[2][l], tangent[3][l]);
            let dspring = (1.0 + 3.0 * p.a3 * y * y) * dy;
            let dx2dd = -k2 * dw - p.a2 * m * dx2 + m * (k1 * dv + dspring);
            dtangent[0][l] = dv;
            dtangent[1][l] = -k1 * dv - dspring - dx2dd;
            dtangent[2][l] = dw;
            dtangent[3][l] = dx2dd;
        }
    }
}
