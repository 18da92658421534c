//! Surrogates by reordering: a random permutation, and blocks in random order.

use crate::random::Stream;

/// Fisher-Yates: every permutation equally likely.
pub(crate) fn permute<T>(v: &mut [T], rng: &mut Stream) {
    for i in (1..v.len()).rev() {
        v.swap(i, rng.below(i + 1));
    }
}

pub(crate) fn shuffle(x: &[f64], rng: &mut Stream) -> Vec<f64> {
    let mut v = x.to_vec();
    permute(&mut v, rng);
    v
}

pub(crate) fn block_shuffle(x: &[f64], len: usize, rng: &mut Stream) -> Vec<f64> {
    let mut blocks: Vec<&[f64]> = x.chunks(len).collect();
    permute(&mut blocks, rng);
    blocks.concat()
}
