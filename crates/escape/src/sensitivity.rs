//! Final-state sensitivity of a basin grid: the cells whose label changes when the grid is
//! mapped again with a finer RK4 step. Near a fractal boundary a cell that settles after a long
//! chaotic transient is decided by rounding; a second run at another step flips such a cell
//! with a chance of about one half, so several runs find nearly all of them.

use roadchaos_parallel::Progress;

use crate::strobe_sets::{reach, set_distance, spacing, tail};
use crate::{
    AttractorBasin, AttractorKind, ExperimentError, Label, Mapping, Oscillator, attractor_basin,
};

/// The most extra runs of [`final_state_sensitive`] (the step divided by 2 to 16).
pub const MAX_CHECK_RUNS: u32 = 15;

/// The cells whose label changes when the same grid is mapped again with a finer step
/// (`second`, e.g. [`Mapping::refine`] = 2): final-state sensitivity, where a cell that takes
/// long to settle near a fractal boundary is decided by rounding. The second run's attractors
/// are matched to the first's (same kind; an orbit's points meeting both ways within
/// `tolerance`, a set's last points within twice the first's spacing); a cell is sensitive
/// where its labels do not correspond (an escape against an attractor included).
pub fn step_sensitive<const N: usize>(
    first: &AttractorBasin<N>,
    second: &AttractorBasin<N>,
    tolerance: f64,
) -> Vec<bool> {
    let matched: Vec<Option<u32>> = second
        .attractors
        .iter()
        .map(|b| {
            first
                .attractors
                .iter()
                .position(|a| {
                    a.kind == b.kind
                        && match a.kind {
                            AttractorKind::Periodic(_) => {
                                set_distance(&a.points, &b.points) <= tolerance
                            }
                            AttractorKind::Aperiodic => {
                                reach(tail(&b.points), &a.points)
                                    <= 2.0 * spacing(&a.points) + tolerance
                            }
                        }
                })
                .map(|i| i as u32)
        })
        .collect();
    first
        .labels
        .iter()
        .zip(&second.labels)
        .map(|(l1, l2)| match (l1, l2) {
            (Label::Escaped(_), Label::Escaped(_)) => false,
            (Label::Attractor(i), Label::Attractor(j)) => matched[*j as usize] != Some(*i),
            _ => true,
        })
        .collect()
}

/// The cells of `first` (a basin at its forcing and mapping, whose `refine` is 1) whose label
/// changes in any of `runs` more runs of the same grid with the RK4 step divided by 2, 3, …,
/// `runs + 1` ([`step_sensitive`] against each, at 100× the mapping's tolerance). One run finds
/// about half the cells that rounding decides, `k` runs all but about `2^-k` of them.
///
/// `progress` counts the runs' cells; [`Progress::cancel`] stops with
/// [`ExperimentError::Cancelled`].
pub fn final_state_sensitive<O, const N: usize, const M: usize>(
    osc: &O,
    first: &AttractorBasin<N>,
    runs: u32,
    progress: &Progress,
) -> Result<Vec<bool>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    if runs == 0 || runs > MAX_CHECK_RUNS || first.mapping.refine != 1 {
        return Err(ExperimentError::DoesNotFit {
            name: "runs",
            value: f64::from(runs),
            why: "1 to 15 more runs (the step divided by 2 to 16) of a basin mapped at the whole step",
        });
    }
    let mut sensitive = vec![false; first.labels.len()];
    for refine in 2..=runs + 1 {
        let finer = Mapping {
            refine,
            ..first.mapping
        };
        let again = attractor_basin(
            osc,
            first.omega,
            first.a,
            &first.q0,
            &first.p0,
            &finer,
            progress,
        )?;
        let changed = step_sensitive(first, &again, 100.0 * first.mapping.tolerance);
        for (s, c) in sensitive.iter_mut().zip(changed) {
            *s |= c;
        }
    }
    Ok(sensitive)
}
