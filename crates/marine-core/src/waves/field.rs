//! Linear (Airy) wave kinematics: the dispersion relation, one regular wave, and the
//! [`WaveField`] interface every sea state implements and every wave load consumes
//! (Fossen 2021, §10.2; Faltinsen 1990, *Sea Loads on Ships and Offshore Structures*, table 2.1).
//!
//! **Frames.** Points are in `{n}` (NED): `x` North, `y` East, `z` **down**, the mean free surface
//! at `z = 0`, the sea bed at `z = h` (`h = +∞` for deep water). A wave component travels
//! *towards* the direction `β` (rad, from North towards East) — the direction convention of
//! [`Current`](crate::Current) —, has amplitude `a` (m), frequency `ω` (rad/s), wave number `k`
//! (rad/m) and phase `φ` (rad). Its phase at `(t, x, y)` is
//!
//! ```text
//! θ = k (x cos β + y sin β) − ω t + φ,     ζ = a cos θ   (elevation, m, positive up)
//! ```
//!
//! and, at the depth `z ≥ 0` below the mean surface,
//!
//! ```text
//! u_h   =  ω a F_c(z) cos θ     (horizontal velocity along β, m/s)
//! w     = −ω a F_s(z) sin θ     (vertical velocity, positive down, m/s)
//! u̇_h   =  ω² a F_c(z) sin θ,   ẇ = ω² a F_s(z) cos θ   (local accelerations ∂/∂t, m/s²)
//! p_d/ρ =  g a F_p(z) cos θ     (dynamic pressure per unit density, m²/s²)
//!
//! F_c = cosh k(h−z) / sinh kh,   F_s = sinh k(h−z) / sinh kh,   F_p = cosh k(h−z) / cosh kh
//! ```
//!
//! with `ω² = g k tanh kh` ([`wave_number`]); in deep water all three are `e^{−kz}`. They are
//! evaluated in the overflow-free form `F_c = e^{−kz} (1 + e^{−2k(h−z)}) / (1 − e^{−2kh})` (and
//! alike), which is exact for every `kh` and is the deep-water limit at `h = +∞`.
//!
//! **Outside the water column** linear theory has no kinematics: points above the mean surface
//! (`z < 0`) get those of `z = 0` (constant extrapolation; the elevation tells a load model
//! whether the point is wet), points below the sea bed those of `z = h`.

use nalgebra::Vector3;

use crate::error::{Error, Result, positive};
use crate::real::{Real, cst, to_f64};

/// Wave kinematics at one point and time (see the [module](self) docs for the formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaveKinematics<T: Real = f64> {
    /// Free-surface elevation `ζ` above the point's horizontal position (m, positive up).
    pub elevation: T,
    /// Water-particle velocity in `{n}` (m/s; `z` positive down).
    pub velocity: Vector3<T>,
    /// Water-particle local acceleration `∂v/∂t` in `{n}` (m/s²) — linear theory, so also the
    /// total acceleration to first order.
    pub acceleration: Vector3<T>,
    /// Dynamic pressure per unit density `p_d/ρ` (m²/s², i.e. Pa per kg/m³); the total pressure
    /// is `p = ρ g z + ρ · dynamic_pressure` below the mean surface.
    pub dynamic_pressure: T,
}

impl<T: Real> WaveKinematics<T> {
    /// Still water: everything zero.
    pub fn zero() -> Self {
        Self {
            elevation: T::zero(),
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            dynamic_pressure: T::zero(),
        }
    }
}

/// A linear wave field: anything that gives the elevation and the particle kinematics at a point
/// in `{n}` at time `t` (s). Implementations are allocation-free; a sea state is the sum of its
/// components' kinematics (linear superposition).
pub trait WaveField<T: Real = f64> {
    /// The free-surface elevation `ζ(t, x, y)` (m, positive up).
    fn elevation(&self, t: T, x: T, y: T) -> T;
    /// The kinematics at the point `p = [x, y, z]` in `{n}` (m, `z` down) at time `t` (s).
    fn kinematics(&self, t: T, p: &Vector3<T>) -> WaveKinematics<T>;
}

/// The most Newton iterations [`wave_number`] takes (it needs fewer than ten from its start).
pub const MAX_DISPERSION_ITERATIONS: usize = 50;

/// The wave number `k` (rad/m) of a wave of frequency `ω` (rad/s) in water of depth `h` (m,
/// `+∞` for deep water): the root of the linear dispersion relation `ω² = g k tanh kh`.
///
/// Deep water (`h = +∞`): `k = ω²/g` exactly. Finite depth: Newton's method on
/// `f(k) = g k tanh kh − ω²` from the larger of the deep-water and shallow-water (`ω/√(gh)`)
/// values, which brackets the root from above so the iteration decreases monotonically; at most
/// [`MAX_DISPERSION_ITERATIONS`] steps, to a relative change of 4 ulp. `ω = 0` gives `k = 0`.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::OutOfRange`] for `ω < 0`, `h ≤ 0`, `g ≤ 0`;
/// [`Error::NotConverged`] if Newton's method does not settle (not seen for any finite input).
///
/// # Example
/// ```
/// use marine_core::waves::wave_number;
/// let k: f64 = wave_number(0.5, f64::INFINITY, 9.81).unwrap();
/// assert_eq!(k, 0.25 / 9.81);
/// let k10 = wave_number(0.5, 10.0, 9.81).unwrap();     // shallower water, shorter waves
/// assert!((9.81 * k10 * (k10 * 10.0).tanh() - 0.25).abs() < 1e-15);
/// ```
pub fn wave_number<T: Real>(omega: T, depth: T, g: T) -> Result<T> {
    if !omega.is_finite() {
        return Err(Error::NonFinite { name: "omega" });
    }
    if omega < T::zero() {
        return Err(Error::OutOfRange {
            name: "omega",
            value: to_f64(omega),
            expected: ">= 0 rad/s",
        });
    }
    let g = positive("g", g)?;
    if depth.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
        return Err(Error::OutOfRange {
            name: "depth",
            value: to_f64(depth),
            expected: "> 0 m (or +inf for deep water)",
        });
    }
    let w2 = omega * omega;
    let k_deep = w2 / g;
    if omega == T::zero() || !depth.is_finite() {
        return Ok(k_deep);
    }
    // f is increasing and concave in k, so Newton from above the root decreases monotonically.
    let k_shallow = omega / (g * depth).sqrt();
    let mut k = if k_deep > k_shallow { k_deep } else { k_shallow };
    let tol: T = cst(4.0 * f64::EPSILON);
    for _ in 0..MAX_DISPERSION_ITERATIONS {
        let th = (k * depth).tanh();
        let f = g * k * th - w2;
        let df = g * (th + k * depth * (T::one() - th * th));
        let next = k - f / df;
        if (next - k).abs() <= tol * k {
            return Ok(next);
        }
        k = next;
    }
    Err(Error::NotConverged {
        name: "wave_number",
        iterations: MAX_DISPERSION_ITERATIONS,
        residual: to_f64(g * k * (k * depth).tanh() - w2),
        reason: "Newton's method on the dispersion relation did not settle",
    })
}

/// One regular (Airy) wave: amplitude `a` (m), frequency `ω` (rad/s), direction of travel `β`
/// (rad, from North), phase `φ` (rad), in water of depth `h` (see the [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularWave<T: Real = f64> {
    amplitude: T,
    omega: T,
    wave_number: T,
    /// `(sin β, cos β)`.
    direction: (T, T),
    phase: T,
    depth: T,
}

impl<T: Real> RegularWave<T> {
    /// A regular wave; `k` from [`wave_number`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite amplitude, direction or phase; [`Error::OutOfRange`]
    /// for `a < 0`; the errors of [`wave_number`].
    pub fn new(amplitude: T, omega: T, direction: T, phase: T, depth: T, g: T) -> Result<Self> {
        for (name, v) in [
            ("amplitude", amplitude),
            ("direction", direction),
            ("phase", phase),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFinite { name });
            }
        }
        if amplitude < T::zero() {
            return Err(Error::OutOfRange {
                name: "amplitude",
                value: to_f64(amplitude),
                expected: ">= 0 m",
            });
        }
        let wave_number = wave_number(omega, depth, g)?;
        Ok(Self {
            amplitude,
            omega,
            wave_number,
            direction: direction.sin_cos(),
            phase,
            depth,
        })
    }

    /// Amplitude `a` (m).
    pub fn amplitude(&self) -> T {
        self.amplitude
    }
    /// Frequency `ω` (rad/s).
    pub fn omega(&self) -> T {
        self.omega
    }
    /// Wave number `k` (rad/m); the wave length is `2π/k`.
    pub fn wave_number(&self) -> T {
        self.wave_number
    }
    /// Direction of travel `β` (rad, from North, in `(−π, π]`).
    pub fn direction(&self) -> T {
        self.direction.0.atan2(self.direction.1)
    }
    /// Phase `φ` (rad).
    pub fn phase(&self) -> T {
        self.phase
    }
    /// Water depth `h` (m, `+∞` for deep water).
    pub fn depth(&self) -> T {
        self.depth
    }

    /// The phase `θ = k (x cos β + y sin β) − ω t + φ` (rad).
    #[inline]
    pub fn phase_at(&self, t: T, x: T, y: T) -> T {
        let (s, c) = self.direction;
        self.wave_number * (x * c + y * s) - self.omega * t + self.phase
    }

    /// The depth factors `(F_c, F_s, F_p)` at the depth `z` (m, clamped to `[0, h]`).
    #[inline]
    pub fn depth_factors(&self, z: T) -> (T, T, T) {
        let zero = T::zero();
        let z = if z > zero { z } else { zero };
        let z = if z < self.depth { z } else { self.depth };
        let k = self.wave_number;
        let two = cst::<T>(2.0);
        let decay = (-k * z).exp();
        if !self.depth.is_finite() {
            return (decay, decay, decay);
        }
        let bottom = (-two * k * (self.depth - z)).exp();
        let whole = (-two * k * self.depth).exp();
        let one = T::one();
        (
            decay * (one + bottom) / (one - whole),
            decay * (one - bottom) / (one - whole),
            decay * (one + bottom) / (one + whole),
        )
    }
}

impl<T: Real> WaveField<T> for RegularWave<T> {
    #[inline]
    fn elevation(&self, t: T, x: T, y: T) -> T {
        self.amplitude * self.phase_at(t, x, y).cos()
    }

    #[inline]
    fn kinematics(&self, t: T, p: &Vector3<T>) -> WaveKinematics<T> {
        let (s_th, c_th) = self.phase_at(t, p.x, p.y).sin_cos();
        let (f_c, f_s, f_p) = if self.wave_number == T::zero() {
            (T::zero(), T::zero(), T::one())
        } else {
            self.depth_factors(p.z)
        };
        let (s_b, c_b) = self.direction;
        let wa = self.omega * self.amplitude;
        let w2a = self.omega * wa;
        let u_h = wa * f_c * c_th;
        let a_h = w2a * f_c * s_th;
        let g_a = if self.wave_number == T::zero() {
            T::zero()
        } else {
            // g a = ω² a / (k tanh kh); in deep water ω² a / k.
            w2a / (self.wave_number * tanh_kh(self.wave_number, self.depth))
        };
        WaveKinematics {
            elevation: self.amplitude * c_th,
            velocity: Vector3::new(u_h * c_b, u_h * s_b, -wa * f_s * s_th),
            acceleration: Vector3::new(a_h * c_b, a_h * s_b, w2a * f_s * c_th),
            dynamic_pressure: g_a * f_p * c_th,
        }
    }
}

/// `tanh kh`, `1` in deep water.
#[inline]
fn tanh_kh<T: Real>(k: T, h: T) -> T {
    if h.is_finite() {
        (k * h).tanh()
    } else {
        T::one()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const G: f64 = 9.81;

    #[test]
    fn dispersion_roots_and_limits() {
        for &h in &[0.5, 2.0, 10.0, 50.0, 200.0, 5000.0] {
            for &w in &[0.05, 0.3, 0.8, 1.5, 3.0, 10.0] {
                let k = wave_number(w, h, G).unwrap();
                assert_relative_eq!(G * k * (k * h).tanh(), w * w, max_relative = 1e-14);
            }
        }
        // Shallow-water limit k → ω/√(gh) and deep-water limit k → ω²/g.
        let k = wave_number(0.01, 1.0, G).unwrap();
        assert_relative_eq!(k, 0.01 / (G * 1.0f64).sqrt(), max_relative = 1e-5);
        let k = wave_number(2.0, 1000.0, G).unwrap();
        assert_relative_eq!(k, 4.0 / G, max_relative = 1e-14);
        assert_eq!(wave_number(0.0, 10.0, G).unwrap(), 0.0);
        assert!(wave_number(-1.0, 10.0, G).is_err());
        assert!(wave_number(f64::NAN, 10.0, G).is_err());
        assert!(wave_number(1.0, 0.0, G).is_err());
        assert!(wave_number(1.0, f64::NAN, G).is_err());
        assert!(wave_number(1.0, 10.0, 0.0).is_err());
        assert!(wave_number(1.0f32, 10.0, 9.81).is_ok());
    }

    /// The kinematics against numerical derivatives of the velocity potential
    /// `Φ = (g a / ω) F_p(z) sin θ` — an independent route: `u = ∇Φ` (with `∂/∂z_up = −∂/∂z`),
    /// `p_d/ρ = −∂Φ/∂t`, and the kinematic free-surface condition `∂ζ/∂t = w_up(0)`.
    #[test]
    fn kinematics_from_the_velocity_potential() {
        for &h in &[8.0, 40.0, f64::INFINITY] {
            let wave = RegularWave::new(1.3, 0.9, 0.7, 0.4, h, G).unwrap();
            let k = wave.wave_number();
            let w = wave.omega();
            let phi = |t: f64, x: f64, y: f64, z: f64| {
                let (_, _, fp) = wave.depth_factors(z);
                G * wave.amplitude() / w * fp * wave.phase_at(t, x, y).sin()
            };
            let (t, x, y, z) = (3.1, 12.0, -7.0, 2.5);
            let e = 1e-5;
            let kin = wave.kinematics(t, &Vector3::new(x, y, z));
            let dx = (phi(t, x + e, y, z) - phi(t, x - e, y, z)) / (2.0 * e);
            let dy = (phi(t, x, y + e, z) - phi(t, x, y - e, z)) / (2.0 * e);
            let dz = (phi(t, x, y, z + e) - phi(t, x, y, z - e)) / (2.0 * e);
            let dt = (phi(t + e, x, y, z) - phi(t - e, x, y, z)) / (2.0 * e);
            assert_relative_eq!(kin.velocity.x, dx, epsilon = 1e-8);
            assert_relative_eq!(kin.velocity.y, dy, epsilon = 1e-8);
            assert_relative_eq!(kin.velocity.z, dz, epsilon = 1e-8);
            assert_relative_eq!(kin.dynamic_pressure, -dt, epsilon = 1e-7);
            // Accelerations are the time derivatives of the velocities.
            let v = |t: f64| wave.kinematics(t, &Vector3::new(x, y, z)).velocity;
            let a = (v(t + e) - v(t - e)) / (2.0 * e);
            assert_relative_eq!(kin.acceleration, a, epsilon = 1e-8);
            // Kinematic free-surface condition at z = 0: ∂ζ/∂t = −w (w positive down).
            let zeta = |t: f64| wave.elevation(t, x, y);
            let w0 = wave.kinematics(t, &Vector3::new(x, y, 0.0)).velocity.z;
            assert_relative_eq!((zeta(t + e) - zeta(t - e)) / (2.0 * e), -w0, epsilon = 1e-8);
            // Deep water: decay as e^{−kz}.
            if !h.is_finite() {
                let s = wave.kinematics(t, &Vector3::new(x, y, 0.0)).velocity.norm();
                assert_relative_eq!(kin.velocity.norm(), s * (-k * z).exp(), max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn laplace_and_bed_condition_in_finite_depth() {
        let h = 15.0;
        let wave = RegularWave::new(0.8, 1.1, -0.3, 0.0, h, G).unwrap();
        // No flow through the bed; above the surface the z = 0 values.
        let bed = wave.kinematics(2.0, &Vector3::new(1.0, 2.0, h));
        assert!(bed.velocity.z.abs() < 1e-15);
        let deeper = wave.kinematics(2.0, &Vector3::new(1.0, 2.0, h + 3.0));
        assert_eq!(bed, deeper);
        let top = wave.kinematics(2.0, &Vector3::new(1.0, 2.0, 0.0));
        let above = wave.kinematics(2.0, &Vector3::new(1.0, 2.0, -1.0));
        assert_eq!(top, above);
        // Incompressibility: ∂u/∂x + ∂v/∂y + ∂w/∂z = 0.
        let (t, x, y, z) = (0.7, 3.0, 4.0, 5.0);
        let e = 1e-5;
        let v = |x: f64, y: f64, z: f64| wave.kinematics(t, &Vector3::new(x, y, z)).velocity;
        let div = (v(x + e, y, z).x - v(x - e, y, z).x
            + v(x, y + e, z).y
            - v(x, y - e, z).y
            + v(x, y, z + e).z
            - v(x, y, z - e).z)
            / (2.0 * e);
        assert!(div.abs() < 1e-8, "{div}");
        // Stable for very large kh: no overflow.
        let short = RegularWave::new(0.1, 6.0, 0.0, 0.0, 4000.0, G).unwrap();
        let k = short.kinematics(0.0, &Vector3::new(0.0, 0.0, 1.0));
        assert!(k.velocity.iter().all(|c| c.is_finite()));
    }

    #[test]
    fn regular_wave_rejects_bad_input() {
        assert!(RegularWave::new(-1.0, 1.0, 0.0, 0.0, 10.0, G).is_err());
        assert!(RegularWave::new(f64::NAN, 1.0, 0.0, 0.0, 10.0, G).is_err());
        assert!(RegularWave::new(1.0, 1.0, f64::INFINITY, 0.0, 10.0, G).is_err());
        assert!(RegularWave::new(1.0, 1.0, 0.0, f64::NAN, 10.0, G).is_err());
        assert!(RegularWave::new(1.0, -1.0, 0.0, 0.0, 10.0, G).is_err());
        let w = RegularWave::new(1.0, 1.0, 0.5, 0.0, f64::INFINITY, G).unwrap();
        assert_relative_eq!(w.direction(), 0.5, epsilon = 1e-15);
    }
}
