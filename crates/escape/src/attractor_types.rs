//! The values of the basins with every attractor: how the stroboscopic map is followed and
//! end states are grouped ([`Mapping`]), what an attractor is, where a cell goes ([`Label`]),
//! and the basins of a grid ([`AttractorBasin`]).

/// How the stroboscopic map is followed and end states are grouped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mapping {
    /// Forcing periods before repetitions are looked for.
    pub transient: u32,
    /// The most forcing periods a state is followed (then it is an aperiodic set's).
    pub max_periods: u32,
    /// Longest period of an orbit looked for, in forcing periods.
    pub max_period: u32,
    /// Consecutive periods a repetition must hold.
    pub confirmations: u32,
    /// Largest difference (max norm, state units) between strobe points `k` periods apart for
    /// a repetition; two orbits are one attractor where their points meet within 10× this.
    pub tolerance: f64,
    /// Strobe points kept of an aperiodic end state (and at most 4× as many of its attractor).
    pub record: u32,
    /// The RK4 step ([`rk4_step`](crate::rk4_step): the period over the fewest whole steps of at
    /// most 0.025) is divided by this (1 to 16): 2 to 16 for the runs of
    /// [`final_state_sensitive`](crate::final_state_sensitive).
    pub refine: u32,
}

impl Default for Mapping {
    /// Repetitions looked for from the first period, at most 2000 periods, periods up to 8
    /// confirmed for 8 periods to 1e-6; 200 points of an aperiodic set.
    fn default() -> Self {
        Self {
            transient: 0,
            max_periods: 2000,
            max_period: 8,
            confirmations: 8,
            tolerance: 1e-6,
            record: 200,
            refine: 1,
        }
    }
}

/// What an attractor is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttractorKind {
    /// A periodic orbit of this many forcing periods.
    Periodic(u32),
    /// No repetition within [`Mapping::max_periods`]: an invariant curve or a chaotic set.
    Aperiodic,
}

/// One attractor: its kind and its strobe points (the orbit's `k` points, or a sample of the
/// set).
#[derive(Debug, Clone, PartialEq)]
pub struct Attractor<const N: usize> {
    /// What it is.
    pub kind: AttractorKind,
    /// Its points on the stroboscopic section `t = 0 (mod 2π/ω)`.
    pub points: Vec<[f64; N]>,
    /// How many grid cells reach it.
    pub cells: usize,
    /// Its largest Lyapunov exponent λ₁ (1/time), by the tangent equations along an orbit from
    /// its first point over [`EXPONENT_PERIODS`](crate::EXPONENT_PERIODS) periods (a periodic
    /// orbit's largest Floquet exponent; above [`CHAOTIC_LYAPUNOV`](crate::CHAOTIC_LYAPUNOV) a
    /// chaotic set); `None` where that orbit left the well.
    pub lyapunov: Option<f64>,
    /// For an aperiodic attractor whose λ₁ is below `CHAOTIC_LYAPUNOV` (an invariant curve):
    /// the rotation number of that orbit's strobe points, in turns per forcing period, in
    /// `[0, 1/2]` ([`rotation_number`](roadchaos_chaos::rotation_number)).
    pub rotation: Option<f64>,
}

/// Where one grid cell goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Label {
    /// To the attractor of this index in [`AttractorBasin::attractors`].
    Attractor(u32),
    /// Out of the well, at this time.
    Escaped(f64),
}

/// The basins of every attractor on a grid of initial `(q, p)` (rows `q0`, columns `p0`).
#[derive(Debug, Clone, PartialEq)]
pub struct AttractorBasin<const N: usize> {
    /// The forcing frequency ω.
    pub omega: f64,
    /// The forcing amplitude a.
    pub a: f64,
    /// How the map was followed.
    pub mapping: Mapping,
    /// The well coordinates of the rows.
    pub q0: Vec<f64>,
    /// The rates of the columns.
    pub p0: Vec<f64>,
    /// Each cell's label, row by row.
    pub labels: Vec<Label>,
    /// The forcing periods each cell took to settle (to repeat, to escape, or the maximum).
    pub settled_after: Vec<u32>,
    /// Where the model's [`rest`](crate::Oscillator::rest) state goes (mapped after the grid: an
    /// attractor that no cell reaches is listed with no cells).
    pub from_rest: Label,
    /// The forcing periods the rest state took to settle.
    pub from_rest_settled_after: u32,
    /// The attractors, largest basin first.
    pub attractors: Vec<Attractor<N>>,
}

impl<const N: usize> AttractorBasin<N> {
    /// Each label as a code: the attractor's index, or the number of attractors for escape.
    pub fn codes(&self) -> Vec<usize> {
        label_codes(&self.labels, self.attractors.len())
    }
}

/// Each label as a code: the attractor's index, or `attractors` (their number) for escape.
pub(crate) fn label_codes(labels: &[Label], attractors: usize) -> Vec<usize> {
    labels
        .iter()
        .map(|l| match l {
            Label::Attractor(k) => *k as usize,
            Label::Escaped(_) => attractors,
        })
        .collect()
}

/// A cell's end state before the grouping.
#[derive(Debug, Clone)]
pub(crate) enum End<const N: usize> {
    Escaped(f64),
    Orbit(Vec<[f64; N]>),
    Set(Vec<[f64; N]>),
}
