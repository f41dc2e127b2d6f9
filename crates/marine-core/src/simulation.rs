//! State-space models `ẋ = f(t, x, u)` and fixed-step simulation loops built on the integrators.
//!
//! A model knows nothing about integrators, and integrators know nothing about vessels: a
//! [`Model`] model gives the derivative for a state `x` (`NX` numbers) and input `u` (`NU`
//! numbers), and [`simulate`] steps it with a [`FixedStep`] method, holding each input constant
//! over its step (zero-order hold). The loop allocates nothing.

use nalgebra::{SVector, Vector6};

use crate::error::{Error, Result};
use crate::integrators::{FixedStep, OdeSystem};
use crate::model::Model;
use crate::real::{Real, cst, to_f64};

/// A [`Model`] under an input held constant over each step (zero-order hold), and optionally an
/// external force `w` (N, N·m), as the ODE system `ẋ = f(t, x, u, w)` that every integrator
/// runs (fixed-step and the adaptive [`DormandPrince`](crate::integrators::DormandPrince)), with
/// the renormalisation of the model's quaternion after each stage.
///
/// # Example
/// ```
/// use marine_core::integrators::DormandPrince;
/// use marine_core::models::remus100::Remus100;
/// use marine_core::simulation::ZeroOrderHold;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector3};
///
/// let auv = Remus100::new(Environment::default()).unwrap();
/// let model = auv.euler();
/// let mut sys = ZeroOrderHold::new(&model, Vector3::new(0.0, 0.0, 100.0));
/// let mut x = SVector::<f64, 12>::zeros();
/// x[6] = 1.0;
/// let (end, stats) = DormandPrince::new(1e-8, 1e-10).unwrap()
///     .integrate(&mut sys, 0.0, &x, 10.0).unwrap();
/// assert!(end[6] > 1.0 && stats.accepted > 0); // 100 rad/s of shaft speed accelerates it
/// ```
pub struct ZeroOrderHold<'a, M: ?Sized, T: Real, const NX: usize, const NU: usize> {
    model: &'a M,
    u: SVector<T, NU>,
    w: Option<Vector6<T>>,
    quaternion: Option<usize>,
    positions: usize,
}

impl<'a, M, T, const NX: usize, const NU: usize> ZeroOrderHold<'a, M, T, NX, NU>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
{
    /// `model` under the input `u`.
    pub fn new(model: &'a M, u: SVector<T, NU>) -> Self {
        Self {
            model,
            u,
            w: None,
            quaternion: model.quaternion_index(),
            positions: model.position_len(),
        }
    }

    /// Holds the input `u` from now on.
    pub fn set_input(&mut self, u: SVector<T, NU>) {
        self.u = u;
    }

    /// Applies the external generalised force `w` (N, N·m in `{b}`) from now on
    /// ([`Model::derivative_forced`]); `None` removes it.
    pub fn set_force(&mut self, w: Option<Vector6<T>>) {
        self.w = w;
    }
}

type Held<'a, M, T, const NX: usize, const NU: usize> = ZeroOrderHold<'a, M, T, NX, NU>;

impl<M, T, const NX: usize, const NU: usize> OdeSystem<T, nalgebra::Const<NX>>
    for Held<'_, M, T, NX, NU>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
{
    #[inline(always)]
    fn derivative(&mut self, t: T, x: &SVector<T, NX>) -> Result<SVector<T, NX>> {
        match &self.w {
            None => self.model.derivative(t, x, &self.u),
            Some(w) => self.model.derivative_forced(t, x, &self.u, w),
        }
    }

    #[inline]
    fn position_derivative(&mut self, t: T, x: &SVector<T, NX>) -> Result<SVector<T, NX>> {
        self.model.position_rate(t, x, &self.u)
    }

    #[inline]
    fn semi_implicit_euler_step(
        &mut self,
        t: T,
        x: &SVector<T, NX>,
        h: T,
        n_pos: usize,
    ) -> Option<Result<SVector<T, NX>>> {
        if n_pos == self.positions {
            self.model
                .semi_implicit_euler_step(t, x, &self.u, self.w.as_ref(), h)
        } else {
            None
        }
    }

    #[inline]
    fn project(&self, x: &mut SVector<T, NX>) -> Result<()> {
        if let Some(i) = self.quaternion {
            if i + 4 > NX {
                return Err(Error::Shape {
                    name: "x",
                    expected: i + 4,
                    got: NX,
                });
            }
            let mut q = x.rows_mut(i, 4);
            let n = q.norm();
            q /= n;
        }
        Ok(())
    }
}

/// The method with the model's position count filled in for semi-implicit Euler.
fn method_for<T: Real, M, const NX: usize, const NU: usize>(
    method: FixedStep,
    model: &M,
) -> FixedStep
where
    M: Model<T, NX, NU> + ?Sized,
{
    match method {
        FixedStep::SemiImplicitEuler { .. } => FixedStep::SemiImplicitEuler {
            n_pos: model.position_len(),
        },
        m => m,
    }
}

/// Checks the time span of a run of `n` steps of `dt` from `t0`: `dt` finite and `> 0`, `t0` and
/// the end time `t0 + n dt` finite (so every step's `t` is finite and [`run_step`] need not check
/// it).
pub(crate) fn check_span<T: Real>(t0: T, dt: T, n: usize) -> Result<()> {
    if !(dt.is_finite() && dt > T::zero()) {
        return Err(Error::OutOfRange {
            name: "dt",
            value: to_f64(dt),
            expected: "finite and > 0",
        });
    }
    if !t0.is_finite() {
        return Err(Error::NonFinite { name: "t0" });
    }
    let end = t0 + cst::<T>(n as f64) * dt;
    if !end.is_finite() {
        return Err(Error::OutOfRange {
            name: "dt",
            value: to_f64(dt),
            expected: "a finite end time t0 + N dt",
        });
    }
    Ok(())
}

/// One step of a run from `(t, x)` under `u` (the hold's input is set to `u`), for a run whose
/// time span ([`check_span`]), initial state and inputs were checked once: semi-implicit Euler
/// goes through the model's own [`Model::semi_implicit_euler_step`] when it has one (the
/// per-step argument checks are then skipped: `x` is the previous step's checked result); the
/// result is checked finite either way.
#[inline(always)]
pub(crate) fn run_step<T, M, const NX: usize, const NU: usize>(
    sys: &mut Held<'_, M, T, NX, NU>,
    method: FixedStep,
    t: T,
    dt: T,
    x: &SVector<T, NX>,
    u: SVector<T, NU>,
) -> Result<SVector<T, NX>>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
{
    sys.u = u;
    if let FixedStep::SemiImplicitEuler { n_pos } = method
        && n_pos == sys.positions
        && let Some(r) = sys
            .model
            .semi_implicit_euler_step(t, x, &sys.u, sys.w.as_ref(), dt)
    {
        return r.and_then(|x1| crate::integrators::check::finite_state(t, x1));
    }
    method.step(sys, t, x, dt)
}

/// The error of a failed step `k` starting at `t` (s), with the reason in words.
pub fn step_failed<T: Real>(k: usize, t: T, e: &Error) -> Error {
    Error::StepFailed {
        step: k,
        t: to_f64(t),
        reason: reason(e),
    }
}

fn reason(e: &Error) -> &'static str {
    match e {
        Error::NonFiniteState { .. } => "the state became non-finite (NaN or infinity)",
        Error::EulerSingularity { .. } => {
            "Euler-angle singularity: pitch within 1e-6 rad of +-90 deg; use the quaternion state"
        }
        Error::NotUnitQuaternion { .. } => "the quaternion in the state is not of unit norm",
        Error::NonFinite { .. } => "a non-finite value in the state, input or derivative",
        Error::OutOfRange { .. } => "a value out of range (check dt > 0)",
        _ => "the model reported an error",
    }
}

/// One step of `method` from `(t, x)` with the input `u` held over `dt` (s).
///
/// # Errors
/// As the integrator and the model; [`Error::OutOfRange`] for `dt ≤ 0`.
pub fn step<T, M, const NX: usize, const NU: usize>(
    model: &M,
    method: FixedStep,
    t: T,
    dt: T,
    x: &SVector<T, NX>,
    u: &SVector<T, NU>,
) -> Result<SVector<T, NX>>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
{
    let mut sys = Held::new(model, *u);
    method_for(method, model).step(&mut sys, t, x, dt)
}

/// Simulates `inputs.len()` steps of `dt` (s) from `x0` at `t0`, input `k` held over step `k`.
///
/// `out` receives the `N + 1` states (`out[0] = x0`) and must have length `inputs.len() + 1`.
///
/// # Errors
/// [`Error::Shape`] for a wrong `out` length, [`Error::OutOfRange`] for `dt ≤ 0` or non-finite,
/// [`Error::NonFinite`] for a non-finite `x0` or input, and [`Error::StepFailed`] naming the
/// step when the model or the integrator fails (the states before it are kept in `out`).
pub fn simulate<T, M, const NX: usize, const NU: usize>(
    model: &M,
    method: FixedStep,
    t0: T,
    dt: T,
    x0: &SVector<T, NX>,
    inputs: &[SVector<T, NU>],
    out: &mut [SVector<T, NX>],
) -> Result<()>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
{
    if out.len() != inputs.len() + 1 {
        return Err(Error::Shape {
            name: "out",
            expected: inputs.len() + 1,
            got: out.len(),
        });
    }
    check_span(t0, dt, inputs.len())?;
    crate::error::check_finite("x0", x0.iter())?;
    for u in inputs {
        crate::error::check_finite("inputs", u.iter())?;
    }
    let method = method_for(method, model);
    let mut sys = Held::new(model, SVector::zeros());
    out[0] = *x0;
    for (k, u) in inputs.iter().enumerate() {
        let t = t0 + cst::<T>(k as f64) * dt;
        let x = out[k];
        out[k + 1] = run_step(&mut sys, method, t, dt, &x, *u).map_err(|e| Error::StepFailed {
            step: k,
            t: to_f64(t),
            reason: reason(&e),
        })?;
    }
    Ok(())
}

/// Simulates `inputs.len()` steps of `dt` (s) from `x0` at `t0` in closed loop: before step `k`
/// the control law gives `u_k = law(t_k, x_k)` (written to `inputs[k]`), held over the step.
/// `out` receives the `N + 1` states and must have length `inputs.len() + 1`.
///
/// The law may fail (a saturated search, a sensor out of range): its error ends the run as
/// [`Error::StepFailed`], the states before it kept.
///
/// # Errors
/// As [`simulate`]; [`Error::NonFinite`] (`"u"`) when the law returns a non-finite input.
///
/// # Example
/// ```
/// use marine_core::integrators::FixedStep;
/// use marine_core::models::remus100::Remus100;
/// use marine_core::simulation::simulate_closed_loop;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector3};
///
/// // A proportional heading autopilot steering the REMUS 100 to ψ = 0.5 rad.
/// let auv = Remus100::new(Environment::default()).unwrap();
/// let mut x0 = SVector::<f64, 12>::zeros();
/// x0[6] = 1.5;
/// let mut inputs = vec![Vector3::zeros(); 3000];
/// let mut out = vec![SVector::<f64, 12>::zeros(); 3001];
/// simulate_closed_loop(&auv.euler(), FixedStep::Rk4, 0.0, 0.02, &x0,
///     |_t, x| Ok(Vector3::new(0.3 * (0.5 - x[5]) - 0.5 * x[11], 0.0, 120.0)),
///     &mut inputs, &mut out).unwrap();
/// assert!((out[3000][5] - 0.5).abs() < 0.02);
/// ```
#[allow(clippy::too_many_arguments)] // the arguments of `simulate` plus the control law
pub fn simulate_closed_loop<T, M, F, const NX: usize, const NU: usize>(
    model: &M,
    method: FixedStep,
    t0: T,
    dt: T,
    x0: &SVector<T, NX>,
    mut law: F,
    inputs: &mut [SVector<T, NU>],
    out: &mut [SVector<T, NX>],
) -> Result<()>
where
    T: Real,
    M: Model<T, NX, NU> + ?Sized,
    F: FnMut(T, &SVector<T, NX>) -> Result<SVector<T, NU>>,
{
    if out.len() != inputs.len() + 1 {
        return Err(Error::Shape {
            name: "out",
            expected: inputs.len() + 1,
            got: out.len(),
        });
    }
    if !(dt.is_finite() && dt > T::zero()) {
        return Err(Error::OutOfRange {
            name: "dt",
            value: to_f64(dt),
            expected: "finite and > 0",
        });
    }
    crate::error::check_finite("x0", x0.iter())?;
    let method = method_for(method, model);
    let mut sys = Held::new(model, SVector::zeros());
    out[0] = *x0;
    for k in 0..inputs.len() {
        let t = t0 + cst::<T>(k as f64) * dt;
        let x = out[k];
        let failed = |e: Error| Error::StepFailed {
            step: k,
            t: to_f64(t),
            reason: reason(&e),
        };
        let u = law(t, &x).map_err(failed)?;
        crate::error::check_finite("u", u.iter())?;
        inputs[k] = u;
        sys.set_input(u);
        out[k + 1] = method.step(&mut sys, t, &x, dt).map_err(failed)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{Vector1, Vector2};

    /// A mass–spring–damper `m ẍ + d ẋ + k x = u` with state `[x, ẋ]`.
    struct Msd {
        m: f64,
        d: f64,
        k: f64,
    }

    impl Model<f64, 2, 1> for Msd {
        fn derivative(&self, _t: f64, x: &Vector2<f64>, u: &Vector1<f64>) -> Result<Vector2<f64>> {
            Ok(Vector2::new(
                x[1],
                (u[0] - self.d * x[1] - self.k * x[0]) / self.m,
            ))
        }
        fn position_len(&self) -> usize {
            1
        }
    }

    #[test]
    fn simulate_equals_repeated_steps_and_reaches_steady_state() {
        let m = Msd {
            m: 2.0,
            d: 3.0,
            k: 4.0,
        };
        let inputs = [Vector1::new(8.0); 2000];
        let mut out = [Vector2::zeros(); 2001];
        simulate(
            &m,
            FixedStep::Rk4,
            0.0,
            0.01,
            &Vector2::zeros(),
            &inputs,
            &mut out,
        )
        .unwrap();
        let mut x = Vector2::zeros();
        for (k, u) in inputs.iter().enumerate() {
            x = step(&m, FixedStep::Rk4, k as f64 * 0.01, 0.01, &x, u).unwrap();
            assert_eq!(x, out[k + 1]);
        }
        // Static deflection u/k.
        assert_relative_eq!(out[2000][0], 2.0, epsilon = 1e-6);
        // Semi-implicit Euler gets the position count from the model.
        let mut out2 = [Vector2::zeros(); 2001];
        simulate(
            &m,
            FixedStep::SemiImplicitEuler { n_pos: 0 },
            0.0,
            0.01,
            &Vector2::zeros(),
            &inputs,
            &mut out2,
        )
        .unwrap();
        assert_relative_eq!(out2[2000][0], 2.0, epsilon = 1e-4);
    }

    struct Blows;
    impl Model<f64, 1, 1> for Blows {
        fn derivative(&self, t: f64, x: &Vector1<f64>, _u: &Vector1<f64>) -> Result<Vector1<f64>> {
            Ok(if t >= 0.5 {
                Vector1::new(f64::NAN)
            } else {
                x * 1.0
            })
        }
    }

    #[test]
    fn failures_name_the_step() {
        let inputs = [Vector1::new(0.0); 10];
        let mut out = [Vector1::zeros(); 11];
        let e = simulate(
            &Blows,
            FixedStep::Euler,
            0.0,
            0.1,
            &Vector1::new(1.0),
            &inputs,
            &mut out,
        )
        .unwrap_err();
        assert!(matches!(e, Error::StepFailed { step: 5, .. }), "{e:?}");
        assert_relative_eq!(out[5][0], 1.1f64.powi(5), epsilon = 1e-12);
        assert!(matches!(
            simulate(
                &Blows,
                FixedStep::Euler,
                0.0,
                0.0,
                &Vector1::new(1.0),
                &inputs,
                &mut out
            ),
            Err(Error::OutOfRange { name: "dt", .. })
        ));
        assert!(matches!(
            simulate(
                &Blows,
                FixedStep::Euler,
                0.0,
                0.1,
                &Vector1::new(1.0),
                &inputs,
                &mut out[..5]
            ),
            Err(Error::Shape { .. })
        ));
        let bad = [Vector1::new(f64::NAN); 10];
        assert_eq!(
            simulate(
                &Blows,
                FixedStep::Euler,
                0.0,
                0.1,
                &Vector1::new(1.0),
                &bad,
                &mut out
            ),
            Err(Error::NonFinite { name: "inputs" })
        );
    }
}
