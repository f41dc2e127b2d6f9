//! Sea-state realisations: a seeded, reproducible long- or short-crested irregular sea as a sum
//! of linear (Airy) harmonics, with the elevation and the particle kinematics of
//! [`field`](super::field) at any point and depth (Fossen 2021, §10.2.1; Faltinsen 1990, §2.3).
//!
//! ```text
//! ζ(t, x, y) = Σᵢ aᵢ cos θᵢ,   θᵢ = kᵢ (x cos βᵢ + y sin βᵢ) − ωᵢ t + φᵢ,   aᵢ = √(2 S(ωᵢ) Δω)
//! ```
//!
//! and the velocities, accelerations and dynamic pressure the sums of the components' (the
//! formulas of [`RegularWave`], with `ωᵢ² = g kᵢ tanh kᵢh`).
//!
//! **Frequencies.** The range `[ω_lo, ω_hi]` (default: where `S(ω) ≥ 10⁻³ max S`, see
//! [`DEFAULT_ENERGY_FRACTION`]) is cut into `n` equal bands of width `Δω`; each component's
//! frequency is drawn uniformly *inside* its band. Equally spaced frequencies would make the
//! record repeat itself after `2π/Δω` (Fossen 2021, §10.2.1; MSS `Wave_init` does the same with
//! `rand_freq = 1`). `S` is evaluated at the drawn frequency, so the expected component energy
//! `E[S(ωᵢ)] Δω = ∫_band S dω` is the band's energy exactly (stratified sampling; MSS evaluates
//! `S` at the band centre instead).
//!
//! **Directions** (short-crested seas, spreading `D(μ)` around the main direction `μ₀`):
//! * [`DirectionSampling::Random`] (the default): *single summation* — every component has its
//!   own direction, drawn from `D` itself (inverse of its cumulative distribution, tabulated on
//!   [`DIRECTION_TABLE`] cells), and carries its band's whole energy. All frequencies are
//!   distinct, so the field is ergodic and homogeneous in space. The classical double summation
//!   with several directions at one frequency is not: components with equal frequency are
//!   phase-locked and the local variance depends on the position (Jefferys 1987, "Directional
//!   seas should be ergodic", *Applied Ocean Research* 9(4), 186–191).
//! * [`DirectionSampling::Grid`]`(m)`: MSS `Wave_init`'s double summation: `m` equal direction
//!   bands over the support of `D`, one component per (frequency band, direction band), the
//!   direction uniform in its band and the frequency drawn independently for every component
//!   (so that no two components share a frequency), `aᵢⱼ = √(2 S(ωᵢⱼ) Δω D(μⱼ − μ₀) Δμ)`.
//!
//! **Random numbers** come from one [`Rng`] in a fixed order — per component: frequency, then
//! direction (short-crested), then phase `φ ∈ [0, 2π)` — so the same seed gives a bit-identical
//! sea, on every platform.
//!
//! **Storage without `std`.** The components are plain [`SeaComponent`] values with everything
//! the evaluation needs precomputed (`k cos β`, `k sin β`, `ω a`, `ω² a`, `g a`, the
//! finite-depth constants). [`SeaSpec::fill`] writes them into a caller's slice (a stack array
//! on a microcontroller) and [`SeaView`] evaluates a borrowed slice; with `alloc`, [`Sea`] owns
//! them in a `Vec`. Evaluation allocates nothing; its cost is one `sin_cos` per component (plus
//! one `exp` for the depth factor in deep water, two in finite depth, for the kinematics).

#[cfg(feature = "alloc")]
use alloc::vec::Vec;

use nalgebra::Vector3;

use crate::error::{Error, Result, positive};
use crate::random::Rng;
use crate::real::{Real, cst, to_f64};

use super::field::{RegularWave, WaveField, WaveKinematics};
use super::spectra::Spectrum;
use super::spreading::{Spreading, SpreadingKind};

/// The default lower limit of the frequency range, as a fraction of `max S`: the range is
/// where `S(ω) ≥ 10⁻³ max S`. For the `ω⁻⁵` tail of the Pierson–Moskowitz family that leaves
/// out about 0.8 % of `m₀` (0.4 % of `H_s`); pass an explicit range for more.
pub const DEFAULT_ENERGY_FRACTION: f64 = 1e-3;

/// The number of cells of the tabulated cumulative spreading distribution used to draw the
/// directions of [`DirectionSampling::Random`] (the table lives on the stack).
pub const DIRECTION_TABLE: usize = 512;

/// The most harmonics a realisation may have (a guard against absurd sizes, 10⁶).
pub const MAX_COMPONENTS: usize = 1_000_000;

/// How the directions of a short-crested sea are chosen (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum DirectionSampling {
    /// One direction per component, drawn from `D(μ)` (single summation, ergodic).
    #[default]
    Random,
    /// `m ≥ 1` direction bands per frequency band (double summation, MSS `Wave_init`).
    Grid(usize),
}

/// What a sea-state realisation is made from: the spectrum, its direction and spreading, the
/// number of harmonics, the frequency range, the water depth and `g`.
///
/// # Example
/// ```
/// use marine_core::random::Rng;
/// use marine_core::waves::{SeaSpec, Spectrum, WaveField};
/// let spec = SeaSpec::new(Spectrum::<f64>::jonswap(2.5, 0.8, 3.3).unwrap(), 0.5).frequencies(100);
/// let sea = spec.build(&mut Rng::new(1)).unwrap();
/// let again = spec.build(&mut Rng::new(1)).unwrap();
/// assert_eq!(sea.elevation(12.0, 3.0, 4.0), again.elevation(12.0, 3.0, 4.0)); // bit for bit
/// assert!((sea.significant_height() / 2.5 - 1.0).abs() < 0.05);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaSpec<T: Real = f64> {
    /// The frequency spectrum `S(ω)` (m²·s).
    pub spectrum: Spectrum<T>,
    /// The main direction of travel `μ₀` (rad, from North, "towards").
    pub direction: T,
    /// The spreading `D(μ)`; `None` for a long-crested sea.
    pub spreading: Option<Spreading<T>>,
    /// How short-crested directions are drawn (ignored when long-crested).
    pub sampling: DirectionSampling,
    /// The number of frequency bands `n` (≥ 1).
    pub frequencies: usize,
    /// The frequency range `(ω_lo, ω_hi)` (rad/s); `None` for the default (see
    /// [`DEFAULT_ENERGY_FRACTION`]).
    pub range: Option<(T, T)>,
    /// The water depth `h` (m, `+∞` for deep water).
    pub depth: T,
    /// The acceleration of gravity `g` (m/s²).
    pub g: T,
}

impl<T: Real> SeaSpec<T> {
    /// A long-crested deep-water sea of `spectrum` travelling towards `direction` (rad), 100
    /// harmonics, the default range, `g = 9.81` m/s².
    pub fn new(spectrum: Spectrum<T>, direction: T) -> Self {
        Self {
            spectrum,
            direction,
            spreading: None,
            sampling: DirectionSampling::Random,
            frequencies: 100,
            range: None,
            depth: T::from_subset(&f64::INFINITY),
            g: cst(9.81),
        }
    }
    /// With `n` frequency bands.
    pub fn frequencies(mut self, n: usize) -> Self {
        self.frequencies = n;
        self
    }
    /// Short-crested with the spreading `d` and the direction sampling `sampling`.
    pub fn spreading(mut self, d: Spreading<T>, sampling: DirectionSampling) -> Self {
        self.spreading = Some(d);
        self.sampling = sampling;
        self
    }
    /// With the frequency range `[lo, hi]` (rad/s).
    pub fn range(mut self, lo: T, hi: T) -> Self {
        self.range = Some((lo, hi));
        self
    }
    /// In water of depth `h` (m; `+∞` deep).
    pub fn depth(mut self, h: T) -> Self {
        self.depth = h;
        self
    }
    /// With the acceleration of gravity `g` (m/s²).
    pub fn gravity(mut self, g: T) -> Self {
        self.g = g;
        self
    }

    /// The number of harmonics the realisation has: `n`, or `n m` for [`DirectionSampling::Grid`].
    pub fn component_count(&self) -> usize {
        match (self.spreading, self.sampling) {
            (Some(_), DirectionSampling::Grid(m)) => self.frequencies.saturating_mul(m),
            _ => self.frequencies,
        }
    }

    /// The frequency range the realisation uses (rad/s): [`Self::range`] checked, or the default
    /// `S(ω) ≥ 10⁻³ max S` found on a logarithmic scan of `[10⁻², 10²] ω_p` (4000 points)
    /// refined by 60 bisections at each end.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] (`"range"`) for a range that is not `0 ≤ lo < hi < ∞`.
    pub fn frequency_range(&self) -> Result<(T, T)> {
        if let Some((lo, hi)) = self.range {
            if !(lo.is_finite() && hi.is_finite() && lo >= T::zero() && hi > lo) {
                return Err(Error::OutOfRange {
                    name: "range",
                    value: to_f64(hi - lo),
                    expected: "0 <= lo < hi < inf (rad/s)",
                });
            }
            return Ok((lo, hi));
        }
        default_range(&self.spectrum, cst(DEFAULT_ENERGY_FRACTION))
    }

    fn validate(&self) -> Result<(T, T)> {
        if !self.direction.is_finite() {
            return Err(Error::NonFinite { name: "direction" });
        }
        positive("g", self.g)?;
        if self.depth.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return Err(Error::OutOfRange {
                name: "depth",
                value: to_f64(self.depth),
                expected: "> 0 m (or +inf for deep water)",
            });
        }
        if self.frequencies == 0 || self.frequencies > MAX_COMPONENTS {
            return Err(Error::OutOfRange {
                name: "frequencies",
                value: self.frequencies as f64,
                expected: "1 to 1e6",
            });
        }
        if let (Some(_), DirectionSampling::Grid(m)) = (self.spreading, self.sampling)
            && (m == 0 || self.component_count() > MAX_COMPONENTS)
        {
            return Err(Error::OutOfRange {
                name: "directions",
                value: m as f64,
                expected: ">= 1, and frequencies * directions <= 1e6",
            });
        }
        self.frequency_range()
    }

    /// Draws the realisation into `out` (length [`Self::component_count`]) with `rng`; no
    /// allocation, so usable without `std` (the components can live in a stack array).
    ///
    /// # Errors
    /// [`Error::Shape`] (`"out"`) for a wrong length; [`Error::NonFinite`] (`"direction"`),
    /// [`Error::OutOfRange`] (`"g"`, `"depth"`, `"frequencies"`, `"directions"`, `"range"`);
    /// the errors of [`wave_number`](super::wave_number).
    pub fn fill(&self, rng: &mut Rng, out: &mut [SeaComponent<T>]) -> Result<()> {
        let (lo, hi) = self.validate()?;
        let count = self.component_count();
        if out.len() != count {
            return Err(Error::Shape {
                name: "out",
                expected: count,
                got: out.len(),
            });
        }
        let n = self.frequencies;
        let dw = (hi - lo) / cst(n as f64);
        let two = cst::<T>(2.0);
        let table = match (self.spreading, self.sampling) {
            (Some(d), DirectionSampling::Random) => Some(CdfTable::new(&d)),
            _ => None,
        };
        let per = match (self.spreading, self.sampling) {
            (Some(_), DirectionSampling::Grid(m)) => m,
            _ => 1,
        };
        for (idx, slot) in out.iter_mut().enumerate() {
            let (i, j) = (idx / per, idx % per);
            let omega = lo + (cst::<T>(i as f64) + rng.uniform::<T>()) * dw;
            let s = self.spectrum.density(omega)?;
            let (beta, energy) = match (self.spreading, &table) {
                (None, _) => (self.direction, two * s * dw),
                (Some(_), Some(tab)) => (
                    self.direction + tab.sample(rng.uniform::<T>()),
                    two * s * dw,
                ),
                (Some(d), None) => {
                    let (a, b) = support(&d);
                    let dmu = (b - a) / cst(per as f64);
                    let mu = a + (cst::<T>(j as f64) + rng.uniform::<T>()) * dmu;
                    (self.direction + mu, two * s * dw * d.density(mu)? * dmu)
                }
            };
            let phase = T::two_pi() * rng.uniform::<T>();
            let wave = RegularWave::new(energy.sqrt(), omega, beta, phase, self.depth, self.g)?;
            *slot = SeaComponent::from_wave(&wave, self.g);
        }
        Ok(())
    }

    /// The realisation drawn with `rng`, owned (needs `alloc`).
    ///
    /// # Errors
    /// As [`Self::fill`].
    #[cfg(feature = "alloc")]
    pub fn build(&self, rng: &mut Rng) -> Result<Sea<T>> {
        self.validate()?;
        let mut c = alloc::vec![SeaComponent::still(); self.component_count()];
        self.fill(rng, &mut c)?;
        Ok(Sea { components: c })
    }
}

/// The support `[a, b]` of a spreading function (rad from the main direction).
fn support<T: Real>(d: &Spreading<T>) -> (T, T) {
    match d.kind() {
        SpreadingKind::CosN => (-T::frac_pi_2(), T::frac_pi_2()),
        _ => (-T::pi(), T::pi()),
    }
}

/// The cumulative distribution of a spreading function on [`DIRECTION_TABLE`] cells
/// (trapezoid rule, normalised to end at exactly 1), inverted by bisection and linear
/// interpolation inside a cell (exact for the piecewise-linear CDF).
struct CdfTable<T: Real> {
    start: T,
    width: T,
    cdf: [T; DIRECTION_TABLE + 1],
}

impl<T: Real> CdfTable<T> {
    fn new(d: &Spreading<T>) -> Self {
        let (a, b) = support(d);
        let width = (b - a) / cst(DIRECTION_TABLE as f64);
        let mut cdf = [T::zero(); DIRECTION_TABLE + 1];
        let dens = |i: usize| d.density(a + width * cst(i as f64)).unwrap_or(T::zero());
        let mut prev = dens(0);
        for i in 1..=DIRECTION_TABLE {
            let next = dens(i);
            cdf[i] = cdf[i - 1] + (prev + next) * width / cst(2.0);
            prev = next;
        }
        let total = cdf[DIRECTION_TABLE];
        for c in cdf.iter_mut() {
            *c /= total;
        }
        Self {
            start: a,
            width,
            cdf,
        }
    }

    /// The angle `μ` (rad from the main direction) with `F(μ) = u`.
    fn sample(&self, u: T) -> T {
        let (mut lo, mut hi) = (0usize, DIRECTION_TABLE);
        // Bisection: cdf[lo] ≤ u < cdf[hi]; log2(512) = 9 steps.
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.cdf[mid] <= u {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (c0, c1) = (self.cdf[lo], self.cdf[hi]);
        let frac = if c1 > c0 {
            (u - c0) / (c1 - c0)
        } else {
            T::zero()
        };
        self.start + (cst::<T>(lo as f64) + frac) * self.width
    }
}

/// The default range where `S ≥ fraction · max S` (see [`SeaSpec::frequency_range`]).
fn default_range<T: Real>(s: &Spectrum<T>, fraction: T) -> Result<(T, T)> {
    const SCAN: usize = 4000;
    let wp = s.peak_frequency();
    let (l0, l1) = (cst::<T>(1e-2).ln(), cst::<T>(1e2).ln());
    let at = |i: usize| wp * (l0 + (l1 - l0) * cst(i as f64) / cst(SCAN as f64)).exp();
    let mut smax = T::zero();
    for i in 0..=SCAN {
        let v = s.density(at(i))?;
        if v > smax {
            smax = v;
        }
    }
    let level = fraction * smax;
    let above = |w: T| s.density(w).map(|v| v >= level);
    let (mut first, mut last) = (None, None);
    for i in 0..=SCAN {
        if above(at(i))? {
            if first.is_none() {
                first = Some(i);
            }
            last = Some(i);
        }
    }
    let (Some(f), Some(l)) = (first, last) else {
        return Err(Error::Infeasible {
            name: "spectrum",
            reason: "the spectrum is zero everywhere on [1e-2, 1e2] omega_p",
        });
    };
    // Bisect each crossing between the scan points either side of it.
    let bisect = |mut below: T, mut over: T| -> Result<T> {
        for _ in 0..60 {
            let mid = (below + over) / cst(2.0);
            if above(mid)? {
                over = mid;
            } else {
                below = mid;
            }
        }
        Ok(over)
    };
    let lo = if f == 0 {
        at(0)
    } else {
        bisect(at(f - 1), at(f))?
    };
    let hi = if l == SCAN {
        at(SCAN)
    } else {
        bisect(at(l + 1), at(l))?
    };
    Ok((lo, hi))
}

/// One harmonic of a sea, with everything the evaluation needs precomputed: the formulas are
/// [`RegularWave`]'s (and agree with it to rounding), arranged so that a call costs one
/// `sin_cos` and one (deep) or two (finite depth) `exp`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaComponent<T: Real = f64> {
    /// `k cos β` (rad/m).
    pub kx: T,
    /// `k sin β` (rad/m).
    pub ky: T,
    /// `ω` (rad/s).
    pub omega: T,
    /// `φ` (rad).
    pub phase: T,
    /// `a` (m).
    pub amplitude: T,
    /// `k` (rad/m).
    pub k: T,
    /// `(cos β, sin β)`.
    pub dir: (T, T),
    /// `ω a` (m/s).
    pub wa: T,
    /// `ω² a` (m/s²).
    pub w2a: T,
    /// `g a` (m²/s²), `= ω² a/(k tanh kh)`.
    pub ga: T,
    /// `h` (m, `+∞` deep).
    pub depth: T,
    /// `e^{−2kh}` (0 deep).
    pub whole: T,
}

impl<T: Real> SeaComponent<T> {
    /// A component of zero amplitude (a placeholder for buffers).
    pub fn still() -> Self {
        Self {
            kx: T::zero(),
            ky: T::zero(),
            omega: T::zero(),
            phase: T::zero(),
            amplitude: T::zero(),
            k: T::zero(),
            dir: (T::one(), T::zero()),
            wa: T::zero(),
            w2a: T::zero(),
            ga: T::zero(),
            depth: T::from_subset(&f64::INFINITY),
            whole: T::zero(),
        }
    }

    /// The component of the regular wave `w` (`g` in m/s², the one `w` was built with).
    pub fn from_wave(w: &RegularWave<T>, g: T) -> Self {
        let k = w.wave_number();
        let beta = w.direction();
        let (s, c) = beta.sin_cos();
        let a = w.amplitude();
        let om = w.omega();
        let finite = w.depth().is_finite();
        Self {
            kx: k * c,
            ky: k * s,
            omega: om,
            phase: w.phase(),
            amplitude: a,
            k,
            dir: (c, s),
            wa: om * a,
            w2a: om * om * a,
            ga: g * a,
            depth: w.depth(),
            whole: if finite {
                (-cst::<T>(2.0) * k * w.depth()).exp()
            } else {
                T::zero()
            },
        }
    }

    /// The same wave as a [`RegularWave`].
    ///
    /// # Errors
    /// As [`RegularWave::new`] (not for a component made by [`SeaSpec::fill`]).
    pub fn to_wave(&self, g: T) -> Result<RegularWave<T>> {
        RegularWave::new(
            self.amplitude,
            self.omega,
            self.dir.1.atan2(self.dir.0),
            self.phase,
            self.depth,
            g,
        )
    }

    /// The phase `θ` (rad).
    #[inline(always)]
    fn theta(&self, t: T, x: T, y: T) -> T {
        self.kx * x + self.ky * y - self.omega * t + self.phase
    }
}

/// `(sin θ, cos θ)` without a library call: Cody–Waite reduction by `π/2` in three parts
/// (fdlibm's `pio2_1`, `pio2_2`, `pio2_3`; exact for `|θ| < 2²⁰ π/2`, beyond it the error stays
/// at the `|θ| 2⁻⁵³` that `θ = k·x − ω t + φ` carries anyway) and fdlibm's `__kernel_sin` /
/// `__kernel_cos` minimax polynomials on `[−π/4, π/4]` (Sun Microsystems, fdlibm 5.3; below 1
/// ulp there), then the quadrant. About twice as fast as the two calls `sin`, `cos`; checked
/// against them in the tests to a few ulp.
///
/// The constants are fdlibm's (`e_rem_pio2.c`, `k_sin.c`, `k_cos.c`), under its notice:
/// "Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunSoft, a
/// Sun Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
/// software is freely granted, provided that this notice is preserved."
#[inline(always)]
#[allow(clippy::excessive_precision)] // fdlibm's constants, digit for digit
fn sin_cos_fast<T: Real>(x: T) -> (T, T) {
    const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
    const PIO2_2: f64 = 6.077_100_506_303_965_976_6e-11;
    const PIO2_3: f64 = 2.022_266_248_711_166_455_8e-21;
    const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_22e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_97e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_07e-9;
    const C6: f64 = -1.135_964_755_778_819_482_94e-11;
    let q = (x * cst::<T>(core::f64::consts::FRAC_2_PI)).round();
    let r = x
        - q * cst::<T>(PIO2_1)
        - q * cst::<T>(PIO2_2)
        - q * cst::<T>(PIO2_3)
        - q * cst::<T>(PIO2_3T);
    let z = r * r;
    let s = r + r
        * z
        * (cst::<T>(S1)
            + z * (cst::<T>(S2)
                + z * (cst::<T>(S3) + z * (cst::<T>(S4) + z * (cst::<T>(S5) + z * cst::<T>(S6))))));
    let half = cst::<T>(0.5);
    let hz = half * z;
    let w = T::one() - hz;
    let poly = z
        * z
        * (cst::<T>(C1)
            + z * (cst::<T>(C2)
                + z * (cst::<T>(C3) + z * (cst::<T>(C4) + z * (cst::<T>(C5) + z * cst::<T>(C6))))));
    let c = w + (((T::one() - w) - hz) + poly);
    // Quadrant q mod 4 ∈ {0, 1, 2, 3}.
    let four = cst::<T>(4.0);
    let m = q - four * (q / four).floor();
    if m < half {
        (s, c)
    } else if m < cst(1.5) {
        (c, -s)
    } else if m < cst(2.5) {
        (-s, -c)
    } else {
        (-c, s)
    }
}

/// `Σ aᵢ cos θᵢ` (m) over `components`.
#[inline]
pub fn elevation_of<T: Real>(components: &[SeaComponent<T>], t: T, x: T, y: T) -> T {
    let mut z = T::zero();
    for c in components {
        z += c.amplitude * sin_cos_fast(c.theta(t, x, y)).1;
    }
    z
}

/// The summed kinematics of `components` at `p = [x, y, z]` (m, `{n}`, `z` down) at `t` (s);
/// the depth clamp of [`field`](super::field) (`z < 0` → 0, `z > h` → h) applies.
#[inline]
pub fn kinematics_of<T: Real>(
    components: &[SeaComponent<T>],
    t: T,
    p: &Vector3<T>,
) -> WaveKinematics<T> {
    let zero = T::zero();
    let one = T::one();
    let two = cst::<T>(2.0);
    let z = if p.z > zero { p.z } else { zero };
    let (mut el, mut uh_x, mut uh_y, mut w) = (zero, zero, zero, zero);
    let (mut ax, mut ay, mut az, mut pd) = (zero, zero, zero, zero);
    for c in components {
        let (s_th, c_th) = sin_cos_fast(c.theta(t, p.x, p.y));
        let (f_c, f_s, f_p) = if c.k == zero {
            (zero, zero, one)
        } else if c.depth.is_finite() {
            let zc = if z < c.depth { z } else { c.depth };
            let decay = (-c.k * zc).exp();
            let bottom = (-two * c.k * (c.depth - zc)).exp();
            (
                decay * (one + bottom) / (one - c.whole),
                decay * (one - bottom) / (one - c.whole),
                decay * (one + bottom) / (one + c.whole),
            )
        } else {
            let decay = (-c.k * z).exp();
            (decay, decay, decay)
        };
        let u_h = c.wa * f_c * c_th;
        let a_h = c.w2a * f_c * s_th;
        el += c.amplitude * c_th;
        uh_x += u_h * c.dir.0;
        uh_y += u_h * c.dir.1;
        w -= c.wa * f_s * s_th;
        ax += a_h * c.dir.0;
        ay += a_h * c.dir.1;
        az += c.w2a * f_s * c_th;
        pd += c.ga * f_p * c_th;
    }
    WaveKinematics {
        elevation: el,
        velocity: Vector3::new(uh_x, uh_y, w),
        acceleration: Vector3::new(ax, ay, az),
        dynamic_pressure: pd,
    }
}

/// The variance `Σ aᵢ²/2` (m²) of the elevation of `components` (the realisation's `m₀`).
pub fn variance_of<T: Real>(components: &[SeaComponent<T>]) -> T {
    components
        .iter()
        .fold(T::zero(), |s, c| s + c.amplitude * c.amplitude)
        / cst(2.0)
}

/// A sea over a borrowed slice of components — the `no_std`, allocation-free form of [`Sea`].
///
/// # Example
/// ```
/// use marine_core::random::Rng;
/// use marine_core::waves::{SeaComponent, SeaSpec, SeaView, Spectrum, WaveField};
/// let spec = SeaSpec::new(Spectrum::<f64>::jonswap(2.0, 0.9, 3.3).unwrap(), 0.0).frequencies(32);
/// let mut buf = [SeaComponent::still(); 32];          // on the stack
/// spec.fill(&mut Rng::new(9), &mut buf).unwrap();
/// let sea = SeaView::new(&buf);
/// let k = sea.kinematics(5.0, &nalgebra::Vector3::new(0.0, 0.0, 1.0));
/// assert_eq!(k.elevation, sea.elevation(5.0, 0.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct SeaView<'a, T: Real = f64> {
    components: &'a [SeaComponent<T>],
}

impl<'a, T: Real> SeaView<'a, T> {
    /// A view of `components`.
    pub fn new(components: &'a [SeaComponent<T>]) -> Self {
        Self { components }
    }
    /// The components.
    pub fn components(&self) -> &'a [SeaComponent<T>] {
        self.components
    }
}

impl<T: Real> WaveField<T> for SeaView<'_, T> {
    #[inline]
    fn elevation(&self, t: T, x: T, y: T) -> T {
        elevation_of(self.components, t, x, y)
    }
    #[inline]
    fn kinematics(&self, t: T, p: &Vector3<T>) -> WaveKinematics<T> {
        kinematics_of(self.components, t, p)
    }
}

/// An owned sea-state realisation (needs `alloc`): made by [`SeaSpec::build`], evaluated
/// allocation-free through [`WaveField`].
#[cfg(feature = "alloc")]
#[derive(Debug, Clone, PartialEq)]
pub struct Sea<T: Real = f64> {
    components: Vec<SeaComponent<T>>,
}

#[cfg(feature = "alloc")]
impl<T: Real> Sea<T> {
    /// A sea of the given components.
    pub fn from_components(components: Vec<SeaComponent<T>>) -> Self {
        Self { components }
    }
    /// The components.
    pub fn components(&self) -> &[SeaComponent<T>] {
        &self.components
    }
    /// A borrowed view.
    pub fn view(&self) -> SeaView<'_, T> {
        SeaView::new(&self.components)
    }
    /// The realisation's elevation variance `m₀ = Σ aᵢ²/2` (m²).
    pub fn variance(&self) -> T {
        variance_of(&self.components)
    }
    /// The realisation's significant height `4 √m₀` (m).
    pub fn significant_height(&self) -> T {
        cst::<T>(4.0) * self.variance().sqrt()
    }
}

#[cfg(feature = "alloc")]
impl<T: Real> WaveField<T> for Sea<T> {
    #[inline]
    fn elevation(&self, t: T, x: T, y: T) -> T {
        elevation_of(&self.components, t, x, y)
    }
    #[inline]
    fn kinematics(&self, t: T, p: &Vector3<T>) -> WaveKinematics<T> {
        kinematics_of(&self.components, t, p)
    }
}

#[cfg(test)]
mod kernel_tests {
    use super::sin_cos_fast;

    /// Against `std`'s `sin`, `cos` over phases a sea meets (|θ| up to 10⁷ rad).
    #[test]
    fn fast_sin_cos_agrees_with_std() {
        let mut worst = 0.0f64;
        let mut x: f64 = -3.0e3;
        for i in 0..400_000 {
            let (s, c) = sin_cos_fast(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
            x += 0.015 + 1e-9 * i as f64;
        }
        assert!(worst < 4.0 * f64::EPSILON, "{worst:e}");
        for &x in &[1e5f64, 1.234e6, 9.9e6, -7.7e6, 0.0, -0.0, 1e-300] {
            let (s, c) = sin_cos_fast(x);
            assert!((s - x.sin()).abs() < 1e-15 * x.abs().max(1.0), "{x}");
            assert!((c - x.cos()).abs() < 1e-15 * x.abs().max(1.0), "{x}");
        }
        let (s, c) = sin_cos_fast(1.3f32);
        assert!((s - 1.3f32.sin()).abs() < 4e-7 && (c - 1.3f32.cos()).abs() < 4e-7);
    }
}
