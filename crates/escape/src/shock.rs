//! The minimal fatal shock (Halekotte & Feudel, *Minimal fatal shocks in multistable complex
//! networks*, Sci. Rep. 10, 11783, 2020): the smallest instantaneous kick to the well
//! coordinate and its rate that takes a state on an attractor into another basin or out of
//! the well, found by a scan along rays from the attractor's strobe points and bisection.

use roadchaos_parallel::Progress;

use crate::attractor_types::End;
use crate::attractors::{follow_all, map_step};
use crate::error::positive;
use crate::strobe_sets::{reach, set_distance, spacing, tail};
use crate::{AttractorBasin, AttractorKind, ExperimentError, Label, Oscillator};

/// How the kicks are searched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockSearch {
    /// The largest kick looked at, `√(Δq² + Δp²)` in the units of the well coordinate and
    /// its rate.
    pub largest: f64,
    /// Directions of the kick, evenly spread over the circle.
    pub directions: u32,
    /// Sizes scanned along each direction, evenly spread up to `largest`.
    pub sizes: u32,
    /// Halvings of the first bracket found along a direction.
    pub bisections: u32,
    /// Strobe points of an aperiodic attractor kicked (evenly spread over its sample); every
    /// point of a periodic orbit is.
    pub set_points: u32,
}

impl Default for ShockSearch {
    /// Kicks up to 1 in 64 directions and 16 sizes each, bisected 24 times; 8 points of a set.
    fn default() -> Self {
        Self {
            largest: 1.0,
            directions: 64,
            sizes: 16,
            bisections: 24,
            set_points: 8,
        }
    }
}

/// The smallest kick found that leaves an attractor's basin.
#[derive(Debug, Clone, PartialEq)]
pub struct FatalShock<const N: usize> {
    /// Its size `√(Δq² + Δp²)`, to `largest / sizes / 2^bisections`.
    pub size: f64,
    /// The kick `(Δq, Δp)`.
    pub kick: (f64, f64),
    /// The attractor's strobe point it is applied to.
    pub from: [f64; N],
    /// Where the kicked state goes: another attractor of the basin's list, or escape; `None`
    /// for an attractor the grid did not find.
    pub to: Option<Label>,
}

/// The minimal fatal shock from the attractor `attractor` of `basin` (at the basin's forcing,
/// its map followed as the basin's was): each strobe point kicked in `search.directions` directions
/// by `search.sizes` sizes, the first size along each direction whose state does not return
/// to the attractor bracketed and bisected; the smallest over points and directions.
/// `None` when every kick up to `largest` returns. A scan can step over a filament of
/// another basin thinner than `largest / sizes`: the result is an upper bound, as for every
/// search by sampling.
pub fn minimal_fatal_shock<O, const N: usize, const M: usize>(
    osc: &O,
    basin: &AttractorBasin<N>,
    attractor: usize,
    search: &ShockSearch,
    progress: &Progress,
) -> Result<Option<FatalShock<N>>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    let (omega, a, mapping) = (basin.omega, basin.a, &basin.mapping);
    let step = map_step(osc, omega, a, mapping)?;
    positive("largest", search.largest)?;
    let target = basin
        .attractors
        .get(attractor)
        .ok_or(ExperimentError::DoesNotFit {
            name: "attractor",
            value: attractor as f64,
            why: "an index into the basin's attractors",
        })?;
    if search.directions == 0
        || search.sizes == 0
        || search.set_points == 0
        || search.bisections > 60
    {
        return Err(ExperimentError::DoesNotFit {
            name: "search",
            value: f64::from(search.directions),
            why: "at least one direction, one size and one point of a set, at most 60 bisections",
        });
    }
    let from: Vec<[f64; N]> = match target.kind {
        AttractorKind::Periodic(_) => target.points.clone(),
        AttractorKind::Aperiodic => {
            let n = target.points.len();
            let k = (search.set_points as usize).min(n);
            (0..k).map(|i| target.points[i * n / k]).collect()
        }
    };
    let judge = Judge::new(basin, mapping.tolerance);
    let rays: Vec<([f64; N], (f64, f64))> = from
        .iter()
        .flat_map(|p| {
            (0..search.directions).map(move |j| {
                let th = std::f64::consts::TAU * f64::from(j) / f64::from(search.directions);
                (*p, (th.cos(), th.sin()))
            })
        })
        .collect();
    let kicked = |ray: &([f64; N], (f64, f64)), r: f64| {
        let mut s = ray.0;
        s[0] += r * ray.1.0;
        s[1] += r * ray.1.1;
        s
    };
    // the scan: every ray at every size
    let dr = search.largest / f64::from(search.sizes);
    let states: Vec<[f64; N]> = rays
        .iter()
        .flat_map(|ray| (1..=search.sizes).map(move |i| kicked(ray, dr * f64::from(i))))
        .collect();
    progress.add_total(states.len() as u64);
    let ends = follow_all(osc, omega, a, &states, step, mapping, progress)?;
    // each ray's bracket (returns at lo, leaves at hi) and where it leaves to
    let mut brackets: Vec<(usize, f64, f64, Option<Label>)> = Vec::new();
    for (r, ray_ends) in ends.chunks(search.sizes as usize).enumerate() {
        if let Some(i) = ray_ends
            .iter()
            .position(|(e, _)| judge.label(e) != Some(Label::Attractor(attractor as u32)))
        {
            let to = judge.label(&ray_ends[i].0);
            brackets.push((r, dr * i as f64, dr * (i + 1) as f64, to));
        }
    }
    for _ in 0..search.bisections {
        if brackets.is_empty() {
            break;
        }
        let mid: Vec<[f64; N]> = brackets
            .iter()
            .map(|b| kicked(&rays[b.0], 0.5 * (b.1 + b.2)))
            .collect();
        progress.add_total(mid.len() as u64);
        let ends = follow_all(osc, omega, a, &mid, step, mapping, progress)?;
        for (b, (e, _)) in brackets.iter_mut().zip(&ends) {
            let m = 0.5 * (b.1 + b.2);
            match judge.label(e) {
                Some(Label::Attractor(k)) if k as usize == attractor => b.1 = m,
                to => (b.2, b.3) = (m, to),
            }
        }
    }
    Ok(brackets.iter().min_by(|x, y| x.2.total_cmp(&y.2)).map(|b| {
        let (ray, size) = (&rays[b.0], b.2);
        FatalShock {
            size,
            kick: (size * ray.1.0, size * ray.1.1),
            from: ray.0,
            to: b.3,
        }
    }))
}

/// Which of a basin's attractors an end state lies on, by the grouping's rule.
struct Judge<'b, const N: usize> {
    basin: &'b AttractorBasin<N>,
    /// An aperiodic attractor's reach: twice its sample's largest spacing, plus 10 × tolerance.
    gaps: Vec<f64>,
    tolerance: f64,
}

impl<'b, const N: usize> Judge<'b, N> {
    fn new(basin: &'b AttractorBasin<N>, tolerance: f64) -> Self {
        let gaps = basin
            .attractors
            .iter()
            .map(|at| match at.kind {
                AttractorKind::Periodic(_) => 0.0,
                AttractorKind::Aperiodic => 2.0 * spacing(&at.points) + 10.0 * tolerance,
            })
            .collect();
        Self {
            basin,
            gaps,
            tolerance,
        }
    }

    /// The end's label; `None` for an attractor not in the basin's list.
    fn label(&self, end: &End<N>) -> Option<Label> {
        let tol = 10.0 * self.tolerance;
        let found = match end {
            End::Escaped(t) => return Some(Label::Escaped(*t)),
            End::Orbit(points) => self.basin.attractors.iter().position(|at| {
                at.kind == AttractorKind::Periodic(points.len() as u32)
                    && set_distance(points, &at.points) <= tol
            }),
            End::Set(points) => {
                let probe = tail(points);
                (0..self.basin.attractors.len()).find(|&i| {
                    self.basin.attractors[i].kind == AttractorKind::Aperiodic
                        && reach(probe, &self.basin.attractors[i].points) <= self.gaps[i]
                })
            }
        };
        found.map(|i| Label::Attractor(i as u32))
    }
}
