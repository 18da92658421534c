//! Event functions `g(t, y) = 0`, located on the dense output.

/// Which sign changes of `g` trigger an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Direction {
    /// `g` goes from negative to non-negative.
    Rising,
    /// `g` goes from positive to non-positive.
    Falling,
    /// Either.
    Both,
}

/// An event: the zeros of `g(t, y)` in a chosen direction, optionally ending the integration.
///
/// # Semantics
/// - Sign changes are sought at `event_subdivisions` points per step (see
///   [`Options`](crate::Options)), not only at step ends, and each bracketed root is located by
///   Brent's method on the dense output to the resolution of `t` (the time's accuracy is then
///   that of the interpolant).
/// - An event already zero at `t0` does not fire at `t0`: the initial state is not an event. It
///   fires at the first later crossing, once `g` has left zero.
/// - A zero landing exactly on a check point (a step end, say) fires once, with the sign it came
///   from; the next non-zero value then only re-arms it, so no duplicate is reported.
/// - A terminal event ends the integration at the event time: the returned state is the dense
///   output at that time, not the step end, and grid outputs after it are not emitted.
///
/// `G` is usually a closure; events of different types can share one slice as
/// `Box<dyn Fn(f64, &[f64; N]) -> f64>`.
#[derive(Debug, Clone)]
pub struct Event<G> {
    /// The event function.
    pub g: G,
    /// Which crossings count.
    pub direction: Direction,
    /// Whether the integration stops at the first crossing.
    pub terminal: bool,
}

impl<G> Event<G> {
    /// A terminal event on crossings in `direction`.
    pub fn terminal(g: G, direction: Direction) -> Self {
        Self {
            g,
            direction,
            terminal: true,
        }
    }
    /// A recorded, non-terminal event on crossings in `direction`.
    pub fn recorded(g: G, direction: Direction) -> Self {
        Self {
            g,
            direction,
            terminal: false,
        }
    }
}

/// One located event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventHit<const N: usize> {
    /// Index of the event in the slice passed to the integrator.
    pub index: usize,
    /// Time of the zero.
    pub t: f64,
    /// State at that time (dense output).
    pub y: [f64; N],
    /// `true` when `g` rose through zero.
    pub rising: bool,
}

#[inline]
pub(crate) fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

impl Direction {
    pub(crate) fn accepts(self, rising: bool) -> bool {
        match self {
            Direction::Rising => rising,
            Direction::Falling => !rising,
            Direction::Both => true,
        }
    }
}

/// Brent's root finder on `[a, b]` with `f(a) f(b) < 0`; returns a point within a few ulps of
/// the bracket's resolution (Brent 1973, *Algorithms for Minimization without Derivatives*,
/// ch. 4).
pub(crate) fn brent(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let mut c = a;
    let mut fc = fa;
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs().max(1.0) * 0.5;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a.to_bits() == c.to_bits() {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
    }
    b
}
