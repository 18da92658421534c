//! Random roads of ISO 8608: a seeded profile of a road class (or of any `G_d(n₀)` and waviness
//! `w`), drawn once on a fine grid in space and evaluated anywhere between the grid points by
//! quintic Hermite interpolation of its exact heights, slopes and curvatures — smooth (`C²`)
//! for the adaptive solvers — and driven over at a speed as a [`RoadProfile`].

use std::f64::consts::TAU;
use std::sync::Arc;

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};

use crate::RoadProfile;
use crate::error::{ModelError, positive, within};

/// The reference spatial frequency of ISO 8608, `n₀ = 0.1` cycles/m.
pub const REFERENCE_WAVENUMBER: f64 = 0.1;

/// The band of spatial frequencies ISO 8608 classifies roads over, `0.011 ≤ n ≤ 2.83`
/// cycles/m (wavelengths from 0.35 m to 91 m).
pub const ISO_BAND: (f64, f64) = (0.011, 2.83);

/// Grid points per shortest wavelength of a profile (the interpolation error of a cosine
/// sampled so is below 1e-7 of its amplitude).
pub const POINTS_PER_WAVELENGTH: f64 = 8.0;

/// The largest waviness accepted: ISO 8608's roads have `w` near 2 (measured ones 1.5 to 3.5);
/// beyond this the spectrum over the band spans hundreds of decades and its heights are no road.
pub const MAX_WAVINESS: f64 = 10.0;

/// The largest `G_d(n₀)` accepted, m³: four times class H's.
pub const MAX_REFERENCE_PSD: f64 = 1.0;

/// ISO 8608 road classes, by the displacement PSD at `n₀` (the geometric mean of the class's
/// range): A (very good) 16·10⁻⁶ m³, each class 4 times the one before, to H 0.262 m³.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RoadClass {
    /// 16·10⁻⁶ m³.
    A,
    /// 64·10⁻⁶ m³.
    B,
    /// 256·10⁻⁶ m³.
    C,
    /// 1024·10⁻⁶ m³.
    D,
    /// 4096·10⁻⁶ m³.
    E,
    /// 16 384·10⁻⁶ m³.
    F,
    /// 65 536·10⁻⁶ m³.
    G,
    /// 262 144·10⁻⁶ m³.
    H,
}

impl RoadClass {
    /// Every class, A to H.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// `G_d(n₀)` of the class, m³ (m² per cycle/m).
    pub fn reference_psd(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// The class whose range holds `G_d(n₀)` = `psd` m³: ISO 8608's ranges run from half to
    /// twice each class's value, a lower bound belonging to its class (`[8, 32)·10⁻⁶ m³` is A,
    /// below it too; H has no upper bound). `None` for a value that is not positive and finite.
    ///
    /// ```
    /// use roadchaos_model::RoadClass;
    /// assert_eq!(RoadClass::containing(1024e-6), Some(RoadClass::D));
    /// assert_eq!(RoadClass::containing(512e-6), Some(RoadClass::D));
    /// assert_eq!(RoadClass::containing(400e-6), Some(RoadClass::C));
    /// assert_eq!(RoadClass::containing(1e-9), Some(RoadClass::A));
    /// ```
    pub fn containing(psd: f64) -> Option<Self> {
        if !(psd.is_finite() && psd > 0.0) {
            return None;
        }
        Self::ALL
            .into_iter()
            .find(|c| psd < 2.0 * c.reference_psd())
            .or(Some(RoadClass::H))
    }

    /// The class's letter.
    pub fn label(self) -> char {
        (b'A' + self as u8) as char
    }
}

impl std::str::FromStr for RoadClass {
    type Err = ModelError;
    /// A letter `A` to `H` (either case).
    fn from_str(s: &str) -> Result<Self, ModelError> {
        let mut chars = s.chars();
        match (chars.next().map(|c| c.to_ascii_uppercase()), chars.next()) {
            (Some(c @ 'A'..='H'), None) => Ok(Self::ALL[(c as u8 - b'A') as usize]),
            _ => Err(ModelError::RoadClass { label: s.into() }),
        }
    }
}

/// How the random profile is drawn (both are Gaussian in the limit of many components).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RoadMethod {
    /// Sum of cosines with random phases (Shinozuka): component `k` at `n_k = k / L` has the
    /// amplitude `√(2 G_d(n_k) Δn)` exactly, so the profile's periodogram is the PSD itself.
    RandomPhase,
    /// White Gaussian noise shaped in the frequency domain by `√G_d(n)`: each component's
    /// complex amplitude is Gaussian with `E|c_k|² = 2 G_d(n_k) Δn` (Rayleigh amplitudes), so the
    /// periodogram scatters around the PSD as χ² with 2 degrees of freedom.
    FilteredWhiteNoise,
}

/// What an [`IsoRoad`] is drawn from. Lengths in metres, spatial frequencies in cycles/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoRoadSpec {
    /// `G_d(n₀)`, m³.
    pub reference_psd: f64,
    /// The waviness `w` of `G_d(n) = G_d(n₀) (n / n₀)^(−w)` (ISO 8608: 2).
    pub waviness: f64,
    /// The length of the profile, m; it repeats after it (its components are periodic in it).
    pub length: f64,
    /// The band of spatial frequencies drawn, `(n_min, n_max)`, cycles/m.
    pub band: (f64, f64),
    /// How the components are drawn.
    pub method: RoadMethod,
    /// The seed: the same seed gives the same profile, bit for bit.
    pub seed: u64,
}

impl IsoRoadSpec {
    /// A road of an ISO 8608 class, `w = 2`, over the standard's band, by random phases.
    pub fn class(class: RoadClass, length: f64, seed: u64) -> Self {
        Self {
            reference_psd: class.reference_psd(),
            waviness: 2.0,
            length,
            band: ISO_BAND,
            method: RoadMethod::RandomPhase,
            seed,
        }
    }

    /// `G_d(n)`, m³, inside the band (0 outside).
    pub fn psd(&self, n: f64) -> f64 {
        if n < self.band.0 || n > self.band.1 {
            0.0
        } else {
            self.reference_psd * (n / REFERENCE_WAVENUMBER).powf(-self.waviness)
        }
    }

    /// The variance of the heights, m²: the PSD's integral over the band,
    /// `G_d(n₀) n₀^w (n_max^(1−w) − n_min^(1−w)) / (1 − w)` (`G_d(n₀) n₀ ln(n_max/n_min)` for
    /// `w = 1`). A drawn profile has the sum over its components, which tends to it as `L` grows.
    pub fn variance(&self) -> f64 {
        let (a, b) = self.band;
        let scale = self.reference_psd * REFERENCE_WAVENUMBER.powf(self.waviness);
        if (self.waviness - 1.0).abs() < 1e-12 {
            scale * (b / a).ln()
        } else {
            let e = 1.0 - self.waviness;
            scale * (b.powf(e) - a.powf(e)) / e
        }
    }

    /// The variance of the slopes `dh/ds`: `∫ (2π n)² G_d(n) dn` over the band,
    /// `(2π)² G_d(n₀) n₀^w (n_max^(3−w) − n_min^(3−w)) / (3 − w)` (`… ln(n_max/n_min)` for
    /// `w = 3`). For `w = 2` the slope spectrum is white: `(2π n₀)² G_d(n₀) (n_max − n_min)`.
    pub fn slope_variance(&self) -> f64 {
        let (a, b) = self.band;
        let scale = TAU * TAU * self.reference_psd * REFERENCE_WAVENUMBER.powf(self.waviness);
        if (self.waviness - 3.0).abs() < 1e-12 {
            scale * (b / a).ln()
        } else {
            let e = 3.0 - self.waviness;
            scale * (b.powf(e) - a.powf(e)) / e
        }
    }

    /// The RMS vertical velocity of the road under a wheel at `speed` (m/s): `v` times the
    /// RMS slope ([`slope_variance`](Self::slope_variance)), m/s.
    pub fn velocity_rms(&self, speed: f64) -> f64 {
        speed * self.slope_variance().sqrt()
    }

    /// Checks the spectrum and the draw without drawing: `G_d(n₀)` positive and at most
    /// [`MAX_REFERENCE_PSD`], the waviness in `[0, MAX_WAVINESS]`, the length positive, a band
    /// `0 < n_min < n_max` holding at least one component `k / L`, the PSD at the band's ends
    /// and the height and slope variances finite, and a grid of at most [`MAX_POINTS`].
    /// [`generate`](Self::generate) refuses exactly these, whatever the seed.
    pub fn check(&self) -> Result<(), ModelError> {
        positive("reference_psd", self.reference_psd)?;
        within("reference_psd", self.reference_psd, 0.0, MAX_REFERENCE_PSD)?;
        crate::error::finite("waviness", self.waviness)?;
        within("waviness", self.waviness, 0.0, MAX_WAVINESS)?;
        positive("length", self.length)?;
        let (a, b) = self.band;
        positive("n_min", a)?;
        positive("n_max", b)?;
        if a >= b || b * self.length < 1.0 || (a * self.length).ceil() > (b * self.length).floor() {
            return Err(ModelError::RoadBand {
                n_min: a,
                n_max: b,
                length: self.length,
            });
        }
        let points = (POINTS_PER_WAVELENGTH * b * self.length).ceil();
        if points > MAX_POINTS as f64 {
            return Err(ModelError::RoadTooFine {
                points,
                max: MAX_POINTS,
            });
        }
        for (what, value) in [
            ("the PSD at n_min", self.psd(a)),
            ("the PSD at n_max", self.psd(b)),
            ("the height variance", self.variance()),
            ("the slope variance", self.slope_variance()),
        ] {
            if !value.is_finite() {
                return Err(ModelError::RoadSpectrum { what, value });
            }
        }
        Ok(())
    }

    /// Draws the profile: the components `k = ⌈n_min L⌉ … ⌊n_max L⌋`, their heights, slopes and
    /// curvatures on a grid of at least [`POINTS_PER_WAVELENGTH`] points per shortest wavelength
    /// by spectral synthesis (three inverse FFTs, exact at the grid points). The components'
    /// phases (or Gaussian amplitudes) are drawn in order of `k` from ChaCha8 seeded by `seed`.
    ///
    /// ```
    /// use roadchaos_model::{IsoRoadSpec, RoadClass};
    /// let road = IsoRoadSpec::class(RoadClass::D, 500.0, 1).generate().unwrap();
    /// let rms = (road.heights().iter().map(|h| h * h).sum::<f64>() / road.heights().len() as f64).sqrt();
    /// // class D: about 2 cm RMS over the standard's band
    /// assert!(rms > 0.01 && rms < 0.04, "{rms}");
    /// ```
    pub fn generate(&self) -> Result<IsoRoad, ModelError> {
        self.check()?;
        let m = ((POINTS_PER_WAVELENGTH * self.band.1 * self.length).ceil() as usize).max(16);
        self.generate_on(m)
    }

    /// [`generate`](Self::generate) on a grid of `points` points over the length (at least
    /// `2 ⌊n_max L⌋ + 1`, at most [`MAX_POINTS`]): the same components for the same seed, so a
    /// finer grid gives the same road sampled more densely.
    pub fn generate_on(&self, points: usize) -> Result<IsoRoad, ModelError> {
        self.check()?;
        let l = self.length;
        let m = points;
        let (k0, k1) = (
            (self.band.0 * l).ceil() as usize,
            (self.band.1 * l).floor() as usize,
        );
        let dn = 1.0 / l;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let mut uniform = || (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let mut spectrum = vec![(0.0, 0.0); k1 + 1];
        for (k, c) in spectrum.iter_mut().enumerate().skip(k0) {
            let g = self.psd(k as f64 * dn);
            *c = match self.method {
                RoadMethod::RandomPhase => {
                    let (s, co) = (TAU * uniform()).sin_cos();
                    let a = (2.0 * g * dn).sqrt();
                    (a * co, a * s)
                }
                RoadMethod::FilteredWhiteNoise => {
                    // Box-Muller: two independent standard normals
                    let (u1, u2) = (1.0 - uniform(), uniform());
                    let r = (-2.0 * u1.ln()).sqrt() * (g * dn).sqrt();
                    let (s, co) = (TAU * u2).sin_cos();
                    (r * co, r * s)
                }
            };
        }
        if m < 2 * k1 + 1 || m > MAX_POINTS {
            return Err(ModelError::RoadGrid {
                points: m,
                min: 2 * k1 + 1,
                max: MAX_POINTS,
            });
        }
        // h, h', h'' at s_j = j L / m, exact there
        let [height, slope, curvature] = roadchaos_ride::periodic_synthesis(&spectrum, l, m)
            .map_err(|e| ModelError::RoadSynthesis(e.to_string()))?;
        Ok(IsoRoad {
            spec: *self,
            step: l / m as f64,
            grid: Arc::new(Grid {
                height,
                slope,
                curvature,
            }),
            distance_per_time: 1.0,
            length_unit: 1.0,
        })
    }
}

/// Grid points a profile may have (10⁸: 2.4 GB of heights, slopes and curvatures).
pub const MAX_POINTS: usize = 100_000_000;

#[derive(Debug, PartialEq)]
struct Grid {
    height: Vec<f64>,
    slope: Vec<f64>,
    curvature: Vec<f64>,
}

/// A drawn ISO 8608 profile ([`IsoRoadSpec::generate`]), periodic in its length. As a
/// [`RoadProfile`] it is driven over at [`at_speed`](Self::at_speed): `x0(t) = h(v t)`,
/// `dx0/dt = v h'(v t)`; cloning it shares the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct IsoRoad {
    spec: IsoRoadSpec,
    step: f64,
    grid: Arc<Grid>,
    distance_per_time: f64,
    length_unit: f64,
}

impl IsoRoad {
    /// What it was drawn from.
    pub fn spec(&self) -> &IsoRoadSpec {
        &self.spec
    }

    /// The grid step, m.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The heights at the grid points `s_j = j · step`, m.
    pub fn heights(&self) -> &[f64] {
        &self.grid.height
    }

    /// The height `h(s)` at a distance `s`, m, and its slope `dh/ds`.
    pub fn height_and_slope(&self, s: f64) -> (f64, f64) {
        let g = &*self.grid;
        let m = g.height.len();
        let x = (s / self.step).rem_euclid(m as f64);
        // x < m, but rounding may give m itself for a tiny negative s
        let j = (x.floor() as usize).min(m - 1);
        let u = x - j as f64;
        let j1 = if j + 1 == m { 0 } else { j + 1 };
        let dx = self.step;
        let (p0, p1) = (g.height[j], g.height[j1]);
        let (d0, d1) = (g.slope[j] * dx, g.slope[j1] * dx);
        let (c0, c1) = (g.curvature[j] * dx * dx, g.curvature[j1] * dx * dx);
        // quintic Hermite: value, first and second derivative matched at both ends
        let (u2, u3) = (u * u, u * u * u);
        let (u4, u5) = (u3 * u, u3 * u2);
        let h = p0 * (1.0 - 10.0 * u3 + 15.0 * u4 - 6.0 * u5)
            + d0 * (u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5)
            + c0 * 0.5 * (u2 - 3.0 * u3 + 3.0 * u4 - u5)
            + p1 * (10.0 * u3 - 15.0 * u4 + 6.0 * u5)
            + d1 * (-4.0 * u3 + 7.0 * u4 - 3.0 * u5)
            + c1 * 0.5 * (u3 - 2.0 * u4 + u5);
        let dh = p0 * (-30.0 * u2 + 60.0 * u3 - 30.0 * u4)
            + d0 * (1.0 - 18.0 * u2 + 32.0 * u3 - 15.0 * u4)
            + c0 * 0.5 * (2.0 * u - 9.0 * u2 + 12.0 * u3 - 5.0 * u4)
            + p1 * (30.0 * u2 - 60.0 * u3 + 30.0 * u4)
            + d1 * (-12.0 * u2 + 28.0 * u3 - 15.0 * u4)
            + c1 * 0.5 * (3.0 * u2 - 8.0 * u3 + 5.0 * u4);
        (h, dh / dx)
    }

    /// The same road driven over at `speed` (distance per unit of time, in the road's units,
    /// m/s for the physical model). Refuses a speed that is not positive and finite.
    pub fn at_speed(mut self, speed: f64) -> Result<Self, ModelError> {
        self.distance_per_time = positive("speed", speed)?;
        Ok(self)
    }

    /// The same road in the dimensionless model (Eq. 8): time `τ = A1 t` (so the road passes
    /// at `v / A1` per unit of `τ`) and heights in units of `length_unit` metres.
    pub fn to_dimensionless(mut self, a1: f64, length_unit: f64) -> Result<Self, ModelError> {
        let a1 = positive("A1", a1)?;
        self.length_unit = positive("length_unit", length_unit)?;
        self.distance_per_time /= a1;
        Ok(self)
    }
}

impl RoadProfile for IsoRoad {
    #[inline]
    fn x0(&self, t: f64) -> f64 {
        self.x0_dx0(t).0
    }
    #[inline]
    fn dx0(&self, t: f64) -> f64 {
        self.x0_dx0(t).1
    }
    #[inline]
    fn x0_dx0(&self, t: f64) -> (f64, f64) {
        let (h, dh) = self.height_and_slope(self.distance_per_time * t);
        (
            h / self.length_unit,
            dh * self.distance_per_time / self.length_unit,
        )
    }
}
