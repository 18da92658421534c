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

    /// The multiplier that crosses the unit circle at a bifurcation of `kind`: the one nearest
    /// `+1` (fold, branch point), `−1` (period doubling), or the circle in the upper half plane
    /// (Neimark-Sacker). On a curve of bifurcations of `kind` it lies on the circle.
    pub fn crossing_multiplier(&self, kind: Kind) -> Option<c64> {
        let distance = |m: &c64| match kind {
            Kind::Fold | Kind::BranchPoint => (*m - 1.0).norm(),
            Kind::PeriodDoubling => (*m + 1.0).norm(),
            Kind::NeimarkSacker if m.im > 0.0 => (m.norm() - 1.0).abs(),
            Kind::NeimarkSacker => f64::INFINITY,
        };
        self.multipliers
            .iter()
            .copied()
            .min_by(|a, b| distance(a).total_cmp(&distance(b)))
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

impl Branch {
    /// Cuts the branch to the parameter range `[lo, hi]`: a continuation that leaves the range
    /// ends on a point past it, which is dropped with the special points past it. Returns
    /// whether the branch had left the range (`false`: it stopped inside, short of its end —
    /// by [`Settings::max_points`](crate::Settings::max_points), say).
    pub fn clip_to(&mut self, lo: f64, hi: f64) -> bool {
        let inside = |l: f64| (lo..=hi).contains(&l);
        if self.points.len() > 1 && self.points.last().is_some_and(|p| !inside(p.lambda)) {
            self.points.pop();
            self.special.retain(|s| inside(s.point.lambda));
            return true;
        }
        false
    }

    /// The `n`-th special point of `kind` along the branch, counted from 1, and how many of
    /// that kind the branch has.
    pub fn nth_special(&self, kind: Kind, n: usize) -> (Option<&Special>, usize) {
        let mut of_kind = self.special.iter().filter(|s| s.kind == kind);
        let count = of_kind.clone().count();
        (n.checked_sub(1).and_then(|i| of_kind.nth(i)), count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(lambda: f64) -> Point {
        Point {
            lambda,
            x: vec![0.0],
            multipliers: vec![],
            stable: true,
            arclength: lambda,
            tangent: vec![0.0, 1.0],
        }
    }

    fn branch(lambdas: &[f64], special: &[(Kind, f64, usize)]) -> Branch {
        Branch {
            points: lambdas.iter().map(|&l| point(l)).collect(),
            special: special
                .iter()
                .map(|&(kind, l, after)| Special {
                    kind,
                    point: point(l),
                    after,
                })
                .collect(),
        }
    }

    #[test]
    fn clipping_drops_the_point_past_the_range_and_the_special_points_there() {
        let special = [
            (Kind::Fold, 0.3, 0),
            (Kind::PeriodDoubling, 0.7, 1),
            (Kind::PeriodDoubling, 1.1, 1),
        ];
        let mut b = branch(&[0.0, 0.5, 1.2], &special);
        assert!(b.clip_to(0.0, 1.0));
        assert_eq!(b.points.len(), 2);
        assert_eq!(b.special.len(), 2);
        let mut short = branch(&[0.0, 0.5, 0.9], &special);
        assert!(!short.clip_to(0.0, 1.0));
        assert_eq!(short, branch(&[0.0, 0.5, 0.9], &special));
    }

    #[test]
    fn special_points_are_counted_from_one_by_kind() {
        let b = branch(
            &[0.0, 1.0],
            &[
                (Kind::PeriodDoubling, 0.2, 0),
                (Kind::Fold, 0.3, 0),
                (Kind::PeriodDoubling, 0.4, 0),
            ],
        );
        let (second, count) = b.nth_special(Kind::PeriodDoubling, 2);
        assert_eq!((second.map(|s| s.point.lambda), count), (Some(0.4), 2));
        assert_eq!(b.nth_special(Kind::PeriodDoubling, 0).0, None);
        assert_eq!(b.nth_special(Kind::PeriodDoubling, 3).0, None);
        assert_eq!(b.nth_special(Kind::BranchPoint, 1), (None, 0));
    }
}
