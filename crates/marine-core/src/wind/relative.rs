//! The relative wind seen by a moving vessel (Fossen 2021, §10.1, eqs. 10.10–10.12).

use crate::error::{Error, Result};
use crate::math::ssa;
use crate::real::Real;

/// The wind relative to the vessel, in `{b}`: components, speed and angle of attack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeWind<T: Real = f64> {
    /// `u_rw = u − u_w` (m/s): the vessel's surge velocity relative to the air.
    pub u: T,
    /// `v_rw = v − v_w` (m/s): the vessel's sway velocity relative to the air.
    pub v: T,
    /// Relative wind speed `V_rw = √(u_rw² + v_rw²)` (m/s).
    pub speed: T,
    /// Relative wind angle `γ_rw = −atan2(v_rw, u_rw)` (rad, in `(−π, π]`): 0 from dead ahead,
    /// `+π/2` from port, `−π/2` from starboard (see the [module](super) conventions).
    pub angle: T,
}

/// The relative wind for a vessel with body velocities `u, v` (m/s) and heading `ψ` (rad) in a
/// wind of speed `V_w ≥ 0` (m/s) blowing **towards** `β_w` (rad, from North):
///
/// ```text
/// u_w = V_w cos(β_w − ψ),   v_w = V_w sin(β_w − ψ)
/// u_rw = u − u_w,   v_rw = v − v_w,   V_rw = √(u_rw² + v_rw²),   γ_rw = −atan2(v_rw, u_rw)
/// ```
///
/// (Fossen 2021, eqs. 10.10–10.12.) In still air a vessel moving ahead sees `γ_rw = 0`.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite argument; [`Error::OutOfRange`] for `V_w < 0`.
///
/// # Example
/// ```
/// use marine_core::wind::relative_wind;
/// use core::f64::consts::FRAC_PI_2;
/// // Heading North, at rest, in a 10 m/s wind blowing towards East (coming from the West):
/// let r = relative_wind(0.0, 0.0, 0.0, 10.0, FRAC_PI_2).unwrap();
/// assert!((r.speed - 10.0).abs() < 1e-12);
/// assert!((r.angle - FRAC_PI_2).abs() < 1e-12); // from port
/// ```
pub fn relative_wind<T: Real>(
    u: T,
    v: T,
    psi: T,
    wind_speed: T,
    wind_direction: T,
) -> Result<RelativeWind<T>> {
    for (name, x) in [
        ("u", u),
        ("v", v),
        ("psi", psi),
        ("wind_speed", wind_speed),
        ("wind_direction", wind_direction),
    ] {
        if !x.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    if wind_speed < T::zero() {
        return Err(Error::OutOfRange {
            name: "wind_speed",
            value: crate::real::to_f64(wind_speed),
            expected: ">= 0 m/s",
        });
    }
    let (s, c) = (wind_direction - psi).sin_cos();
    let u_rw = u - wind_speed * c;
    let v_rw = v - wind_speed * s;
    let speed = (u_rw * u_rw + v_rw * v_rw).sqrt();
    // −atan2 maps (−π, π] to [−π, π); the wrap brings −π back to +π.
    let angle = if speed == T::zero() {
        T::zero()
    } else {
        wrap_angle(-v_rw.atan2(u_rw))
    };
    Ok(RelativeWind {
        u: u_rw,
        v: v_rw,
        speed,
        angle,
    })
}

/// The direction the wind blows towards, `β_w = β_from + π` (rad, wrapped to `(−π, π]`), from
/// a meteorological direction `β_from` (where the wind comes from, rad from North).
pub fn direction_towards<T: Real>(direction_from: T) -> T {
    wrap_angle(direction_from + T::pi())
}

/// `angle` wrapped to `(−π, π]` (rad): `−ssa(−angle)`, exact for every finite input.
#[inline]
pub(crate) fn wrap_angle<T: Real>(angle: T) -> T {
    -ssa(-angle)
}
