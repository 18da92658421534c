//! What a continuation returns: the points of a branch, their multipliers and tangents, and the
//! special points located between them (BifurcationKit's `Results.jl` plays this part).

use faer::c64;

/// One point of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The parameter.
    pub lambda: f64,
    /// The solution (shooting: the segments' start states, then the period if autonomous).
    pub x: Vec<f64>,
    /// The multipliers ([`ZeroProblem::multipliers`](crate::ZeroProblem::multipliers)).
    pub multipliers: Vec<c64>,
    /// All multipliers inside the unit circle.
    pub stable: bool,
    /// Arclength from the branch's start.
    pub arclength: f64,
    /// The unit tangent `(dx/ds, dλ/ds)` (weighted norm).
    pub tangent: Vec<f64>,
}

impl Point {
    /// The number of multipliers outside the unit circle.
    pub fn unstable_multipliers(&self) -> usize {
        self.multipliers.iter().filter(|m| m.norm() > 1.0).count()
    }

    /// The multiplier of largest modulus (of a complex pair, the one with `im ≥ 0`): the one
    /// that leaves the unit circle first. `None` when there are none.
    pub fn critical_multiplier(&self) -> Option<c64> {
        self.multipliers
            .iter()
            .map(|m| if m.im < 0.0 { m.conj() } else { *m })
            .max_by(|p, q| p.norm().total_cmp(&q.norm()))
    }

    /// The distance (max norm) from `state` to the solution's first `state.len()` unknowns: a
    /// shooting orbit's state at phase 0, or a periodic point of a map.
    pub fn distance(&self, state: &[f64]) -> f64 {
        state
            .iter()
            .zip(&self.x)
            .fold(0.0, |m, (p, q)| m.max((p - q).abs()))
    }

    /// Whether `state` has settled onto this solution as onto an attractor: the solution is
    /// stable and `state` lies within `tolerance` of it ([`Point::distance`]). A section point
    /// of a simulation that passes this test is on the periodic orbit, not on an invariant
    /// curve, a locked or a chaotic set near it.
    pub fn attracts(&self, state: &[f64], tolerance: f64) -> bool {
        self.stable && self.distance(state) < tolerance
    }
}

/// A continued branch: its points in order, and the special points found between them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Branch {
    /// The points, in arclength order.
    pub points: Vec<Point>,
    /// Special points (folds, period doublings, Neimark-Sacker and branch points), each located
    /// between `points[after]` and `points[after + 1]`.
    pub special: Vec<Special>,
}

/// What happens at a special point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A turning point in `λ` (saddle-node of periodic orbits): a multiplier through `+1`.
    Fold,
    /// A multiplier through `−1`: the orbit of twice the period bifurcates.
    PeriodDoubling,
    /// A complex pair of multipliers through the unit circle: an invariant torus bifurcates.
    NeimarkSacker,
    /// A multiplier through `+1` without a turn (a symmetry-breaking pitchfork or a
    /// transcritical point): another branch crosses.
    BranchPoint,
}

impl Kind {
    /// The label written to files: `fold`, `period-doubling`, `neimark-sacker`,
    /// `branch-point`.
    pub fn label(self) -> &'static str {
        match self {
            Kind::Fold => "fold",
            Kind::PeriodDoubling => "period-doubling",
            Kind::NeimarkSacker => "neimark-sacker",
            Kind::BranchPoint => "branch-point",
        }
    }
}

/// A located special point of a branch.
#[derive(Debug, Clone, PartialEq)]
pub struct Special {
    /// What happens there.
    pub kind: Kind,
    /// The point (its multipliers show the crossing one on the unit circle).
    pub point: Point,
    /// It lies between `points[after]` and `points[after + 1]` of its branch.
    pub after: usize,
}
