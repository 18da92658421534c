//! The square kernel written for AVX-512 with explicit vectors (through `pulp`, safely): the
//! compiler's own vectorisation of [`fill_square`](super::loops::fill_square) moves lanes through
//! the stack and builds masks lane by lane, where AVX-512 compares 8 lanes into a mask register
//! at once. Chosen at run time where the CPU has AVX-512; the same bits as the portable kernel
//! (the same operations in the same order).

use pulp::core_arch::x86::Avx512f;
use pulp::{cast, f64x8, x86::V4};
use std::arch::x86_64::{__m256, __m512, __m512i};

use super::balls::MARGIN;
use super::loops::PairSides;
use super::norms::{NormKernel, RecurrenceTest};

/// Eight consecutive values.
#[inline(always)]
fn load(values: &[f64]) -> f64x8 {
    let lanes: [f64; 8] = values[..8].try_into().expect("8 lanes");
    cast(lanes)
}

/// The recurrent lanes of 8 accumulated values, as bits: both bounds compared, so that the one
/// branch (lanes between the bounds, at the rounding boundary of the threshold) is almost never
/// taken. A branch on "no lane recurs", taken or not as the screen's false positives fall, was
/// mispredicted so often that removing it took all measures at N = 10⁵ on one core from
/// 1.11-1.21 s to 0.96-1.01 s.
#[inline(always)]
fn pack<N: NormKernel>(simd: V4, test: &RecurrenceTest, hi: f64x8, lo: f64x8, acc: f64x8) -> u64 {
    let maybe = u64::from(simd.cmp_le_f64x8(acc, hi).0);
    let sure = u64::from(simd.cmp_le_f64x8(acc, lo).0);
    if maybe == sure {
        return sure;
    }
    let lanes: [f64; 8] = cast(acc);
    test.decide::<N, 8>(&lanes, maybe & !sure, sure)
}

/// A whole 64 × 64 square (rows `i0..i0 + 64`, columns `j0..j0 + 64`) as column words, as
/// [`fill_square`](super::loops::fill_square), for points of up to 8 dimensions, each count compiled
/// on its own, unrolled (`false` for more: the caller uses the portable kernel). Each column point is screened against the
/// balls of the eight row windows (one vector, one mask), then each group of 8 rows that may
/// recur is computed in one vector.
pub(super) fn fill_square<N: NormKernel>(
    simd: V4,
    s: &PairSides,
    test: RecurrenceTest,
    i0: usize,
    j0: usize,
    out: &mut [u64; 64],
) -> bool {
    macro_rules! dims {
        ($($d:literal)*) => {
            match s.x.dims() {
                $($d => simd.vectorize(
                    #[inline(always)]
                    || square::<N, $d>(simd, s, &test, i0, j0, out),
                ),)*
                _ => return false,
            }
        };
    }
    dims!(1 2 3 4 5 6 7 8);
    true
}

/// [`fill_square`] for `D` dimensions.
#[inline(always)]
fn square<N: NormKernel, const D: usize>(
    simd: V4,
    s: &PairSides,
    test: &RecurrenceTest,
    i0: usize,
    j0: usize,
    out: &mut [u64; 64],
) {
    let rows: [&[f64; 64]; D] =
        std::array::from_fn(|d| s.x.coord(d)[i0..i0 + 64].try_into().expect("64 rows"));
    let cols: [&[f64; 64]; D] =
        std::array::from_fn(|d| s.y.coord(d)[j0..j0 + 64].try_into().expect("64 columns"));
    let centres: [f64x8; D] = std::array::from_fn(|d| load(s.xb.centres8(d, i0)));
    let eps = simd.splat_f64x8(test.eps * (1.0 + MARGIN));
    let radii = load(s.xb.radii8(i0));
    let reach = N::to_acc_v4(simd, simd.add_f64x8(radii, eps));
    let keep = simd.splat_f64x8(1.0 - MARGIN);
    let (hi, lo) = (simd.splat_f64x8(test.hi), simd.splat_f64x8(test.lo));
    let zero = simd.splat_f64x8(0.0);
    let single = s
        .slack
        .map(|slack| Single::new::<N>(simd.avx512f, &centres, radii, eps, slack));
    *out = [0; 64];
    for cb in 0..8 {
        // bit 8c + q: row window q may recur with column 8 cb + c
        let mut left = 0u64;
        if let Some(single) = &single {
            left = single.screen::<N>(&cols, cb);
        } else {
            for c in 0..8 {
                let j = 8 * cb + c;
                let mut acc = zero;
                for d in 0..D {
                    acc = N::accumulate_v4(simd, acc, centres[d], simd.splat_f64x8(cols[d][j]));
                }
                let near = simd.cmp_le_f64x8(simd.mul_f64x8(acc, keep), reach);
                left |= u64::from(near.0) << (8 * c);
            }
        }
        let words = &mut out[8 * cb..8 * cb + 8];
        while left != 0 {
            let g = left.trailing_zeros() as usize;
            left &= left - 1;
            let (c, q) = (g / 8, g % 8);
            let j = 8 * cb + c;
            let mut acc = zero;
            for d in 0..D {
                let r = load(&rows[d][8 * q..]);
                acc = N::accumulate_v4(simd, acc, r, simd.splat_f64x8(cols[d][j]));
            }
            words[c] |= pack::<N>(simd, test, hi, lo, acc) << (8 * q);
        }
    }
}

/// The balls' screen in single precision, two columns in one 16-lane vector (lanes 0-7 the
/// eight row windows against column `j`, lanes 8-15 against `j + 1`): half the vector
/// operations of the double-precision screen. Its bound allows for every rounding, so it keeps
/// every group the double-precision screen keeps (and a few more): a ball of radius `r` around
/// a centre `c` reaches `y` within `ε` only if `‖c′ − y′‖ ≤ r + ε + s` for the points rounded to
/// single precision (`s`: [`single_precision_slack`](super::loops::single_precision_slack)),
/// and the single-precision norm of `c′ − y′` errs by less than `4 (D + 4) u` relative (`D`
/// roundings of differences and of sums, the products, the bound's own rounding; `u = 2⁻²⁴`)
/// plus, below single precision's normal range, `(D + 1)` times its smallest normal value.
struct Single<const D: usize> {
    f: Avx512f,
    /// The windows' centres in both halves.
    centres: [__m512; D],
    /// `N::to_acc(r + ε + s) (1 + 4 (D + 4) u)` per window, in both halves.
    reach: __m512,
}

impl<const D: usize> Single<D> {
    #[inline(always)]
    fn new<N: NormKernel>(
        f: Avx512f,
        centres: &[f64x8; D],
        radii: f64x8,
        eps: f64x8,
        slack: f64,
    ) -> Self {
        let both = |v: f64x8| -> __m512 {
            let half: __m256 = f._mm512_cvtpd_ps(cast(v));
            let twice: __m512i = cast([0i32, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7]);
            f._mm512_permutexvar_ps(twice, f._mm512_castps256_ps512(half))
        };
        let radii: [f64; 8] = cast(radii);
        let eps: [f64; 8] = cast(eps);
        let grow = 1.0 + 4.0 * (D as f64 + 4.0) * f64::from(f32::EPSILON) / 2.0;
        // and an absolute allowance for results below f32's normal range
        let tiny = f64::from(f32::MIN_POSITIVE) * (D as f64 + 1.0);
        let reach: [f64; 8] =
            std::array::from_fn(|q| N::to_acc(radii[q] + eps[q] + slack) * grow + tiny);
        Self {
            f,
            centres: std::array::from_fn(|d| both(centres[d])),
            reach: both(cast(reach)),
        }
    }

    /// Bit `8 c + q` set where row window `q` may recur with column `8 cb + c`.
    #[inline(always)]
    fn screen<N: NormKernel>(&self, cols: &[&[f64; 64]; D], cb: usize) -> u64 {
        let f = self.f;
        let y: [__m512; D] = std::array::from_fn(|d| {
            let lanes: [f64; 8] = cols[d][8 * cb..8 * cb + 8].try_into().expect("8 columns");
            f._mm512_castps256_ps512(f._mm512_cvtpd_ps(cast(lanes)))
        });
        let mut left = 0u64;
        for k in 0..4i32 {
            let (a, b) = (2 * k, 2 * k + 1);
            let pair: __m512i = cast([a, a, a, a, a, a, a, a, b, b, b, b, b, b, b, b]);
            let mut acc = f._mm512_setzero_ps();
            for d in 0..D {
                let yy = f._mm512_permutexvar_ps(pair, y[d]);
                acc = N::accumulate_f32(f, acc, self.centres[d], yy);
            }
            let near = f._mm512_cmp_ps_mask::<{ std::arch::x86_64::_CMP_LE_OQ }>(acc, self.reach);
            left |= u64::from(near) << (16 * k);
        }
        left
    }
}

#[cfg(test)]
mod tests {
    use super::super::balls::Balls;
    use super::super::norms::{Euclidean, Manhattan, Maximum, distance};
    use super::*;
    use crate::{Comparison, Norm, Points};

    /// A random walk in `dims` dimensions (consecutive points close, as on a trajectory, so
    /// that the balls screen some groups and keep others).
    fn walk(n: usize, dims: usize, seed: u64) -> Points {
        let mut s = seed;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let columns = (0..dims)
            .map(|_| {
                let mut v = 0.0;
                (0..n)
                    .map(|_| {
                        v += next();
                        v
                    })
                    .collect()
            })
            .collect();
        Points::from_columns(columns).unwrap()
    }

    /// `p` moved by `offset` in every coordinate.
    fn moved(p: &Points, offset: f64) -> Points {
        let columns = (0..p.dims())
            .map(|d| p.coord(d).iter().map(|v| v + offset).collect())
            .collect();
        Points::from_columns(columns).unwrap()
    }

    /// The AVX-512 square equals the portable kernel's and the definition `|x_i − y_j| ≤ ε`
    /// (or `< ε`), entry by entry, for every norm and 1-8 dimensions, with the single- and the
    /// double-precision screen, near the origin and far from it (where rounding to single
    /// precision moves the points by about 0.01, a hundredth of ε).
    fn agrees<N: NormKernel>(norm: Norm) {
        let Some(simd) = V4::try_new() else {
            eprintln!("SKIP: this CPU has no AVX-512; the AVX-512 square kernel is not run");
            return;
        };
        for (dims, offset, single) in
            (1..=8).flat_map(|d| [(0.0, true), (0.0, false), (1e5, true)].map(|(o, s)| (d, o, s)))
        {
            let x = moved(&walk(640, dims, 7 + dims as u64), offset);
            let y = moved(&walk(640, dims, 99 + dims as u64), offset);
            let xb = Balls::new::<N>(&x);
            let slack = super::super::loops::single_precision_slack(&x, &y);
            assert!(slack.is_some(), "coordinates within f32 range");
            let sides = PairSides {
                x: &x,
                y: &y,
                xb: &xb,
                slack: if single { slack } else { None },
            };
            for (eps, cmp) in [(0.8, Comparison::LessEqual), (1.5, Comparison::Less)] {
                // ε equal to one of the distances: the comparison at the boundary decides
                let eps = if cmp == Comparison::Less {
                    distance::<N>(&x.point(70), &y.point(5))
                } else {
                    eps * (dims as f64).sqrt()
                };
                let test = RecurrenceTest::new(norm, eps, cmp);
                let mut recurrent = 0;
                for (i0, j0) in [(0, 0), (64, 0), (0, 192), (320, 448), (64, 5), (7, 500)] {
                    let (mut fast, mut portable) = ([0u64; 64], [0u64; 64]);
                    assert!(fill_square::<N>(simd, &sides, test, i0, j0, &mut fast));
                    super::super::loops::fill_square::<N>(&sides, test, i0, j0, &mut portable);
                    assert_eq!(fast, portable, "dims {dims}, square ({i0}, {j0})");
                    for (c, w) in fast.iter().enumerate() {
                        for r in 0..64 {
                            let d = distance::<N>(&x.point(i0 + r), &y.point(j0 + c));
                            let expected = if cmp == Comparison::Less {
                                d < eps
                            } else {
                                d <= eps
                            };
                            assert_eq!((w >> r) & 1 == 1, expected, "dims {dims} ({r}, {c})");
                            recurrent += usize::from(expected);
                        }
                    }
                }
                assert!(recurrent > 0, "dims {dims}: the test saw no recurrence");
            }
        }
    }

    #[test]
    fn the_avx512_square_is_the_portable_one_and_the_definition() {
        agrees::<Euclidean>(Norm::Euclidean);
        agrees::<Maximum>(Norm::Maximum);
        agrees::<Manhattan>(Norm::Manhattan);
    }
}
