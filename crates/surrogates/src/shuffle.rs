//! Surrogates by reordering: a random permutation, and blocks in random order, of the time
//! indices (the same for every channel, so each time's values stay together).

use crate::random::Stream;

/// Fisher-Yates: every permutation equally likely.
pub(crate) fn permute<T>(v: &mut [T], rng: &mut Stream) {
    for i in (1..v.len()).rev() {
        v.swap(i, rng.below(i + 1));
    }
}

/// Every channel read at `order`.
fn reorder(x: &[&[f64]], order: &[usize]) -> Vec<Vec<f64>> {
    x.iter()
        .map(|c| order.iter().map(|&i| c[i]).collect())
        .collect()
}

pub(crate) fn shuffle(x: &[&[f64]], rng: &mut Stream) -> Vec<Vec<f64>> {
    let mut order: Vec<usize> = (0..x[0].len()).collect();
    permute(&mut order, rng);
    reorder(x, &order)
}

pub(crate) fn block_shuffle(x: &[&[f64]], len: usize, rng: &mut Stream) -> Vec<Vec<f64>> {
    let times: Vec<usize> = (0..x[0].len()).collect();
    let mut blocks: Vec<&[usize]> = times.chunks(len).collect();
    permute(&mut blocks, rng);
    reorder(x, &blocks.concat())
}
