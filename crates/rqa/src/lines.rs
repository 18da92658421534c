//! Line-length histograms and the run-length tracker that fills them from packed words.

use crate::Border;

/// Line-length histograms: `diagonal[l]` is the number of diagonal lines of length `l`
/// (`l >= 1`; index 0 unused), likewise `vertical` and `white` (white vertical lines, i.e.
/// recurrence times). Lines are counted in the whole matrix (both triangles of a symmetric one),
/// after the Theiler windows and border rules of the [`Conventions`](crate::Conventions).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Histograms {
    /// Diagonal lines.
    pub diagonal: Vec<u64>,
    /// Vertical (black) lines.
    pub vertical: Vec<u64>,
    /// White vertical lines.
    pub white: Vec<u64>,
    /// Whether `diagonal` contains the LOI as a line of length `N` (Theiler window 0 on the
    /// diagonals of an auto-recurrence matrix); `L_max` leaves it out.
    pub loi_line: bool,
}

impl Histograms {
    /// Empty histograms for lines up to `max_len`.
    pub(crate) fn new(max_len: usize) -> Self {
        Self {
            diagonal: vec![0; max_len + 1],
            vertical: vec![0; max_len + 1],
            white: vec![0; max_len + 1],
            loi_line: false,
        }
    }
}

/// Which runs a tracker records.
#[derive(Clone, Copy)]
pub(crate) struct Rules {
    pub(crate) black: Border,
    pub(crate) white: Option<Border>,
}

/// Runs of ones (black) and zeros (white) along one line of the matrix, fed 64 entries at a time.
pub(crate) struct Tracker {
    pos: usize,
    black: usize,
    black_start: usize,
    white: usize,
    white_start: usize,
    rules: Rules,
}

impl Tracker {
    pub(crate) fn new(rules: Rules) -> Self {
        Self {
            pos: 0,
            black: 0,
            black_start: 0,
            white: 0,
            white_start: 0,
            rules,
        }
    }

    #[inline(always)]
    fn emit(hist: &mut [u64], len: usize, touches: bool, rule: Border) {
        if !(touches && rule == Border::Exclude) {
            hist[len] += 1;
        }
    }

    /// Feeds the low `nbits` bits of `word` (higher bits must be zero).
    #[inline]
    pub(crate) fn feed(
        &mut self,
        mut word: u64,
        nbits: usize,
        black: &mut [u64],
        white: &mut [u64],
    ) {
        let mut rem = nbits;
        while rem > 0 {
            let t;
            if word & 1 == 1 {
                t = (word.trailing_ones() as usize).min(rem);
                if self.white > 0 {
                    if let Some(rule) = self.rules.white {
                        Self::emit(white, self.white, self.white_start == 0, rule);
                    }
                    self.white = 0;
                }
                if self.black == 0 {
                    self.black_start = self.pos;
                }
                self.black += t;
            } else {
                t = (word.trailing_zeros() as usize).min(rem);
                if self.black > 0 {
                    Self::emit(black, self.black, self.black_start == 0, self.rules.black);
                    self.black = 0;
                }
                if self.white == 0 {
                    self.white_start = self.pos;
                }
                self.white += t;
            }
            word = if t >= 64 { 0 } else { word >> t };
            rem -= t;
            self.pos += t;
        }
    }

    /// Ends the line: the last runs touch the far border.
    #[inline]
    pub(crate) fn finish(&mut self, black: &mut [u64], white: &mut [u64]) {
        if self.black > 0 {
            let touches = true;
            Self::emit(black, self.black, touches, self.rules.black);
        }
        if self.white > 0
            && let Some(rule) = self.rules.white
        {
            Self::emit(white, self.white, true, rule);
        }
        self.pos = 0;
        self.black = 0;
        self.white = 0;
    }
}
