//! Norrbin's nonlinear heading (autopilot) model with rudder machinery, and the two ships MSS
//! gives for it: a 100 m frigate and the 45 m recreational craft Zeefakkel (N. H. Norrbin, "On the
//! design and analysis of the zig-zag test on base of quasi-linear frequency response", SSPA
//! report 104-3, 1963; J. van Amerongen, "Adaptive steering of ships — a model reference approach
//! to improved maneuvering and economical course keeping", PhD thesis, Delft University of
//! Technology, 1982; MSS `CRAFT/SHIP/models/frigate.m` and `zeefakkel.m`).
//!
//! ```text
//! ψ̇ = r
//! T ṙ + n₃ r³ + n₁ r = K δ + d_r
//! δ̇ = sat((sat(δ_c, δ_max) − δ)/T_δ, δ̇_max)
//! ẋ = U cos ψ,   ẏ = U sin ψ
//! ```
//!
//! `K` (1/s), `T` (s) and `n₃` (s²/rad²) depend on the speed `U` and are interpolated linearly,
//! with linear extrapolation beyond the end points (MSS `interp1(…, 'linear', 'extrap')`), from
//! van Amerongen's tables; `n₁ = 1` (course-stable ships). The tables are evaluated **once**, in
//! the constructor, for a fixed speed `U`. Both ships have `δ_max = 30°`, `δ̇_max = 10°/s`,
//! `T_δ = 1 s`. A positive rudder angle turns to starboard (`K > 0`).
//!
//! | ship | `U` range (m/s) | table `U: K, T, n₃` |
//! |---|---|---|
//! | frigate | 5–12 | 6: 0.08, 20, 0.4; 9: 0.18, 27, 0.6; 12: 0.23, 21, 0.3 |
//! | Zeefakkel | 1–7 | 2: 0.15, 33; 2.6: 0.19, 33; 3.6: 0.29, 33; 4: 0.37, 33; 5: 0.50, 31; 6.2: 0.83, 43; `n₃ = 0.4` |
//!
//! # State layout and the map to MSS
//! The state is `x = [x, y, ψ, r, δ]` (m, m, rad, rad/s, rad), the input `[δ_c]` (rad). MSS's
//! `[psi_dot, r_dot, delta_dot] = frigate(r, U, delta, delta_c, d_r)` returns `ẋ[2..5]`;
//! `U` is the constructor's speed and `d_r` the argument of [`Norrbin::acceleration`].
//!
//! A second form, `x = [x, y, ψ, u, v, r, δ]` (`Model<T, 7, 1>`,
//! [`MANEUVERING_STATE_NAMES`]), holds `u` and `v` constant so that the trials of
//! [`crate::maneuvering`] run on the heading model with
//! [`ShipLayout::SHIP_3DOF`](crate::maneuvering::ShipLayout::SHIP_3DOF).
//!
//! ## Differences from MSS (deliberate)
//! * The track `x, y` is part of the state (the heading model moves at the constant speed `U`
//!   along `ψ`; MSS returns only the heading, yaw-rate and rudder rates).
//! * `d_r` has the units of `K δ`, rad/s (an equivalent rudder disturbance); MSS's help text
//!   calls it a yaw moment in N·m, which the equation cannot hold.
//! * A speed outside the model's range is [`Error::OutOfRange`] naming `U` (MSS: `error`).
//!
//! ## External force (not in MSS)
//! Norrbin's equation is the yaw equation `m₃₃ ṙ + d (n₃ r³ + n₁ r) = N_δ δ + N` divided by the
//! linear yaw damping `d` (N·m·s/rad), with `T = m₃₃/d` and `K = N_δ/d`; `m₃₃ = I_z − N_ṙ`
//! (kg·m²) is the yaw inertia with added mass. An external yaw moment `N` (N·m) therefore adds
//!
//! ```text
//! Δṙ = N / m₃₃      (the equivalent disturbance d_r = N/d = N T/m₃₃, rad/s)
//! ```
//!
//! The tables give `K` and `T` only, not `m₃₃`: set it with [`Norrbin::with_yaw_inertia`] (no
//! inertia is assumed for the frigate or the Zeefakkel); without it a non-zero `N` is
//! [`Error::Unsupported`]. The heading model has constant speed and no sway, roll or pitch, so
//! `X`, `Y`, `Z`, `K` and `M` of `w = [X, Y, Z, K, M, N]` are refused.

use nalgebra::{SVector, Vector1, Vector6};

use super::rudder::{RudderServo, positive};
use crate::error::{Error, Result, check_finite};
use crate::model::Model;
use crate::model::planar::{self, SURGE_SWAY_YAW};
use crate::model::{InputSpec, Quantity, Signature};
use crate::real::{Real, cst, to_f64};

/// Names of the five states `[x, y, ψ, r, δ]`, in order.
pub const STATE_NAMES: [&str; 5] = ["x", "y", "psi", "r", "delta"];
/// Name of the input: the commanded rudder angle `δ_c` (rad).
pub const INPUT_NAMES: [&str; 1] = ["delta_c"];

/// Names, units and roles of the Norrbin heading model: `x = [x, y, ψ, r, δ]`, `u = [δ_c]` (rad;
/// the frigate and the Zeefakkel saturate at ±30°, other instances at their own limit).
pub const SIGNATURE: Signature = Signature::plain("norrbin", &STATES, &[RUDDER_INPUT], 3);
/// `[x, y, ψ]`, then `r` and `δ`.
const STATES: [Quantity; 5] = planar::states(
    SURGE_SWAY_YAW.split_at(3).0,
    &[SURGE_SWAY_YAW[5], planar::RUDDER_STATE],
);

/// The rudder command of the Norrbin models (±30°, the frigate's and the Zeefakkel's limit).
const RUDDER_INPUT: InputSpec = planar::rudder_command(30.0, 1);

/// The 7-state maneuvering form `x = [x, y, ψ, u, v, r, δ]` (`u = U`, `v = 0` held).
pub const MANEUVERING_SIGNATURE: Signature = Signature::plain(
    "norrbin",
    &planar::SURGE_SWAY_YAW_RUDDER,
    &[RUDDER_INPUT],
    3,
);
/// Names of the seven states of the maneuvering form `[x, y, ψ, u, v, r, δ]`, in order (the
/// layout [`ShipLayout::SHIP_3DOF`](crate::maneuvering::ShipLayout::SHIP_3DOF) of the ship
/// models, so that the trials of [`crate::maneuvering`] run on a heading model).
pub const MANEUVERING_STATE_NAMES: [&str; 7] = ["x", "y", "psi", "u", "v", "r", "delta"];

/// Frigate table `[U (m/s), K (1/s), T (s), n₃]` (van Amerongen 1982; MSS frigate.m).
const FRIGATE: [[f64; 4]; 3] = [
    [6.0, 0.08, 20.0, 0.4],
    [9.0, 0.18, 27.0, 0.6],
    [12.0, 0.23, 21.0, 0.3],
];
/// Zeefakkel table `[U (m/s), K (1/s), T (s)]`, `n₃ = 0.4` (van Amerongen 1982; MSS zeefakkel.m).
const ZEEFAKKEL: [[f64; 3]; 6] = [
    [2.0, 0.15, 33.0],
    [2.6, 0.19, 33.0],
    [3.6, 0.29, 33.0],
    [4.0, 0.37, 33.0],
    [5.0, 0.50, 31.0],
    [6.2, 0.83, 43.0],
];

/// Linear interpolation of `ys` over the increasing `xs` at `x`, extrapolating the end segments
/// (MSS `interp1(xs, ys, x, 'linear', 'extrap')`).
fn interp_extrap<T: Real>(xs: &[f64], ys: &[f64], x: T) -> T {
    let n = xs.len();
    let mut i = 0;
    while i + 2 < n && x > cst(xs[i + 1]) {
        i += 1;
    }
    let (x0, x1, y0, y1) = (
        cst::<T>(xs[i]),
        cst::<T>(xs[i + 1]),
        cst::<T>(ys[i]),
        cst::<T>(ys[i + 1]),
    );
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Norrbin's nonlinear heading model with a rate-limited rudder: `Model<T, 5, 1>`.
///
/// State `x = [x, y, ψ, r, δ]` (m, m, rad, rad/s, rad), input `[δ_c]` (rad). Build one with
/// [`Norrbin::frigate`], [`Norrbin::zeefakkel`] or [`Norrbin::new`]. See the
/// [module documentation](self).
///
/// # Example
/// ```
/// use marine_core::models::norrbin::Norrbin;
/// use marine_core::model::Model;
/// use nalgebra::{SVector, Vector1};
///
/// let frigate = Norrbin::frigate(9.0).unwrap();
/// approx::assert_relative_eq!(frigate.gain(), 0.18);          // K at 9 m/s (table point)
/// let x = SVector::<f64, 5>::from([0.0, 0.0, 0.0, 0.0, 0.1]);
/// let xdot = frigate.derivative(0.0, &x, &Vector1::new(0.1)).unwrap();
/// approx::assert_relative_eq!(xdot[3], 0.18 * 0.1 / 27.0);     // ṙ = K δ / T from rest
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Norrbin<T: Real = f64> {
    speed: T,
    k: T,
    t: T,
    n1: T,
    n3: T,
    rudder: RudderServo<T>,
    /// The yaw inertia `m₃₃ = I_z − N_ṙ` (kg·m²), if given ([`Norrbin::with_yaw_inertia`]).
    yaw_inertia: Option<T>,
}

impl<T: Real> Norrbin<T> {
    /// A Norrbin model with gain `k` (1/s), time constant `t` (s, > 0), coefficients `n1`
    /// (dimensionless) and `n3` (s²/rad²), forward speed `speed` (m/s, ≥ 0, used only for the
    /// track) and rudder servo `rudder`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite value; [`Error::OutOfRange`] for `t ≤ 0` or
    /// `speed < 0`.
    pub fn new(k: T, t: T, n1: T, n3: T, speed: T, rudder: RudderServo<T>) -> Result<Self> {
        check_finite("k, n1, n3, speed", [k, n1, n3, speed].iter())?;
        let t = positive("t", t)?;
        if speed < T::zero() {
            return Err(Error::OutOfRange {
                name: "speed",
                value: to_f64(speed),
                expected: ">= 0",
            });
        }
        positive("rudder.max_angle", rudder.max_angle)?;
        positive("rudder.max_rate", rudder.max_rate)?;
        positive("rudder.time_constant", rudder.time_constant)?;
        Ok(Self {
            speed,
            k,
            t,
            n1,
            n3,
            rudder,
            yaw_inertia: None,
        })
    }

    /// The model with the yaw inertia `m₃₃ = I_z − N_ṙ` (kg·m², rigid body plus added mass), so
    /// that [`Model::derivative_forced`] can take an external yaw moment `N`: `Δṙ = N/m₃₃`
    /// (module documentation). The heading dynamics without `w` do not depend on it.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::OutOfRange`] (naming `yaw_inertia`) unless `m₃₃` is finite
    /// and `> 0`.
    pub fn with_yaw_inertia(mut self, m33: T) -> Result<Self> {
        self.yaw_inertia = Some(positive("yaw_inertia", m33)?);
        Ok(self)
    }

    /// The yaw inertia `m₃₃` (kg·m²) given to [`Norrbin::with_yaw_inertia`], if any.
    pub fn yaw_inertia(&self) -> Option<T> {
        self.yaw_inertia
    }

    /// Adds `Δṙ = N/m₃₃` of the external force `w` to the yaw-rate row `row` of `xdot`.
    fn add_yaw_moment<const N: usize>(
        &self,
        xdot: &mut SVector<T, N>,
        row: usize,
        w: &Vector6<T>,
    ) -> Result<()> {
        let n = Vector1::new(planar::yaw_moment(w)?);
        match self.yaw_inertia {
            Some(m33) => planar::add_acceleration(xdot, [row], &Vector1::new(T::one() / m33), &n),
            None if n[0] == T::zero() => Ok(()),
            None => Err(Error::Unsupported {
                what: "a yaw moment on a Norrbin model without its yaw inertia (set it with Norrbin::with_yaw_inertia)",
            }),
        }
    }

    fn check_speed(u: T, lo: f64, hi: f64, expected: &'static str) -> Result<()> {
        if !u.is_finite() {
            return Err(Error::NonFinite { name: "U" });
        }
        if u < cst(lo) || u > cst(hi) {
            return Err(Error::OutOfRange {
                name: "U",
                value: to_f64(u),
                expected,
            });
        }
        Ok(())
    }

    /// The 100 m frigate of van Amerongen (1982) at the speed `u` (m/s, 5–12; MSS `frigate`):
    /// `K`, `T`, `n₃` interpolated from the table at 6, 9 and 12 m/s (extrapolated below 6 m/s).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `U` outside 5–12 m/s; [`Error::NonFinite`].
    pub fn frigate(u: T) -> Result<Self> {
        Self::check_speed(u, 5.0, 12.0, "in [5, 12] m/s (frigate)")?;
        let us = FRIGATE.map(|r| r[0]);
        let col = |j: usize| FRIGATE.map(|r| r[j]);
        Self::new(
            interp_extrap(&us, &col(1), u),
            interp_extrap(&us, &col(2), u),
            T::one(),
            interp_extrap(&us, &col(3), u),
            u,
            RudderServo::from_degrees(30.0, 10.0, 1.0)?,
        )
    }

    /// The 45 m recreational craft Zeefakkel of van Amerongen (1982) at the speed `u` (m/s, 1–7;
    /// MSS `zeefakkel`): `K`, `T` interpolated from the table at 2–6.2 m/s (extrapolated beyond),
    /// `n₃ = 0.4`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `U` outside 1–7 m/s; [`Error::NonFinite`].
    pub fn zeefakkel(u: T) -> Result<Self> {
        Self::check_speed(u, 1.0, 7.0, "in [1, 7] m/s (zeefakkel)")?;
        let us = ZEEFAKKEL.map(|r| r[0]);
        let col = |j: usize| ZEEFAKKEL.map(|r| r[j]);
        Self::new(
            interp_extrap(&us, &col(1), u),
            interp_extrap(&us, &col(2), u),
            T::one(),
            cst(0.4),
            u,
            RudderServo::from_degrees(30.0, 10.0, 1.0)?,
        )
    }

    /// The forward speed `U` (m/s) the parameters were interpolated at.
    pub fn speed(&self) -> T {
        self.speed
    }

    /// The Nomoto gain `K` (1/s).
    pub fn gain(&self) -> T {
        self.k
    }

    /// The Nomoto time constant `T` (s).
    pub fn time_constant(&self) -> T {
        self.t
    }

    /// Norrbin's coefficients `(n₁, n₃)`.
    pub fn norrbin_coefficients(&self) -> (T, T) {
        (self.n1, self.n3)
    }

    planar::rudder_accessors!(
        "The rudder servo (30°, 10°/s, `T_δ` = 1 s for both ships).",
        "",
        ""
    );

    /// The yaw acceleration `ṙ = (K δ + d_r − n₃ r³ − n₁ r)/T` (rad/s²) for the yaw rate `r`
    /// (rad/s), the rudder angle `δ` (rad) and the disturbance `d_r` (rad/s, in the units of `K δ`).
    pub fn acceleration(&self, r: T, delta: T, d_r: T) -> T {
        (self.k * delta + d_r - self.n3 * r * r * r - self.n1 * r) / self.t
    }
}

impl<T: Real> Model<T, 5, 1> for Norrbin<T> {
    /// `ẋ = [U cos ψ, U sin ψ, r, ṙ, δ̇]` for `x = [x, y, ψ, r, δ]`, `u = [δ_c]`, `d_r = 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite state or input, or a rate that overflows (the
    /// `n₃ r³` term of a yaw rate near `10¹⁰⁰` rad/s).
    fn derivative(&self, _t: T, x: &SVector<T, 5>, u: &Vector1<T>) -> Result<SVector<T, 5>> {
        planar::check_state_and_input!(x, u);
        let (s, c) = x[2].sin_cos();
        let x_dot = SVector::<T, 5>::from([
            self.speed * c,
            self.speed * s,
            x[3],
            self.acceleration(x[3], x[4], T::zero()),
            self.rudder.rate(x[4], u[0]),
        ]);
        check_finite("x_dot", x_dot.iter())?;
        Ok(x_dot)
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 5>, _u: &Vector1<T>) -> Result<SVector<T, 5>> {
        check_finite("x", x.iter())?;
        let (s, c) = x[2].sin_cos();
        Ok(SVector::<T, 5>::from([
            self.speed * c,
            self.speed * s,
            x[3],
            T::zero(),
            T::zero(),
        ]))
    }

    /// `ẋ` under the external force `w`: `ṙ` gains `N/m₃₃` (module documentation).
    ///
    /// # Errors
    /// As [`Model::derivative`]; [`Error::Unsupported`] for a non-zero `X`, `Y`, `Z`, `K` or `M`,
    /// or a non-zero `N` without the yaw inertia ([`Norrbin::with_yaw_inertia`]);
    /// [`Error::NonFinite`] for a non-finite `N`.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 5>,
        u: &Vector1<T>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 5>> {
        let mut xdot = self.derivative(t, x, u)?;
        self.add_yaw_moment(&mut xdot, 3, w)?;
        Ok(xdot)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        SIGNATURE
    }
}

impl<T: Real> Model<T, 7, 1> for Norrbin<T> {
    /// The maneuvering form, `x = [x, y, ψ, u, v, r, δ]`, `u = [δ_c]`:
    /// `ẋ = [u cos ψ − v sin ψ, u sin ψ + v cos ψ, r, 0, 0, ṙ, δ̇]` with `ṙ`, `δ̇` as in the
    /// 5-state form. The heading model has no surge or sway dynamics: `u` and `v` keep their
    /// initial values (start them at `u = U`, [`Norrbin::speed`], and `v = 0`), so a turn has no
    /// speed loss and no drift angle.
    ///
    /// # Errors
    /// As the 5-state form.
    fn derivative(&self, _t: T, x: &SVector<T, 7>, u: &Vector1<T>) -> Result<SVector<T, 7>> {
        planar::check_state_and_input!(x, u);
        let e = planar::planar_position_rate(x[2], x[3], x[4], x[5]);
        let x_dot = SVector::<T, 7>::from([
            e[0],
            e[1],
            e[2],
            T::zero(),
            T::zero(),
            self.acceleration(x[5], x[6], T::zero()),
            self.rudder.rate(x[6], u[0]),
        ]);
        check_finite("x_dot", x_dot.iter())?;
        Ok(x_dot)
    }

    /// As the 5-state form: `ṙ` gains `N/m₃₃`.
    ///
    /// # Errors
    /// As the 5-state form.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, 7>,
        u: &Vector1<T>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, 7>> {
        let mut xdot = self.derivative(t, x, u)?;
        self.add_yaw_moment(&mut xdot, 5, w)?;
        Ok(xdot)
    }

    fn position_rate(&self, _t: T, x: &SVector<T, 7>, _u: &Vector1<T>) -> Result<SVector<T, 7>> {
        planar::checked_position_rate(x)
    }

    fn position_len(&self) -> usize {
        3
    }

    fn signature(&self) -> Signature {
        MANEUVERING_SIGNATURE
    }
}

/// The Norrbin model on another scalar: `K` (1/s), `T` (s), `n₁`, `n₃` (s²/rad²), the speed
/// (m/s), the rudder servo and the yaw inertia (kg·m², if set) converted; no current (`E = 0`).
impl<T: Real> crate::model::Cast for Norrbin<T> {
    type On<S: Real> = Norrbin<S>;

    fn cast<S: Real>(&self) -> Result<Norrbin<S>> {
        use crate::model::recast;
        let model = Norrbin::new(
            recast(self.k),
            recast(self.t),
            recast(self.n1),
            recast(self.n3),
            recast(self.speed),
            self.rudder.cast()?,
        )?;
        match self.yaw_inertia {
            Some(m33) => model.with_yaw_inertia(recast(m33)),
            None => Ok(model),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::FixedStep;
    use crate::simulation::simulate;
    use approx::assert_relative_eq;

    #[test]
    fn tables_are_interpolated_and_extrapolated() {
        let f = Norrbin::frigate(7.5).unwrap();
        assert_relative_eq!(f.gain(), 0.13, max_relative = 1e-14);
        assert_relative_eq!(f.time_constant(), 23.5, max_relative = 1e-14);
        assert_relative_eq!(f.norrbin_coefficients().1, 0.5, max_relative = 1e-14);
        let f = Norrbin::frigate(5.0).unwrap(); // below the table: first segment extended
        assert_relative_eq!(f.gain(), 0.08 - 0.1 / 3.0, max_relative = 1e-14);
        let z = Norrbin::zeefakkel(7.0).unwrap(); // above the table
        assert_relative_eq!(z.gain(), 0.83 + 0.8 * (0.33 / 1.2), max_relative = 1e-14);
        assert_relative_eq!(z.time_constant(), 43.0 + 0.8 * 10.0, max_relative = 1e-14);
        let z = Norrbin::zeefakkel(4.0).unwrap();
        assert_relative_eq!(z.gain(), 0.37);
    }

    #[test]
    fn speed_range_is_checked() {
        for u in [4.9, 12.1, f64::NAN] {
            assert!(Norrbin::frigate(u).is_err());
        }
        for u in [0.9, 7.1, f64::INFINITY] {
            assert!(Norrbin::zeefakkel(u).is_err());
        }
        assert!(matches!(
            Norrbin::frigate(4.0),
            Err(Error::OutOfRange { name: "U", .. })
        ));
        let r = RudderServo::from_degrees(30.0, 10.0, 1.0).unwrap();
        assert!(Norrbin::new(0.1, 0.0, 1.0, 0.0, 5.0, r).is_err());
        assert!(Norrbin::new(0.1, 10.0, 1.0, 0.0, -5.0, r).is_err());
    }

    #[test]
    fn steady_turn_and_rudder_limits() {
        let m = Norrbin::frigate(9.0).unwrap();
        let x0 = SVector::<f64, 5>::zeros();
        let inputs = [Vector1::new(1.0); 6000]; // beyond 30°
        let mut out = [SVector::<f64, 5>::zeros(); 6001];
        simulate(&m, FixedStep::Rk4, 0.0, 0.05, &x0, &inputs, &mut out).unwrap();
        let dmax = 30f64.to_radians();
        for w in out.windows(2) {
            assert!(w[1][4] <= dmax + 1e-12);
            assert!(w[1][4] - w[0][4] <= 10f64.to_radians() * 0.05 * (1.0 + 1e-12));
        }
        // Steady yaw rate: n₃ r³ + r = K δ_max.
        let r = out[6000][3];
        // (300 s = 11 time constants after the rudder reached 30°.)
        assert_relative_eq!(0.6 * r * r * r + r, 0.18 * dmax, max_relative = 1e-4);
        // Track at constant speed.
        let xf = out[6000];
        assert!((xf[0] * xf[0] + xf[1] * xf[1]).sqrt() <= 9.0 * 300.0);
    }

    #[test]
    fn external_yaw_moment_through_the_yaw_inertia() {
        use crate::model::planar::testing::check_forced;
        use crate::model::testing::Rng;
        let mut rng = Rng::new(0x40bb);
        let m33 = 4.2e9; // an arbitrary yaw inertia (kg m²), not the frigate's
        let ship = Norrbin::frigate(9.0)
            .unwrap()
            .with_yaw_inertia(m33)
            .unwrap();
        let m_dim = nalgebra::Matrix1::new(m33);
        for _ in 0..20 {
            let (psi, r, delta) = (
                rng.uniform(-3.0, 3.0),
                rng.uniform(-0.02, 0.02),
                rng.uniform(-0.5, 0.5),
            );
            let n = Vector1::new(rng.uniform(-1e7, 1e7));
            let u = Vector1::new(rng.uniform(-0.5, 0.5));
            let x5 = SVector::<f64, 5>::from([1.0, 2.0, psi, r, delta]);
            let x7 = SVector::<f64, 7>::from([1.0, 2.0, psi, 9.0, 0.0, r, delta]);
            check_forced::<_, 5, 1, 1>(&ship, &x5, &u, [3], [5], &m_dim, &n);
            check_forced::<_, 7, 1, 1>(&ship, &x7, &u, [5], [5], &m_dim, &n);
            // The same as the equivalent disturbance d_r = N T/m₃₃ inside the equation.
            let w = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, n[0]);
            let free = Model::<f64, 5, 1>::derivative(&ship, 0.0, &x5, &u).unwrap();
            let forced = Model::<f64, 5, 1>::derivative_forced(&ship, 0.0, &x5, &u, &w).unwrap();
            let d_r = n[0] * ship.time_constant() / m33;
            let expected = ship.acceleration(r, delta, d_r) - ship.acceleration(r, delta, 0.0);
            assert_relative_eq!(forced[3] - free[3], expected, max_relative = 1e-9);
        }
        // Without the inertia: w = 0 passes, a yaw moment is refused, the others too.
        let bare = Norrbin::zeefakkel(3.0).unwrap();
        assert_eq!(bare.yaw_inertia(), None);
        let x = SVector::<f64, 5>::from([0.0, 0.0, 0.1, 0.01, 0.1]);
        let u = Vector1::new(0.2);
        assert_eq!(
            bare.derivative_forced(0.0, &x, &u, &Vector6::zeros())
                .unwrap(),
            bare.derivative(0.0, &x, &u).unwrap()
        );
        for k in 0..6 {
            let mut w = Vector6::zeros();
            w[k] = 1.0;
            assert!(matches!(
                bare.derivative_forced(0.0, &x, &u, &w),
                Err(Error::Unsupported { .. })
            ));
        }
    }

    #[test]
    fn yaw_inertia_is_checked_and_cast() {
        use crate::model::Cast;
        let f = Norrbin::frigate(8.0).unwrap();
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(f.clone().with_yaw_inertia(bad).is_err());
        }
        assert!(matches!(
            f.clone().with_yaw_inertia(-1.0),
            Err(Error::OutOfRange {
                name: "yaw_inertia",
                ..
            })
        ));
        let f = f.with_yaw_inertia(3e9).unwrap();
        let f32m: Norrbin<f32> = f.cast().unwrap();
        assert_eq!(f32m.yaw_inertia(), Some(3e9));
        let bare: Norrbin<f32> = Norrbin::frigate(8.0).unwrap().cast().unwrap();
        assert_eq!(bare.yaw_inertia(), None);
    }

    #[test]
    fn runs_in_f32() {
        let m = Norrbin::<f32>::zeefakkel(3.0).unwrap();
        let f = m
            .derivative(
                0.0,
                &SVector::<f32, 5>::from([0.0, 0.0, 0.1, 0.01, 0.1]),
                &Vector1::new(0.2),
            )
            .unwrap();
        assert!(f.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn an_overflowing_rate_is_an_error_not_an_infinity() {
        let ship = Norrbin::<f64>::frigate(8.0).unwrap();
        let x = SVector::<f64, 5>::from([0.0, 0.0, 0.0, 1e300, 0.0]);
        assert!(matches!(
            ship.derivative(0.0, &x, &Vector1::new(0.0)),
            Err(Error::NonFinite { name: "x_dot" })
        ));
    }

    #[test]
    fn the_maneuvering_form_runs_the_turning_circle_to_the_steady_radius() {
        // Independent route: the steady yaw rate solves n₃ r³ + n₁ r = K δ (a cubic with one
        // real root for n₁, n₃ > 0), and the steady radius is U / r.
        use crate::maneuvering::{ShipLayout, TrialConfig, turning_circle};
        let ship = Norrbin::<f64>::frigate(8.0).unwrap();
        let (n1, n3) = ship.norrbin_coefficients();
        let delta = 20f64.to_radians();
        let (k, u) = (ship.gain(), ship.speed());
        let mut r = k * delta / n1;
        for _ in 0..60 {
            r -= (n3 * r * r * r + n1 * r - k * delta) / (3.0 * n3 * r * r + n1);
        }
        let mut x0 = SVector::<f64, 7>::zeros();
        x0[3] = u;
        let cfg = TrialConfig::new(ShipLayout::SHIP_3DOF, 100.0, 0.1);
        let m = turning_circle(&ship, &cfg, &x0, delta, 10.0, 900.0, |_, _, _| {}).unwrap();
        let radius = m.steady_turning_radius.unwrap();
        assert!(
            (radius - u / r).abs() < 1e-3 * radius,
            "{radius} vs {}",
            u / r
        );
        assert!(m.speed_loss.abs() < 1e-12 && m.tactical_diameter.unwrap() > 0.0);
        // The 5- and 7-state forms have the same heading dynamics.
        let x5 = SVector::<f64, 5>::from([1.0, 2.0, 0.3, 0.05, 0.1]);
        let x7 = SVector::<f64, 7>::from([1.0, 2.0, 0.3, u, 0.0, 0.05, 0.1]);
        let u0 = Vector1::new(0.2);
        let f5 = Model::<f64, 5, 1>::derivative(&ship, 0.0, &x5, &u0).unwrap();
        let f7 = Model::<f64, 7, 1>::derivative(&ship, 0.0, &x7, &u0).unwrap();
        for (a, b) in [(0, 0), (1, 1), (2, 2), (3, 5), (4, 6)] {
            assert!((f5[a] - f7[b]).abs() < 1e-12);
        }
    }
}
