//! The tile kernel written for AVX-512 with explicit vectors (through `pulp`, safely): the
//! compiler's own vectorisation of [`fill_tile`](super::loops::fill_tile) moves lanes through
//! the stack and builds masks lane by lane, where AVX-512 compares 8 lanes into a mask register
//! at once. Chosen at run time where the CPU has AVX-512; the same bits as the portable kernel
//! (the same operations in the same order).

use pulp::{cast, f64x8, x86::V4};

use super::balls::MARGIN;
use super::loops::PairSides;
use super::norms::{NormKernel, RecurrenceTest};

/// Eight consecutive values.
#[inline(always)]
fn load(values: &[f64]) -> f64x8 {
    let lanes: [f64; 8] = values[..8].try_into().expect("8 lanes");
    cast(lanes)
}

/// The recurrent lanes of 8 accumulated values, as bits.
#[inline(always)]
fn pack<N: NormKernel>(simd: V4, test: &RecurrenceTest, hi: f64x8, lo: f64x8, acc: f64x8) -> u64 {
    let maybe = u64::from(simd.cmp_le_f64x8(acc, hi).0);
    if maybe == 0 || test.lo.to_bits() == test.hi.to_bits() {
        return maybe;
    }
    let sure = u64::from(simd.cmp_le_f64x8(acc, lo).0);
    if maybe == sure {
        return sure;
    }
    let lanes: [f64; 8] = cast(acc);
    test.decide::<N, 8>(&lanes, maybe & !sure, sure)
}

/// A whole 64 × 64 tile (rows `i0..i0 + 64`, columns `j0..j0 + 64`) as column words, as
/// [`fill_tile`](super::loops::fill_tile), for points of up to 8 dimensions, each count compiled
/// on its own, unrolled (`false` for more: the caller uses the portable kernel). Each column point is screened against the
/// balls of the eight row windows (one vector, one mask), then each group of 8 rows that may
/// recur is computed in one vector.
pub(super) fn fill_tile<N: NormKernel>(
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
                    || tile::<N, $d>(simd, s, &test, i0, j0, out),
                ),)*
                _ => return false,
            }
        };
    }
    dims!(1 2 3 4 5 6 7 8);
    true
}

/// [`fill_tile`] for `D` dimensions.
#[inline(always)]
fn tile<N: NormKernel, const D: usize>(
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
    let reach = N::to_acc_v4(simd, simd.add_f64x8(load(s.xb.radii8(i0)), eps));
    let keep = simd.splat_f64x8(1.0 - MARGIN);
    let (hi, lo) = (simd.splat_f64x8(test.hi), simd.splat_f64x8(test.lo));
    let zero = simd.splat_f64x8(0.0);
    *out = [0; 64];
    for cb in 0..8 {
        // bit 8c + q: row window q may recur with column 8 cb + c
        let mut left = 0u64;
        for c in 0..8 {
            let j = 8 * cb + c;
            let mut acc = zero;
            for d in 0..D {
                acc = N::accumulate_v4(simd, acc, centres[d], simd.splat_f64x8(cols[d][j]));
            }
            let near = simd.cmp_le_f64x8(simd.mul_f64x8(acc, keep), reach);
            left |= u64::from(near.0) << (8 * c);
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

    /// The AVX-512 tile equals the portable kernel's and the definition `|x_i − y_j| ≤ ε`
    /// (or `< ε`), entry by entry, for every norm and 1-8 dimensions.
    fn agrees<N: NormKernel>(norm: Norm) {
        let Some(simd) = V4::try_new() else {
            eprintln!("SKIP: this CPU has no AVX-512; the AVX-512 tile kernel is not run");
            return;
        };
        for dims in 1..=8 {
            let x = walk(640, dims, 7 + dims as u64);
            let y = walk(640, dims, 99 + dims as u64);
            let xb = Balls::new::<N>(&x);
            let sides = PairSides {
                x: &x,
                y: &y,
                xb: &xb,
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
                    assert!(fill_tile::<N>(simd, &sides, test, i0, j0, &mut fast));
                    super::super::loops::fill_tile::<N>(&sides, test, i0, j0, &mut portable);
                    assert_eq!(fast, portable, "dims {dims}, tile ({i0}, {j0})");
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
    fn the_avx512_tile_is_the_portable_one_and_the_definition() {
        agrees::<Euclidean>(Norm::Euclidean);
        agrees::<Maximum>(Norm::Maximum);
        agrees::<Manhattan>(Norm::Manhattan);
    }
}
