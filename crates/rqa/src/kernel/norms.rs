//! Norms as compile-time strategies and the recurrence test on 64 accumulated distances at a
//! time, packed into a `u64` word (bit `t` is entry `t`).

#[cfg(target_arch = "x86_64")]
use pulp::{core_arch::x86::Avx512f, f64x8, x86::V4};
#[cfg(target_arch = "x86_64")]
use std::arch::x86_64::__m512;

use crate::{Comparison, Norm};

/// A norm as a compile-time strategy: accumulate one coordinate's differences into the lanes.
pub(crate) trait NormKernel: Copy + Send + Sync {
    /// `acc[t] ⊕= f(a[t] − b[t])` over the 64 lanes.
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]);
    /// The same with `b` broadcast.
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64);
    /// One lane, for tails.
    fn accumulate_one(acc: f64, diff: f64) -> f64;
    /// Distance from the accumulated value (square root for the Euclidean norm).
    fn finish(acc: f64) -> f64;
    /// The accumulated value of a distance (its square for the Euclidean norm): the inverse of
    /// [`finish`](Self::finish), monotone, so that bounds are compared without square roots.
    fn to_acc(d: f64) -> f64;
    /// [`accumulate`](Self::accumulate) on one AVX-512 vector (the same operations in the
    /// same order: no fused multiply-add, so every build computes the same distances).
    #[cfg(target_arch = "x86_64")]
    fn accumulate_v4(simd: V4, acc: f64x8, a: f64x8, b: f64x8) -> f64x8;
    /// [`to_acc`](Self::to_acc) on one AVX-512 vector.
    #[cfg(target_arch = "x86_64")]
    fn to_acc_v4(simd: V4, d: f64x8) -> f64x8;
    /// [`accumulate_v4`](Self::accumulate_v4) in single precision, 16 lanes: the balls' screen
    /// only (its bound allows for the rounding, see [`super::v4`]).
    #[cfg(target_arch = "x86_64")]
    fn accumulate_f32(f: Avx512f, acc: __m512, a: __m512, b: __m512) -> __m512;
}

/// The distance of two points in norm `N` (as the engines accumulate it, dimension by dimension).
pub(crate) fn distance<N: NormKernel>(a: &[f64], b: &[f64]) -> f64 {
    N::finish(
        a.iter()
            .zip(b)
            .fold(0.0, |acc, (x, y)| N::accumulate_one(acc, x - y)),
    )
}

/// [`Norm::Euclidean`]: accumulates squares.
#[derive(Clone, Copy)]
pub(crate) struct Euclidean;
/// [`Norm::Maximum`]: accumulates the largest difference.
#[derive(Clone, Copy)]
pub(crate) struct Maximum;
/// [`Norm::Manhattan`]: accumulates absolute differences.
#[derive(Clone, Copy)]
pub(crate) struct Manhattan;

/// Evaluates `$body` with the type `$kernel` bound to the [`NormKernel`] of `$norm`: the one
/// place where a run-time [`Norm`] becomes a compile-time type, outside every loop.
macro_rules! with_norm_kernel {
    ($norm:expr, $kernel:ident => $body:expr) => {
        match $norm {
            $crate::Norm::Euclidean => {
                type $kernel = $crate::kernel::Euclidean;
                $body
            }
            $crate::Norm::Maximum => {
                type $kernel = $crate::kernel::Maximum;
                $body
            }
            $crate::Norm::Manhattan => {
                type $kernel = $crate::kernel::Manhattan;
                $body
            }
        }
    };
}
pub(crate) use with_norm_kernel;

impl Norm {
    /// The distance of two points of the same dimension in this norm, computed exactly as the
    /// engines compute it (the same accumulation order), so that `distance(a, b) <= ε` agrees
    /// with the recurrence matrix.
    ///
    /// ```
    /// use roadchaos_rqa::Norm;
    /// let (a, b) = ([0.0, 0.0], [3.0, -4.0]);
    /// assert_eq!(Norm::Euclidean.distance(&a, &b), 5.0);
    /// assert_eq!(Norm::Maximum.distance(&a, &b), 4.0);
    /// assert_eq!(Norm::Manhattan.distance(&a, &b), 7.0);
    /// ```
    pub fn distance(self, a: &[f64], b: &[f64]) -> f64 {
        with_norm_kernel!(self, K => distance::<K>(a, b))
    }
}

impl NormKernel for Euclidean {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            let d = a[t] - b[t];
            acc[t] += d * d;
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            let d = a[t] - b;
            acc[t] += d * d;
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc + diff * diff
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc.sqrt()
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d * d
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_v4(simd: V4, acc: f64x8, a: f64x8, b: f64x8) -> f64x8 {
        let d = simd.sub_f64x8(a, b);
        simd.add_f64x8(acc, simd.mul_f64x8(d, d))
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn to_acc_v4(simd: V4, d: f64x8) -> f64x8 {
        simd.mul_f64x8(d, d)
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_f32(f: Avx512f, acc: __m512, a: __m512, b: __m512) -> __m512 {
        let d = f._mm512_sub_ps(a, b);
        f._mm512_add_ps(acc, f._mm512_mul_ps(d, d))
    }
}

impl NormKernel for Maximum {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            acc[t] = acc[t].max((a[t] - b[t]).abs());
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            acc[t] = acc[t].max((a[t] - b).abs());
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc.max(diff.abs())
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_v4(simd: V4, acc: f64x8, a: f64x8, b: f64x8) -> f64x8 {
        simd.max_f64x8(acc, simd.abs_f64x8(simd.sub_f64x8(a, b)))
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn to_acc_v4(_: V4, d: f64x8) -> f64x8 {
        d
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_f32(f: Avx512f, acc: __m512, a: __m512, b: __m512) -> __m512 {
        f._mm512_max_ps(acc, f._mm512_abs_ps(f._mm512_sub_ps(a, b)))
    }
}

impl NormKernel for Manhattan {
    #[inline(always)]
    fn accumulate(acc: &mut [f64; 64], a: &[f64; 64], b: &[f64; 64]) {
        for t in 0..64 {
            acc[t] += (a[t] - b[t]).abs();
        }
    }
    #[inline(always)]
    fn accumulate_scalar(acc: &mut [f64; 64], a: &[f64; 64], b: f64) {
        for t in 0..64 {
            acc[t] += (a[t] - b).abs();
        }
    }
    #[inline(always)]
    fn accumulate_one(acc: f64, diff: f64) -> f64 {
        acc + diff.abs()
    }
    #[inline(always)]
    fn finish(acc: f64) -> f64 {
        acc
    }
    #[inline(always)]
    fn to_acc(d: f64) -> f64 {
        d
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_v4(simd: V4, acc: f64x8, a: f64x8, b: f64x8) -> f64x8 {
        simd.add_f64x8(acc, simd.abs_f64x8(simd.sub_f64x8(a, b)))
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn to_acc_v4(_: V4, d: f64x8) -> f64x8 {
        d
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn accumulate_f32(f: Avx512f, acc: __m512, a: __m512, b: __m512) -> __m512 {
        f._mm512_add_ps(acc, f._mm512_abs_ps(f._mm512_sub_ps(a, b)))
    }
}

/// The recurrence test on accumulated values: lanes `<= lo` are certainly recurrent, lanes
/// `> hi` certainly not, lanes in between (only at the rounding boundary of `ε²`) are decided on
/// the exact distance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RecurrenceTest {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) eps: f64,
    less: bool,
}

impl RecurrenceTest {
    pub(crate) fn new(norm: Norm, eps: f64, cmp: Comparison) -> Self {
        let less = cmp == Comparison::Less;
        match norm {
            Norm::Euclidean => {
                let e2 = eps * eps;
                Self {
                    lo: e2 * (1.0 - 8.0 * f64::EPSILON),
                    hi: e2 * (1.0 + 8.0 * f64::EPSILON),
                    eps,
                    less,
                }
            }
            Norm::Maximum | Norm::Manhattan => {
                let t = if less { eps.next_down() } else { eps };
                Self {
                    lo: t,
                    hi: t,
                    eps,
                    less,
                }
            }
        }
    }

    /// Whether a distance is recurrent.
    #[inline(always)]
    pub(crate) fn exact(&self, d: f64) -> bool {
        if self.less {
            d < self.eps
        } else {
            d <= self.eps
        }
    }

    /// The recurrent lanes of 64 accumulated values, as bits.
    #[inline(always)]
    pub(super) fn pack<N: NormKernel>(&self, acc: &[f64; 64]) -> u64 {
        let maybe = mask_le(acc, self.hi);
        if maybe == 0 || self.lo.to_bits() == self.hi.to_bits() {
            return maybe;
        }
        let sure = mask_le(acc, self.lo);
        if maybe == sure {
            return sure;
        }
        self.decide::<N, 64>(acc, maybe & !sure, sure)
    }

    /// `sure` and those of the lanes `undecided` that the exact distance finds recurrent (only
    /// lanes at the rounding boundary of the threshold: rare, so not inlined).
    #[inline(never)]
    pub(super) fn decide<N: NormKernel, const L: usize>(
        &self,
        acc: &[f64; L],
        undecided: u64,
        sure: u64,
    ) -> u64 {
        let (mut sure, mut undecided) = (sure, undecided);
        while undecided != 0 {
            let t = undecided.trailing_zeros() as usize;
            if self.exact(N::finish(acc[t])) {
                sure |= 1 << t;
            }
            undecided &= undecided - 1;
        }
        sure
    }
}

/// Bit `t` set where `acc[t] <= bound`: one comparison per lane shifted into place, which the
/// AVX2 and AVX-512 builds compile to vector comparisons and mask moves (gathering bytes by a
/// 64-bit multiplication, once faster in the SSE2 build, has no vector form in AVX2).
#[inline(always)]
pub(super) fn mask_le(acc: &[f64; 64], bound: f64) -> u64 {
    let mut mask = 0u64;
    for t in 0..64 {
        mask |= u64::from(acc[t] <= bound) << t;
    }
    mask
}

/// Bit `t` set where `a[t] <= b[t]` (as [`mask_le`], with a bound per lane).
#[inline(always)]
pub(super) fn mask_le_each(a: &[f64; 64], b: &[f64; 64]) -> u64 {
    let mut mask = 0u64;
    for t in 0..64 {
        mask |= u64::from(a[t] <= b[t]) << t;
    }
    mask
}
