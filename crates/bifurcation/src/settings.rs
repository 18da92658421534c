//! The settings of a continuation: steps, tolerances, the parameter's range, detection.

use crate::BifurcationError;
use crate::linear::LinearSolver;

/// Settings of a continuation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The first step in arclength.
    pub ds: f64,
    /// The smallest step before the continuation gives up.
    pub ds_min: f64,
    /// The largest step.
    pub ds_max: f64,
    /// Points of the branch at most.
    pub max_points: usize,
    /// Newton's tolerance: on the residual and on the update (relative to `1 + |x|`).
    pub tolerance: f64,
    /// Newton iterations per correction at most.
    pub max_iterations: usize,
    /// The branch ends where `λ` leaves `[lambda_min, lambda_max]`.
    pub lambda_min: f64,
    /// See `lambda_min`.
    pub lambda_max: f64,
    /// Special points are located by bisection in arclength to this length.
    pub locate_tolerance: f64,
    /// Whether to detect and locate special points.
    pub detect: bool,
    /// End the branch at its first special point (where the orbit first bifurcates).
    pub stop_at_special: bool,
    /// Dense or sparse LU for the Newton and tangent systems ([`LinearSolver`]).
    pub linear_solver: LinearSolver,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            ds: 1e-2,
            ds_min: 1e-9,
            ds_max: 0.1,
            max_points: 500,
            tolerance: 1e-10,
            max_iterations: 10,
            lambda_min: f64::NEG_INFINITY,
            lambda_max: f64::INFINITY,
            locate_tolerance: 1e-10,
            detect: true,
            stop_at_special: false,
            linear_solver: LinearSolver::Auto,
        }
    }
}

impl Settings {
    pub(crate) fn check(&self) -> Result<(), BifurcationError> {
        use crate::error::positive;
        positive("ds", self.ds)?;
        positive("ds_min", self.ds_min)?;
        positive("ds_max", self.ds_max)?;
        positive("tolerance", self.tolerance)?;
        positive("locate_tolerance", self.locate_tolerance)?;
        if self.ds_min > self.ds || self.ds > self.ds_max {
            return Err(BifurcationError::BadArgument {
                name: "ds",
                value: self.ds,
                why: "must lie in [ds_min, ds_max]",
            });
        }
        if self.max_iterations == 0 {
            return Err(BifurcationError::BadArgument {
                name: "max_iterations",
                value: 0.0,
                why: "Newton needs at least one iteration",
            });
        }
        if self.lambda_min.is_nan()
            || self.lambda_max.is_nan()
            || self.lambda_min >= self.lambda_max
        {
            return Err(BifurcationError::BadArgument {
                name: "lambda_min",
                value: self.lambda_min,
                why: "the parameter range must be lambda_min < lambda_max",
            });
        }
        Ok(())
    }
}
