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
/// 16 bytes: the engines keep one per column and per diagonal of an `N × N` matrix.
pub(crate) struct Tracker {
    black: u32,
    white: u32,
    /// Whether the current black (white) run began at the line's first entry.
    black_at_start: bool,
    white_at_start: bool,
    /// Whether nothing has been fed yet.
    fresh: bool,
    rules: Rules,
}

impl Tracker {
    pub(crate) fn new(rules: Rules) -> Self {
        Self {
            black: 0,
            white: 0,
            black_at_start: false,
            white_at_start: false,
            fresh: true,
            rules,
        }
    }

    #[inline(always)]
    fn emit(hist: &mut [u64], len: u32, touches: bool, rule: Border) {
        if !(touches && rule == Border::Exclude) {
            hist[len as usize] += 1;
        }
    }

    /// Feeds the low `nbits` bits of `word` (higher bits must be zero). Always inlined, so that
    /// it is compiled into the engines' feature-specific builds.
    #[inline(always)]
    pub(crate) fn feed(
        &mut self,
        mut word: u64,
        nbits: usize,
        black: &mut [u64],
        white: &mut [u64],
    ) {
        if nbits == 0 {
            return;
        }
        // most words of a sparse matrix are empty: extend (or start) the white run at once
        if word == 0 {
            if self.black > 0 {
                Self::emit(black, self.black, self.black_at_start, self.rules.black);
                self.black = 0;
            }
            if self.white == 0 {
                self.white_at_start = self.fresh;
            }
            self.white += nbits as u32;
            self.fresh = false;
            return;
        }
        let mut rem = nbits as u32;
        while rem > 0 {
            let t;
            if word & 1 == 1 {
                t = word.trailing_ones().min(rem);
                if self.white > 0 {
                    if let Some(rule) = self.rules.white {
                        Self::emit(white, self.white, self.white_at_start, rule);
                    }
                    self.white = 0;
                }
                if self.black == 0 {
                    self.black_at_start = self.fresh;
                }
                self.black += t;
            } else {
                t = word.trailing_zeros().min(rem);
                if self.black > 0 {
                    Self::emit(black, self.black, self.black_at_start, self.rules.black);
                    self.black = 0;
                }
                if self.white == 0 {
                    self.white_at_start = self.fresh;
                }
                self.white += t;
            }
            word = if t >= 64 { 0 } else { word >> t };
            rem -= t;
            self.fresh = false;
        }
    }

    /// The run of recurrences still open at the end of what was fed, taken out unrecorded (a
    /// part's open segment, which the merge joins to its neighbour's).
    #[inline]
    pub(crate) fn take_open_run(&mut self) -> usize {
        let open = self.black as usize;
        self.black = 0;
        open
    }

    /// Ends the line: the last runs touch the far border.
    #[inline]
    pub(crate) fn finish(&mut self, black: &mut [u64], white: &mut [u64]) {
        if self.black > 0 {
            Self::emit(black, self.black, true, self.rules.black);
        }
        if self.white > 0
            && let Some(rule) = self.rules.white
        {
            Self::emit(white, self.white, true, rule);
        }
        self.black = 0;
        self.white = 0;
        self.fresh = true;
    }
}
