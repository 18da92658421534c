//! The run trackers of one block of 64 columns, as arrays (structure of arrays), fed a square's 64
//! column words at once: where the CPU has AVX-512, eight columns per vector, the `k`-th run of
//! recurrences of eight words at a time (the run's ends by leading-zero counts of isolated bit
//! masks, the lines that end by compressing their lengths into a buffer), else word by word
//! through [`Tracker`]. Both give the same trackers and histograms: each column's runs are seen
//! in the same order, and adding to a histogram commutes.

use crate::Border;
use crate::lines::{Ends, Rules, Tracker, nonzero};

/// The trackers of 64 consecutive columns that share their first position (the `origin` of
/// every [`Tracker`]) and their [`Rules`], field by field.
pub(crate) struct ColumnBlock {
    origin: u32,
    start: [u32; 64],
    end: [u32; 64],
    head: [u32; 64],
    lead: [u32; 64],
    pub(crate) rules: Rules,
}

impl ColumnBlock {
    /// 64 new trackers of lines whose first position is `origin`.
    pub(crate) fn new(origin: usize, rules: Rules) -> Self {
        let o = origin as u32;
        Self {
            origin: o,
            start: [o; 64],
            end: [o; 64],
            head: [0; 64],
            lead: [0; 64],
            rules,
        }
    }

    #[inline(always)]
    fn tracker(&self, c: usize) -> Tracker {
        Tracker::from_state([
            self.origin,
            self.start[c],
            self.end[c],
            self.head[c],
            self.lead[c],
        ])
    }

    #[inline(always)]
    fn store(&mut self, c: usize, t: &Tracker) {
        let [_, start, end, head, lead] = t.state();
        (self.start[c], self.end[c], self.head[c], self.lead[c]) = (start, end, head, lead);
    }

    /// Feeds word `c` of `words` to column `c`, its bit `t` the entry at position `at + t`
    /// ([`Tracker::feed`]), with the AVX-512 loop where `simd` has it (its lengths buffered in
    /// `pending`).
    #[inline(always)]
    pub(crate) fn feed(
        &mut self,
        words: &[u64; 64],
        at: usize,
        simd: Simd,
        black: &mut [u64],
        white: &mut [u64],
        pending: &mut PendingLines,
    ) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = simd.v4 {
            return v4::feed(simd, self, words, at as u32, black, white, pending);
        }
        let _ = (simd, pending);
        self.feed_words(words, at, black, white);
    }

    /// [`ColumnBlock::feed`] word by word.
    #[inline(always)]
    fn feed_words(&mut self, words: &[u64; 64], at: usize, black: &mut [u64], white: &mut [u64]) {
        let mut nonzero = nonzero(words);
        while nonzero != 0 {
            let c = nonzero.trailing_zeros() as usize;
            nonzero &= nonzero - 1;
            let mut t = self.tracker(c);
            t.feed(words[c], at, self.rules, black, white);
            self.store(c, &t);
        }
    }

    /// [`Tracker::finish`] for column `c`.
    pub(crate) fn finish(&mut self, c: usize, end: usize, black: &mut [u64], white: &mut [u64]) {
        let mut t = self.tracker(c);
        t.finish(end, self.rules, black, white);
        self.store(c, &t);
    }

    /// [`Tracker::take_ends`] for column `c`.
    pub(crate) fn take_ends(&mut self, c: usize, end: usize, black: &mut [u64]) -> Ends {
        let mut t = self.tracker(c);
        let ends = t.take_ends(end, self.rules, black);
        self.store(c, &t);
        ends
    }
}

/// Line lengths buffered before they are added to a histogram: a group of 8 columns ends at
/// most 256 lines of each colour (32 runs per word), so a buffer is emptied when it holds more
/// than `BUFFER - 256 - 8`.
const BUFFER: usize = 1024;

/// The buffers of the lengths of the lines that end in the vector feeds, one per colour, kept by
/// each worker (clearing 8 kB per square measured 12 % of the run).
pub(crate) struct PendingLines {
    black: Box<[u64; BUFFER]>,
    white: Box<[u64; BUFFER]>,
}

impl PendingLines {
    pub(crate) fn new() -> Self {
        Self {
            black: Box::new([0; BUFFER]),
            white: Box::new([0; BUFFER]),
        }
    }
}

/// The vector instructions the column feeds may use: AVX-512 where the CPU has it.
#[derive(Clone, Copy)]
pub(crate) struct Simd {
    #[cfg(target_arch = "x86_64")]
    v4: Option<pulp::x86::V4>,
}

impl Simd {
    /// This CPU's.
    pub(crate) fn detect() -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            v4: pulp::x86::V4::try_new(),
        }
    }

    /// None: the word-by-word feeds (the tests compare the two).
    #[cfg(test)]
    pub(crate) fn portable() -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            v4: None,
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod v4 {
    use super::{BUFFER, Border, ColumnBlock, PendingLines};
    use pulp::cast;
    use pulp::core_arch::x86::Avx512f;
    use pulp::x86::V4;
    use std::arch::x86_64::{__m256i, __m512i};

    /// Lengths of the lines that end, not yet added to their histogram.
    struct Pending<'h> {
        lengths: &'h mut [u64; BUFFER],
        len: usize,
        hist: &'h mut [u64],
    }

    impl Pending<'_> {
        /// The lanes of `mask` of `lengths`, packed (eight lanes are written; `len` advances by
        /// the lanes taken).
        #[inline(always)]
        fn push(&mut self, f: Avx512f, mask: u8, lengths: __m512i) {
            let packed: [u64; 8] = cast(f._mm512_maskz_compress_epi64(mask, lengths));
            self.lengths[self.len..self.len + 8].copy_from_slice(&packed);
            self.len += mask.count_ones() as usize;
        }

        #[inline(always)]
        fn flush(&mut self) {
            for &l in &self.lengths[..self.len] {
                self.hist[l as usize] += 1;
            }
            self.len = 0;
        }
    }

    #[inline(always)]
    fn load(f: Avx512f, values: &[u32]) -> __m512i {
        let lanes: [u32; 8] = values[..8].try_into().expect("8 lanes");
        f._mm512_cvtepu32_epi64(cast::<[u32; 8], __m256i>(lanes))
    }

    #[inline(always)]
    fn store(f: Avx512f, v: __m512i, values: &mut [u32]) {
        let lanes: [u32; 8] = cast(f._mm512_cvtepi64_epi32(v));
        values[..8].copy_from_slice(&lanes);
    }

    /// `values[8 g + lane] = v[lane]` for the lanes of `mask` (the rare first runs of a part's
    /// stretch).
    #[inline(always)]
    fn store_lanes(v: __m512i, mut mask: u8, values: &mut [u32]) {
        let lanes: [u64; 8] = cast(v);
        while mask != 0 {
            let lane = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            values[lane] = lanes[lane] as u32;
        }
    }

    /// The lines that end in the lanes `lanes`: their lengths and first positions.
    struct Ended {
        lanes: u8,
        len: __m512i,
        from: __m512i,
    }

    impl Ended {
        /// Records the lines in `pending`, but those that begin at the origin: kept apart in
        /// `kept` with `keep` (a part's first runs), dropped with `drop` (`keep` or the border
        /// rule), recorded otherwise.
        #[inline(always)]
        fn record(
            &self,
            f: Avx512f,
            origin: __m512i,
            keep: bool,
            drop: bool,
            kept: &mut [u32],
            pending: &mut Pending,
        ) {
            let touches = f._mm512_mask_cmpeq_epi64_mask(self.lanes, self.from, origin);
            if keep && touches != 0 {
                store_lanes(self.len, touches, kept);
            }
            let dropped = if drop { touches } else { 0 };
            pending.push(f, self.lanes & !dropped, self.len);
        }
    }

    /// [`ColumnBlock::feed`] in AVX-512: per group of eight columns, one iteration per run of
    /// recurrences (of the word with the most), each lane doing what [`Tracker::run`] does.
    ///
    /// [`Tracker::run`]: crate::lines::Tracker
    #[inline(always)]
    pub(super) fn feed(
        simd: V4,
        b: &mut ColumnBlock,
        words: &[u64; 64],
        at: u32,
        black: &mut [u64],
        white: &mut [u64],
        pending: &mut PendingLines,
    ) {
        simd.vectorize(
            #[inline(always)]
            || {
                let f = simd.avx512f;
                let cd = simd.avx512cd;
                let rules = b.rules;
                let keep = rules.keep_head;
                // lines that touch the origin and are not recorded: kept apart, or excluded
                let drop_black = keep || rules.black == Border::Exclude;
                let drop_white = keep || rules.white == Some(Border::Exclude);
                let origin = f._mm512_set1_epi64(i64::from(b.origin));
                // at + trailing zeros of x = (at + 64) − leading zeros of (!x & (x − 1))
                let top = f._mm512_set1_epi64(i64::from(at) + 64);
                let minus_one = f._mm512_set1_epi64(-1);
                let one = f._mm512_set1_epi64(1);
                let mut blacks = Pending {
                    lengths: &mut pending.black,
                    len: 0,
                    hist: black,
                };
                let mut whites = Pending {
                    lengths: &mut pending.white,
                    len: 0,
                    hist: white,
                };
                for g in 0..8 {
                    let lanes: [u64; 8] = words[8 * g..8 * g + 8].try_into().expect("8 words");
                    let mut w: __m512i = cast(lanes);
                    let mut active = f._mm512_test_epi64_mask(w, w);
                    if active == 0 {
                        continue;
                    }
                    let cols = 8 * g..8 * g + 8;
                    let mut start = load(f, &b.start[cols.clone()]);
                    let mut end = load(f, &b.end[cols.clone()]);
                    while active != 0 {
                        // the lowest run of ones of each word, [s, e)
                        let below = f._mm512_andnot_si512(w, f._mm512_add_epi64(w, minus_one));
                        let s = f._mm512_sub_epi64(top, cd._mm512_lzcnt_epi64(below));
                        let next = f._mm512_add_epi64(w, f._mm512_add_epi64(below, one));
                        let below_next =
                            f._mm512_andnot_si512(next, f._mm512_add_epi64(next, minus_one));
                        let e = f._mm512_sub_epi64(top, cd._mm512_lzcnt_epi64(below_next));
                        w = f._mm512_and_si512(w, next);
                        let open = f._mm512_mask_cmpneq_epi64_mask(active, end, start);
                        let extends = f._mm512_mask_cmpeq_epi64_mask(open, s, end);
                        let fresh = active & !extends;
                        let closing = open & !extends;
                        if closing != 0 {
                            let ended = Ended {
                                lanes: closing,
                                len: f._mm512_sub_epi64(end, start),
                                from: start,
                            };
                            let heads = &mut b.head[8 * g..8 * g + 8];
                            ended.record(f, origin, keep, drop_black, heads, &mut blacks);
                        }
                        if rules.white.is_some() {
                            let gaps = f._mm512_mask_cmpgt_epu64_mask(fresh, s, end);
                            if gaps != 0 {
                                let ended = Ended {
                                    lanes: gaps,
                                    len: f._mm512_sub_epi64(s, end),
                                    from: end,
                                };
                                let leads = &mut b.lead[8 * g..8 * g + 8];
                                ended.record(f, origin, keep, drop_white, leads, &mut whites);
                            }
                        }
                        start = f._mm512_mask_mov_epi64(start, fresh, s);
                        end = f._mm512_mask_mov_epi64(end, active, e);
                        active = f._mm512_mask_test_epi64_mask(active, w, w);
                    }
                    store(f, start, &mut b.start[cols.clone()]);
                    store(f, end, &mut b.end[cols]);
                    for p in [&mut blacks, &mut whites] {
                        if p.len > BUFFER - 256 - 8 {
                            p.flush();
                        }
                    }
                }
                blacks.flush();
                whites.flush();
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Random words with runs of every length, some crossing word borders, some words empty.
    fn words(seed: &mut u64) -> [u64; 64] {
        let mut next = move || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            *seed
        };
        std::array::from_fn(|_| match next() % 6 {
            0 => 0,
            1 => !0,
            2 => next() & next() & next(),
            3 => (!0u64) << (next() % 64),
            4 => (!0u64) >> (next() % 64),
            _ => next(),
        })
    }

    /// The AVX-512 feeds leave the trackers and histograms the word-by-word feeds leave, for
    /// every rule (black and white borders, the parts' kept heads), origins 0 and 192, lines
    /// ended by `finish` and by `take_ends`, and a feed that fills the length buffer.
    #[test]
    fn vector_feeds_are_the_word_by_word_ones() {
        let simd = Simd::detect();
        #[cfg(target_arch = "x86_64")]
        if simd.v4.is_none() {
            println!("skipped: this CPU has no AVX-512 (the word-by-word feeds are the only ones)");
            return;
        }
        let borders = [Border::Include, Border::Exclude];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for black in borders {
            for white in [None, Some(Border::Include), Some(Border::Exclude)] {
                for keep_head in [false, true] {
                    for origin in [0usize, 192] {
                        let rules = Rules {
                            black,
                            white,
                            keep_head,
                        };
                        let n = origin + 64 * 12;
                        let mut a = ColumnBlock::new(origin, rules);
                        let mut b = ColumnBlock::new(origin, rules);
                        let hist = || (vec![0u64; n + 1], vec![0u64; n + 1]);
                        let (mut ab, mut aw) = hist();
                        let (mut bb, mut bw) = hist();
                        let mut pending = PendingLines::new();
                        for k in 0..12 {
                            // and one feed of 32 runs per word: more lines than one buffer
                            let w = if k == 5 {
                                std::array::from_fn(|c| 0x5555_5555_5555_5555u64 << (c % 2))
                            } else {
                                words(&mut seed)
                            };
                            let at = origin + 64 * k;
                            a.feed(&w, at, simd, &mut ab, &mut aw, &mut pending);
                            let portable = Simd::portable();
                            b.feed(&w, at, portable, &mut bb, &mut bw, &mut pending);
                            assert!(a.start == b.start && a.end == b.end);
                            assert!(a.head == b.head && a.lead == b.lead);
                        }
                        assert!(ab == bb && aw == bw, "{black:?} {white:?} {keep_head}");
                        for c in 0..64 {
                            if keep_head {
                                let ends = a.take_ends(c, n, &mut ab);
                                assert_eq!(ends, b.take_ends(c, n, &mut bb));
                            } else {
                                a.finish(c, n, &mut ab, &mut aw);
                                b.finish(c, n, &mut bb, &mut bw);
                            }
                        }
                        assert!(ab == bb && aw == bw, "{black:?} {white:?} {keep_head}");
                        assert!(ab.iter().sum::<u64>() > 64, "lines were recorded");
                    }
                }
            }
        }
    }
}
