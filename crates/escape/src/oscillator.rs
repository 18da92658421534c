//! What an experiment needs to know of an oscillator: the [`Oscillator`] trait.

use roadchaos_ode::{BatchSystem, Jacobian, System};

/// Lanes per SIMD batch: the width at which the batched RK4 of `roadchaos-ode` runs fastest
/// (the `batch` bench: 8 lanes of `f64` fill one AVX-512 register per component).
pub const LANES: usize = 8;

/// A harmonically forced oscillator with a potential well it can escape from, as the
/// experiments of this crate see it: state `[f64; N]`, forcing of frequency `ω` and amplitude
/// `a` (time-periodic with period `2π/ω`), a well coordinate `q = state[0]` with its rate
/// `p = state[1]`, and an escape rule.
///
/// `M` is `2 N`: the state with one tangent vector, for Lyapunov exponents and Floquet
/// multipliers. (Rust cannot yet write `[f64; 2 * N]` in a trait, so both are parameters.)
///
/// Requirements, which the experiments rely on:
/// - [`batch`](Self::batch) lane `l` and [`single`](Self::single) with the amplitude `a[l]`
///   follow the same equations; [`tangent_batch`](Self::tangent_batch) integrates components
///   `0..N` bit for bit as `batch` does, and components `N..M` by `δ' = J δ`.
/// - The forcing is `2π/ω`-periodic in time.
/// - [`escaped`](Self::escaped) is true exactly when [`escape_margin`](Self::escape_margin) is
///   positive; the margin is continuous, for an adaptive solver's event location.
///
/// The experiments check `ω` (finite, > 0) and `a` (finite) before calling any method, so the
/// methods cannot fail.
pub trait Oscillator<const N: usize, const M: usize>: Sync {
    /// The state equations of [`LANES`] lanes at one frequency, one amplitude per lane.
    type Batch: BatchSystem<N, LANES> + Sync;
    /// The same with a tangent vector per lane (components `N..M`).
    type TangentBatch: BatchSystem<M, LANES> + Sync;
    /// One trajectory, for adaptive solvers and the variational equations.
    type Single: System<N> + Jacobian<N> + Sync;

    /// The lanes at frequency `omega` with amplitudes `a`. The experiments make a batch for
    /// each piece of work a thread takes, never sharing one between threads at once: a batch
    /// may keep scratch of its own (behind a lock, as `Sync` asks) without contention.
    fn batch(&self, omega: f64, a: [f64; LANES]) -> Self::Batch;
    /// The lanes with their tangent dynamics.
    fn tangent_batch(&self, omega: f64, a: [f64; LANES]) -> Self::TangentBatch;
    /// One trajectory at `(omega, a)`.
    fn single(&self, omega: f64, a: f64) -> Self::Single;

    /// Whether a state has left the well for good (the model's escape rule). Reads the first
    /// `N` components of `state` (a tangent batch hands its whole lane).
    fn escaped(&self, state: &[f64]) -> bool;
    /// A continuous function of the state, positive exactly when [`escaped`](Self::escaped)
    /// is, rising through zero at escape: the escape event of an adaptive solver.
    fn escape_margin(&self, state: &[f64; N]) -> f64;

    /// Names of the state components for files, with units (`"y [length]"`, …).
    fn component_names(&self) -> [&'static str; N];

    /// The component sampled once per forcing period for the 0-1 test (the well coordinate
    /// unless said otherwise).
    fn sampled_component(&self) -> usize {
        0
    }
    /// The state at rest at the bottom of the well, where a sweep starts.
    fn rest(&self) -> [f64; N] {
        [0.0; N]
    }
    /// The initial state of a basin grid point with well coordinate `q` and rate `p` at
    /// forcing `(omega, a)`: the other components are the model's to choose (a steady state of
    /// a driven subsystem, say).
    fn basin_state(&self, omega: f64, a: f64, q: f64, p: f64) -> [f64; N];
    /// Whether `(q, p)` lies inside the unforced well (below the barrier energy, on the well's
    /// side of the saddles): the unforced safe basin.
    fn in_well(&self, q: f64, p: f64) -> bool;
}
