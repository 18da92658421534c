//! Adaptive Gauss-Kronrod quadrature (7-point Gauss, 15-point Kronrod), on finite intervals and
//! on the whole real line through `t = u / (1 − u²)`.

use crate::MelnikovError;

/// Kronrod nodes on [0, 1) of the 15-point rule (symmetric), from QUADPACK's `qk15`.
const XGK: [f64; 8] = [
    0.991455371120812639206854697526329,
    0.949107912342758524526189684047851,
    0.864864423359769072789712788640926,
    0.741531185599394439863864773280788,
    0.586087235467691130294144845693013,
    0.405845151377397166906606412076961,
    0.207784955007898467600689403773245,
    0.000000000000000000000000000000000,
];
/// Kronrod weights.
const WGK: [f64; 8] = [
    0.022935322010529224963732008058970,
    0.063092092629978553290700663189204,
    0.104790010322250183839876322541518,
    0.140653259715525918745189590510238,
    0.169004726639267902826583426598550,
    0.190350578064785409913256402421014,
    0.204432940075298892414161999234649,
    0.209482141084727828012999174891714,
];
/// Gauss weights of the embedded 7-point rule (at the odd Kronrod nodes 1, 3, 5, 7).
const WG: [f64; 4] = [
    0.129484966168869693270611432679082,
    0.279705391489276667901467771423780,
    0.381830050505118944950369775488975,
    0.417959183673469387755102040816327,
];

/// One GK15 panel on `[a, b]`: (Kronrod estimate, |Kronrod − Gauss|).
fn panel(f: &mut impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let mut k = WGK[7] * fc;
    let mut g = WG[3] * fc;
    for j in 0..7 {
        let x = h * XGK[j];
        let s = f(c - x) + f(c + x);
        k += WGK[j] * s;
        if j % 2 == 1 {
            g += WG[j / 2] * s;
        }
    }
    (k * h, ((k - g) * h).abs())
}

/// `∫_a^b f(t) dt` to `|error| <= max(abs_tol, rel_tol |I|)` by globally adaptive bisection of the
/// panel with the largest error estimate (at most `max_intervals` panels).
pub fn integrate(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    abs_tol: f64,
    rel_tol: f64,
    max_intervals: usize,
) -> Result<f64, MelnikovError> {
    let mut panels = vec![{
        let (v, e) = panel(&mut f, a, b);
        (a, b, v, e)
    }];
    loop {
        let total: f64 = panels.iter().map(|p| p.2).sum();
        let err: f64 = panels.iter().map(|p| p.3).sum();
        if !total.is_finite() || !err.is_finite() {
            return Err(MelnikovError::Quadrature {
                estimate: err,
                intervals: panels.len(),
            });
        }
        if err <= abs_tol.max(rel_tol * total.abs()) {
            return Ok(total);
        }
        if panels.len() >= max_intervals {
            return Err(MelnikovError::Quadrature {
                estimate: err,
                intervals: panels.len(),
            });
        }
        let (i, _) = panels
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.3.total_cmp(&y.1.3))
            .expect("at least one panel");
        let (pa, pb, _, _) = panels.swap_remove(i);
        let m = 0.5 * (pa + pb);
        let (v1, e1) = panel(&mut f, pa, m);
        let (v2, e2) = panel(&mut f, m, pb);
        panels.push((pa, m, v1, e1));
        panels.push((m, pb, v2, e2));
    }
}

/// `∫_{−∞}^{∞} f(t) dt` for an integrand that decays at least like a power beyond `scale`, through
/// `t = scale · u / (1 − u²)` on `u ∈ (−1, 1)` (the Gauss-Kronrod nodes never touch `±1`).
pub fn integrate_real_line(
    mut f: impl FnMut(f64) -> f64,
    scale: f64,
    abs_tol: f64,
    rel_tol: f64,
) -> Result<f64, MelnikovError> {
    let g = |u: f64| {
        let d = 1.0 - u * u;
        let t = scale * u / d;
        let jac = scale * (1.0 + u * u) / (d * d);
        let v = f(t);
        // far tails: the integrand has decayed below the jacobian's growth
        if v == 0.0 { 0.0 } else { v * jac }
    };
    integrate(g, -1.0, 1.0, abs_tol, rel_tol, 4000)
}
