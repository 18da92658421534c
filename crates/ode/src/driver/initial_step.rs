//! The initial step size of an adaptive integration (Hairer's `hinit`).

use crate::method::weight;
use crate::{Options, System};

/// Hairer's initial step-size selection (`hinit` in `dopri5.f`; HNW I, Sec. II.4): one Euler step
/// to estimate the second derivative, then `h = (0.01 / max(|f'|, |f|))^(1/order)` in the
/// weighted norm, capped by `100 h_explicit` and `h_max`. Returns `|h|`.
pub(super) fn hinit<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    dir: f64,
    h_max: f64,
    order: u32,
    opts: &Options<N>,
) -> f64 {
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for i in 0..N {
        let sk = weight(opts.rtol[i], opts.atol[i], y[i], y[i]);
        dnf += (f0[i] / sk).powi(2);
        dny += (y[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    let mut y1 = [0.0; N];
    for i in 0..N {
        y1[i] = y[i] + dir * h * f0[i];
    }
    let mut f1 = [0.0; N];
    sys.rhs(t + dir * h, &y1, &mut f1);
    let mut der2 = 0.0;
    for i in 0..N {
        let sk = weight(opts.rtol[i], opts.atol[i], y[i], y[i]);
        der2 += ((f1[i] - f0[i]) / sk).powi(2);
    }
    let der2 = der2.sqrt() / h;
    if !der2.is_finite() {
        return h;
    }
    let der12 = der2.max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / order as f64)
    };
    (100.0 * h).min(h1).min(h_max)
}
