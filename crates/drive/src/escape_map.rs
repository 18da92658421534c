//! The escape probability over a map of roads and speeds: [`road_escape`] at every cell, the
//! same seeds in every cell.

use roadchaos_escape::{EnsembleEscape, Progress};

use roadchaos_model::IsoRoadSpec;

use crate::drive::check_seeds;
use crate::error::DriveError;
use crate::{Drive, road_escape};

/// The most drives an [`escape_map`] runs between two looks at its [`Progress`]: a cancelled
/// map stops within this many (each drive an integration over the whole road).
pub const CANCEL_EVERY: usize = 64;

/// One cell of an [`escape_map`]: a road spectrum at a speed.
#[derive(Debug, Clone, PartialEq)]
pub struct EscapeMapCell {
    /// The roads' spectrum (its `seed` is the first member's).
    pub road: IsoRoadSpec,
    /// The speed, m/s.
    pub speed: f64,
    /// The RMS vertical velocity of the road under the wheel at this speed, m/s
    /// ([`IsoRoadSpec::velocity_rms`]).
    pub road_velocity_rms: f64,
    /// The drives' escape times, s, and their statistics.
    pub escape: EnsembleEscape,
}

/// [`road_escape`] of `members` drives at every cell `(road, speed)` of `cells`, in order,
/// every cell with the seeds `road.seed + i`: cells of one spectrum drive the same roads at
/// other speeds, and cells of one waviness and band the same roads scaled (common random
/// numbers: the map's differences are the class's and the speed's, not the draws'). Every
/// setting is checked before the first cell runs. `progress` counts drives (the total is
/// `cells.len() × members`); [`Progress::cancel`] stops the run within [`CANCEL_EVERY`] drives
/// with [`DriveError::Cancelled`].
///
/// ```
/// use roadchaos_drive::{Drive, Progress, escape_map};
/// use roadchaos_model::{IsoRoadSpec, RoadClass};
/// let cells = [RoadClass::A, RoadClass::H].map(|c| (IsoRoadSpec::class(c, 100.0, 1), 20.0));
/// let map = escape_map(&cells, 4, &Drive::paper_car(20.0), &Progress::new()).unwrap();
/// assert_eq!(map[0].escape.probability().count, 0); // class A: never
/// assert_eq!(map[1].escape.probability().count, 4); // class H: always
/// ```
pub fn escape_map(
    cells: &[(IsoRoadSpec, f64)],
    members: usize,
    drive: &Drive,
    progress: &Progress,
) -> Result<Vec<EscapeMapCell>, DriveError> {
    let at = |speed: f64| Drive { speed, ..*drive };
    // refusals first: a bad speed or road fails before hours of work
    for (road, speed) in cells {
        road_escape(road, 0, &at(*speed))?;
    }
    for (road, _) in cells {
        check_seeds(road, members)?;
    }
    progress.add_total((cells.len() as u64).saturating_mul(members as u64));
    let mut map = Vec::with_capacity(cells.len());
    for &(road, speed) in cells {
        let mut escape = EnsembleEscape {
            times: Vec::with_capacity(members),
            horizon: road.length / speed,
        };
        // the members in runs of CANCEL_EVERY seeds: the same drives as one run of them all
        for first in (0..members).step_by(CANCEL_EVERY) {
            if progress.is_cancelled() {
                return Err(DriveError::Cancelled);
            }
            let run = CANCEL_EVERY.min(members - first);
            let seeds = IsoRoadSpec {
                seed: road.seed + first as u64,
                ..road
            };
            let part = road_escape(&seeds, run, &at(speed))?;
            escape.times.extend(part.times);
            escape.horizon = part.horizon;
            progress.advance(run as u64);
        }
        map.push(EscapeMapCell {
            road,
            speed,
            road_velocity_rms: road.velocity_rms(speed),
            escape,
        });
    }
    Ok(map)
}
