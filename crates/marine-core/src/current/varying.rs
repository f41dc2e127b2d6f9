//! A current that varies in time and with depth, in the relative-velocity equations.
//!
//! The hydrodynamic terms act on `ν_r = ν − ν_c` with `ν_c = [Rᵀ v_cⁿ; 0₃]`, and the equations
//! of motion need its rate `ν̇_c`. For a current `v_cⁿ(t, p)` that depends on the time and the
//! position `p` (NED) of the vehicle, along the vehicle's path `p(t)` (`Ṙᵀ = −S(ω) Rᵀ`):
//!
//! ```text
//! ν̇_c = [−S(ω) Rᵀ v_cⁿ + Rᵀ v̇_cⁿ; 0₃],    v̇_cⁿ = ∂v_cⁿ/∂t + (∂v_cⁿ/∂z) ż,    ż = (R ν₁)_z
//! ```
//!
//! with `ν₁ = [u, v, w]` the vehicle's velocity over ground in `{b}` and `ż` its vertical speed
//! in `{n}` (m/s, down): an AUV diving through a sheared profile feels the current change even
//! in a steady ocean. Horizontal gradients of the current are not modelled (the profiles here
//! depend on depth only). For a current constant in `{n}` the rate reduces to
//! [`current_acceleration`](super::current_acceleration).
//!
//! A [`CurrentField`] gives, at `(t, p)`, the [`CurrentState`]: `v_cⁿ`, `∂v_cⁿ/∂t` and
//! `∂v_cⁿ/∂z`. Implemented by [`Current`] (constant), the profiles of
//! [`profile`](super::profile), [`CurrentSegment`] and [`CurrentSeries`] (sampled in time), and
//! the pair `(A, B)` (the sum of two fields, e.g. DNV's tidal plus wind-generated current).
//!
//! **The derivative of a sampled current.** A Gauss–Markov current is a sequence of samples
//! `c_k` at `t_k`; the underlying process is nowhere differentiable and its "derivative" is
//! white noise. Between samples the current is therefore taken as the linear interpolation of
//! `(V_c, β_c, w_c)`, and `∂v_cⁿ/∂t` is the derivative of that interpolant (constant speed and
//! direction rates in a segment). This is the only choice that is consistent: integrating the
//! current acceleration over a step gives back exactly the change of `ν_c` that the
//! relative velocity sees, so the inertial force of the current (`M_A ν̇_c`) does no spurious
//! work. The deterministic drift `−μ (V_c − V̄)` would be smooth but would contradict the
//! sampled path (it is zero on average where the path moves), and a finite difference of the
//! white noise would scale as `1/√h`. The integrator must then not step across a sample time
//! with a derivative from one side only; with a fixed step equal to the sample time (or a
//! divisor of it) every step lies within one segment.

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::environment::Current;
use crate::error::{Error, Result};
use crate::math::{skew, ssa};
use crate::real::Real;

/// The current at one time and position: `v_cⁿ` (m/s), its time rate `∂v_cⁿ/∂t` (m/s²) and its
/// depth gradient `∂v_cⁿ/∂z` (1/s), all in `{n}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentState<T: Real = f64> {
    /// `v_cⁿ` (m/s).
    pub velocity: Vector3<T>,
    /// `∂v_cⁿ/∂t` (m/s²) at fixed position.
    pub rate: Vector3<T>,
    /// `∂v_cⁿ/∂z` (1/s), z the depth (down).
    pub shear: Vector3<T>,
}

impl<T: Real> CurrentState<T> {
    /// A constant current of velocity `v_cⁿ` (no rate, no shear).
    pub fn constant(velocity: Vector3<T>) -> Self {
        Self {
            velocity,
            rate: Vector3::zeros(),
            shear: Vector3::zeros(),
        }
    }

    /// The rate along a path with vertical speed `z_dot = ż` (m/s, down):
    /// `v̇_cⁿ = ∂v_cⁿ/∂t + (∂v_cⁿ/∂z) ż` (m/s²).
    pub fn rate_along(&self, z_dot: T) -> Vector3<T> {
        self.rate + self.shear * z_dot
    }
}

/// A current that varies in time and with depth (see the [module](self) docs).
///
/// # Example
/// ```
/// use marine_core::current::CurrentField;
/// use marine_core::Current;
/// use nalgebra::Vector3;
/// let c = Current { speed: 0.5, direction: 0.0, vertical: 0.0 };
/// let s = c.at(10.0, &Vector3::new(0.0, 0.0, 20.0));
/// assert_eq!(s.velocity, Vector3::new(0.5, 0.0, 0.0));
/// assert_eq!(s.rate, Vector3::zeros());
/// ```
pub trait CurrentField<T: Real> {
    /// The current at time `t` (s) and NED position `position` (m, z down).
    fn at(&self, t: T, position: &Vector3<T>) -> CurrentState<T>;
}

impl<T: Real> CurrentField<T> for Current<T> {
    fn at(&self, _t: T, _position: &Vector3<T>) -> CurrentState<T> {
        CurrentState::constant(self.velocity_ned())
    }
}

impl<T: Real, F: CurrentField<T> + ?Sized> CurrentField<T> for &F {
    fn at(&self, t: T, position: &Vector3<T>) -> CurrentState<T> {
        (**self).at(t, position)
    }
}

/// The sum of two fields (velocities, rates and shears add).
impl<T: Real, A: CurrentField<T>, B: CurrentField<T>> CurrentField<T> for (A, B) {
    fn at(&self, t: T, position: &Vector3<T>) -> CurrentState<T> {
        let (a, b) = (self.0.at(t, position), self.1.at(t, position));
        CurrentState {
            velocity: a.velocity + b.velocity,
            rate: a.rate + b.rate,
            shear: a.shear + b.shear,
        }
    }
}

/// The current `v_cⁿ` of `(V, β, w)` and its derivative for the rates `(V̇, β̇, ẇ)`:
/// `v̇ = V̇ [cos β, sin β, 0] + V β̇ [−sin β, cos β, 0] + [0, 0, ẇ]`.
fn velocity_and_rate<T: Real>(c: &Current<T>, rate: &Current<T>) -> (Vector3<T>, Vector3<T>) {
    let (s, co) = c.direction.sin_cos();
    (
        Vector3::new(c.speed * co, c.speed * s, c.vertical),
        Vector3::new(
            rate.speed * co - c.speed * rate.direction * s,
            rate.speed * s + c.speed * rate.direction * co,
            rate.vertical,
        ),
    )
}

/// The linear interpolation of `(V, β, w)` from `a` at `t0` to `b` at `t1` at time `t`
/// (direction along the shorter arc), and the rates; the end value (zero rates) outside.
fn interpolate<T: Real>(t0: T, t1: T, a: &Current<T>, b: &Current<T>, t: T) -> CurrentState<T> {
    let dt = t1 - t0;
    let ordered = dt > T::zero();
    if !ordered || t < t0 || t >= t1 {
        let c = if ordered && t >= t1 { b } else { a };
        return CurrentState::constant(c.velocity_ned());
    }
    let s = (t - t0) / dt;
    let d = Current {
        speed: b.speed - a.speed,
        direction: ssa(b.direction - a.direction),
        vertical: b.vertical - a.vertical,
    };
    let c = Current {
        speed: a.speed + s * d.speed,
        direction: a.direction + s * d.direction,
        vertical: a.vertical + s * d.vertical,
    };
    let rate = Current {
        speed: d.speed / dt,
        direction: d.direction / dt,
        vertical: d.vertical / dt,
    };
    let (velocity, rate) = velocity_and_rate(&c, &rate);
    CurrentState {
        velocity,
        rate,
        shear: Vector3::zeros(),
    }
}

/// The current between two samples: `(V_c, β_c, w_c)` linear from `start` at `t0` to `end` at
/// `t1` (s), `start` held before `t0` and `end` from `t1` on (a constant current when
/// `t1 ≤ t0`). What [`GaussMarkovCurrent::segment`](super::GaussMarkovCurrent::segment) gives
/// for the step being integrated; see the [module](self) docs for the derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentSegment<T: Real = f64> {
    /// Start time (s).
    pub t0: T,
    /// End time (s).
    pub t1: T,
    /// The current at `t0`.
    pub start: Current<T>,
    /// The current at `t1`.
    pub end: Current<T>,
}

impl<T: Real> CurrentField<T> for CurrentSegment<T> {
    fn at(&self, t: T, _position: &Vector3<T>) -> CurrentState<T> {
        interpolate(self.t0, self.t1, &self.start, &self.end, t)
    }
}

/// A current given as a time series in slices: samples `(t_k, V_k, β_k, w_k)` (s, m/s, rad,
/// m/s), linearly interpolated (see [`CurrentSegment`]; the first sample held before `t_0`, the
/// last after `t_{N−1}`). A record of [`GaussMarkovCurrent::record`](super::GaussMarkovCurrent::record)
/// or a tidal table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurrentSeries<'a, T: Real = f64> {
    time: &'a [T],
    speed: &'a [T],
    direction: &'a [T],
    vertical: &'a [T],
}

impl<'a, T: Real> CurrentSeries<'a, T> {
    /// The series of the samples `time` (strictly increasing, s), `speed` (≥ 0, m/s),
    /// `direction` (rad) and `vertical` (m/s), at least one, all finite.
    ///
    /// # Errors
    /// [`Error::Shape`] for slices of different lengths (or none), [`Error::NonFinite`] naming
    /// the slice, [`Error::OutOfRange`] for a negative speed or times that do not increase.
    pub fn new(
        time: &'a [T],
        speed: &'a [T],
        direction: &'a [T],
        vertical: &'a [T],
    ) -> Result<Self> {
        let n = time.len();
        if n == 0 {
            return Err(Error::Shape {
                name: "time",
                expected: 1,
                got: 0,
            });
        }
        for (name, got) in [
            ("speed", speed.len()),
            ("direction", direction.len()),
            ("vertical", vertical.len()),
        ] {
            if got != n {
                return Err(Error::Shape {
                    name,
                    expected: n,
                    got,
                });
            }
        }
        for (name, s) in [
            ("time", time),
            ("speed", speed),
            ("direction", direction),
            ("vertical", vertical),
        ] {
            crate::error::check_finite(name, s.iter())?;
        }
        super::check_table("time", time, speed)?;
        Ok(Self {
            time,
            speed,
            direction,
            vertical,
        })
    }

    fn sample(&self, k: usize) -> Current<T> {
        Current {
            speed: self.speed[k],
            direction: self.direction[k],
            vertical: self.vertical[k],
        }
    }
}

impl<T: Real> CurrentField<T> for CurrentSeries<'_, T> {
    fn at(&self, t: T, _position: &Vector3<T>) -> CurrentState<T> {
        let n = self.time.len();
        if n == 1 || t.partial_cmp(&t).is_none() || t < self.time[0] {
            return CurrentState::constant(self.sample(0).velocity_ned());
        }
        if t >= self.time[n - 1] {
            return CurrentState::constant(self.sample(n - 1).velocity_ned());
        }
        // The last sample at or before t (binary search: ≤ log₂ n steps).
        let k = self.time.partition_point(|s| *s <= t) - 1;
        interpolate(
            self.time[k],
            self.time[k + 1],
            &self.sample(k),
            &self.sample(k + 1),
            t,
        )
    }
}

/// The rate of the body-frame current velocity for a current that varies along the path,
/// `ν̇_c = [−S(ω) Rᵀ v_cⁿ + Rᵀ v̇_cⁿ; 0₃]` (m/s²), with `v̇_cⁿ` (m/s²) the rate of the current
/// along the path ([`CurrentState::rate_along`]; see the [module](self) docs).
///
/// # Example
/// ```
/// use marine_core::current::{current_acceleration, current_acceleration_varying};
/// use nalgebra::{Matrix3, Vector3, Vector6};
/// let nu = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.1);
/// let (r, vc) = (Matrix3::identity(), Vector3::new(0.5, 0.0, 0.0));
/// // With v̇_cⁿ = 0 it is the constant-current rate.
/// let a = current_acceleration_varying(&nu, &r, &vc, &Vector3::zeros());
/// assert_eq!(a, current_acceleration(&nu, &r, &vc));
/// ```
pub fn current_acceleration_varying<T: Real>(
    nu: &Vector6<T>,
    r: &Matrix3<T>,
    v_c_ned: &Vector3<T>,
    v_c_ned_dot: &Vector3<T>,
) -> Vector6<T> {
    let omega = nu.fixed_rows::<3>(3).into_owned();
    let rt = r.transpose();
    let a = rt * v_c_ned_dot - skew(&omega) * (rt * v_c_ned);
    Vector6::new(a.x, a.y, a.z, T::zero(), T::zero(), T::zero())
}

/// `(ν_c, ν̇_c)` (m/s, m/s²) of the field `field` for a vehicle at time `t` (s), NED position
/// `position` (m), attitude `r` (`{b}` to `{n}`) and velocity `nu`: `ν_c = [Rᵀ v_cⁿ; 0₃]` and
/// `ν̇_c` of [`current_acceleration_varying`] with `v̇_cⁿ = ∂v_cⁿ/∂t + (∂v_cⁿ/∂z) ż`,
/// `ż = (R ν₁)_z` (see the [module](self) docs). This is the pair the vessel models' `Body`
/// carries.
pub fn current_in_body_field<T: Real, F: CurrentField<T> + ?Sized>(
    field: &F,
    t: T,
    position: &Vector3<T>,
    r: &Matrix3<T>,
    nu: &Vector6<T>,
) -> (Vector6<T>, Vector6<T>) {
    let s = field.at(t, position);
    let z_dot = r.row(2).transpose().dot(&nu.fixed_rows::<3>(0));
    let v_dot = s.rate_along(z_dot);
    (
        super::current_velocity(r, &s.velocity),
        current_acceleration_varying(nu, r, &s.velocity, &v_dot),
    )
}
