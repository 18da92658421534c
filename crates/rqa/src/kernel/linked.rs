//! A recurrence matrix given by its recurrent pairs: each column's rows as a sorted list (the
//! adaptive neighbourhood size builds one), produced 64 entries at a time.

use super::source::Source;

/// `R_ij = 1` exactly where `i` is in `rows[j]` (sorted, without repeats).
pub(crate) struct Linked<'a> {
    pub(crate) rows: &'a [Vec<u32>],
    /// Count only the upper triangle's diagonal lines, doubled.
    pub(crate) upper: bool,
}

impl Source for Linked<'_> {
    fn rows(&self) -> usize {
        self.rows.len()
    }
    fn cols(&self) -> usize {
        self.rows.len()
    }
    fn symmetric(&self) -> bool {
        // symmetric, but without a recurrent LOI: swept whole
        false
    }
    fn upper_diagonals_only(&self) -> bool {
        self.upper
    }
    fn column(&self, i0: usize, j: usize, len: usize, out: &mut [u64]) {
        out.fill(0);
        let list = &self.rows[j];
        let from = list.partition_point(|&i| (i as usize) < i0);
        for &i in list[from..]
            .iter()
            .take_while(|&&i| (i as usize) < i0 + len)
        {
            let t = i as usize - i0;
            out[t / 64] |= 1 << (t % 64);
        }
    }
    fn square(&self, i0: usize, j0: usize, rows: usize, cols: usize, out: &mut [u64; 64]) {
        *out = [0; 64];
        for (c, word) in out.iter_mut().enumerate().take(cols) {
            self.column(i0, j0 + c, rows, std::slice::from_mut(word));
        }
    }
}
