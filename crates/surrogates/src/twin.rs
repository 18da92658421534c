//! Twin surrogates (Thiel et al. 2006): new trajectories of the same attractor, from the points
//! whose neighbourhoods in the recurrence matrix are identical.

use crate::random::Stream;
use crate::seed_of;

/// The twins of a trajectory of `n` points: points `i` and `j` are twins when their columns of
/// the recurrence matrix are identical, `R_ki = R_kj` for every `k` — the same neighbours, so the
/// dynamics cannot tell them apart at this resolution.
///
/// A twin surrogate (Thiel, Romano, Kurths, Rolfs & Kliem, *Europhys. Lett.* 75, 535, 2006) is
/// a walk along the trajectory that, at each point, may jump to one of the point's twins before
/// stepping to the successor: start at a random point `k`; write `k`; choose `k'` uniformly among
/// `k` and its twins; go to `k' + 1` (a random point if `k'` is the last). The surrogate is a
/// list of indices into the trajectory, so it consists of the trajectory's own points and keeps
/// its attractor while the order of its excursions is new. Twins closer in time than
/// `min_separation` are not used (pyunicorn's `min_dist`): neighbours on the trajectory of an
/// oversampled flow are often twins of each other, and jumping between them changes little.
///
/// ```
/// use roadchaos_surrogates::Twins;
/// // a period-3 orbit: points 0, 3, 6 are one state, 1, 4, 7 another, 2, 5, 8 the third
/// let x = [0.0f64, 1.0, 2.0, 0.0, 1.0, 2.0, 0.0, 1.0, 2.0];
/// let twins = Twins::find(x.len(), 1, |i, j| (x[i] - x[j]).abs() <= 0.5);
/// assert_eq!(twins.twins_of(4), [1, 7]);
/// let walk = twins.surrogate(3);
/// assert_eq!(walk.len(), 9);
/// // a step from point k goes to the successor of k or of a twin: the next state of the orbit
/// // (or, after the last point, to a random one)
/// let follows = |a: usize, b: usize| b % 3 == (a + 1) % 3;
/// assert!(walk.windows(2).filter(|w| follows(w[0], w[1])).count() >= 6);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Twins {
    /// `class[i]`: the class of point `i` (points of one class are twins of each other).
    class: Vec<usize>,
    /// The members of class `c`, ascending: `members[offsets[c] .. offsets[c + 1]]`.
    members: Vec<usize>,
    offsets: Vec<usize>,
    min_separation: usize,
}

/// A 64-bit mix of `v` (SplitMix64's finaliser): the key a neighbour adds to a column's hash.
fn mix(v: u64) -> u64 {
    let mut z = v.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Twins {
    /// The twins of the `n` points whose recurrence is `recurrent(i, j)` (symmetric, `true` on
    /// the diagonal, as `‖x_i − x_j‖ ≤ ε`). Columns are compared exactly: each column is hashed
    /// (the count of its neighbours and two independent sums of keyed neighbour indices), and
    /// the members of each hash group are checked against the group's first column, neighbour
    /// by neighbour. `O(n²)` calls of `recurrent` and `O(n)` memory.
    pub fn find(n: usize, min_separation: usize, recurrent: impl Fn(usize, usize) -> bool) -> Self {
        let keys: Vec<(u64, u64)> = (0..n as u64)
            .map(|j| (mix(j), mix(j ^ 0x5555_5555_5555_5555)))
            .collect();
        let mut hashed: Vec<(usize, u64, u64, usize)> = (0..n)
            .map(|i| {
                let (mut count, mut h1, mut h2) = (0usize, 0u64, 0u64);
                for (j, &(k1, k2)) in keys.iter().enumerate() {
                    if recurrent(i, j) {
                        count += 1;
                        h1 = h1.wrapping_add(k1);
                        h2 = h2.wrapping_add(k2);
                    }
                }
                (count, h1, h2, i)
            })
            .collect();
        hashed.sort_unstable();
        let mut class = vec![usize::MAX; n];
        let mut members = Vec::with_capacity(n);
        let mut offsets = vec![0];
        let mut column = vec![false; n];
        for group in hashed.chunk_by(|a, b| (a.0, a.1, a.2) == (b.0, b.1, b.2)) {
            // members left to place; each round takes the first one's column as the class and
            // the members equal to it (a hash collision leaves the others for the next round)
            let mut left: Vec<usize> = group.iter().map(|g| g.3).collect();
            while let Some(&first) = left.first() {
                for (j, c) in column.iter_mut().enumerate() {
                    *c = recurrent(first, j);
                }
                let (same, other): (Vec<usize>, Vec<usize>) = left
                    .iter()
                    .partition(|&&i| i == first || (0..n).all(|j| recurrent(i, j) == column[j]));
                let c = offsets.len() - 1;
                for &i in &same {
                    class[i] = c;
                }
                members.extend(same);
                offsets.push(members.len());
                left = other;
            }
        }
        // classes in the order of their first member, members ascending: the same structure
        // whatever order the hashes sorted in
        let mut order: Vec<usize> = (0..offsets.len() - 1).collect();
        let first = |c: usize| members[offsets[c]..offsets[c + 1]].iter().min().copied();
        order.sort_by_key(|&c| first(c));
        let (mut sorted_members, mut sorted_offsets) = (Vec::with_capacity(n), vec![0]);
        let mut renumber = vec![0; order.len()];
        for (new, &old) in order.iter().enumerate() {
            let mut m = members[offsets[old]..offsets[old + 1]].to_vec();
            m.sort_unstable();
            sorted_members.extend(m);
            sorted_offsets.push(sorted_members.len());
            renumber[old] = new;
        }
        for c in &mut class {
            *c = renumber[*c];
        }
        Self {
            class,
            members: sorted_members,
            offsets: sorted_offsets,
            min_separation,
        }
    }

    /// Points of the trajectory.
    pub fn len(&self) -> usize {
        self.class.len()
    }

    /// No points.
    pub fn is_empty(&self) -> bool {
        self.class.is_empty()
    }

    /// The twins of point `i` that a walk may jump to (at least `min_separation` apart in time,
    /// not `i` itself), ascending.
    pub fn twins_of(&self, i: usize) -> Vec<usize> {
        self.class_of(i)
            .iter()
            .copied()
            .filter(|&j| self.usable(i, j) && j != i)
            .collect()
    }

    /// Points with at least one usable twin: a walk through a trajectory with none is the
    /// trajectory itself, cut at random points.
    pub fn points_with_twins(&self) -> usize {
        (0..self.len())
            .filter(|&i| {
                self.class_of(i)
                    .iter()
                    .any(|&j| j != i && self.usable(i, j))
            })
            .count()
    }

    /// One twin surrogate from `seed`: `len()` indices into the trajectory.
    pub fn surrogate(&self, seed: u64) -> Vec<usize> {
        let n = self.len();
        let mut rng = Stream::new(seed);
        let mut walk = Vec::with_capacity(n);
        if n == 0 {
            return walk;
        }
        let mut k = rng.below(n);
        for _ in 0..n {
            walk.push(k);
            let next = self.choose(k, &mut rng) + 1;
            k = if next < n { next } else { rng.below(n) };
        }
        walk
    }

    /// `count` twin surrogates, surrogate `i` from [`seed_of`]`(seed, i)`.
    pub fn surrogates(&self, count: usize, seed: u64) -> Vec<Vec<usize>> {
        (0..count)
            .map(|i| self.surrogate(seed_of(seed, i)))
            .collect()
    }

    fn class_of(&self, i: usize) -> &[usize] {
        let c = self.class[i];
        &self.members[self.offsets[c]..self.offsets[c + 1]]
    }

    /// `j` may stand in for `i`: itself, or a twin far enough in time.
    fn usable(&self, i: usize, j: usize) -> bool {
        j == i || i.abs_diff(j) >= self.min_separation
    }

    /// Uniform among `k` and its usable twins: by rejection while the excluded members (at most
    /// `2 min_separation − 2` of them) are few, else from the filtered list.
    fn choose(&self, k: usize, rng: &mut Stream) -> usize {
        let class = self.class_of(k);
        if class.len() == 1 {
            return k;
        }
        if class.len() > 4 * self.min_separation {
            loop {
                let j = class[rng.below(class.len())];
                if self.usable(k, j) {
                    return j;
                }
            }
        }
        let usable: Vec<usize> = class
            .iter()
            .copied()
            .filter(|&j| self.usable(k, j))
            .collect();
        usable[rng.below(usable.len())]
    }
}
