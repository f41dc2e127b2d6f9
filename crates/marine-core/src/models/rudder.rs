//! Rudder machinery shared by the ship models: a first-order servo with angle and rate limits.
//!
//! Every MSS ship model (`mariner`, `container`, `Lcontainer`, `tanker`, `frigate`,
//! `zeefakkel`) moves its rudder as
//!
//! ```text
//! δ̇ = sat((sat(δ_c, δ_max) − δ) / T_δ, δ̇_max)
//! ```
//!
//! with `sat(v, a) = max(−a, min(a, v))`: the command is limited to `±δ_max`, the servo is a first
//! order lag with time constant `T_δ`, and its rate is limited to `±δ̇_max`. (MSS writes
//! `if abs(v) >= a, v = sign(v)*a`, which is the same function.)

use crate::error::Result;
use crate::real::{Real, cst};

/// Saturates `v` to `[−lim, lim]` (`lim ≥ 0`), as MSS's `if abs(v) >= lim, v = sign(v)*lim`.
///
/// # Example
/// ```
/// use marine_core::models::rudder::sat;
/// assert_eq!(sat(0.7, 0.5), 0.5);
/// assert_eq!(sat(-0.7, 0.5), -0.5);
/// assert_eq!(sat(0.2, 0.5), 0.2);
/// ```
#[inline]
pub fn sat<T: Real>(v: T, lim: T) -> T {
    v.max(-lim).min(lim)
}

pub(crate) use crate::error::positive;

/// First-order rudder servo with angle and rate limits (MSS's ship models):
/// `δ̇ = sat((sat(δ_c, δ_max) − δ)/T_δ, δ̇_max)` (rad/s).
///
/// # Example
/// ```
/// use marine_core::models::rudder::RudderServo;
///
/// let servo = RudderServo::<f64>::from_degrees(35.0, 2.3, 1.0).unwrap();
/// // A 40° command from 0°: limited to 35° and then to 2.3°/s.
/// approx::assert_relative_eq!(servo.rate(0.0, 40f64.to_radians()), 2.3f64.to_radians());
/// // Close to the command the servo is a first-order lag: δ̇ = (δ_c − δ)/T_δ.
/// approx::assert_relative_eq!(servo.rate(0.10, 0.11), 0.01, epsilon = 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RudderServo<T: Real = f64> {
    /// Maximum rudder angle `δ_max` (rad).
    pub max_angle: T,
    /// Maximum rudder rate `δ̇_max` (rad/s).
    pub max_rate: T,
    /// Time constant `T_δ` (s).
    pub time_constant: T,
}

impl<T: Real> RudderServo<T> {
    /// A servo with the limits in degrees and deg/s, as the sources give them (converted once).
    ///
    /// # Errors
    /// [`Error::OutOfRange`](crate::error::Error::OutOfRange) / [`Error::NonFinite`](crate::error::Error::NonFinite) unless all three are finite and `> 0`.
    pub fn from_degrees(
        max_angle_deg: f64,
        max_rate_deg_s: f64,
        time_constant: f64,
    ) -> Result<Self> {
        let d2r = core::f64::consts::PI / 180.0;
        Ok(Self {
            max_angle: positive("max_angle", cst::<T>(max_angle_deg * d2r))?,
            max_rate: positive("max_rate", cst::<T>(max_rate_deg_s * d2r))?,
            time_constant: positive("time_constant", cst::<T>(time_constant))?,
        })
    }

    /// The rudder rate `δ̇ = sat((sat(δ_c, δ_max) − δ)/T_δ, δ̇_max)` (rad/s) for the actual angle
    /// `δ` and the command `δ_c` (rad).
    #[inline]
    pub fn rate(&self, delta: T, delta_c: T) -> T {
        let dc = sat(delta_c, self.max_angle);
        sat((dc - delta) / self.time_constant, self.max_rate)
    }
}

/// The servo on another scalar: `δ_max` (rad), `δ̇_max` (rad/s), `T_δ` (s) converted.
impl<T: Real> crate::model::Cast for RudderServo<T> {
    type On<S: Real> = RudderServo<S>;

    fn cast<S: Real>(&self) -> crate::error::Result<RudderServo<S>> {
        use crate::model::recast;
        Ok(RudderServo {
            max_angle: recast(self.max_angle),
            max_rate: recast(self.max_rate),
            time_constant: recast(self.time_constant),
        })
    }
}
