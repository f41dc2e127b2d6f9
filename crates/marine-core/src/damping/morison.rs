//! Drag due to vortex shedding: Morison's drag term with a Reynolds-number dependent drag
//! coefficient (seed slides p. 27; Fossen 2021, §6.4; Faltinsen 1990, *Sea Loads on Ships and
//! Offshore Structures*, ch. 7).
//!
//! ```text
//! f(U) = −½ ρ C_D(Re) A |U| U,    Re = |U| D / ν
//! ```
//!
//! `f` is the force **on** the body (right-hand side, opposing U); as a left-hand-side damping
//! term it is `−f`. `ρ` (kg/m³) and the kinematic viscosity `ν` (m²/s) come from
//! [`Environment`].

use nalgebra::{Unit, Vector3, Vector6};

use crate::environment::Environment;
use crate::error::{Error, Result, check_finite};
use crate::real::{Real, cst, to_f64};

/// The Reynolds-number range `[1, 2·10⁵]` of the cylinder drag fit in
/// [`cylinder_drag_coefficient`] (White 2006): laminar separation up to the drag crisis.
pub const CYLINDER_DRAG_REYNOLDS_RANGE: (f64, f64) = (1.0, 2.0e5);

/// The Reynolds number `Re = |U| D / ν` (dimensionless) for a speed `U` (m/s), a characteristic
/// length `D` (m, the diameter for a cylinder) and the kinematic viscosity `ν` (m²/s).
///
/// # Example
/// ```
/// use marine_core::{damping::reynolds_number, Environment};
/// let env = Environment::<f64>::default();
/// let re = reynolds_number(-0.5, 0.2, env.kinematic_viscosity);
/// approx::assert_relative_eq!(re, 0.5 * 0.2 / 1.1883e-6);
/// ```
pub fn reynolds_number<T: Real>(speed: T, length: T, kinematic_viscosity: T) -> T {
    speed.abs() * length / kinematic_viscosity
}

/// The drag coefficient of a smooth circular cylinder in steady cross flow, the curve fit of
/// White (F. M. White, *Viscous Fluid Flow*, 3rd ed., McGraw-Hill 2006, curve fits of the
/// cylinder and sphere drag data):
///
/// ```text
/// C_D(Re) ≈ 1 + 10 Re^(−2/3),    1 ≤ Re ≤ 2·10⁵
/// ```
///
/// a fit to the measured curve, smooth and decreasing (C_D(1) = 11, C_D(10³) = 1.1,
/// C_D(2·10⁵) ≈ 1.003, consistent with the subcritical `C_D ≈ 1` of Antonelli's Table 2.2).
/// Above `Re = 2·10⁵` the fit is held at its end value (the evaluation uses `min(Re, 2·10⁵)`),
/// so C_D stays continuous; the drag crisis (C_D falling to 0.2–0.4 for 2·10⁵ < Re < 5·10⁵ and
/// recovering to 0.5–0.9 above ≈ 3·10⁶ depending on roughness, Faltinsen 1990, seed slides
/// p. 28) is **not** modelled — use [`DragCoefficient::Constant`] there. Below `Re = 1` the
/// formula is used as is (it under-predicts creeping-flow drag, where forces are negligible).
/// `Re = 0` gives +∞; [`MorisonMember`] never evaluates it there.
///
/// # Example
/// ```
/// use marine_core::damping::cylinder_drag_coefficient;
/// approx::assert_relative_eq!(cylinder_drag_coefficient(1000.0), 1.1, epsilon = 1e-12);
/// assert_eq!(cylinder_drag_coefficient(1e6), cylinder_drag_coefficient(2e5));
/// ```
pub fn cylinder_drag_coefficient<T: Real>(reynolds: T) -> T {
    let re = reynolds.abs().min(cst(CYLINDER_DRAG_REYNOLDS_RANGE.1));
    T::one() + cst::<T>(10.0) * re.powf(cst(-2.0 / 3.0))
}

/// Morison's drag on a body of projected area `A` (m²) moving at `U` (m/s) relative to the
/// water: `f = −½ ρ C_D A |U| U` (N), with the water density `ρ` (kg/m³) and the drag
/// coefficient `C_D` (dimensionless, based on `A`). The result opposes `U`.
///
/// # Example
/// ```
/// use marine_core::damping::morison_drag;
/// approx::assert_relative_eq!(morison_drag(1025.0, 1.0, 0.5, -2.0), 0.5 * 1025.0 * 0.5 * 4.0);
/// ```
pub fn morison_drag<T: Real>(density: T, drag_coefficient: T, area: T, speed: T) -> T {
    -cst::<T>(0.5) * density * drag_coefficient * area * speed.abs() * speed
}

/// How a [`MorisonMember`] gets its drag coefficient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DragCoefficient<T: Real = f64> {
    /// A fixed `C_D` (≥ 0), e.g. a supercritical value from Faltinsen's curves.
    Constant(T),
    /// `C_D(Re)` of a smooth circular cylinder in cross flow, [`cylinder_drag_coefficient`].
    CircularCylinder,
}

impl<T: Real> DragCoefficient<T> {
    /// `C_D` at the Reynolds number `Re` (dimensionless).
    pub fn value(&self, reynolds: T) -> T {
        match self {
            Self::Constant(c) => *c,
            Self::CircularCylinder => cylinder_drag_coefficient(reynolds),
        }
    }
}

/// A slender cylindrical member of a craft (a leg, brace, strut or thruster housing) with
/// Morison drag in cross flow, lumped at the member's centre (Faltinsen 1990, ch. 7; the
/// cross-flow or "independence" principle: only the velocity normal to the axis causes drag).
///
/// With the member centre at `r` (m, relative to CO in `{b}`), the unit axis `e`, diameter `D` and
/// length `L` (m), and the body velocity relative to the water `ν_r = [v; ω]`:
///
/// ```text
/// U   = v + ω × r,    U_n = U − (U·e) e,    Re = |U_n| D / ν
/// F   = −½ ρ C_D(Re) D L |U_n| U_n                    (N, on the craft)
/// τ   = [F; r × F] = H(r)ᵀ [F; 0]                     (N, N·m, at CO)
/// ```
///
/// The velocity variation along the member (from ω) is neglected, so the lumping needs `L`
/// small compared with the lever arm `|r|` or a small `ω L`. The power `νᵀ τ = U_nᵀ F ≤ 0`:
/// the member always dissipates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MorisonMember<T: Real = f64> {
    position: Vector3<T>,
    axis: Unit<Vector3<T>>,
    diameter: T,
    length: T,
    drag_coefficient: DragCoefficient<T>,
}

impl<T: Real> MorisonMember<T> {
    /// Builds a member at `position` (m) along `axis` (any non-zero vector, normalised here), of
    /// `diameter` and `length` (m, both > 0).
    ///
    /// # Errors
    /// [`Error::NonFinite`], or [`Error::OutOfRange`] for a diameter or length `≤ 0`, a zero
    /// axis, or a negative constant drag coefficient.
    ///
    /// # Example
    /// ```
    /// use marine_core::damping::{DragCoefficient, MorisonMember};
    /// use marine_core::Environment;
    /// use nalgebra::{Vector3, Vector6};
    /// // A vertical leg (0.3 m × 2 m) 5 m forward of CO, in 0.5 m/s sway.
    /// let leg = MorisonMember::new(Vector3::new(5.0, 0.0, 1.0), Vector3::z(), 0.3, 2.0,
    ///                              DragCoefficient::CircularCylinder).unwrap();
    /// let tau = leg.force(&Vector6::new(0.0, 0.5, 0.0, 0.0, 0.0, 0.0), &Environment::default());
    /// assert!(tau[1] < 0.0);  // the drag opposes the sway velocity...
    /// assert!(tau[5] < 0.0);  // ...and, acting forward of CO, turns the bow back
    /// ```
    pub fn new(
        position: Vector3<T>,
        axis: Vector3<T>,
        diameter: T,
        length: T,
        drag_coefficient: DragCoefficient<T>,
    ) -> Result<Self> {
        check_finite("position", position.iter())?;
        check_finite("axis", axis.iter())?;
        positive("diameter", diameter)?;
        positive("length", length)?;
        if let DragCoefficient::Constant(c) = drag_coefficient {
            if !c.is_finite() {
                return Err(Error::NonFinite {
                    name: "drag_coefficient",
                });
            }
            if c < T::zero() {
                return Err(Error::OutOfRange {
                    name: "drag_coefficient",
                    value: to_f64(c),
                    expected: ">= 0",
                });
            }
        }
        let n = axis.norm();
        if n <= T::zero() {
            return Err(Error::OutOfRange {
                name: "axis",
                value: to_f64(n),
                expected: "a non-zero vector (its norm must be > 0)",
            });
        }
        Ok(Self {
            position,
            axis: Unit::new_unchecked(axis / n),
            diameter,
            length,
            drag_coefficient,
        })
    }

    /// The member centre `r` (m, relative to CO in `{b}`).
    pub fn position(&self) -> Vector3<T> {
        self.position
    }

    /// The unit axis `e` (in `{b}`).
    pub fn axis(&self) -> Unit<Vector3<T>> {
        self.axis
    }

    /// The diameter `D` (m).
    pub fn diameter(&self) -> T {
        self.diameter
    }

    /// The length `L` (m).
    pub fn length(&self) -> T {
        self.length
    }

    /// How the drag coefficient is found.
    pub fn drag_coefficient(&self) -> DragCoefficient<T> {
        self.drag_coefficient
    }

    /// The cross-flow velocity `U_n = U − (U·e) e` at the member centre (m/s), with
    /// `U = v + ω × r` from the relative body velocity `ν_r` (m/s, rad/s).
    pub fn cross_flow_velocity(&self, nu_r: &Vector6<T>) -> Vector3<T> {
        let v = nu_r.fixed_rows::<3>(0) + nu_r.fixed_rows::<3>(3).cross(&self.position);
        let e = self.axis.as_ref();
        v - e * e.dot(&v)
    }

    /// The drag force and moment on the craft at CO, `τ = [F; r × F]` (N, N·m), for the body
    /// velocity relative to the water `ν_r`; ρ and ν from `env`. Zero cross flow gives exactly
    /// zero (the one branch: `C_D(Re)` is not evaluated at `Re = 0`).
    pub fn force(&self, nu_r: &Vector6<T>, env: &Environment<T>) -> Vector6<T> {
        let un = self.cross_flow_velocity(nu_r);
        let speed = un.norm();
        if speed <= T::zero() {
            return Vector6::zeros();
        }
        let re = reynolds_number(speed, self.diameter, env.kinematic_viscosity);
        let cd = self.drag_coefficient.value(re);
        let f =
            un * (-cst::<T>(0.5) * env.water_density * cd * self.diameter * self.length * speed);
        let m = self.position.cross(&f);
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    /// The same as a left-hand-side damping term, `−τ` (N, N·m).
    pub fn damping(&self, nu_r: &Vector6<T>, env: &Environment<T>) -> Vector6<T> {
        -self.force(nu_r, env)
    }
}

fn positive<T: Real>(name: &'static str, v: T) -> Result<()> {
    if !v.is_finite() {
        Err(Error::NonFinite { name })
    } else if v <= T::zero() {
        Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: "> 0",
        })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn drag_opposes_velocity_and_dissipates(
            axis in prop::array::uniform3(-1.0..1.0f64),
            r in prop::array::uniform3(-5.0..5.0f64),
            nu in prop::array::uniform6(-3.0..3.0f64),
            d in 0.01..2.0f64,
            cyl in any::<bool>(),
        ) {
            let axis = Vector3::from(axis);
            prop_assume!(axis.norm() > 1e-3);
            let drag = if cyl { DragCoefficient::CircularCylinder } else { DragCoefficient::Constant(0.7) };
            let m = MorisonMember::new(Vector3::from(r), axis, d, 1.5, drag).unwrap();
            let nu = Vector6::from(nu);
            let env = Environment::default();
            let tau = m.force(&nu, &env);
            let f = tau.fixed_rows::<3>(0).into_owned();
            let un = m.cross_flow_velocity(&nu);
            // F is anti-parallel to U_n, and normal to the axis.
            prop_assert!(f.dot(&un) <= 0.0);
            assert_relative_eq!(f.cross(&un).norm(), 0.0, epsilon = 1e-8 * (1.0 + f.norm() * un.norm()));
            prop_assert!(f.dot(&axis).abs() <= 1e-9 * (1.0 + f.norm()));
            // The generalized force does negative work at CO.
            prop_assert!(nu.dot(&tau) <= 1e-9);
            assert_relative_eq!(m.damping(&nu, &env), -tau);
        }

        /// C_D(Re) is continuous: small relative changes of Re give small changes of C_D, also
        /// across the end of the fit's range.
        #[test]
        fn cylinder_drag_coefficient_is_continuous(log_re in -1.0..7.0f64, h in -1e-7..1e-7f64) {
            let re = 10f64.powf(log_re);
            let (a, b) = (cylinder_drag_coefficient(re), cylinder_drag_coefficient(re * (1.0 + h)));
            // |dC_D/dRe| · Re ≤ (20/3) Re^(−2/3) ≤ 7 · 10^(2/3) on Re ≥ 0.1.
            prop_assert!((a - b).abs() <= 40.0 * h.abs() + 1e-15);
            prop_assert!(a >= 1.0);
        }
    }

    #[test]
    fn white_fit_values_and_range_end() {
        assert_relative_eq!(cylinder_drag_coefficient(1.0), 11.0);
        assert_relative_eq!(cylinder_drag_coefficient(1e3), 1.1, epsilon = 1e-12);
        let end = CYLINDER_DRAG_REYNOLDS_RANGE.1;
        let below = cylinder_drag_coefficient(end * (1.0 - 1e-12));
        let above = cylinder_drag_coefficient(end * (1.0 + 1e-12));
        assert_relative_eq!(below, above, epsilon = 1e-12);
        assert_relative_eq!(above, 1.0 + 10.0 * end.powf(-2.0 / 3.0));
        // Monotonically decreasing on the fit's range.
        let mut prev = f64::INFINITY;
        for k in 0..=53 {
            let c = cylinder_drag_coefficient(10f64.powf(k as f64 * 0.1));
            assert!(c < prev);
            prev = c;
        }
    }

    #[test]
    fn pure_cross_flow_equals_scalar_morison() {
        let env = Environment::<f64>::default();
        let m = MorisonMember::new(
            Vector3::zeros(),
            Vector3::z(),
            0.2,
            3.0,
            DragCoefficient::CircularCylinder,
        )
        .unwrap();
        let u = 0.8;
        let tau = m.force(&Vector6::new(u, 0.0, 0.0, 0.0, 0.0, 0.0), &env);
        let re = reynolds_number(u, 0.2, env.kinematic_viscosity);
        let f = morison_drag(
            env.water_density,
            cylinder_drag_coefficient(re),
            0.2 * 3.0,
            u,
        );
        assert_relative_eq!(tau[0], f, max_relative = 1e-12);
        // Axial flow gives no drag, zero velocity gives exactly zero.
        assert_eq!(
            m.force(&Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0), &env),
            Vector6::zeros()
        );
        assert_eq!(m.force(&Vector6::zeros(), &env), Vector6::zeros());
    }

    #[test]
    fn bad_inputs_are_named() {
        let c = DragCoefficient::CircularCylinder;
        let e = |p: Vector3<f64>, a: Vector3<f64>, d: f64, l: f64, c: DragCoefficient<f64>| {
            MorisonMember::new(p, a, d, l, c).unwrap_err()
        };
        let (p, a) = (Vector3::zeros(), Vector3::x());
        assert!(matches!(
            e(p, a, -0.1, 1.0, c),
            Error::OutOfRange {
                name: "diameter",
                ..
            }
        ));
        assert!(matches!(
            e(p, a, 0.1, 0.0, c),
            Error::OutOfRange { name: "length", .. }
        ));
        assert!(matches!(
            e(p, Vector3::zeros(), 0.1, 1.0, c),
            Error::OutOfRange { name: "axis", .. }
        ));
        assert!(matches!(
            e(Vector3::new(f64::NAN, 0.0, 0.0), a, 0.1, 1.0, c),
            Error::NonFinite { name: "position" }
        ));
        assert!(matches!(
            e(p, a, 0.1, 1.0, DragCoefficient::Constant(-1.0)),
            Error::OutOfRange {
                name: "drag_coefficient",
                ..
            }
        ));
    }

    #[test]
    fn works_in_f32() {
        let m = MorisonMember::<f32>::new(
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::y(),
            0.1,
            1.0,
            DragCoefficient::CircularCylinder,
        )
        .unwrap();
        let tau = m.force(
            &Vector6::new(0.5, 0.0, 0.2, 0.0, 0.0, 0.0),
            &Environment::default(),
        );
        assert!(tau[0] < 0.0 && tau[2] < 0.0 && tau.iter().all(|v| v.is_finite()));
    }
}
