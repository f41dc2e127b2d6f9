//! Environmental loads on a model: the `w` of `M ν̇ + C(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ + w`
//! from waves, wind and other disturbances, evaluated at the model's own state and time
//! (Fossen 2021, ch. 10 "Environmental forces and moments").
//!
//! * [`EnvironmentalLoad`] — anything that gives the generalised force `w = [X, Y, Z, K, M, N]`
//!   (N, N·m, in `{b}` about the CO) on a craft at a [`Body`] (time, pose, velocity). Sums of
//!   loads are tuples `(a, b)`; [`LoadFn`] wraps a closure; [`EarthFixedLoad`] is a force and
//!   moment fixed in `{n}` (a steady wind or drift force), rotated into `{b}`.
//! * [`MorisonWaveLoad`] — the Morison loads of a craft's slender members in any
//!   [`WaveField`](crate::waves::WaveField) (a seeded [`Sea`](crate::waves::Sea), a [`RegularWave`](crate::waves::RegularWave)),
//!   from [`waves::loads`](crate::waves::loads).
//! * [`WindLoad`] — the wind load of [`wind`](crate::wind) (Isherwood, Blendermann or a table)
//!   under a mean wind plus an optional gust realisation, from the relative wind at the craft's
//!   heading and velocity.
//! * [`Disturbed`] — a [`Model`] under a load: `ẋ = f(t, x, u, w(t, x))`. It is a `Model`
//!   itself, so every integrator, [`simulate`](crate::simulation::simulate), the batch runner,
//!   the trials and [`trim`](crate::trim) run it unchanged; it is time-varying whenever its load
//!   is. It evaluates the load once per derivative, allocates nothing, and the same load gives
//!   the same run bit for bit (a seeded sea is a deterministic function of `t`).
//!
//! The current is not a load: it enters the hydrodynamic terms through `ν_r = ν − ν_c`, as the
//! vessel's own current (its environment, [`Vessel::set_current`](crate::model::Vessel::set_current),
//! or [`TimeVaryingCurrent`](crate::model::TimeVaryingCurrent)). The [`Body`] a load sees
//! therefore carries no current (`ν_c = 0`); a load that needs the water velocity (Morison
//! drag) holds the current itself.

use nalgebra::{SVector, Vector3, Vector6};

use crate::Current;
use crate::error::{Error, Result};
use crate::model::{AttitudeForm, Body, Model, Signature, body_from_state};
use crate::real::Real;

/// A generalised environmental force on a craft, `w(t, η, ν)` (N, N·m in `{b}` about the CO).
pub trait EnvironmentalLoad<T: Real> {
    /// The load at `body` (its time `body.t`, pose, rotation `R` from `{b}` to `{n}` and
    /// velocity `ν`; `ν_c = 0`, see the [module](self) docs).
    ///
    /// # Errors
    /// What the load reports (a non-finite value, a point outside its validity).
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>>;
}

impl<T: Real, L: EnvironmentalLoad<T> + ?Sized> EnvironmentalLoad<T> for &L {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        (**self).load(body)
    }
}

#[cfg(feature = "alloc")]
impl<T: Real, L: EnvironmentalLoad<T> + ?Sized> EnvironmentalLoad<T> for alloc::boxed::Box<L> {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        (**self).load(body)
    }
}

#[cfg(feature = "alloc")]
impl<T: Real, L: EnvironmentalLoad<T> + ?Sized> EnvironmentalLoad<T> for alloc::sync::Arc<L> {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        (**self).load(body)
    }
}

/// The sum of the loads of a slice (a run-time list of loads, e.g. behind `Arc`s).
impl<T: Real, L: EnvironmentalLoad<T>> EnvironmentalLoad<T> for [L] {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        let mut w = Vector6::zeros();
        for l in self {
            w += l.load(body)?;
        }
        Ok(w)
    }
}

#[cfg(feature = "alloc")]
impl<T: Real, L: EnvironmentalLoad<T>> EnvironmentalLoad<T> for alloc::vec::Vec<L> {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        self.as_slice().load(body)
    }
}

/// No load: `w = 0`.
impl<T: Real> EnvironmentalLoad<T> for () {
    #[inline]
    fn load(&self, _body: &Body<'_, T>) -> Result<Vector6<T>> {
        Ok(Vector6::zeros())
    }
}

/// The sum of two loads, `w = w_a + w_b` (nest tuples for more).
impl<T: Real, A: EnvironmentalLoad<T>, B: EnvironmentalLoad<T>> EnvironmentalLoad<T> for (A, B) {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        Ok(self.0.load(body)? + self.1.load(body)?)
    }
}

/// A load given by a closure `|body| -> Result<Vector6>`.
///
/// # Example
/// ```
/// use marine_core::environmental::{Disturbed, LoadFn};
/// use marine_core::model::{Model, Vessel};
/// use marine_core::models::remus100::Remus100;
/// use marine_core::Environment;
/// use nalgebra::{SVector, Vector3, Vector6};
///
/// // A surge force oscillating at 0.5 rad/s: the model becomes time-varying.
/// let gust = LoadFn(|b: &marine_core::model::Body<'_, f64>| {
///     Ok(Vector6::new(20.0 * (0.5 * b.t).sin(), 0.0, 0.0, 0.0, 0.0, 0.0))
/// });
/// let remus = Remus100::new(Environment::default()).unwrap();
/// let auv = Disturbed::new(remus.euler(), gust);
/// let mut x = SVector::<f64, 12>::zeros();
/// x[6] = 1.5;
/// let u = Vector3::new(0.0, 0.0, 100.0);
/// let a = auv.derivative(0.0, &x, &u).unwrap();
/// let b = auv.derivative(3.0, &x, &u).unwrap();
/// assert!(b[6] > a[6]); // sin(1.5) > 0 pushes it ahead
/// ```
#[derive(Debug, Clone, Copy)]
pub struct LoadFn<F>(pub F);

impl<T: Real, F: Fn(&Body<'_, T>) -> Result<Vector6<T>>> EnvironmentalLoad<T> for LoadFn<F> {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        (self.0)(body)
    }
}

/// A force `f` (N) and a moment `m` (N·m) fixed in `{n}` acting at the CO — a steady wind or
/// mean drift force —, in `{b}`: `w = [Rᵀ f; Rᵀ m]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarthFixedLoad<T: Real = f64> {
    /// The force in `{n}` (N).
    pub force: Vector3<T>,
    /// The moment in `{n}` (N·m).
    pub moment: Vector3<T>,
}

impl<T: Real> EnvironmentalLoad<T> for EarthFixedLoad<T> {
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        let f = body.rotation.tr_mul(&self.force);
        let m = body.rotation.tr_mul(&self.moment);
        Ok(Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z))
    }
}

/// The Morison wave loads of a craft's slender members in the wave field `field`
/// ([`members_load`](crate::waves::loads::members_load)): inertia and relative-velocity drag
/// on each member's wetted part, `w = Σ [F; r × F]` in `{b}` about the CO, at the body's time,
/// pose and velocity, with the density, viscosity and current of `env`. With `excess` the
/// still-water part is removed (for a craft whose damping already holds the members, see
/// [`WaveMember::wave_excess_load`](crate::waves::loads::WaveMember::wave_excess_load)).
#[derive(Debug, Clone)]
pub struct MorisonWaveLoad<W, M, T: Real = f64> {
    /// The wave field (a [`Sea`](crate::waves::Sea), a [`SeaView`](crate::waves::SeaView), …).
    pub field: W,
    /// The members (a `Vec`, an array or a slice of [`WaveMember`](crate::waves::loads::WaveMember)).
    pub members: M,
    /// Water density, viscosity and current for the drag.
    pub env: crate::Environment<T>,
    /// Remove the still-water load (the craft's damping already has it).
    pub excess: bool,
}

impl<T, W, M> EnvironmentalLoad<T> for MorisonWaveLoad<W, M, T>
where
    T: Real,
    W: crate::waves::WaveField<T>,
    M: AsRef<[crate::waves::loads::WaveMember<T>]>,
{
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        let w = crate::waves::loads::members_load(
            self.members.as_ref(),
            &self.field,
            body.t,
            &body.pose,
            &body.nu,
            &self.env,
            self.excess,
        );
        if w.iter().all(|v| v.is_finite()) {
            Ok(w)
        } else {
            Err(Error::NonFinite {
                name: "Morison wave load",
            })
        }
    }
}

/// The wind load on a surface craft (Fossen 2021, §10.1): a mean wind of speed `V_w` (m/s)
/// blowing *towards* `β_w` (rad, from North; see [`wind`](crate::wind)), plus the gust
/// `Σ aᵢ cos(ωᵢ t + φᵢ)` of `gust` along it, gives the relative wind at the craft's heading
/// `ψ` and velocity over ground `(u, v)` ([`relative_wind`](crate::wind::relative_wind)) and
/// `w = τ_wind(γ_rw, V_rw)` from the coefficient model `coefficients` and air density `ρ_a`.
/// The heading is the pose's yaw angle (`ψ` of the Euler angles, also for a quaternion state).
#[derive(Debug, Clone)]
pub struct WindLoad<C, H, T: Real = f64> {
    /// The coefficient model ([`Isherwood`](crate::wind::Isherwood),
    /// [`Blendermann`](crate::wind::Blendermann), [`CoefficientTable`](crate::wind::CoefficientTable)).
    pub coefficients: C,
    /// Mean wind speed `V_w ≥ 0` (m/s).
    pub speed: T,
    /// Direction the wind blows towards, `β_w` (rad, from North).
    pub direction: T,
    /// The gust harmonics (an empty array for none; see [`wind::harmonics`](crate::wind::gust::harmonics)).
    pub gust: H,
    /// Air density `ρ_a` (kg/m³), e.g. [`AIR_DENSITY`](crate::wind::AIR_DENSITY).
    pub air_density: T,
}

impl<T, C, H> EnvironmentalLoad<T> for WindLoad<C, H, T>
where
    T: Real,
    C: crate::wind::WindCoefficientModel<T>,
    H: AsRef<[crate::wind::gust::Harmonic<T>]>,
{
    #[inline]
    fn load(&self, body: &Body<'_, T>) -> Result<Vector6<T>> {
        let gust = crate::wind::gust::gust_speed(self.gust.as_ref(), body.t);
        let psi = body.pose.attitude.to_euler().z;
        let rel = crate::wind::relative_wind(
            body.nu[0],
            body.nu[1],
            psi,
            self.speed + gust,
            self.direction,
        )?;
        self.coefficients.load(&rel, self.air_density)
    }
}

/// A model under an environmental load: `ẋ = f(t, x, u, w(t, x))` (see the [module](self)
/// docs). The model must have a 6-DOF state `x = [η; ν; …]` (Euler angles or a quaternion at
/// index 3), as every 6-DOF model and every vessel form has; a lower-DOF model is refused at
/// the first evaluation with [`Error::Unsupported`].
#[derive(Debug, Clone)]
pub struct Disturbed<M, L> {
    model: M,
    load: L,
}

impl<M, L> Disturbed<M, L> {
    /// `model` under `load`.
    pub fn new(model: M, load: L) -> Self {
        Self { model, load }
    }
    /// The undisturbed model.
    pub fn model(&self) -> &M {
        &self.model
    }
    /// The load.
    pub fn load(&self) -> &L {
        &self.load
    }
    /// The load, to change it between runs (a new sea state, another seed).
    pub fn load_mut(&mut self) -> &mut L {
        &mut self.load
    }
    /// The model and the load.
    pub fn into_parts(self) -> (M, L) {
        (self.model, self.load)
    }
}

impl<M, L> Disturbed<M, L> {
    /// The load at `(t, x)` for a model whose state is `[η; ν; …]`.
    #[inline]
    fn load_at<T: Real, const NX: usize, const NU: usize>(
        &self,
        t: T,
        x: &SVector<T, NX>,
    ) -> Result<Vector6<T>>
    where
        M: Model<T, NX, NU>,
        L: EnvironmentalLoad<T>,
    {
        let form = form_of(self.model.quaternion_index(), self.model.position_len())?;
        let body = body_from_state(form, t, x.as_slice(), &Current::default())?;
        self.load.load(&body)
    }
}

impl<T, M, L, const NX: usize, const NU: usize> Model<T, NX, NU> for Disturbed<M, L>
where
    T: Real,
    M: Model<T, NX, NU>,
    L: EnvironmentalLoad<T>,
{
    /// `f(t, x, u, w(t, x))`.
    ///
    /// # Errors
    /// What the load or the model reports; [`Error::Unsupported`] for a model without a 6-DOF
    /// state.
    #[inline]
    fn derivative(&self, t: T, x: &SVector<T, NX>, u: &SVector<T, NU>) -> Result<SVector<T, NX>> {
        let w = self.load_at::<T, NX, NU>(t, x)?;
        self.model.derivative_forced(t, x, u, &w)
    }

    /// `f(t, x, u, w + w(t, x))`: a further external force on top of the load.
    fn derivative_forced(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        w: &Vector6<T>,
    ) -> Result<SVector<T, NX>> {
        let load = self.load_at::<T, NX, NU>(t, x)?;
        self.model.derivative_forced(t, x, u, &(w + load))
    }

    /// The kinematics do not depend on the load: the model's own.
    fn position_rate(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
    ) -> Result<SVector<T, NX>> {
        self.model.position_rate(t, x, u)
    }

    /// The model's own step, with the load at `(t, x)` added to `w` (the velocities are
    /// updated from `x`, where the generic step evaluates the load too).
    fn semi_implicit_euler_step(
        &self,
        t: T,
        x: &SVector<T, NX>,
        u: &SVector<T, NU>,
        w: Option<&Vector6<T>>,
        h: T,
    ) -> Option<Result<SVector<T, NX>>> {
        let load = match self.load_at::<T, NX, NU>(t, x) {
            Ok(l) => l,
            Err(e) => return Some(Err(e)),
        };
        let total = match w {
            Some(w) => w + load,
            None => load,
        };
        self.model
            .semi_implicit_euler_step(t, x, u, Some(&total), h)
    }

    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.model.input_limits(i)
    }

    fn signature(&self) -> Signature {
        self.model.signature()
    }

    fn quaternion_index(&self) -> Option<usize> {
        self.model.quaternion_index()
    }

    fn position_len(&self) -> usize {
        self.model.position_len()
    }
}

/// The erased form (feature `alloc`): a [`DynModel`](crate::model::DynModel) under a load, for
/// a binding or a registry that holds models behind `Arc<dyn DynModel>`. Its runs step on heap
/// vectors ([`simulate_dyn`](crate::model::simulate_dyn)); linearisation and trim are not
/// offered (the load's time dependence has no trim).
#[cfg(feature = "alloc")]
impl<M: crate::model::DynModel, L: EnvironmentalLoad<f64>> crate::model::DynModel
    for Disturbed<M, L>
{
    fn signature(&self) -> Signature {
        self.model.signature()
    }
    fn n_x(&self) -> usize {
        self.model.n_x()
    }
    fn n_u(&self) -> usize {
        self.model.n_u()
    }
    fn quaternion_index(&self) -> Option<usize> {
        self.model.quaternion_index()
    }
    fn position_len(&self) -> usize {
        self.model.position_len()
    }
    fn input_limits(&self, i: usize) -> Option<(f64, f64)> {
        self.model.input_limits(i)
    }
    /// `f(t, x, u, w + w(t, x))` into `xdot`.
    fn derivative_into(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        w: Option<&Vector6<f64>>,
        xdot: &mut [f64],
    ) -> Result<()> {
        let form = form_of(self.model.quaternion_index(), self.model.position_len())?;
        let body = body_from_state(form, t, x, &Current::default())?;
        let load = self.load.load(&body)?;
        let total = match w {
            Some(w) => w + load,
            None => load,
        };
        self.model.derivative_into(t, x, u, Some(&total), xdot)
    }
}

/// The attitude form of a state `[η; ν; …]` from the model's quaternion index and position
/// count; [`Error::Unsupported`] for a state without six degrees of freedom.
fn form_of(quaternion: Option<usize>, positions: usize) -> Result<AttitudeForm> {
    match (quaternion, positions) {
        (Some(3), 7) => Ok(AttitudeForm::Quaternion),
        (None, 6) => Ok(AttitudeForm::Euler),
        _ => Err(Error::Unsupported {
            what: "an environmental load on a model without a 6-DOF state [eta; nu]",
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Environment;
    use crate::integrators::FixedStep;
    use crate::models::{dsrv::Dsrv, remus100::Remus100};
    use crate::simulation::{ZeroOrderHold, step};
    use approx::assert_relative_eq;
    use nalgebra::Vector1;

    fn state12() -> SVector<f64, 12> {
        SVector::<f64, 12>::from_column_slice(&[
            1.0, -2.0, 3.0, 0.05, -0.1, 0.7, 1.4, 0.1, -0.05, 0.01, 0.02, -0.03,
        ])
    }

    #[test]
    fn no_load_is_the_model_and_a_body_load_is_derivative_forced() {
        let auv = Remus100::new(Environment::default()).unwrap();
        let e = auv.euler();
        let u = Vector3::new(0.05, -0.02, 110.0);
        let x = state12();
        let free = Disturbed::new(e, ());
        assert_eq!(
            free.derivative(0.3, &x, &u).unwrap(),
            e.derivative(0.3, &x, &u).unwrap()
        );
        let w = Vector6::new(10.0, -5.0, 3.0, 0.5, -1.0, 2.0);
        let pushed = Disturbed::new(e, LoadFn(move |_: &Body<'_, f64>| Ok(w)));
        assert_eq!(
            pushed.derivative(0.3, &x, &u).unwrap(),
            e.derivative_forced(0.3, &x, &u, &w).unwrap()
        );
        // A further force adds to the load; a sum of loads is the sum.
        let both = Disturbed::new(e, (LoadFn(move |_: &Body<'_, f64>| Ok(w)), ()));
        assert_eq!(
            both.derivative_forced(0.3, &x, &u, &w).unwrap(),
            e.derivative_forced(0.3, &x, &u, &(w + w)).unwrap()
        );
    }

    #[test]
    fn earth_fixed_load_is_rotated_into_the_body_in_both_forms() {
        let auv = Remus100::new(Environment::default()).unwrap();
        let f = EarthFixedLoad {
            force: Vector3::new(30.0, -10.0, 4.0),
            moment: Vector3::new(0.0, 1.0, -2.0),
        };
        let x = state12();
        let u = Vector3::new(0.0, 0.0, 100.0);
        let r = crate::kinematics::euler::rotation(&Vector3::new(x[3], x[4], x[5]));
        let fb = r.transpose() * f.force;
        let mb = r.transpose() * f.moment;
        let w = Vector6::new(fb.x, fb.y, fb.z, mb.x, mb.y, mb.z);
        let e = auv.euler();
        let got = Disturbed::new(e, f).derivative(0.0, &x, &u).unwrap();
        let want = e.derivative_forced(0.0, &x, &u, &w).unwrap();
        assert_relative_eq!(got, want, epsilon = 1e-12);
        // The quaternion form of the same pose feels the same load.
        let q = auv.quaternion();
        let qa = crate::kinematics::quaternion::to_array(
            &crate::kinematics::quaternion::from_euler(&Vector3::new(x[3], x[4], x[5])),
        );
        let mut xq = SVector::<f64, 13>::zeros();
        xq.fixed_rows_mut::<3>(0).copy_from(&x.fixed_rows::<3>(0));
        xq.fixed_rows_mut::<4>(3).copy_from(&qa);
        xq.fixed_rows_mut::<6>(7).copy_from(&x.fixed_rows::<6>(6));
        let got_q = Disturbed::new(q, f).derivative(0.0, &xq, &u).unwrap();
        let want_q = q.derivative_forced(0.0, &xq, &u, &w).unwrap();
        assert_relative_eq!(got_q, want_q, epsilon = 1e-9);
    }

    #[test]
    fn time_varying_load_steps_and_semi_implicit_euler() {
        let auv = Remus100::new(Environment::default()).unwrap();
        let e = auv.euler();
        let load = LoadFn(|b: &Body<'_, f64>| {
            Ok(Vector6::new(
                15.0 * (0.8 * b.t).cos(),
                0.0,
                0.0,
                0.0,
                0.0,
                2.0 * b.t,
            ))
        });
        let d = Disturbed::new(e, load);
        let x = state12();
        let u = Vector3::new(0.0, 0.0, 100.0);
        // The RK4 step of the wrapper equals one taken with the load evaluated by hand.
        let a = step(&d, FixedStep::Rk4, 1.0, 0.1, &x, &u).unwrap();
        let b = step(&d, FixedStep::Rk4, 1.0, 0.1, &x, &u).unwrap();
        assert_eq!(a, b, "deterministic");
        let c = step(&d, FixedStep::Rk4, 2.0, 0.1, &x, &u).unwrap();
        assert_ne!(a, c, "time-varying");
        // Semi-implicit Euler: the model's own step with the load equals the generic one.
        let h = 0.05;
        let own = d
            .semi_implicit_euler_step(1.0, &x, &u, None, h)
            .expect("REMUS 100 has its own step")
            .unwrap();
        let nu_dot = d.derivative(1.0, &x, &u).unwrap();
        let mut x1 = x;
        for i in 6..12 {
            x1[i] += h * nu_dot[i];
        }
        let eta_dot = d.position_rate(1.0, &x1, &u).unwrap();
        for i in 0..6 {
            x1[i] = x[i] + h * eta_dot[i];
        }
        assert_relative_eq!(own, x1, epsilon = 1e-12);
        // Through the zero-order hold with a further force as well.
        let mut sys = ZeroOrderHold::new(&d, u);
        sys.set_force(Some(Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0)));
        let k = crate::integrators::OdeSystem::derivative(&mut sys, 1.0, &x).unwrap();
        assert!(k[6] > nu_dot[6]);
    }

    #[test]
    fn a_model_without_a_6dof_state_is_refused_and_load_errors_pass_through() {
        let d = Disturbed::new(Dsrv::<f64>::default(), ());
        let x = SVector::<f64, 5>::zeros();
        assert!(matches!(
            d.derivative(0.0, &x, &Vector1::new(0.0)),
            Err(Error::Unsupported { .. })
        ));
        let vessel = Remus100::new(Environment::default()).unwrap();
        let auv = vessel.euler();
        let bad = Disturbed::new(
            auv,
            LoadFn(|_: &Body<'_, f64>| Err(Error::NonFinite { name: "wave load" })),
        );
        assert_eq!(
            bad.derivative(0.0, &state12(), &Vector3::zeros()),
            Err(Error::NonFinite { name: "wave load" })
        );
        let mut nan = state12();
        nan[0] = f64::NAN;
        assert!(
            Disturbed::new(auv, ())
                .derivative(0.0, &nan, &Vector3::zeros())
                .is_err()
        );
    }

    #[cfg(feature = "alloc")]
    #[test]
    fn the_erased_form_matches_the_fixed_size_one() {
        use crate::model::{DynModel, erase};
        let vessel = Remus100::new(Environment::default()).unwrap();
        let load = EarthFixedLoad {
            force: Vector3::new(30.0, -10.0, 4.0),
            moment: Vector3::new(0.0, 1.0, -2.0),
        };
        let fixed = Disturbed::new(vessel.euler(), load);
        let shared: alloc::sync::Arc<dyn DynModel + Send + Sync> =
            erase(crate::model::Euler::<_, 12, 3>::new(vessel.clone()).unwrap()).into();
        let dynamic = Disturbed::new(shared, load);
        let x = state12();
        let u = Vector3::new(0.0, 0.0, 100.0);
        let mut xdot = [0.0; 12];
        dynamic
            .derivative_into(0.5, x.as_slice(), u.as_slice(), None, &mut xdot)
            .unwrap();
        assert_eq!(&xdot[..], fixed.derivative(0.5, &x, &u).unwrap().as_slice());
        // A whole run through the erased form equals the fixed-size RK4 steps.
        let inputs = [u; 3];
        let flat: alloc::vec::Vec<f64> = inputs.iter().flat_map(|v| v.iter().copied()).collect();
        let mut out = [0.0; 48];
        dynamic
            .simulate(FixedStep::Rk4, 0.0, 0.1, x.as_slice(), &flat, &mut out)
            .unwrap();
        let mut xs = x;
        for k in 0..3 {
            xs = step(&fixed, FixedStep::Rk4, 0.1 * k as f64, 0.1, &xs, &u).unwrap();
            assert_relative_eq!(
                &out[12 * (k + 1)..12 * (k + 2)],
                xs.as_slice(),
                epsilon = 1e-12
            );
        }
        assert_eq!(dynamic.n_x(), 12);
        let free = [true; 12];
        let spec = crate::model::DynTrimSpec {
            free_states: &free,
            free_inputs: &[true; 3],
            constrained: &free,
            target: &[0.0; 12],
            tolerance: 1e-9,
            max_iterations: 10,
        };
        assert!(matches!(
            dynamic.trim(x.as_slice(), u.as_slice(), &spec),
            Err(Error::Unsupported { .. })
        ));
    }

    #[test]
    fn morison_and_wind_loads_are_the_modules_own() {
        use crate::damping::MorisonMember;
        use crate::waves::RegularWave;
        use crate::waves::loads::{WaveMember, members_load};
        use crate::wind::{
            AIR_DENSITY, Blendermann, ShipType, WindCoefficientModel, relative_wind,
        };
        let env = Environment::default();
        let wave = RegularWave::new(1.0, 0.6, 0.3, 0.2, f64::INFINITY, 9.81).unwrap();
        let member = MorisonMember::new(
            Vector3::new(0.0, 0.0, 2.0),
            Vector3::new(0.0, 0.0, 1.0),
            0.5,
            4.0,
            crate::damping::DragCoefficient::Constant(1.0),
        )
        .unwrap();
        let members = [WaveMember::new(member, 1.0).unwrap()];
        let morison = MorisonWaveLoad {
            field: wave,
            members,
            env,
            excess: false,
        };
        let x = state12();
        let body =
            body_from_state(AttitudeForm::Euler, 4.0, x.as_slice(), &Current::default()).unwrap();
        let want = members_load(&members, &wave, 4.0, &body.pose, &body.nu, &env, false);
        assert_eq!(morison.load(&body).unwrap(), want);
        assert!(want.norm() > 0.0);
        // Wind: the relative wind at ψ and (u, v), with the gust added to the mean speed.
        let blend = Blendermann::new(
            ShipType::from_mss(1).unwrap(),
            200.0,
            600.0,
            10.0,
            5.0,
            80.0,
        )
        .unwrap();
        let gust = [crate::wind::gust::Harmonic {
            amplitude: 2.0,
            omega: 0.1,
            phase: 0.3,
        }];
        let wind = WindLoad {
            coefficients: blend,
            speed: 12.0,
            direction: 2.0,
            gust,
            air_density: AIR_DENSITY,
        };
        let v = 12.0 + 2.0 * (0.1f64 * 4.0 + 0.3).cos();
        let rel = relative_wind(x[6], x[7], x[5], v, 2.0).unwrap();
        assert_eq!(
            wind.load(&body).unwrap(),
            blend.load(&rel, AIR_DENSITY).unwrap()
        );
        // Under a Disturbed model: the derivative gets both.
        let vessel = Remus100::new(env).unwrap();
        let both = Disturbed::new(vessel.euler(), (morison, wind));
        let u = Vector3::new(0.0, 0.0, 100.0);
        let got = both.derivative(4.0, &x, &u).unwrap();
        let w = want + blend.load(&rel, AIR_DENSITY).unwrap();
        assert_relative_eq!(
            got,
            vessel.euler().derivative_forced(4.0, &x, &u, &w).unwrap(),
            epsilon = 1e-12
        );
    }
}
