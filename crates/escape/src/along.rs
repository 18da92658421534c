//! Basin fractions continued along a path of forcings: [`attractor_basin`](crate::attractor_basin)
//! at each `(ω, a)`, the attractors matched from one forcing to the next by the distance of their
//! strobe sets, births and deaths recorded — the erosion profile of every basin (Thompson &
//! Soliman's integrity curves; Datseris, Luiz Rossi & Wagemakers' global continuation in
//! Attractors.jl, Chaos 33, 073151, 2023).

use roadchaos_parallel::Progress;

use crate::attractors::mapped_basin;
use crate::strobe_sets::set_distance;
use crate::{AttractorKind, ExperimentError, Label, Mapping, Oscillator};

/// One attractor followed along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct Track<const N: usize> {
    /// The index of the forcing where it first appears.
    pub born: usize,
    /// The index of the first forcing where it is gone (`None`: there to the end).
    pub died: Option<usize>,
    /// At each forcing of the path: its kind, share of the grid's cells and strobe points where
    /// it is there, `None` where it is not.
    pub states: Vec<Option<TrackState<N>>>,
}

/// A tracked attractor at one forcing.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackState<const N: usize> {
    /// What it is there.
    pub kind: AttractorKind,
    /// Its basin's share of the grid's cells.
    pub fraction: f64,
    /// Its strobe points there.
    pub points: Vec<[f64; N]>,
}

/// Every attractor's basin along a path of forcings.
#[derive(Debug, Clone, PartialEq)]
pub struct FractionsAlong<const N: usize> {
    /// The forcings `(ω, a)`.
    pub forcings: Vec<(f64, f64)>,
    /// The attractors, in the order they are born (ties: the larger basin first).
    pub tracks: Vec<Track<N>>,
    /// The share of escaping cells at each forcing.
    pub escaped: Vec<f64>,
    /// At each forcing, the track the model's rest state goes to (`None`: it escapes).
    pub from_rest: Vec<Option<usize>>,
    /// The grid's cells.
    pub cells: usize,
}

/// The basins of every attractor at each forcing of `forcings` on the grid `q0 × p0`, and the
/// attractors tracked along the path: an attractor continues the track of the previous
/// forcing whose strobe set is nearest (the larger of the two one-sided distances, max norm),
/// pairs taken from the nearest up, each track and attractor once, at most `match_distance`
/// apart (`f64::INFINITY`: any distance, as Attractors.jl's default); an attractor left over is
/// born, a track left over dies. A track keeps its identity through a change of kind (a period
/// doubling continues the orbit it doubles).
///
/// `progress` counts cells over the whole path (its total, every forcing's cells, is known at
/// the start).
pub fn fractions_along<O, const N: usize, const M: usize>(
    osc: &O,
    forcings: &[(f64, f64)],
    q0: &[f64],
    p0: &[f64],
    mapping: &Mapping,
    match_distance: f64,
    progress: &Progress,
) -> Result<FractionsAlong<N>, ExperimentError>
where
    O: Oscillator<N, M>,
{
    if match_distance.is_nan() || match_distance < 0.0 {
        return Err(ExperimentError::DoesNotFit {
            name: "match_distance",
            value: match_distance,
            why: "a distance >= 0 (infinite: the nearest always continues a track)",
        });
    }
    let cells = q0.len() * p0.len();
    progress.add_total(((cells + 1) * forcings.len()) as u64);
    let mut tracks: Vec<Track<N>> = Vec::new();
    let mut escaped = Vec::with_capacity(forcings.len());
    let mut from_rest = Vec::with_capacity(forcings.len());
    for (i, &(omega, a)) in forcings.iter().enumerate() {
        let b = mapped_basin(osc, (omega, a), q0, p0, mapping, progress)?;
        let outside = b.labels.len() - b.attractors.iter().map(|at| at.cells).sum::<usize>();
        escaped.push(outside as f64 / cells as f64);
        let rest = match b.from_rest {
            Label::Attractor(k) => Some(k as usize),
            Label::Escaped(_) => None,
        };
        let states: Vec<TrackState<N>> = b
            .attractors
            .into_iter()
            .map(|at| TrackState {
                kind: at.kind,
                fraction: at.cells as f64 / cells as f64,
                points: at.points,
            })
            .collect();
        let alive: Vec<usize> = (0..tracks.len())
            .filter(|&t| i > 0 && tracks[t].states[i - 1].is_some())
            .collect();
        let pairs = nearest_pairs(&tracks, &alive, &states, i, match_distance);
        for t in &mut tracks {
            t.states.push(None);
        }
        let mut taken = vec![false; states.len()];
        // each attractor's track: a continued one, or one born below in the attractors' order
        let mut track_of = vec![0; states.len()];
        for &(t, s) in &pairs {
            taken[s] = true;
            track_of[s] = t;
            tracks[t].states[i] = Some(states[s].clone());
        }
        for &t in &alive {
            if tracks[t].states[i].is_none() {
                tracks[t].died = Some(i);
            }
        }
        for (s, state) in states.into_iter().enumerate().filter(|(s, _)| !taken[*s]) {
            track_of[s] = tracks.len();
            let mut along = vec![None; i + 1];
            along[i] = Some(state);
            tracks.push(Track {
                born: i,
                died: None,
                states: along,
            });
        }
        from_rest.push(rest.map(|s| track_of[s]));
    }
    Ok(FractionsAlong {
        forcings: forcings.to_vec(),
        tracks,
        escaped,
        from_rest,
        cells,
    })
}

/// The (track, attractor) pairs from the nearest up, each once, within `limit`.
fn nearest_pairs<const N: usize>(
    tracks: &[Track<N>],
    alive: &[usize],
    states: &[TrackState<N>],
    i: usize,
    limit: f64,
) -> Vec<(usize, usize)> {
    let mut candidates: Vec<(f64, usize, usize)> = Vec::new();
    for &t in alive {
        let before = tracks[t].states[i - 1].as_ref().expect("alive");
        for (s, now) in states.iter().enumerate() {
            let d = set_distance(&before.points, &now.points);
            if d <= limit {
                candidates.push((d, t, s));
            }
        }
    }
    candidates.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let (mut used_t, mut used_s) = (vec![false; tracks.len()], vec![false; states.len()]);
    let mut pairs = Vec::new();
    for (_, t, s) in candidates {
        if !used_t[t] && !used_s[s] {
            used_t[t] = true;
            used_s[s] = true;
            pairs.push((t, s));
        }
    }
    pairs
}
