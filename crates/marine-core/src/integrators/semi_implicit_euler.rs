//! The semi-implicit (symplectic) Euler method for a state split into positions and velocities.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};

use super::{OdeSystem, check};
use crate::error::{Error, Result};
use crate::real::Real;

/// One semi-implicit (symplectic) Euler step from `(t, x)` with step `h` (s).
///
/// The state is split as `x = [η; ν]`: the first `n_pos` components are the "positions" `η`, the
/// rest the "velocities" `ν` and any other states (actuators). The velocities are advanced first,
/// with the derivative at the old state, then the positions with the derivative at the state that
/// holds the *new* velocities:
///
/// ```text
/// ν⁺ = ν + h ν̇(t, η, ν)
/// η⁺ = η + h η̇(t, η, ν⁺)        (for a vessel: η⁺ = η + h J(η) ν⁺)
/// ```
///
/// This is the scheme of PythonVehicleSimulator's simulation loop. First order, but for a
/// separable Hamiltonian system (`ν̇` independent of `ν`, `η̇` independent of `η`) it is symplectic:
/// the energy of an undamped oscillator stays bounded for ever instead of growing as with
/// [`euler`](super::euler). It costs two evaluations of `f` (the position part of the first and
/// the velocity part of the second are discarded). Both intermediate `[η; ν⁺]` and final states
/// are projected with [`OdeSystem::project`]. `n_pos = 0` or `n_pos = n` is forward Euler.
///
/// # Errors
/// As [`euler`](super::euler), and [`Error::OutOfRange`] when `n_pos` exceeds the state length.
///
/// # Example
/// ```
/// use marine_core::integrators::{semi_implicit_euler, FnSystem};
/// use nalgebra::Vector2;
/// // Constant acceleration a = 2 m/s² on x = [position (m), speed (m/s)].
/// let mut sys = FnSystem(|_t: f64, x: &Vector2<f64>| Vector2::new(x[1], 2.0));
/// let x = semi_implicit_euler(&mut sys, 0.0, &Vector2::new(0.0, 1.0), 0.5, 1).unwrap();
/// // u⁺ = 1 + 0.5·2 = 2 m/s, then the position moves with the new speed: 0 + 0.5·2 = 1 m.
/// approx::assert_relative_eq!(x, Vector2::new(1.0, 2.0));
/// ```
pub fn semi_implicit_euler<T, D, S>(
    sys: &mut S,
    t: T,
    x: &OVector<T, D>,
    h: T,
    n_pos: usize,
) -> Result<OVector<T, D>>
where
    T: Real,
    D: Dim,
    S: OdeSystem<T, D> + ?Sized,
    DefaultAllocator: Allocator<D>,
{
    check::step_start(t, x, h)?;
    let n = x.len();
    if n_pos > n {
        return Err(Error::OutOfRange {
            name: "n_pos",
            value: n_pos as f64,
            expected: "at most the state length",
        });
    }
    if let Some(x1) = sys.semi_implicit_euler_step(t, x, h, n_pos) {
        return check::finite_state(t, x1?);
    }
    let n_vel = n - n_pos;
    let k1 = check::derivative(sys, t, x)?;
    let mut x1 = x.clone();
    x1.rows_mut(n_pos, n_vel)
        .axpy(h, &k1.rows(n_pos, n_vel), T::one());
    check::project(sys, &mut x1)?;
    let k2 = check::position_derivative(sys, t, &x1)?;
    x1.rows_mut(0, n_pos).axpy(h, &k2.rows(0, n_pos), T::one());
    check::project(sys, &mut x1)?;
    check::finite_state(t, x1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrators::test_problems::{Oscillator, observed_order};
    use crate::integrators::{FnSystem, euler};
    use nalgebra::{DVector, Vector3};
    use proptest::prelude::*;

    #[test]
    fn global_error_falls_as_h() {
        let p = observed_order(|sys, t, x, h| semi_implicit_euler(sys, t, x, h, 1), 1000);
        assert!((p - 1.0).abs() < 0.3, "observed order {p}");
    }

    #[test]
    fn energy_of_the_oscillator_stays_bounded() {
        // 1000 periods at h = 0.1 s (ω = 1 rad/s): forward Euler multiplies E by 1.01 per step;
        // symplectic Euler conserves the modified energy E − ½ h ω² x ẋ, so E stays within
        // a factor (1 ± ωh/2)/(1 ∓ ωh/2) of E₀.
        let osc = Oscillator::new(1.0);
        let mut sys = osc.system();
        let h = 0.1;
        let mut x = osc.x0();
        let e0 = osc.energy(&x);
        let (mut e_min, mut e_max) = (e0, e0);
        for k in 0..62_832 {
            x = semi_implicit_euler(&mut sys, f64::from(k) * h, &x, h, 1).unwrap();
            let e = osc.energy(&x);
            e_min = e_min.min(e);
            e_max = e_max.max(e);
        }
        let bound = (1.0 + 0.05) / (1.0 - 0.05);
        assert!(
            e_max / e0 < bound && e0 / e_min < bound,
            "E in [{e_min}, {e_max}]"
        );
        assert!(e_max / e0 > 1.01, "the bound is not vacuous");
    }

    #[test]
    fn no_split_is_forward_euler() {
        let osc = Oscillator::new(1.5);
        let mut sys = osc.system();
        let x = nalgebra::Vector2::new(0.3, -0.7);
        let e = euler(&mut sys, 0.0, &x, 0.1).unwrap();
        assert_eq!(semi_implicit_euler(&mut sys, 0.0, &x, 0.1, 0).unwrap(), e);
        assert_eq!(semi_implicit_euler(&mut sys, 0.0, &x, 0.1, 2).unwrap(), e);
    }

    #[test]
    fn rejects_n_pos_beyond_the_state() {
        let mut sys = FnSystem(|_t: f64, x: &Vector3<f64>| -x);
        assert!(matches!(
            semi_implicit_euler(&mut sys, 0.0, &Vector3::zeros(), 0.1, 4),
            Err(Error::OutOfRange { name: "n_pos", .. })
        ));
        assert!(matches!(
            semi_implicit_euler(&mut sys, 0.0, &Vector3::zeros(), -0.1, 1),
            Err(Error::OutOfRange { name: "h", .. })
        ));
    }

    proptest! {
        /// Fixed-size and `DVector` states give bit-for-bit the same numbers.
        #[test]
        fn dyn_equals_fixed(p in -5.0..5.0f64, v in -5.0..5.0f64, h in 0.001..0.5f64) {
            let f = |_t: f64, x: &Vector3<f64>| Vector3::new(x[1], -x[0] - 0.1 * x[1], x[0] * x[1]);
            let g = |t: f64, x: &DVector<f64>| {
                DVector::from_column_slice(f(t, &Vector3::from_column_slice(x.as_slice())).as_slice())
            };
            let x = Vector3::new(p, v, 0.5);
            let a = semi_implicit_euler(&mut FnSystem(f), 0.0, &x, h, 1).unwrap();
            let b = semi_implicit_euler(&mut FnSystem(g), 0.0, &DVector::from_column_slice(x.as_slice()), h, 1)
                .unwrap();
            prop_assert_eq!(a.as_slice(), b.as_slice());
        }
    }
}
