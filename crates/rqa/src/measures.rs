//! The RQA measures, computed from the histograms and the recurrence counts.

use crate::{Conventions, EntropyLines, Histograms};

/// Every standard RQA measure. Definitions (`P` the histograms of [`Histograms`], sums over line
/// lengths; see [`Conventions`] for what enters the histograms and RR):
///
/// | measure | definition |
/// | --- | --- |
/// | `rr` | `C_w / A_w`: recurrences over cells outside the RR Theiler window |
/// | `det` | `Σ_{l≥l_min} l P(l) / Σ_{l≥1} l P(l)` |
/// | `l` | `Σ_{l≥l_min} l P(l) / Σ_{l≥l_min} P(l)` (mean diagonal line) |
/// | `l_max` | longest diagonal line, the LOI excluded |
/// | `div` | `1 / l_max` (0 when there is no line) |
/// | `entr` | `−Σ p(l) ln p(l)`, `p(l) = P(l) / Σ P` over `l ≥ l_min` (or all lines) |
/// | `trend` | `10³ Σ_k δ_k (RR_k − ⟨RR_k⟩) / Σ_k δ_k²` over the diagonals of [`trend`] |
/// | `lam` | `Σ_{v≥v_min} v P(v) / Σ_{v≥1} v P(v)` |
/// | `tt` | `Σ_{v≥v_min} v P(v) / Σ_{v≥v_min} P(v)` (trapping time) |
/// | `v_max`, `v_entr` | longest vertical line; entropy of `P(v)`, `v ≥ v_min` |
/// | `det_over_rr`, `lam_over_det` | ratios |
/// | `mrt` | `Σ_{w≥w_min} w P(w) / Σ_{w≥w_min} P(w)` over white vertical lines (mean recurrence time) |
/// | `rte`, `w_max` | entropy of `P(w)`, `w ≥ w_min` (recurrence-time entropy); longest white line |
/// | `nmprt` | `max_{w≥w_min} P(w)`: how often the most probable recurrence time occurs (Ngamga et al. 2007) |
///
/// A ratio whose denominator is zero (no recurrences, no lines, fewer than two diagonals for
/// TREND) is reported as 0, and an entropy of an empty histogram as 0.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Measures {
    /// Recurrence rate.
    pub rr: f64,
    /// Determinism.
    pub det: f64,
    /// Mean diagonal line length.
    pub l: f64,
    /// Longest diagonal line (LOI excluded).
    pub l_max: usize,
    /// Divergence, `1 / l_max`.
    pub div: f64,
    /// Diagonal line entropy (often written `L_ENTR`).
    pub entr: f64,
    /// TREND: how the recurrence rate of the diagonals changes with their distance from the LOI,
    /// in recurrence rate per 1000 points (negative where recurrences fade away from the LOI: a
    /// drift, a transient); see [`trend`].
    pub trend: f64,
    /// Laminarity.
    pub lam: f64,
    /// Trapping time.
    pub tt: f64,
    /// Longest vertical line.
    pub v_max: usize,
    /// Vertical line entropy.
    pub v_entr: f64,
    /// `DET / RR`.
    pub det_over_rr: f64,
    /// `LAM / DET`.
    pub lam_over_det: f64,
    /// Mean recurrence time (mean white vertical line length).
    pub mrt: f64,
    /// Recurrence-time entropy.
    pub rte: f64,
    /// Number of the most probable recurrence time: the largest count of the white-line
    /// histogram (`w ≥ w_min`).
    pub nmprt: u64,
    /// Longest white vertical line.
    pub w_max: usize,
}

fn ratio(a: f64, b: f64) -> f64 {
    if b > 0.0 { a / b } else { 0.0 }
}

/// `(Σ_{l≥min} l P, Σ_{l≥1} l P, Σ_{l≥min} P)`.
fn sums(h: &[u64], min: usize) -> (f64, f64, f64) {
    let (mut weighted, mut all, mut count) = (0.0, 0.0, 0.0);
    for (l, &c) in h.iter().enumerate().skip(1) {
        let c = c as f64;
        all += l as f64 * c;
        if l >= min {
            weighted += l as f64 * c;
            count += c;
        }
    }
    (weighted, all, count)
}

fn entropy(h: &[u64], min: usize, which: EntropyLines) -> f64 {
    let from = match which {
        EntropyLines::AtLeastMin => min.max(1),
        EntropyLines::All => 1,
    };
    let total: f64 = h.iter().skip(from).map(|&c| c as f64).sum();
    if total <= 0.0 {
        return 0.0;
    }
    // 0 − Σ rather than −Σ: one length alone gives +0, not −0 (the same value elsewhere)
    0.0 - h
        .iter()
        .skip(from)
        .filter(|&&c| c > 0)
        .map(|&c| {
            let p = c as f64 / total;
            p * p.ln()
        })
        .sum::<f64>()
}

fn longest(h: &[u64]) -> usize {
    h.iter().rposition(|&c| c > 0).unwrap_or(0)
}

impl Measures {
    /// The measures' names, in the order of [`values`](Self::values) and of every output.
    pub const NAMES: [&'static str; 17] = [
        "RR", "DET", "L", "Lmax", "DIV", "ENTR", "TREND", "LAM", "TT", "Vmax", "VENTR", "DET/RR",
        "LAM/DET", "MRT", "RTE", "NMPRT", "Wmax",
    ];

    /// The measures in the order of [`NAMES`](Self::NAMES), the counts (longest lines, NMPRT)
    /// as reals.
    pub fn values(&self) -> [f64; 17] {
        [
            self.rr,
            self.det,
            self.l,
            self.l_max as f64,
            self.div,
            self.entr,
            self.trend,
            self.lam,
            self.tt,
            self.v_max as f64,
            self.v_entr,
            self.det_over_rr,
            self.lam_over_det,
            self.mrt,
            self.rte,
            self.nmprt as f64,
            self.w_max as f64,
        ]
    }

    /// The measures from histograms, the recurrence rate's numerator and denominator, and
    /// TREND (from the recurrences of each diagonal: [`trend`]).
    pub fn from_histograms(
        h: &Histograms,
        recurrences: u64,
        cells: u64,
        trend: f64,
        c: &Conventions,
    ) -> Self {
        let rr = ratio(recurrences as f64, cells as f64);
        let (dl, dall, dn) = sums(&h.diagonal, c.l_min);
        let det = ratio(dl, dall);
        // the LOI is the only line of length N = len − 1
        let l_max = if h.loi_line {
            longest(&h.diagonal[..h.diagonal.len() - 1])
        } else {
            longest(&h.diagonal)
        };
        let (vl, vall, vn) = sums(&h.vertical, c.v_min);
        let lam = ratio(vl, vall);
        let (wl, _, wn) = sums(&h.white, c.w_min);
        Measures {
            rr,
            det,
            l: ratio(dl, dn),
            l_max,
            div: if l_max > 0 { 1.0 / l_max as f64 } else { 0.0 },
            entr: entropy(&h.diagonal, c.l_min, c.entropy),
            trend,
            lam,
            tt: ratio(vl, vn),
            v_max: longest(&h.vertical),
            v_entr: entropy(&h.vertical, c.v_min, c.entropy),
            det_over_rr: ratio(det, rr),
            lam_over_det: ratio(lam, det),
            mrt: ratio(wl, wn),
            rte: entropy(&h.white, c.w_min, c.entropy),
            nmprt: h.white.iter().skip(c.w_min).copied().max().unwrap_or(0),
            w_max: longest(&h.white),
        }
    }
}

/// TREND (Webber & Zbilut 2005; Marwan et al. 2007, Sec. 3.2, in RecurrenceAnalysis.jl's
/// indexing): the recurrences fading away from (or gathering towards) the line of identity.
///
/// `diagonal_recurrences[k + rows − 1]` is the number of recurrences on diagonal `k = j − i` of
/// a `rows × cols` matrix (`−rows < k < cols`). With `n = min(rows, cols)`, the recurrence rate
/// at distance `k` is `RR_k = (C_k + C_{−k}) / (|k| + |−k|)` (`|k|` the length of diagonal `k`;
/// `C_0 / n` for `k = 0`), and over the diagonals `w ≤ k ≤ n − 1 − b` (`w` the diagonal Theiler
/// window, `b` the [`trend_border`](Conventions::trend_border))
///
/// `TREND = 10³ Σ_k δ_k (RR_k − ⟨RR_k⟩) / Σ_k δ_k²`, `δ_k = k + 1 − (n − b) / 2`,
///
/// in recurrence rate per 1000 points. `δ_k` is measured from half the range, as in Marwan et
/// al. and RecurrenceAnalysis.jl, not from the mean of the range: TREND is the least-squares
/// slope of `RR_k` on `k` times `Σ (δ_k − δ̄)² / Σ δ_k² = 1 / (1 + 3 (w + 1)² / (m² − 1))`,
/// `m = n − b − w` the diagonals in the range. For a square matrix this is
/// RecurrenceAnalysis.jl's `trend` to rounding; for a rectangular one (cross recurrence of
/// unequal lengths) the diagonals are taken whole, where RecurrenceAnalysis.jl cuts them to the
/// largest square. Fewer than two diagonals in the range give 0.
///
/// # Panics
/// If `diagonal_recurrences` does not hold `rows + cols − 1` counts (`rows, cols ≥ 1`).
///
/// ```
/// use roadchaos_rqa::{Profile, trend};
/// // 40 × 40, diagonal k holding max(0, 40 − 2k) of its 40 − k cells: fading recurrences
/// let n = 40usize;
/// let counts: Vec<u64> = (0..2 * n - 1)
///     .map(|idx| (n as i64 - 2 * (idx as i64 - (n as i64 - 1)).abs()).max(0) as u64)
///     .collect();
/// let c = Profile::RecurrenceAnalysisJl.conventions();
/// assert!(trend(&counts, n, n, &c) < -10.0);
/// ```
pub fn trend(diagonal_recurrences: &[u64], rows: usize, cols: usize, c: &Conventions) -> f64 {
    assert!(
        rows >= 1 && cols >= 1 && diagonal_recurrences.len() == rows + cols - 1,
        "one count per diagonal of a {rows} x {cols} matrix, not {}",
        diagonal_recurrences.len()
    );
    let n = rows.min(cols);
    let first = c.theiler_diagonal;
    // k ≤ n − 1 − b, empty when n ≤ b
    let Some(end) = n.checked_sub(c.trend_border) else {
        return 0.0;
    };
    if end < first + 2 {
        return 0.0;
    }
    let len = |k: isize| crate::lines::diagonal_len(k, rows, cols);
    let rate = |k: usize| -> f64 {
        let at = |k: isize| diagonal_recurrences[(k + rows as isize - 1) as usize];
        let k = k as isize;
        if k == 0 {
            at(0) as f64 / len(0) as f64
        } else {
            (at(k) + at(-k)) as f64 / (len(k) + len(-k)) as f64
        }
    };
    let mean = (first..end).map(rate).sum::<f64>() / (end - first) as f64;
    let half = end as f64 / 2.0;
    let (mut num, mut den) = (0.0, 0.0);
    for k in first..end {
        let delta = (k + 1) as f64 - half;
        num += delta * (rate(k) - mean);
        den += delta * delta;
    }
    ratio(1000.0 * num, den)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entropy_of_one_length_is_positive_zero() {
        // every line of length 3: p = 1, −p ln p = 0, and written as 0, never −0
        let h = [0u64, 0, 0, 7];
        assert_eq!(entropy(&h, 2, EntropyLines::AtLeastMin).to_bits(), 0);
        // two lengths equally often: ln 2
        let h = [0u64, 0, 5, 5];
        assert!((entropy(&h, 2, EntropyLines::AtLeastMin) - 2f64.ln()).abs() < 1e-15);
    }
}
