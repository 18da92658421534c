//! The statistics of whole matrices from the matrix-free engine's sweep ([`crate::squares`]):
//! every line ended at the matrix border, the diagonals' recurrences counted (mirrored for
//! auto-recurrence) and the line of identity, one result per layer (threshold) of the source.

use crate::engine::DiagonalCounts;
use crate::kernel::Source;
use crate::lines::Histograms;
use crate::squares::{Swept, sweep_layers};
use crate::{Border, Conventions};
use roadchaos_parallel::Progress;

/// The statistics of `src` (see [`crate::squares`]): auto-recurrence (symmetric) from the
/// squares of the upper triangle, cross-recurrence from every square; one per layer of `src`.
pub(crate) fn by_squares(
    src: &dyn Source,
    conv: &Conventions,
    progress: &Progress,
) -> Vec<(Histograms, DiagonalCounts)> {
    let (cols, symmetric) = (src.cols(), src.symmetric());
    sweep_layers(src, conv, progress, 0..cols, symmetric, false)
        .into_iter()
        .map(|swept| finish_layer(swept, src, conv))
        .collect()
}

/// A whole matrix's layer: its lines ended at the matrix border, the diagonals counted (and
/// mirrored), the LOI.
fn finish_layer(
    mut swept: Swept,
    src: &dyn Source,
    conv: &Conventions,
) -> (Histograms, DiagonalCounts) {
    let (rows, cols, symmetric) = (src.rows(), src.cols(), src.symmetric());
    let upper = src.upper_diagonals_only();
    // every line ends at the matrix border
    let h = &mut swept.histograms;
    for (b, col) in swept.columns.iter_mut().enumerate() {
        for c in 0..64.min(cols - 64 * b) {
            col.finish(c, rows, &mut h.vertical, &mut h.white);
        }
    }
    let mut counts = vec![0u64; rows + cols - 1];
    for b in 0..swept.diagonals.len() {
        for c in 0..64 {
            let k = swept.diagonal_of(b, c, 0);
            let exists = if symmetric {
                k >= 1 && k < cols as isize
            } else {
                k > -(rows as isize) && k < cols as isize
            };
            if exists {
                let diag = &mut swept.diagonals[b];
                counts[(k + rows as isize - 1) as usize] = diag.counts[c];
                if symmetric {
                    counts[(rows as isize - 1 - k) as usize] = diag.counts[c];
                }
                if k.unsigned_abs() >= conv.theiler_diagonal && !(upper && k < 1) {
                    // diagonal k holds the columns [max(k, 0), min(cols, rows + k))
                    let end = (rows as isize + k).min(cols as isize) as usize;
                    let h = &mut swept.histograms;
                    diag.trackers[c].finish(end, diag.rules, &mut h.diagonal, &mut h.unused);
                }
            }
        }
    }
    let mut h = swept.histograms;
    let mut loi_line = false;
    if symmetric {
        counts[rows - 1] = rows as u64;
        // the upper triangle's diagonal lines, mirrored, then the LOI
        for x in h.diagonal.iter_mut() {
            *x *= 2;
        }
        if conv.theiler_diagonal == 0 {
            if conv.border == Border::Include {
                h.diagonal[rows] += 1;
            }
            loi_line = true;
        }
    } else if upper {
        // the upper triangle's diagonal lines stand for both triangles' (the LOI is left out)
        for x in h.diagonal.iter_mut() {
            *x *= 2;
        }
    }
    (
        Histograms {
            diagonal: h.diagonal,
            vertical: h.vertical,
            white: h.white,
            loi_line,
        },
        DiagonalCounts { rows, cols, counts },
    )
}
