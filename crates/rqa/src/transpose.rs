//! 64 × 64 bit transposes: a square's column words into its row words (and its skewed columns
//! into diagonals). [`Transposer`] picks the AVX-512 form where the CPU has it (4 of the 6
//! rounds of block swaps in vector registers, the last 3 across lanes by permutation) and the
//! portable form otherwise; both give the same bits.

/// Transposes a 64 × 64 bit matrix in place: bit `c` of `a[r]` becomes bit `r` of `a[c]`
/// (recursive block swaps, 6 rounds of 32 word pairs).
#[inline(always)]
pub(crate) fn transpose64(a: &mut [u64; 64]) {
    let mut width = 32;
    let mut mask: u64 = 0x0000_0000_FFFF_FFFF;
    while width != 0 {
        let mut k = 0;
        while k < 64 {
            for r in k..k + width {
                // the high `width` bits of a[r] swap with the low ones of a[r + width]
                let t = ((a[r] >> width) ^ a[r + width]) & mask;
                a[r] ^= t << width;
                a[r + width] ^= t;
            }
            k += 2 * width;
        }
        width /= 2;
        mask ^= mask << width;
    }
}

/// The 64 × 64 bit transpose of this CPU: AVX-512 where it has it.
#[derive(Clone, Copy)]
pub(crate) struct Transposer {
    #[cfg(target_arch = "x86_64")]
    v4: Option<pulp::x86::V4>,
}

impl Transposer {
    pub(crate) fn new() -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            v4: pulp::x86::V4::try_new(),
        }
    }

    /// [`transpose64`].
    #[inline(always)]
    pub(crate) fn transpose(self, a: &mut [u64; 64]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = self.v4 {
            return v4::transpose64(simd, a);
        }
        transpose64(a);
    }
}

#[cfg(target_arch = "x86_64")]
mod v4 {
    use pulp::cast;
    use pulp::core_arch::x86::Avx512f;
    use pulp::x86::V4;
    use std::arch::x86_64::__m512i;

    /// Rows `8k … 8k + 7` in register `k`: the rounds of width 32, 16 and 8 swap between
    /// registers, those of width 4, 2 and 1 between the lanes of one register.
    #[inline(always)]
    pub(super) fn transpose64(simd: V4, a: &mut [u64; 64]) {
        simd.vectorize(
            #[inline(always)]
            || {
                let f = simd.avx512f;
                let mut v: [__m512i; 8] = std::array::from_fn(|k| {
                    let lanes: [u64; 8] = a[8 * k..8 * k + 8].try_into().expect("8 rows");
                    cast(lanes)
                });
                across::<32, 4>(f, &mut v, 0x0000_0000_FFFF_FFFF);
                across::<16, 2>(f, &mut v, 0x0000_FFFF_0000_FFFF);
                across::<8, 1>(f, &mut v, 0x00FF_00FF_00FF_00FF);
                within::<4>(f, &mut v, 0x0F0F_0F0F_0F0F_0F0F, 0x0F);
                within::<2>(f, &mut v, 0x3333_3333_3333_3333, 0x33);
                within::<1>(f, &mut v, 0x5555_5555_5555_5555, 0x55);
                for (k, v) in v.iter().enumerate() {
                    let lanes: [u64; 8] = cast(*v);
                    a[8 * k..8 * k + 8].copy_from_slice(&lanes);
                }
            },
        )
    }

    /// One round of width `W`: rows `r` and `r + W` in registers `k` and `k + W / 8`.
    #[inline(always)]
    fn across<const W: u32, const REGS: usize>(f: Avx512f, v: &mut [__m512i; 8], mask: u64) {
        let mask = f._mm512_set1_epi64(mask as i64);
        for k in 0..8 {
            if k & REGS == 0 {
                let (lo, hi) = (v[k], v[k + REGS]);
                let t =
                    f._mm512_and_si512(f._mm512_xor_si512(f._mm512_srli_epi64::<W>(lo), hi), mask);
                v[k] = f._mm512_xor_si512(lo, f._mm512_slli_epi64::<W>(t));
                v[k + REGS] = f._mm512_xor_si512(hi, t);
            }
        }
    }

    /// One round of width `W < 8`: lanes `l` and `l + W` of each register, `lower` the mask of
    /// the lanes `l` (`l & W == 0`).
    #[inline(always)]
    fn within<const W: u32>(f: Avx512f, v: &mut [__m512i; 8], mask: u64, lower: u8) {
        let w = W as i64;
        let partner = f._mm512_setr_epi64(w, 1 ^ w, 2 ^ w, 3 ^ w, 4 ^ w, 5 ^ w, 6 ^ w, 7 ^ w);
        let mask = f._mm512_set1_epi64(mask as i64);
        for x in v.iter_mut() {
            let other = f._mm512_permutexvar_epi64(partner, *x);
            // in a lower lane t from (x, other) = (row r, row r + W); in an upper lane the
            // same t from (other, x)
            let t_low = f._mm512_and_si512(
                f._mm512_xor_si512(f._mm512_srli_epi64::<W>(*x), other),
                mask,
            );
            let t_up = f._mm512_and_si512(
                f._mm512_xor_si512(f._mm512_srli_epi64::<W>(other), *x),
                mask,
            );
            let low = f._mm512_xor_si512(*x, f._mm512_slli_epi64::<W>(t_low));
            let up = f._mm512_xor_si512(*x, t_up);
            *x = f._mm512_mask_blend_epi64(lower, up, low);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random_matrix(seed: u64) -> [u64; 64] {
        let mut s = seed;
        let mut a = [0u64; 64];
        for w in a.iter_mut() {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            *w = s;
        }
        a
    }

    #[test]
    fn transpose_moves_bit_c_of_row_r_to_bit_r_of_row_c() {
        let a = random_matrix(0x9E37_79B9_7F4A_7C15);
        let mut t = a;
        transpose64(&mut t);
        for r in 0..64 {
            for c in 0..64 {
                assert_eq!((a[r] >> c) & 1, (t[c] >> r) & 1, "r {r} c {c}");
            }
        }
    }

    #[test]
    fn this_cpus_transpose_is_the_portable_one() {
        let fast = Transposer::new();
        #[cfg(target_arch = "x86_64")]
        if fast.v4.is_none() {
            eprintln!("SKIP: this CPU has no AVX-512; only the portable transpose exists");
        }
        for seed in 1..50u64 {
            let a = random_matrix(seed.wrapping_mul(0x2545_F491_4F6C_DD1D));
            let (mut x, mut y) = (a, a);
            transpose64(&mut x);
            fast.transpose(&mut y);
            assert_eq!(x, y, "seed {seed}");
        }
    }
}
