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
/// | `lam` | `Σ_{v≥v_min} v P(v) / Σ_{v≥1} v P(v)` |
/// | `tt` | `Σ_{v≥v_min} v P(v) / Σ_{v≥v_min} P(v)` (trapping time) |
/// | `v_max`, `v_entr` | longest vertical line; entropy of `P(v)`, `v ≥ v_min` |
/// | `det_over_rr`, `lam_over_det` | ratios |
/// | `mrt` | `Σ_{w≥w_min} w P(w) / Σ_{w≥w_min} P(w)` over white vertical lines (mean recurrence time) |
/// | `rte`, `w_max` | entropy of `P(w)`, `w ≥ w_min` (recurrence-time entropy); longest white line |
///
/// A ratio whose denominator is zero (no recurrences, no lines) is reported as 0, and an entropy
/// of an empty histogram as 0.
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
    pub const NAMES: [&'static str; 15] = [
        "RR", "DET", "L", "Lmax", "DIV", "ENTR", "LAM", "TT", "Vmax", "VENTR", "DET/RR", "LAM/DET",
        "MRT", "RTE", "Wmax",
    ];

    /// The measures in the order of [`NAMES`](Self::NAMES), the longest lines as reals.
    pub fn values(&self) -> [f64; 15] {
        [
            self.rr,
            self.det,
            self.l,
            self.l_max as f64,
            self.div,
            self.entr,
            self.lam,
            self.tt,
            self.v_max as f64,
            self.v_entr,
            self.det_over_rr,
            self.lam_over_det,
            self.mrt,
            self.rte,
            self.w_max as f64,
        ]
    }

    /// The measures from histograms and the recurrence rate's numerator and denominator.
    pub fn from_histograms(h: &Histograms, recurrences: u64, cells: u64, c: &Conventions) -> Self {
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
            lam,
            tt: ratio(vl, vn),
            v_max: longest(&h.vertical),
            v_entr: entropy(&h.vertical, c.v_min, c.entropy),
            det_over_rr: ratio(det, rr),
            lam_over_det: ratio(lam, det),
            mrt: ratio(wl, wn),
            rte: entropy(&h.white, c.w_min, c.entropy),
            w_max: longest(&h.white),
        }
    }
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
