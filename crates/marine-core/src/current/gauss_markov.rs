//! The first-order Gauss–Markov current (Fossen 2021, §10.3 "Ocean current forces and
//! moments"; Fossen 2011, §8.3).
//!
//! Fossen models a slowly varying current speed as
//!
//! ```text
//! V̇_c + μ V_c = w,    V_min ≤ V_c ≤ V_max
//! ```
//!
//! with `w` Gaussian white noise, `μ ≥ 0` (1/s) and a saturating element; the direction `β_c`
//! (and here also the vertical component `w_c`) by the same model. This module writes each of
//! them as one [`GaussMarkov`] process
//!
//! ```text
//! ẋ = −μ (x − x̄) + w,    E[w(t) w(s)] = σ² δ(t − s)
//! ```
//!
//! (σ² the white-noise intensity, in units of x² per second; the mean `x̄ = 0` is Fossen's
//! equation exactly, a non-zero `x̄` the same process about a mean current). For `μ > 0` the
//! unlimited process is stationary with
//!
//! ```text
//! Var x = σ² / (2μ),    E[(x(t) − x̄)(x(t + τ) − x̄)] = σ²/(2μ) · e^{−μ|τ|}
//! ```
//!
//! so its correlation time is `1/μ`; `μ = 0` is the random walk, `Var x(t) = σ² t`.
//!
//! **Discretisations** for a step `h` (s), with `n_k ~ N(0, 1)` from [`Rng`]:
//!
//! * [`Discretisation::Exact`], the exact transition of the linear SDE:
//!   `x_{k+1} = x̄ + e^{−μh} (x_k − x̄) + σ √((1 − e^{−2μh})/(2μ)) n_k`, whose one-step mean and
//!   variance are those of the continuous process for any `h` (for `μ = 0` the factor is `√h`;
//!   `1 − e^{−2μh}` is computed with `expm1`, so small `μh` loses no digits).
//! * [`Discretisation::Euler`], Fossen's algorithm: `x_{k+1} = x_k + h ẋ_k` with the white noise
//!   sampled as `w_k = σ n_k / √h` (Euler–Maruyama), i.e.
//!   `x_{k+1} = x_k − μh (x_k − x̄) + σ √h n_k`; it converges to the exact update as `h → 0`.
//!   (MSS's `SIMnpsauv.m` writes `Vc + 0.05 h randn`: that is this form with `σ = 0.05 √h`,
//!   an intensity that depends on the step; here σ is a property of the process.)
//!
//! **Saturation** ([`Limiter`]), applied to the proposed `x_{k+1}`:
//!
//! * [`Limiter::Reverse`] (the default) is Fossen's limiter: if `x_{k+1} > x_max` or
//!   `x_{k+1} < x_min`, the step is taken backwards, `x_{k+1} = x_k − (x_{k+1} − x_k)` (Fossen:
//!   `V_c(k+1) = V_c(k) − h V̇_c(k)`). Fossen's rule alone can still leave the interval when the
//!   increment is wider than the distance to the *other* limit; then (only then, an addition
//!   to Fossen) the value is clamped to the nearer limit, so the state never leaves
//!   `[x_min, x_max]`.
//! * [`Limiter::Clamp`]: `x_{k+1} = min(max(x_{k+1}, x_min), x_max)`. This is what MSS's
//!   scripts do (`SIMnpsauv.m`: `Vc = sat(Vc + 0.05 h randn, 1.0)`, a clamp to `±1`, with
//!   `μ = 0`); MSS has no Gauss–Markov current function of its own, so there are no MSS
//!   reference vectors here (its draws come from Octave's `randn` anyway).
//!
//! With limits, the stationary law is no longer Gaussian and the closed forms above hold only
//! while the limits are far (many `σ/√(2μ)`) from the mean.
//!
//! **Reproducibility.** One [`Rng`] per [`GaussMarkovCurrent`], drawing exactly three normals
//! per step (speed, direction, vertical, in this order, also for a process with `σ = 0`), so the
//! same seed and the same steps give the same record bit for bit. Nothing allocates; every
//! step is a fixed number of operations.

use crate::environment::Current;
use crate::error::{Error, Result};
use crate::random::Rng;
use crate::real::{Real, cst, to_f64};

/// How a [`GaussMarkov`] step is discretised (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Discretisation {
    /// The exact transition `x̄ + e^{−μh}(x − x̄) + σ √((1 − e^{−2μh})/(2μ)) n`.
    #[default]
    Exact,
    /// Fossen's Euler step `x + h(−μ(x − x̄)) + σ √h n` (Euler–Maruyama).
    Euler,
}

/// How a [`GaussMarkov`] step is kept within its limits (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Limiter {
    /// Fossen's limiter: a step that leaves `[x_min, x_max]` is taken backwards
    /// (`x_{k+1} = 2 x_k − x_{k+1}`), then clamped if that also leaves it.
    #[default]
    Reverse,
    /// Clamp the step to `[x_min, x_max]`.
    Clamp,
}

/// One first-order Gauss–Markov process `ẋ = −μ (x − x̄) + w` with limits
/// `x_min ≤ x ≤ x_max` (Fossen 2021, §10.3; see the [module](self) docs).
///
/// Units: `x` in the unit of the quantity (m/s for a speed, rad for a direction), `μ` in 1/s,
/// `σ` in unit/√s (the white noise `w` has intensity σ²: `E[w(t)w(s)] = σ² δ(t − s)`).
///
/// # Example
/// ```
/// use marine_core::current::GaussMarkov;
/// // Correlation time 100 s, stationary standard deviation 0.1 m/s about 0.5 m/s, within [0, 1].
/// let mu = 0.01;
/// let sigma = 0.1 * (2.0 * mu as f64).sqrt();
/// let p = GaussMarkov::new(mu, sigma, 0.5, 0.0, 1.0).unwrap();
/// assert!((p.stationary_variance() - 0.01).abs() < 1e-15);
/// assert!((p.correlation_time() - 100.0).abs() < 1e-12);
/// let x1 = p.step(0.5, 1.0, 0.3).unwrap(); // one exact step of 1 s with the normal draw 0.3
/// assert!((x1 - (0.5 + 0.1 * (1.0 - (-0.02f64).exp()).sqrt() * 0.3)).abs() < 1e-15);
/// ```
#[doc(alias = "Gauss-Markov")]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussMarkov<T: Real = f64> {
    mu: T,
    sigma: T,
    mean: T,
    min: T,
    max: T,
    limiter: Limiter,
    discretisation: Discretisation,
}

impl<T: Real> GaussMarkov<T> {
    /// A process with rate `mu = μ ≥ 0` (1/s), noise intensity `sigma = σ ≥ 0` (unit/√s), mean
    /// `mean = x̄` and limits `min ≤ max` (either may be infinite), with Fossen's limiter and
    /// the exact discretisation.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `mu`, `sigma` or `mean` (or a NaN limit),
    /// [`Error::OutOfRange`] for a negative `mu` or `sigma`, `min > max`, or a mean outside the
    /// limits.
    pub fn new(mu: T, sigma: T, mean: T, min: T, max: T) -> Result<Self> {
        non_negative("mu", mu)?;
        non_negative("sigma", sigma)?;
        if !mean.is_finite() {
            return Err(Error::NonFinite { name: "mean" });
        }
        // (Limits may be ±∞ but not NaN.)
        for (name, v) in [("min", min), ("max", max)] {
            if v.partial_cmp(&v).is_none() {
                return Err(Error::NonFinite { name });
            }
        }
        if min > max {
            return Err(Error::OutOfRange {
                name: "max",
                value: to_f64(max),
                expected: ">= min",
            });
        }
        if mean < min || mean > max {
            return Err(Error::OutOfRange {
                name: "mean",
                value: to_f64(mean),
                expected: "within [min, max]",
            });
        }
        Ok(Self {
            mu,
            sigma,
            mean,
            min,
            max,
            limiter: Limiter::Reverse,
            discretisation: Discretisation::Exact,
        })
    }

    /// A process that stays at `value` (`μ = σ = 0`, no limits): a constant component.
    pub fn constant(value: T) -> Result<Self> {
        Self::new(
            T::zero(),
            T::zero(),
            value,
            cst(f64::NEG_INFINITY),
            cst(f64::INFINITY),
        )
    }

    /// The same process with the limiter `limiter`.
    #[must_use]
    pub fn with_limiter(mut self, limiter: Limiter) -> Self {
        self.limiter = limiter;
        self
    }

    /// The same process with the discretisation `discretisation`.
    #[must_use]
    pub fn with_discretisation(mut self, discretisation: Discretisation) -> Self {
        self.discretisation = discretisation;
        self
    }

    /// μ (1/s).
    pub fn mu(&self) -> T {
        self.mu
    }
    /// σ (unit/√s).
    pub fn sigma(&self) -> T {
        self.sigma
    }
    /// The mean x̄.
    pub fn mean(&self) -> T {
        self.mean
    }
    /// The limits `(x_min, x_max)`.
    pub fn limits(&self) -> (T, T) {
        (self.min, self.max)
    }
    /// The limiter.
    pub fn limiter(&self) -> Limiter {
        self.limiter
    }
    /// The discretisation.
    pub fn discretisation(&self) -> Discretisation {
        self.discretisation
    }

    /// The stationary variance of the unlimited process, `σ²/(2μ)` (unit²); `+∞` for `μ = 0`
    /// (the random walk has none) unless `σ = 0`.
    pub fn stationary_variance(&self) -> T {
        if self.sigma == T::zero() {
            T::zero()
        } else {
            self.sigma * self.sigma / (self.mu + self.mu)
        }
    }

    /// The correlation time `1/μ` (s); `+∞` for `μ = 0`.
    pub fn correlation_time(&self) -> T {
        T::one() / self.mu
    }

    /// The stationary autocovariance `σ²/(2μ) e^{−μ|τ|}` (unit²) at lag `tau` (s).
    pub fn autocovariance(&self, tau: T) -> T {
        self.stationary_variance() * (-self.mu * tau.abs()).exp()
    }

    /// The drift `−μ (x − x̄)` (unit/s): the expected rate `E[ẋ | x]`.
    pub fn drift(&self, x: T) -> T {
        -self.mu * (x - self.mean)
    }

    /// The coefficients `(a, s)` of the step `x_{k+1} = x̄ + a (x_k − x̄) + s n_k` of length
    /// `h` (s) in this process's discretisation: exact `a = e^{−μh}`,
    /// `s = σ √(−expm1(−2μh)/(2μ))` (`σ √h` for `μ = 0`); Euler `a = 1 − μh`, `s = σ √h`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] for a step `h` that is not finite and `> 0`.
    pub fn coefficients(&self, h: T) -> Result<(T, T)> {
        crate::error::positive("h", h)?;
        Ok(match self.discretisation {
            Discretisation::Exact => {
                let a = (-self.mu * h).exp();
                let var = if self.mu == T::zero() {
                    h
                } else {
                    -(-(self.mu + self.mu) * h).exp_m1() / (self.mu + self.mu)
                };
                (a, self.sigma * var.sqrt())
            }
            Discretisation::Euler => (T::one() - self.mu * h, self.sigma * h.sqrt()),
        })
    }

    /// One step of length `h` (s) from `x` with the standard normal draw `n`, limited (see the
    /// [module](self) docs). `x` is expected within the limits (a value outside is first
    /// clamped to them).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] for a bad `h`, [`Error::NonFinite`] for a
    /// non-finite `x` or `n`.
    pub fn step(&self, x: T, h: T, n: T) -> Result<T> {
        let (a, s) = self.coefficients(h)?;
        if !x.is_finite() {
            return Err(Error::NonFinite { name: "x" });
        }
        if !n.is_finite() {
            return Err(Error::NonFinite { name: "n" });
        }
        Ok(self.step_with(x, a, s, n))
    }

    /// The step with precomputed coefficients (no checks).
    #[inline]
    fn step_with(&self, x: T, a: T, s: T, n: T) -> T {
        let x = self.clamp(x);
        let proposed = self.mean + a * (x - self.mean) + s * n;
        self.limit(x, proposed)
    }

    /// The limiter applied to the step `x → proposed`.
    #[inline]
    pub fn limit(&self, x: T, proposed: T) -> T {
        if proposed >= self.min && proposed <= self.max {
            return proposed;
        }
        match self.limiter {
            Limiter::Clamp => self.clamp(proposed),
            Limiter::Reverse => self.clamp(x - (proposed - x)),
        }
    }

    #[inline]
    fn clamp(&self, x: T) -> T {
        if x < self.min {
            self.min
        } else if x > self.max {
            self.max
        } else {
            x
        }
    }
}

fn non_negative<T: Real>(name: &'static str, v: T) -> Result<T> {
    if !v.is_finite() {
        return Err(Error::NonFinite { name });
    }
    if v < T::zero() {
        return Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: ">= 0",
        });
    }
    Ok(v)
}

/// A current whose speed `V_c`, direction `β_c` and vertical component `w_c` are three
/// [`GaussMarkov`] processes driven by one seeded [`Rng`] (Fossen 2021, §10.3).
///
/// [`step`](Self::step) advances all three by `h` and keeps the previous sample, so that
/// [`segment`](Self::segment) is the piecewise-linear current between the last two samples,
/// with its time derivative (the [`varying`](super::varying) module explains why a sampled
/// current is interpolated this way). [`record`](Self::record) fills caller-provided slices.
///
/// # Example
/// ```
/// use marine_core::current::{GaussMarkov, GaussMarkovCurrent};
/// use marine_core::Current;
/// let speed = GaussMarkov::new(0.01, 0.01, 0.5, 0.0, 1.0).unwrap();
/// let direction = GaussMarkov::new(0.0, 0.005, 0.0, -1.0, 1.0).unwrap();
/// let vertical = GaussMarkov::constant(0.0).unwrap();
/// let start = Current { speed: 0.5, direction: 0.0, vertical: 0.0 };
/// let mut a = GaussMarkovCurrent::new(speed, direction, vertical, start, 7).unwrap();
/// let mut b = a.clone();
/// for _ in 0..100 {
///     assert_eq!(a.step(0.1).unwrap(), b.step(0.1).unwrap()); // same seed, same record
/// }
/// assert!(a.current().speed >= 0.0 && a.current().speed <= 1.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GaussMarkovCurrent<T: Real = f64> {
    speed: GaussMarkov<T>,
    direction: GaussMarkov<T>,
    vertical: GaussMarkov<T>,
    rng: Rng,
    t: T,
    current: Current<T>,
    t_previous: T,
    previous: Current<T>,
    /// The step of the cached coefficients (0: none yet) and the coefficients of the three
    /// processes for it, so that a fixed step costs no `exp` or `sqrt`.
    h_cached: T,
    coefficients: [(T, T); 3],
}

impl<T: Real> GaussMarkovCurrent<T> {
    /// The current starting at `initial` at `t = 0`, with the generator [`Rng::new(seed)`](Rng::new).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite initial component, [`Error::OutOfRange`] for one
    /// outside its process's limits (names `initial.speed`, `initial.direction`,
    /// `initial.vertical`) or a speed process whose limits allow a negative speed
    /// (`speed.min`).
    pub fn new(
        speed: GaussMarkov<T>,
        direction: GaussMarkov<T>,
        vertical: GaussMarkov<T>,
        initial: Current<T>,
        seed: u64,
    ) -> Result<Self> {
        Self::with_rng(speed, direction, vertical, initial, Rng::new(seed))
    }

    /// [`new`](Self::new) with a given generator (for example [`Rng::stream`] of a batch).
    pub fn with_rng(
        speed: GaussMarkov<T>,
        direction: GaussMarkov<T>,
        vertical: GaussMarkov<T>,
        initial: Current<T>,
        rng: Rng,
    ) -> Result<Self> {
        if speed.min < T::zero() {
            return Err(Error::OutOfRange {
                name: "speed.min",
                value: to_f64(speed.min),
                expected: ">= 0 (a current speed is not negative)",
            });
        }
        for (name, p, v) in [
            ("initial.speed", &speed, initial.speed),
            ("initial.direction", &direction, initial.direction),
            ("initial.vertical", &vertical, initial.vertical),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFinite { name });
            }
            if v < p.min || v > p.max {
                return Err(Error::OutOfRange {
                    name,
                    value: to_f64(v),
                    expected: "within the limits of its process",
                });
            }
        }
        Ok(Self {
            speed,
            direction,
            vertical,
            rng,
            t: T::zero(),
            current: initial,
            t_previous: T::zero(),
            previous: initial,
            h_cached: T::zero(),
            coefficients: [(T::one(), T::zero()); 3],
        })
    }

    /// The current now.
    pub fn current(&self) -> Current<T> {
        self.current
    }

    /// The time of the current sample (s), the sum of the steps taken.
    pub fn time(&self) -> T {
        self.t
    }

    /// The three processes `(speed, direction, vertical)`.
    pub fn processes(&self) -> (&GaussMarkov<T>, &GaussMarkov<T>, &GaussMarkov<T>) {
        (&self.speed, &self.direction, &self.vertical)
    }

    /// Advances every component by one step of `h` (s) and returns the new current.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] (`h`) for a step that is not finite and
    /// `> 0`; the state is then unchanged.
    pub fn step(&mut self, h: T) -> Result<Current<T>> {
        if h != self.h_cached {
            self.coefficients = [
                self.speed.coefficients(h)?,
                self.direction.coefficients(h)?,
                self.vertical.coefficients(h)?,
            ];
            self.h_cached = h;
        }
        let [cs, cd, cv] = self.coefficients;
        let t1 = self.t + h;
        if !t1.is_finite() {
            return Err(Error::NonFinite { name: "t + h" });
        }
        let n: [T; 3] = [
            self.rng.standard_normal(),
            self.rng.standard_normal(),
            self.rng.standard_normal(),
        ];
        let c = self.current;
        let next = Current {
            speed: self.speed.step_with(c.speed, cs.0, cs.1, n[0]),
            direction: self.direction.step_with(c.direction, cd.0, cd.1, n[1]),
            vertical: self.vertical.step_with(c.vertical, cv.0, cv.1, n[2]),
        };
        self.previous = c;
        self.t_previous = self.t;
        self.current = next;
        self.t = t1;
        Ok(next)
    }

    /// The piecewise-linear current between the previous and the current sample (a constant
    /// current before the first step), for the time-varying relative-velocity path
    /// ([`CurrentField`](super::CurrentField)).
    pub fn segment(&self) -> super::CurrentSegment<T> {
        super::CurrentSegment {
            t0: self.t_previous,
            t1: self.t,
            start: self.previous,
            end: self.current,
        }
    }

    /// Fills `speed`, `direction`, `vertical` (equal lengths `N`) with the current now and
    /// after each of `N − 1` further steps of `h` (s): `out[0]` is the current state.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices of different lengths; the errors of [`step`](Self::step).
    pub fn record(
        &mut self,
        h: T,
        speed: &mut [T],
        direction: &mut [T],
        vertical: &mut [T],
    ) -> Result<()> {
        let n = speed.len();
        for (name, got) in [("direction", direction.len()), ("vertical", vertical.len())] {
            if got != n {
                return Err(Error::Shape {
                    name,
                    expected: n,
                    got,
                });
            }
        }
        crate::error::positive("h", h)?;
        for k in 0..n {
            if k > 0 {
                self.step(h)?;
            }
            speed[k] = self.current.speed;
            direction[k] = self.current.direction;
            vertical[k] = self.current.vertical;
        }
        Ok(())
    }
}
