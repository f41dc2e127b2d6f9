//! Fossen's linear wave-response model: a second-order filter driven by white noise whose
//! output has (approximately) the spectrum of the sea, its fit to a spectrum, its exact
//! discrete-time simulation, and the wave-frequency motion `η_WF` of a vessel built from it
//! (Fossen 2021, §10.2.4 "linear state-space models" and §10.4 `η = η_LF + η_WF`; Fossen 1994,
//! *Guidance and Control of Ocean Vehicles*, §3.2; MSS `mssExamples/exLinspec.m`).
//!
//! ```text
//! h(s) = K_w s / (s² + 2 λ ω₀ s + ω₀²),      K_w = 2 λ ω₀ σ_w,   σ_w = √(max S)
//!
//! ẋ_w = A_w x_w + E_w w,   y = C_w x_w,   A_w = [0 1; −ω₀² −2λω₀],   E_w = [0; K_w],   C_w = [0 1]
//!
//! |h(jω)|² = 4 (λ ω₀ σ_w)² ω² / ((ω₀² − ω²)² + 4 (λ ω₀ ω)²)       (peak σ_w² at ω = ω₀)
//! ```
//!
//! **White-noise scaling.** `w` is zero-mean Gaussian white noise with `E[w(t) w(s)] = π δ(t−s)`,
//! which makes the *one-sided* spectrum of `y` (in the convention of [`Spectrum`],
//! `∫₀^∞ S dω = m₀`) equal to `|h(jω)|²`. The stationary variance is then
//! `E[y²] = ∫₀^∞ |h(jω)|² dω = π K_w²/(4 λ ω₀) = π λ ω₀ σ_w²` ([`WaveResponse::variance`]).
//! (Fossen writes "unit-power white noise" and compares `|h(jω)|²` with `S(ω)` directly; the
//! factor π is what makes that comparison hold for the variance.)
//!
//! **Discretisation** (exact for a zero-order-hold sample of the continuous process; no
//! approximation in the step `Δt`): `x_{k+1} = Φ x_k + L ξ_k`, `ξ_k ~ N(0, I₂)`, with
//! `Φ = e^{A_w Δt}` in closed form and `L Lᵀ = Q_d = ∫₀^Δt e^{A_w τ} E_w π E_wᵀ e^{A_wᵀ τ} dτ
//! = P_∞ − Φ P_∞ Φᵀ` (the stationary covariance `P_∞ = diag(P₂₂/ω₀², P₂₂)`,
//! `P₂₂ = π K_w²/(4λω₀)`, solves `A P + P Aᵀ + π E Eᵀ = 0`). A record sampled at any `Δt` has
//! exactly the continuous process's statistics at the sample times.
//!
//! **Fit** ([`WaveResponse::fit`]): `ω₀ = ω_p` of the spectrum, `σ_w² = max S` on the grid,
//! and `λ ∈ [10⁻⁴, 1]` minimising `Σ (|h(jωᵢ)|² − S(ωᵢ))²` on `ωᵢ = i·3.75 ω₀/300`,
//! `i = 0…300` — for `ω₀ = 0.8` rad/s exactly the grid `0:0.01:3` of MSS's `exLinspec` (which
//! uses `lsqcurvefit`) —: a scan of 200 values then golden-section search (100 steps).

use nalgebra::{Matrix2, Vector2, Vector6};

use crate::error::{Error, Result, positive};
use crate::random::Rng;
use crate::real::{Real, cst};

use super::spectra::Spectrum;

/// The number of points of the fitting grid of [`WaveResponse::fit`].
pub const FIT_POINTS: usize = 301;

/// The upper end of the fitting grid in units of `ω₀` (MSS `exLinspec`: 3 rad/s for
/// `ω₀ = 0.8` rad/s).
pub const FIT_RANGE: f64 = 3.75;

/// Fossen's linear wave-response model `h(s) = K_w s/(s² + 2λω₀s + ω₀²)` (module docs).
///
/// # Example
/// ```
/// use marine_core::waves::{Spectrum, WaveResponse};
/// let s = Spectrum::<f64>::jonswap(3.0, 0.8, 3.3).unwrap();
/// let m = WaveResponse::fit(&s).unwrap();
/// assert!(m.lambda() > 0.05 && m.lambda() < 0.2);                      // λ ≈ 0.1 (Fossen)
/// let peak = s.density(0.8).unwrap();
/// assert!((m.magnitude_squared(0.8) / peak - 1.0).abs() < 1e-12);       // |h(jω₀)|² = σ_w²
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveResponse<T: Real = f64> {
    omega0: T,
    lambda: T,
    sigma: T,
}

impl<T: Real> WaveResponse<T> {
    /// The model with peak frequency `ω₀` (rad/s), relative damping `λ` (–) and intensity
    /// `σ_w` (m·s^½, `σ_w² = |h(jω₀)|²` in m²·s), all `> 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] naming `"omega0"`, `"lambda"` or `"sigma"`.
    pub fn new(omega0: T, lambda: T, sigma: T) -> Result<Self> {
        Ok(Self {
            omega0: positive("omega0", omega0)?,
            lambda: positive("lambda", lambda)?,
            sigma: positive("sigma", sigma)?,
        })
    }

    /// The model fitted to `spectrum` (module docs: `ω₀ = ω_p`, `σ_w² = max S`, `λ` by least
    /// squares on the grid `0 … 3.75 ω₀`).
    ///
    /// # Errors
    /// [`Error::Infeasible`] (`"spectrum"`) if the spectrum is zero on the grid.
    pub fn fit(spectrum: &Spectrum<T>) -> Result<Self> {
        let w0 = spectrum.peak_frequency();
        Self::fit_with(spectrum, w0, cst::<T>(FIT_RANGE) * w0)
    }

    /// As [`Self::fit`] with a given `ω₀` (rad/s) on the grid `ωᵢ = i ω_max/300`, `i = 0…300`
    /// (rad/s). MSS `exLinspec` is `fit_with(S, 0.8, 3.0)` (it takes `ω₀` to be the spectrum's
    /// parameter, which for the ITTC forms with rounded constants is 10⁻⁴ off the true peak).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] (`"omega0"`, `"omega_max"`); [`Error::Infeasible`] (`"spectrum"`).
    pub fn fit_with(spectrum: &Spectrum<T>, omega0: T, omega_max: T) -> Result<Self> {
        let omega0 = positive("omega0", omega0)?;
        let omega_max = positive("omega_max", omega_max)?;
        let mut w = [T::zero(); FIT_POINTS];
        let mut s = [T::zero(); FIT_POINTS];
        let mut smax = T::zero();
        for i in 0..FIT_POINTS {
            w[i] = omega_max * cst(i as f64) / cst((FIT_POINTS - 1) as f64);
            s[i] = spectrum.density(w[i])?;
            if s[i] > smax {
                smax = s[i];
            }
        }
        if smax <= T::zero() {
            return Err(Error::Infeasible {
                name: "spectrum",
                reason: "the spectrum is zero on the fitting grid",
            });
        }
        let sigma = smax.sqrt();
        let cost = |lambda: T| {
            let m = Self {
                omega0,
                lambda,
                sigma,
            };
            let mut c = T::zero();
            for i in 0..FIT_POINTS {
                let r = m.magnitude_squared(w[i]) - s[i];
                c += r * r;
            }
            c
        };
        // Coarse scan on [1e-4, 1], then golden section in the bracket around the best value.
        const SCAN: usize = 200;
        let (lo, hi) = (cst::<T>(1e-4), T::one());
        let at = |i: usize| lo + (hi - lo) * cst(i as f64) / cst(SCAN as f64);
        let mut best = 0;
        let mut best_c = cost(at(0));
        for i in 1..=SCAN {
            let c = cost(at(i));
            if c < best_c {
                best = i;
                best_c = c;
            }
        }
        let mut a = at(best.saturating_sub(1));
        let mut b = at((best + 1).min(SCAN));
        let r = cst::<T>(0.618_033_988_749_894_8);
        let mut x1 = b - r * (b - a);
        let mut x2 = a + r * (b - a);
        let (mut f1, mut f2) = (cost(x1), cost(x2));
        for _ in 0..100 {
            if f1 < f2 {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - r * (b - a);
                f1 = cost(x1);
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + r * (b - a);
                f2 = cost(x2);
            }
        }
        Self::new(omega0, (a + b) / cst(2.0), sigma)
    }

    /// The peak frequency `ω₀` (rad/s).
    pub fn omega0(&self) -> T {
        self.omega0
    }
    /// The relative damping `λ` (–).
    pub fn lambda(&self) -> T {
        self.lambda
    }
    /// The intensity `σ_w` (m·s^½).
    pub fn sigma(&self) -> T {
        self.sigma
    }
    /// The gain `K_w = 2 λ ω₀ σ_w`.
    pub fn gain(&self) -> T {
        cst::<T>(2.0) * self.lambda * self.omega0 * self.sigma
    }

    /// `|h(jω)|²` (m²·s) at `ω` (rad/s): the model's one-sided output spectrum.
    pub fn magnitude_squared(&self, omega: T) -> T {
        let k = self.gain();
        let w2 = omega * omega;
        let d = self.omega0 * self.omega0 - w2;
        let c = cst::<T>(2.0) * self.lambda * self.omega0 * omega;
        k * k * w2 / (d * d + c * c)
    }

    /// `(A_w, E_w)` of `ẋ_w = A_w x_w + E_w w` (`C_w = [0 1]`).
    pub fn state_space(&self) -> (Matrix2<T>, Vector2<T>) {
        let w0 = self.omega0;
        (
            Matrix2::new(
                T::zero(),
                T::one(),
                -w0 * w0,
                -cst::<T>(2.0) * self.lambda * w0,
            ),
            Vector2::new(T::zero(), self.gain()),
        )
    }

    /// The stationary variance of the output, `E[y²] = ∫₀^∞ |h(jω)|² dω = π λ ω₀ σ_w²` (m²).
    pub fn variance(&self) -> T {
        T::pi() * self.lambda * self.omega0 * self.sigma * self.sigma
    }

    /// The stationary state covariance `P_∞ = diag(E[y²]/ω₀², E[y²])`.
    pub fn stationary_covariance(&self) -> Matrix2<T> {
        let v = self.variance();
        Matrix2::new(v / (self.omega0 * self.omega0), T::zero(), T::zero(), v)
    }

    /// `Φ = e^{A_w Δt}` in closed form (`a = λω₀`, `ω_d² = ω₀² − a²`; `cos`/`sin` for `λ < 1`,
    /// `cosh`/`sinh` for `λ > 1`, the limit for `λ = 1`).
    pub fn transition(&self, dt: T) -> Matrix2<T> {
        let a = self.lambda * self.omega0;
        let w0sq = self.omega0 * self.omega0;
        let d = w0sq - a * a;
        let (c, s) = if d > T::zero() {
            let wd = d.sqrt();
            let (sn, cs) = (wd * dt).sin_cos();
            (cs, sn / wd)
        } else if d < T::zero() {
            let wd = (-d).sqrt();
            ((wd * dt).cosh(), (wd * dt).sinh() / wd)
        } else {
            (T::one(), dt)
        };
        let e = (-a * dt).exp();
        Matrix2::new(e * (c + a * s), e * s, -e * w0sq * s, e * (c - a * s))
    }

    /// The exact discrete-time model for the sample interval `Δt` (s) (module docs).
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] (`"dt"`); [`Error::NotPositiveDefinite`]
    /// (`"Q_d"`) if `Δt` is so small that `P_∞ − Φ P_∞ Φᵀ` loses all precision (not for `f64`
    /// at `Δt ≥ 10⁻⁶ /ω₀`).
    pub fn discretize(&self, dt: T) -> Result<DiscreteWaveResponse<T>> {
        let dt = positive("dt", dt)?;
        let phi = self.transition(dt);
        let p = self.stationary_covariance();
        let q = p - phi * p * phi.transpose();
        let q12 = (q[(0, 1)] + q[(1, 0)]) / cst(2.0);
        if q[(0, 0)].partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return Err(Error::NotPositiveDefinite { name: "Q_d" });
        }
        let l11 = q[(0, 0)].sqrt();
        let l21 = q12 / l11;
        let r = q[(1, 1)] - l21 * l21;
        if r.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return Err(Error::NotPositiveDefinite { name: "Q_d" });
        }
        Ok(DiscreteWaveResponse {
            model: *self,
            dt,
            phi,
            chol: Matrix2::new(l11, T::zero(), l21, r.sqrt()),
        })
    }
}

/// The exact discrete-time form of a [`WaveResponse`] for one sample interval: `x_{k+1} =
/// Φ x_k + L ξ_k`, `y_k = [0 1] x_k`, `ξ_k ~ N(0, I₂)` from [`Rng::standard_normal`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiscreteWaveResponse<T: Real = f64> {
    model: WaveResponse<T>,
    dt: T,
    phi: Matrix2<T>,
    chol: Matrix2<T>,
}

impl<T: Real> DiscreteWaveResponse<T> {
    /// The continuous model.
    pub fn model(&self) -> &WaveResponse<T> {
        &self.model
    }
    /// The sample interval `Δt` (s).
    pub fn dt(&self) -> T {
        self.dt
    }
    /// `Φ = e^{A_w Δt}`.
    pub fn transition(&self) -> Matrix2<T> {
        self.phi
    }
    /// `Q_d = L Lᵀ`, the covariance of the noise added per step.
    pub fn noise_covariance(&self) -> Matrix2<T> {
        self.chol * self.chol.transpose()
    }

    /// The state one interval later, drawing two standard normals from `rng`.
    #[inline]
    pub fn step(&self, x: &Vector2<T>, rng: &mut Rng) -> Vector2<T> {
        let xi = Vector2::new(rng.standard_normal::<T>(), rng.standard_normal::<T>());
        self.phi * x + self.chol * xi
    }

    /// A state drawn from the stationary distribution `N(0, P_∞)` (a start without transient).
    pub fn stationary_state(&self, rng: &mut Rng) -> Vector2<T> {
        let p = self.model.stationary_covariance();
        Vector2::new(
            p[(0, 0)].sqrt() * rng.standard_normal::<T>(),
            p[(1, 1)].sqrt() * rng.standard_normal::<T>(),
        )
    }

    /// The output `y = x₂` (m).
    #[inline]
    pub fn output(x: &Vector2<T>) -> T {
        x.y
    }

    /// Fills `out` with a record `y₀, y₁, …` from the state `x` (advanced in place).
    pub fn record(&self, x: &mut Vector2<T>, rng: &mut Rng, out: &mut [T]) {
        for y in out.iter_mut() {
            *y = x.y;
            *x = self.step(x, rng);
        }
    }
}

/// The wave-frequency motion `η_WF` of a vessel (Fossen 2021, §10.4: `η = η_LF + η_WF`): one
/// [`WaveResponse`] per DOF `[x, y, z, φ, θ, ψ]`, each driven by its own white noise, scaled by
/// a gain per DOF (m/m for surge, sway, heave; rad/m for roll, pitch, yaw — the order of
/// magnitude of the motion RAO near the peak; 0 switches a DOF off):
///
/// ```text
/// η_WF,i = gᵢ yᵢ,   yᵢ = C_w x_w,i,   x_w,i(k+1) = Φᵢ x_w,i(k) + Lᵢ ξᵢ(k)
/// ```
///
/// A simulation adds `η_WF` to the low-frequency pose it integrates (the wave-frequency motion
/// does not feed back into the maneuvering model, which is the point of the separation).
/// Random numbers: two normals per DOF per step, in DOF order, always drawn (so a gain of zero
/// does not shift the other DOFs' noise).
///
/// # Example
/// ```
/// use marine_core::random::Rng;
/// use marine_core::waves::{Spectrum, WaveFrequencyMotion, WaveResponse};
/// let m = WaveResponse::fit(&Spectrum::<f64>::jonswap(2.0, 0.8, 3.3).unwrap()).unwrap();
/// // Heave 1 m/m, roll 0.05 rad/m, pitch 0.02 rad/m; sampled at 0.1 s.
/// let mut wf = WaveFrequencyMotion::uniform(m, [0.0, 0.0, 1.0, 0.05, 0.02, 0.0], 0.1).unwrap();
/// let mut rng = Rng::new(3);
/// let eta_wf = wf.step(&mut rng);
/// assert_eq!(eta_wf[0], 0.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WaveFrequencyMotion<T: Real = f64> {
    models: [DiscreteWaveResponse<T>; 6],
    gains: [T; 6],
    states: [Vector2<T>; 6],
}

impl<T: Real> WaveFrequencyMotion<T> {
    /// One model per DOF, the gains, and the sample interval `Δt` (s); the states start at 0.
    ///
    /// # Errors
    /// [`Error::NonFinite`] (`"gains"`); the errors of [`WaveResponse::discretize`].
    pub fn new(models: [WaveResponse<T>; 6], gains: [T; 6], dt: T) -> Result<Self> {
        if gains.iter().any(|g| !g.is_finite()) {
            return Err(Error::NonFinite { name: "gains" });
        }
        let d0 = models[0].discretize(dt)?;
        let mut d = [d0; 6];
        for (slot, m) in d.iter_mut().zip(models.iter()).skip(1) {
            *slot = m.discretize(dt)?;
        }
        Ok(Self {
            models: d,
            gains,
            states: [Vector2::zeros(); 6],
        })
    }

    /// The same model in every DOF (each with its own noise).
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn uniform(model: WaveResponse<T>, gains: [T; 6], dt: T) -> Result<Self> {
        Self::new([model; 6], gains, dt)
    }

    /// The gains `gᵢ`.
    pub fn gains(&self) -> [T; 6] {
        self.gains
    }
    /// The discrete model of DOF `i` (0–5).
    pub fn model(&self, i: usize) -> Option<&DiscreteWaveResponse<T>> {
        self.models.get(i)
    }
    /// The sample interval `Δt` (s).
    pub fn dt(&self) -> T {
        self.models[0].dt()
    }

    /// Restarts from the stationary distribution (no transient).
    pub fn reset_stationary(&mut self, rng: &mut Rng) {
        for (x, m) in self.states.iter_mut().zip(self.models.iter()) {
            *x = m.stationary_state(rng);
        }
    }

    /// Restarts from rest.
    pub fn reset(&mut self) {
        self.states = [Vector2::zeros(); 6];
    }

    /// The current `η_WF` (m, rad).
    pub fn eta(&self) -> Vector6<T> {
        Vector6::from_fn(|i, _| self.gains[i] * self.states[i].y)
    }

    /// Advances one interval `Δt` and returns the new `η_WF`.
    pub fn step(&mut self, rng: &mut Rng) -> Vector6<T> {
        for (x, m) in self.states.iter_mut().zip(self.models.iter()) {
            *x = m.step(x, rng);
        }
        self.eta()
    }
}
