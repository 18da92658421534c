//! Phase-space points in structure-of-arrays layout.

use crate::RqaError;

/// `N` points in `m` dimensions, stored as one contiguous `Vec<f64>` per coordinate (structure
/// of arrays): the distance kernels then read each coordinate as a contiguous slice, which the
/// compiler vectorises.
///
/// ```
/// use roadchaos_rqa::Points;
/// // time-delay embedding of a scalar series: m = 2, τ = 1
/// let p = Points::delay_embedding(&[1.0, 2.0, 3.0, 4.0], 2, 1).unwrap();
/// assert_eq!(p.len(), 3);
/// assert_eq!(p.point(1), vec![2.0, 3.0]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Points {
    coords: Vec<Vec<f64>>,
    n: usize,
    source_std: f64,
}

/// The most points a series may have: the engines' run trackers hold positions as `u32`.
pub const MAX_POINTS: usize = u32::MAX as usize;

/// Refuses a series of more than [`MAX_POINTS`] points.
fn check_count(n: usize) -> Result<(), RqaError> {
    if n > MAX_POINTS {
        return Err(RqaError::TooManyPoints { n });
    }
    Ok(())
}

impl Points {
    /// A multivariate series given column by column (`columns[d][i]` is coordinate `d` of point
    /// `i`), e.g. two simulated coordinates `[y, x2]`.
    pub fn from_columns(columns: Vec<Vec<f64>>) -> Result<Self, RqaError> {
        let n = columns.first().map(Vec::len).ok_or(RqaError::EmptySeries)?;
        if n == 0 {
            return Err(RqaError::EmptySeries);
        }
        check_count(n)?;
        for (dim, c) in columns.iter().enumerate() {
            if c.len() != n {
                return Err(RqaError::DimMismatch {
                    expected: n,
                    found: c.len(),
                    dim,
                });
            }
            if let Some((index, &value)) = c.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(RqaError::NonFinite { index, dim, value });
            }
        }
        let source_std = std_of(columns.iter().flatten().copied());
        Ok(Self {
            coords: columns,
            n,
            source_std,
        })
    }

    /// Time-delay embedding of a scalar series: point `i` is
    /// `(x_i, x_{i+τ}, …, x_{i+(m−1)τ})`, `i = 0 … N − (m−1)τ − 1`.
    pub fn delay_embedding(x: &[f64], m: usize, tau: usize) -> Result<Self, RqaError> {
        if m == 0 || tau == 0 {
            return Err(RqaError::BadEmbedding { m, tau });
        }
        if x.is_empty() {
            return Err(RqaError::EmptySeries);
        }
        let needed = (m - 1)
            .checked_mul(tau)
            .and_then(|s| s.checked_add(1))
            .ok_or(RqaError::EmbeddingOverflow { m, tau })?;
        if x.len() < needed {
            return Err(RqaError::TooShort {
                n: x.len(),
                m,
                tau,
                needed,
            });
        }
        if let Some((index, &value)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(RqaError::NonFinite {
                index,
                dim: 0,
                value,
            });
        }
        let n = x.len() - (m - 1) * tau;
        check_count(n)?;
        let coords = (0..m).map(|d| x[d * tau..d * tau + n].to_vec()).collect();
        Ok(Self {
            coords,
            n,
            source_std: std_of(x.iter().copied()),
        })
    }

    /// Number of points `N`.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false: empty series are refused at construction.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Number of dimensions `m`.
    pub fn dims(&self) -> usize {
        self.coords.len()
    }

    /// Coordinate `d` of every point.
    pub fn coord(&self, d: usize) -> &[f64] {
        &self.coords[d]
    }

    /// Point `i` as a vector.
    pub fn point(&self, i: usize) -> Vec<f64> {
        self.coords.iter().map(|c| c[i]).collect()
    }

    /// Points `start .. start + len` (a window), sharing no storage.
    pub fn slice(&self, start: usize, len: usize) -> Points {
        let coords: Vec<Vec<f64>> = self
            .coords
            .iter()
            .map(|c| c[start..start + len].to_vec())
            .collect();
        Points {
            n: len,
            source_std: std_of(coords.iter().flatten().copied()),
            coords,
        }
    }

    /// The points at `indices`, in that order (repeats allowed): a twin surrogate's trajectory.
    /// Panics on an index out of range.
    pub fn select(&self, indices: &[usize]) -> Points {
        let coords: Vec<Vec<f64>> = self
            .coords
            .iter()
            .map(|c| indices.iter().map(|&i| c[i]).collect())
            .collect();
        Points {
            n: indices.len(),
            source_std: std_of(coords.iter().flatten().copied()),
            coords,
        }
    }

    /// The points with every coordinate z-scored (zero mean, unit population standard deviation;
    /// a constant coordinate is only centred): the normalisation some RQA tools apply before
    /// thresholding, which makes ε a fraction of each coordinate's spread.
    pub fn standardized(&self) -> Points {
        let coords: Vec<Vec<f64>> = self
            .coords
            .iter()
            .map(|c| {
                let sd = std_of(c.iter().copied());
                let mean = c.iter().sum::<f64>() / c.len() as f64;
                let scale = if sd > 0.0 { 1.0 / sd } else { 1.0 };
                c.iter().map(|v| (v - mean) * scale).collect()
            })
            .collect();
        Points {
            n: self.n,
            source_std: std_of(coords.iter().flatten().copied()),
            coords,
        }
    }

    /// Population standard deviation of the source data: of the scalar series for a delay
    /// embedding, of all coordinates pooled for a multivariate series (pyunicorn's
    /// `threshold_std` convention).
    pub fn source_std(&self) -> f64 {
        self.source_std
    }
}

fn std_of(values: impl Iterator<Item = f64> + Clone) -> f64 {
    let (mut n, mut sum) = (0usize, 0.0);
    for v in values.clone() {
        n += 1;
        sum += v;
    }
    let mean = sum / n as f64;
    let var = values.map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64;
    var.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_series_longer_than_the_trackers_positions_is_refused() {
        assert_eq!(check_count(MAX_POINTS), Ok(()));
        let err = check_count(MAX_POINTS + 1).unwrap_err();
        assert_eq!(err, RqaError::TooManyPoints { n: MAX_POINTS + 1 });
        assert_eq!(
            err.to_string(),
            "4294967296 points: a series may have at most 4294967295 (2^32 - 1)"
        );
    }
}
