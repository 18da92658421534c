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
    /// A part's stretch of a diagonal: a run of recurrences that begins at the tracker's origin
    /// is kept apart in [`Tracker::head`] when it ends, not recorded (the merge joins it to the
    /// neighbouring part's).
    pub(crate) keep_head: bool,
}

/// The runs of ones (black) and zeros (white) along one line of the matrix, fed its words of
/// recurrences in order of position. Only the latest run of ones is held, as positions: a word
/// without recurrences needs not be fed at all (the white run it belongs to is the gap between
/// two runs of ones, or between the line's ends and a run), so a tracker costs nothing where the
/// matrix is empty and one step per run of ones where it is not. 20 bytes: the engines keep one
/// per column and per diagonal of an `N × N` matrix.
///
/// Positions are `u32` (lines of up to 2³² − 1 entries: the engines refuse longer ones).
pub(crate) struct Tracker {
    /// The line's first position (or the first of a part's stretch of it).
    origin: u32,
    /// The latest run of ones, `[start, end)`; `start == end == origin` before the first.
    start: u32,
    end: u32,
    /// With [`Rules::keep_head`]: the length of the run that began at the origin, once it ended.
    head: u32,
    /// With [`Rules::keep_head`] and white runs: the length of the white run that began at the
    /// origin, once it ended.
    lead: u32,
}

/// The runs at the two ends of a part's stretch of a line, which the part hands on unrecorded
/// ([`Tracker::take_ends`]). With white runs tracked, exactly one of the two lengths at each end
/// is non-zero (without, `lead` and `trail` are zero); a stretch of one colour has both lengths
/// of that colour equal to its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Ends {
    /// Non-recurrences from the stretch's first entry on (white runs only).
    pub(crate) lead: usize,
    /// Recurrences from the stretch's first entry on.
    pub(crate) head: usize,
    /// Recurrences up to the stretch's last entry.
    pub(crate) tail: usize,
    /// Non-recurrences up to the stretch's last entry (white runs only).
    pub(crate) trail: usize,
}

impl Tracker {
    /// A line (or stretch) whose first entry is at position `origin`.
    pub(crate) fn new(origin: usize) -> Self {
        let o = origin as u32;
        Self {
            origin: o,
            start: o,
            end: o,
            head: 0,
            lead: 0,
        }
    }

    /// A tracker from its fields `[origin, start, end, head, lead]` ([`Tracker::state`]): the
    /// column blocks keep them as arrays.
    #[inline(always)]
    pub(crate) fn from_state([origin, start, end, head, lead]: [u32; 5]) -> Self {
        Self {
            origin,
            start,
            end,
            head,
            lead,
        }
    }

    /// The fields `[origin, start, end, head, lead]`.
    #[inline(always)]
    pub(crate) fn state(&self) -> [u32; 5] {
        [self.origin, self.start, self.end, self.head, self.lead]
    }

    #[inline(always)]
    fn emit(hist: &mut [u64], len: u32, touches: bool, rule: Border) {
        hist[len as usize] += u64::from(!(touches && rule == Border::Exclude));
    }

    /// Feeds `word`, whose bit `t` is the entry at position `at + t` (only bits of positions
    /// inside the line may be set; zeros need not be fed). Always inlined, so that it is
    /// compiled into the engines' feature-specific builds.
    #[inline(always)]
    pub(crate) fn feed(
        &mut self,
        word: u64,
        at: usize,
        rules: Rules,
        black: &mut [u64],
        white: &mut [u64],
    ) {
        let at = at as u32;
        let mut w = word;
        while w != 0 {
            // the lowest run of ones, [s, e): adding its lowest bit carries through it
            let s = w.trailing_zeros();
            let next = w.wrapping_add(1u64 << s);
            let e = next.trailing_zeros();
            w &= next;
            self.run(at + s, at + e, rules, black, white);
        }
    }

    /// A run of ones `[s, e)`, `s >= end`.
    #[inline(always)]
    fn run(&mut self, s: u32, e: u32, rules: Rules, black: &mut [u64], white: &mut [u64]) {
        let open = self.end != self.start;
        if open && s == self.end {
            self.end = e;
            return;
        }
        if open {
            self.close(rules, black);
        }
        if let Some(rule) = rules.white
            && s > self.end
        {
            // only the white run before the first run of ones begins at the origin
            let touches = self.end == self.origin;
            if rules.keep_head && touches {
                self.lead = s - self.end;
            } else {
                Self::emit(white, s - self.end, touches, rule);
            }
        }
        self.start = s;
        self.end = e;
    }

    /// Records the latest run of ones, which is followed by a zero.
    #[inline(always)]
    fn close(&mut self, rules: Rules, black: &mut [u64]) {
        let touches = self.start == self.origin;
        if rules.keep_head && touches {
            self.head = self.end - self.start;
        } else {
            Self::emit(black, self.end - self.start, touches, rules.black);
        }
    }

    /// Ends the line at position `end` (exclusive): its last runs touch the far border. The
    /// tracker is then as new.
    #[inline]
    pub(crate) fn finish(
        &mut self,
        end: usize,
        rules: Rules,
        black: &mut [u64],
        white: &mut [u64],
    ) {
        let end = end as u32;
        if self.end != self.start {
            let touches = self.start == self.origin || self.end == end;
            Self::emit(black, self.end - self.start, touches, rules.black);
        }
        if let Some(rule) = rules.white
            && end > self.end
        {
            Self::emit(white, end - self.end, true, rule);
        }
        *self = Self::new(self.origin as usize);
    }

    /// A part's stretch ends at `end` (exclusive): the runs at its two ends taken out
    /// unrecorded ([`Ends`]), the inner runs recorded in `black` (and the tracker's white runs
    /// in its histogram during the feeds) as lines that touch no border. The tracker is then as
    /// new.
    pub(crate) fn take_ends(&mut self, end: usize, rules: Rules, black: &mut [u64]) -> Ends {
        let end = end as u32;
        let whole = (end - self.origin) as usize;
        let len = (self.end - self.start) as usize;
        let white = |n: u32| if rules.white.is_some() { n as usize } else { 0 };
        let ends = if self.end == self.start {
            // no recurrence in the stretch
            Ends {
                lead: white(end - self.origin),
                head: 0,
                tail: 0,
                trail: white(end - self.origin),
            }
        } else if self.start == self.origin {
            // the run from the origin is the only one
            if self.end == end {
                Ends {
                    lead: 0,
                    head: whole,
                    tail: whole,
                    trail: 0,
                }
            } else {
                Ends {
                    lead: 0,
                    head: len,
                    tail: 0,
                    trail: white(end - self.end),
                }
            }
        } else {
            let (tail, trail) = if self.end == end {
                (len, 0)
            } else {
                Self::emit(black, self.end - self.start, false, rules.black);
                (0, white(end - self.end))
            };
            Ends {
                lead: white(self.lead),
                head: self.head as usize,
                tail,
                trail,
            }
        };
        *self = Self::new(self.origin as usize);
        ends
    }
}

/// Bit `t` set where `words[t]` is not zero.
#[inline(always)]
pub(crate) fn nonzero(words: &[u64; 64]) -> u64 {
    let mut mask = 0u64;
    for (t, &w) in words.iter().enumerate() {
        mask |= u64::from(w != 0) << t;
    }
    mask
}

/// Length of diagonal `k = j − i` of a `rows × cols` matrix.
pub(crate) fn diagonal_len(k: isize, rows: usize, cols: usize) -> usize {
    if k >= 0 {
        cols.saturating_sub(k as usize).min(rows)
    } else {
        rows.saturating_sub(k.unsigned_abs()).min(cols)
    }
}
