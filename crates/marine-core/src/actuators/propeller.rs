//! Propellers: thrust and shaft torque from the shaft speed (Fossen 2021, §9.1; Carlton,
//! *Marine Propellers and Propulsion*, ch. 6; MSS `remus100`, `otter`; PythonVehicleSimulator
//! `lib/actuator.py` `thruster`).
//!
//! With the shaft speed `n` (rad/s; `n_r = n / 2π` in rev/s), the diameter `D` (m) and the
//! advance ratio `J = V_a / (n_r D)` at the advance speed `V_a = (1 − w) U` (m/s):
//!
//! ```text
//! open water:   T = ρ D⁴ K_T(J) n_r |n_r|,     Q = ρ D⁵ K_Q(J) n_r |n_r|       (N, N·m)
//! bollard fit:  T = k₊ n |n| (n > 0),   T = k₋ n |n| (n ≤ 0);   Q = q₊ n|n|, q₋ n|n|
//! ```
//!
//! The open-water curves are either Wageningen B-series polynomials
//! ([`wageningen`](crate::hydrodynamics::wageningen())) or their straight-line fit
//! `K_T = K_T0 + (K_Tmax − K_T0) J / J_max` (MSS `remus100`, Allen et al. 2000), used ahead
//! (`n > 0`); astern the bollard values `K_T(0)`, `K_Q(0)` apply, as in MSS. The bollard fit takes
//! different coefficients ahead and astern (MSS `otter`: `k₊ = 0.01108`, `k₋ = 0.006445`
//! N·s²/rad²). Thrust acts along the shaft axis at the propeller's position (a
//! [`crate::thrusters::Thruster`]), reduced by the thrust-deduction fraction `t`:
//! `τ = (1 − t) T [e; r × e]`. What the shaft torque does to the hull (roll reaction, its sign and
//! any empirical scaling) is left to the model.

use nalgebra::Vector6;

use crate::Environment;
use crate::error::{Error, Result};
use crate::hydrodynamics::wageningen;
use crate::real::{Real, cst, to_f64};
use crate::thrusters::Thruster;

/// How a [`Propeller`] turns its shaft speed into thrust and torque (formulas in the
/// [module documentation](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PropellerCurve<T: Real = f64> {
    /// `T = k n|n|` with `k = k_forward` for `n > 0` and `k_reverse` otherwise (N·s²/rad²), and
    /// the torque `Q = q n|n|` likewise (N·m·s²/rad²). No dependence on the advance speed.
    Quadratic {
        /// Thrust coefficient ahead `k₊ ≥ 0`.
        k_forward: T,
        /// Thrust coefficient astern `k₋ ≥ 0`.
        k_reverse: T,
        /// Torque coefficient ahead `q₊ ≥ 0`.
        q_forward: T,
        /// Torque coefficient astern `q₋ ≥ 0`.
        q_reverse: T,
    },
    /// The straight-line open-water fit `K_T = K_T0 + (K_Tmax − K_T0) J/J_max`,
    /// `K_Q = K_Q0 + (K_Qmax − K_Q0) J/J_max` ahead, `K_T0`, `K_Q0` astern.
    LinearOpenWater {
        /// `K_T` at `J = 0`.
        kt0: T,
        /// `K_Q` at `J = 0`.
        kq0: T,
        /// `K_T` at `J = J_max`.
        kt_max: T,
        /// `K_Q` at `J = J_max`.
        kq_max: T,
        /// The advance ratio `J_max > 0` of the second point.
        j_max: T,
    },
    /// Wageningen B-series: pitch ratio `P/D`, blade-area ratio `A_E/A_O`, number of blades `Z`;
    /// `K_T(J)`, `K_Q(J)` ahead (with `J ≥ 0`), `K_T(0)`, `K_Q(0)` astern.
    Wageningen {
        /// Pitch ratio `P/D`.
        pitch_ratio: T,
        /// Blade-area ratio `A_E/A_O`.
        area_ratio: T,
        /// Number of blades `Z`.
        blades: T,
    },
}

/// A propeller: diameter, open-water curve, wake and thrust deduction, and placement.
///
/// # Example
/// ```
/// use marine_core::actuators::{Propeller, PropellerCurve};
/// use marine_core::thrusters::Thruster;
/// use marine_core::Environment;
/// use nalgebra::Vector3;
/// // One Otter propeller (MSS otter.m): bollard fit, 0.395 m to port.
/// let curve = PropellerCurve::Quadratic { k_forward: 0.01108, k_reverse: 0.006445, q_forward: 0.0, q_reverse: 0.0 };
/// let placement = Thruster::main_propeller(Vector3::new(0.0, -0.395, 0.0)).unwrap();
/// let prop = Propeller::new(0.0, curve, 0.0, 0.0, placement).unwrap();
/// let env = Environment::default();
/// let (t_ahead, _) = prop.thrust_torque(100.0, 0.0, &env);
/// let (t_astern, _) = prop.thrust_torque(-100.0, 0.0, &env);
/// approx::assert_relative_eq!(t_ahead, 0.01108 * 1e4);
/// approx::assert_relative_eq!(t_astern, -0.006445 * 1e4);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propeller<T: Real = f64> {
    diameter: T,
    curve: PropellerCurve<T>,
    wake_fraction: T,
    thrust_deduction: T,
    placement: Thruster<T>,
}

fn non_negative<T: Real>(name: &'static str, v: T) -> Result<T> {
    if !v.is_finite() {
        Err(Error::NonFinite { name })
    } else if v < T::zero() {
        Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: ">= 0",
        })
    } else {
        Ok(v)
    }
}

fn fraction<T: Real>(name: &'static str, v: T) -> Result<T> {
    let v = non_negative(name, v)?;
    if v >= T::one() {
        return Err(Error::OutOfRange {
            name,
            value: to_f64(v),
            expected: "in [0, 1)",
        });
    }
    Ok(v)
}

impl<T: Real> Propeller<T> {
    /// A propeller of diameter `D` (m; `> 0` for the open-water curves, ignored by
    /// [`PropellerCurve::Quadratic`]), wake fraction `w ∈ [0, 1)` (`V_a = (1 − w) U`), thrust
    /// deduction `t ∈ [0, 1)` and placement (position and shaft direction).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `D ≤ 0` with an open-water curve (`"diameter"`), a negative
    /// coefficient (`"k_forward"`, …), `J_max ≤ 0` (`"j_max"`), `P/D ≤ 0`, `A_E/A_O ≤ 0` or
    /// `Z < 2`, `w` or `t` outside `[0, 1)`; [`Error::NonFinite`] for non-finite values.
    pub fn new(
        diameter: T,
        curve: PropellerCurve<T>,
        wake_fraction: T,
        thrust_deduction: T,
        placement: Thruster<T>,
    ) -> Result<Self> {
        let wake_fraction = fraction("wake_fraction", wake_fraction)?;
        let thrust_deduction = fraction("thrust_deduction", thrust_deduction)?;
        let positive = |name: &'static str, v: T| -> Result<T> {
            let v = non_negative(name, v)?;
            if v == T::zero() {
                return Err(Error::OutOfRange {
                    name,
                    value: 0.0,
                    expected: "> 0",
                });
            }
            Ok(v)
        };
        match curve {
            PropellerCurve::Quadratic {
                k_forward,
                k_reverse,
                q_forward,
                q_reverse,
            } => {
                non_negative("k_forward", k_forward)?;
                non_negative("k_reverse", k_reverse)?;
                non_negative("q_forward", q_forward)?;
                non_negative("q_reverse", q_reverse)?;
                if !diameter.is_finite() {
                    return Err(Error::NonFinite { name: "diameter" });
                }
            }
            PropellerCurve::LinearOpenWater {
                kt0,
                kq0,
                kt_max,
                kq_max,
                j_max,
            } => {
                positive("diameter", diameter)?;
                non_negative("kt0", kt0)?;
                non_negative("kq0", kq0)?;
                if !kt_max.is_finite() || !kq_max.is_finite() {
                    return Err(Error::NonFinite {
                        name: "kt_max, kq_max",
                    });
                }
                positive("j_max", j_max)?;
            }
            PropellerCurve::Wageningen {
                pitch_ratio,
                area_ratio,
                blades,
            } => {
                positive("diameter", diameter)?;
                crate::hydrodynamics::wageningen::check_geometry(pitch_ratio, area_ratio, blades)?;
            }
        }
        Ok(Self {
            diameter,
            curve,
            wake_fraction,
            thrust_deduction,
            placement,
        })
    }

    /// The diameter `D` (m).
    pub fn diameter(&self) -> T {
        self.diameter
    }

    /// The open-water curve.
    pub fn curve(&self) -> &PropellerCurve<T> {
        &self.curve
    }

    /// The position and shaft direction.
    pub fn placement(&self) -> &Thruster<T> {
        &self.placement
    }

    /// The thrust-deduction fraction `t`.
    pub fn thrust_deduction(&self) -> T {
        self.thrust_deduction
    }

    /// The open-water thrust `T` (N) and shaft torque `Q` (N·m) at the shaft speed `n` (rad/s)
    /// and the speed `U` (m/s) that sets the advance speed `V_a = (1 − w) U` (formulas in the
    /// [module documentation](self)). Plain math; `ρ` from `env`. Odd in `n` for a symmetric
    /// curve: `T(−n) = −T(n)` when `k₋ = k₊` (and for the open-water curves at `U = 0`).
    pub fn thrust_torque(&self, n: T, speed: T, env: &Environment<T>) -> (T, T) {
        let rho = env.water_density;
        match self.curve {
            PropellerCurve::Quadratic {
                k_forward,
                k_reverse,
                q_forward,
                q_reverse,
            } => {
                let nn = n * n.abs();
                if n > T::zero() {
                    (k_forward * nn, q_forward * nn)
                } else {
                    (k_reverse * nn, q_reverse * nn)
                }
            }
            PropellerCurve::LinearOpenWater {
                kt0,
                kq0,
                kt_max,
                kq_max,
                j_max,
            } => {
                let d = self.diameter;
                let d4 = d * d * d * d;
                let n_r = n / (cst::<T>(2.0) * T::pi());
                let nn = n_r * n_r.abs();
                if n_r > T::zero() {
                    // K(J) n_r² = K₀ n_r² + (K_max − K₀)/J_max (V_a/D) n_r, J = V_a/(n_r D).
                    let va_d = (T::one() - self.wake_fraction) * speed / d * n_r.abs();
                    (
                        rho * d4 * (kt0 * nn + (kt_max - kt0) / j_max * va_d),
                        rho * d4 * d * (kq0 * nn + (kq_max - kq0) / j_max * va_d),
                    )
                } else {
                    (rho * d4 * kt0 * nn, rho * d4 * d * kq0 * nn)
                }
            }
            PropellerCurve::Wageningen {
                pitch_ratio,
                area_ratio,
                blades,
            } => {
                let d = self.diameter;
                let d4 = d * d * d * d;
                let n_r = n / (cst::<T>(2.0) * T::pi());
                let nn = n_r * n_r.abs();
                let j = if n_r > T::zero() {
                    ((T::one() - self.wake_fraction) * speed / (n_r * d)).max(T::zero())
                } else {
                    T::zero()
                };
                match wageningen(j, pitch_ratio, area_ratio, blades) {
                    Ok(c) => (rho * d4 * c.kt * nn, rho * d4 * d * c.kq * nn),
                    Err(_) => (T::zero(), T::zero()),
                }
            }
        }
    }

    /// The generalised force of the thrust, `τ = (1 − t) T [e; r × e]` (N, N·m), and the shaft
    /// torque `Q` (N·m) at shaft speed `n` (rad/s) and speed `U` (m/s).
    #[inline(always)]
    pub fn force(&self, n: T, speed: T, env: &Environment<T>) -> (Vector6<T>, T) {
        let (t, q) = self.thrust_torque(n, speed, env);
        (
            self.placement.force((T::one() - self.thrust_deduction) * t),
            q,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Vector3;

    fn aft() -> Thruster<f64> {
        Thruster::main_propeller(Vector3::new(-0.8, 0.0, 0.0)).unwrap()
    }

    fn remus_curve() -> PropellerCurve<f64> {
        PropellerCurve::LinearOpenWater {
            kt0: 0.4566,
            kq0: 0.0700,
            kt_max: 0.1798,
            kq_max: 0.0312,
            j_max: 0.6632,
        }
    }

    #[test]
    fn quadratic_is_asymmetric_and_sign_preserving() {
        let curve = PropellerCurve::Quadratic {
            k_forward: 0.02,
            k_reverse: 0.01,
            q_forward: 0.001,
            q_reverse: 0.0005,
        };
        let p = Propeller::new(0.0, curve, 0.0, 0.0, aft()).unwrap();
        let env = Environment::default();
        for n in [1.0, 20.0, 100.0] {
            let (tp, qp) = p.thrust_torque(n, 1.0, &env);
            let (tn, qn) = p.thrust_torque(-n, 1.0, &env);
            assert_relative_eq!(tp, 0.02 * n * n);
            assert_relative_eq!(tn, -0.01 * n * n);
            assert_relative_eq!(qp, 0.001 * n * n);
            assert_relative_eq!(qn, -0.0005 * n * n);
        }
        assert_eq!(p.thrust_torque(0.0, 1.0, &env), (0.0, 0.0));
        // Symmetric coefficients: T(−n) = −T(n).
        let sym = PropellerCurve::Quadratic {
            k_forward: 0.02,
            k_reverse: 0.02,
            q_forward: 0.0,
            q_reverse: 0.0,
        };
        let p = Propeller::new(0.0, sym, 0.0, 0.0, aft()).unwrap();
        assert_relative_eq!(
            p.thrust_torque(37.0, 0.0, &env).0,
            -p.thrust_torque(-37.0, 0.0, &env).0
        );
    }

    #[test]
    fn open_water_closed_form_and_mss_remus_values() {
        let env = Environment {
            water_density: 1026.0,
            ..Default::default()
        };
        let p = Propeller::new(0.14, remus_curve(), 0.056, 0.1, aft()).unwrap();
        // At J = J_max the thrust is ρ D⁴ K_Tmax n_r²: choose U so that V_a/(n_r D) = J_max.
        let n = 1525.0 * 2.0 * core::f64::consts::PI / 60.0;
        let n_r = 1525.0 / 60.0;
        let u = 0.6632 * n_r * 0.14 / 0.944;
        let (t, q) = p.thrust_torque(n, u, &env);
        assert_relative_eq!(
            t,
            1026.0 * 0.14f64.powi(4) * 0.1798 * n_r * n_r,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            q,
            1026.0 * 0.14f64.powi(5) * 0.0312 * n_r * n_r,
            max_relative = 1e-12
        );
        // Astern: bollard coefficients, odd in n at U = 0.
        let (ta, _) = p.thrust_torque(-n, u, &env);
        assert_relative_eq!(
            ta,
            -1026.0 * 0.14f64.powi(4) * 0.4566 * n_r * n_r,
            max_relative = 1e-12
        );
        assert_relative_eq!(p.thrust_torque(n, 0.0, &env).0, -ta, max_relative = 1e-12);
        // The force acts along the shaft, reduced by (1 − t).
        let (tau, _) = p.force(n, u, &env);
        assert_relative_eq!(tau[0], 0.9 * t, max_relative = 1e-12);
        assert_relative_eq!(tau.fixed_rows::<5>(1).norm(), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn wageningen_curve_reuses_the_polynomials() {
        let env = Environment::default();
        let curve = PropellerCurve::Wageningen {
            pitch_ratio: 1.0,
            area_ratio: 0.718,
            blades: 3.0,
        };
        let p = Propeller::new(0.14, curve, 0.056, 0.0, aft()).unwrap();
        let n = 100.0;
        let n_r = n / (2.0 * core::f64::consts::PI);
        let j = 0.944 * 1.2 / (n_r * 0.14);
        let c = wageningen(j, 1.0, 0.718, 3.0).unwrap();
        let (t, q) = p.thrust_torque(n, 1.2, &env);
        assert_relative_eq!(
            t,
            1025.0 * 0.14f64.powi(4) * c.kt * n_r * n_r,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            q,
            1025.0 * 0.14f64.powi(5) * c.kq * n_r * n_r,
            max_relative = 1e-12
        );
        // MSS's linear fit for this propeller was taken from these curves (remus100.m).
        let c0 = wageningen(0.0, 1.0, 0.718, 3.0).unwrap();
        assert_relative_eq!(c0.kt, 0.4566, epsilon = 1e-4);
        assert_relative_eq!(c0.kq, 0.0700, epsilon = 1e-4);
    }

    #[test]
    fn validation() {
        let q = |k: f64| PropellerCurve::Quadratic {
            k_forward: k,
            k_reverse: 0.01,
            q_forward: 0.0,
            q_reverse: 0.0,
        };
        assert!(Propeller::new(0.0, q(-0.1), 0.0, 0.0, aft()).is_err());
        assert!(Propeller::new(0.0, q(f64::NAN), 0.0, 0.0, aft()).is_err());
        assert!(Propeller::new(0.0, q(0.1), 1.0, 0.0, aft()).is_err());
        assert!(Propeller::new(0.0, q(0.1), 0.0, -0.1, aft()).is_err());
        assert!(matches!(
            Propeller::new(0.0, remus_curve(), 0.0, 0.0, aft()),
            Err(Error::OutOfRange {
                name: "diameter",
                ..
            })
        ));
        let w = PropellerCurve::Wageningen {
            pitch_ratio: 1.0,
            area_ratio: 0.7,
            blades: 1.0,
        };
        assert!(Propeller::new(0.2, w, 0.0, 0.0, aft()).is_err());
    }
}
