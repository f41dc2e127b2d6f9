//! Checks every [`Vessel`] must pass, shared by the tests of each model: the term-by-term
//! identity `M ν̇ + C + D + g = τ + τ_c + w` (with a current), exact feedback linearisation
//! through the trait, and agreement of the Euler and quaternion forms.

use nalgebra::{Const, Matrix3, SVector, Vector3, Vector6};

use super::{AttitudeForm, Body, Euler, Model, Vessel, vessel_derivative};
use crate::environment::Current;
use crate::error::Result;
use crate::integrators::{OdeSystem, semi_implicit_euler};
use crate::kinematics::pose::{Attitude, Pose};
use crate::kinematics::{euler, quaternion};
use crate::simulation::ZeroOrderHold;

/// A small deterministic generator (splitmix64) for reproducible random states.
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// Uniform in `[lo, hi)`.
    pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// An ODE system that hides a system's [`OdeSystem::semi_implicit_euler_step`], so that
/// semi-implicit Euler takes its generic two-evaluation step: the reference for the fused steps.
pub(crate) struct GenericSteps<S>(pub(crate) S);

impl<const N: usize, S: OdeSystem<f64, Const<N>>> OdeSystem<f64, Const<N>> for GenericSteps<S> {
    fn derivative(&mut self, t: f64, x: &SVector<f64, N>) -> Result<SVector<f64, N>> {
        self.0.derivative(t, x)
    }
    fn project(&self, x: &mut SVector<f64, N>) -> Result<()> {
        self.0.project(x)
    }
    fn position_derivative(&mut self, t: f64, x: &SVector<f64, N>) -> Result<SVector<f64, N>> {
        self.0.position_derivative(t, x)
    }
}

/// Asserts that the model's own semi-implicit Euler step (if it has one) is the generic step to
/// the last bit, with and without the force `w` (`h = 0.05 s`); returns whether it has one.
pub(crate) fn check_fused_step<M, const NX: usize, const NU: usize>(
    model: &M,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
    w: Option<Vector6<f64>>,
) -> bool
where
    M: Model<f64, NX, NU>,
{
    let n_pos = model.position_len();
    let mut hold = ZeroOrderHold::new(model, *u);
    hold.set_force(w);
    let fused = model
        .semi_implicit_euler_step(0.0, x, u, w.as_ref(), 0.05)
        .is_some();
    let a = semi_implicit_euler(&mut hold, 0.0, x, 0.05, n_pos);
    let b = semi_implicit_euler(&mut GenericSteps(&mut hold), 0.0, x, 0.05, n_pos);
    match (a, b) {
        (Ok(a), Ok(b)) => assert_eq!(a, b, "fused and generic semi-implicit Euler steps differ"),
        (Err(_), Err(_)) => {}
        (a, b) => panic!("fused {a:?} vs generic {b:?}"),
    }
    fused
}

fn rel_err(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    let scale = a.amax().max(b.amax()).max(1.0);
    (a - b).amax() / scale
}

/// Checks the vessel at `cases` random states with Euler and quaternion attitude, in its own
/// current and in `current`: the identity `M ν̇ = τ + τ_c + w − C − D − g`, the feedback
/// linearisation `w = M a + C + D + g − τ − τ_c` giving `ν̇ = a`, and equal `ν̇` in both forms.
/// `input(rng)` draws an input; `actuators` is the actuator-state vector to use; `speed` the
/// typical surge speed (m/s).
pub(crate) fn check_vessel<V, const NE: usize, const NQ: usize, const NU: usize>(
    vessel: &mut V,
    current: Current<f64>,
    speed: f64,
    cases: usize,
    mut input: impl FnMut(&mut Rng) -> SVector<f64, NU>,
    mut actuators: impl FnMut(&mut Rng, &mut [f64]),
) where
    V: Vessel<f64> + Model<f64, NE, NU>,
{
    let mut rng = Rng::new(0x5eed);
    for round in 0..2 {
        if round == 1 {
            vessel.set_current(current).unwrap();
        }
        for _ in 0..cases {
            let theta = Vector3::new(
                rng.uniform(-0.4, 0.4),
                rng.uniform(-0.4, 0.4),
                rng.uniform(-3.0, 3.0),
            );
            let nu = Vector6::new(
                speed * rng.uniform(0.3, 1.2),
                rng.uniform(-0.2, 0.2) * speed,
                rng.uniform(-0.2, 0.2) * speed,
                rng.uniform(-0.1, 0.1),
                rng.uniform(-0.1, 0.1),
                rng.uniform(-0.1, 0.1),
            );
            let position = Vector3::new(rng.uniform(-10.0, 10.0), rng.uniform(-10.0, 10.0), 2.0);
            let u = input(&mut rng);
            let w = Vector6::from_fn(|_, _| rng.uniform(-5.0, 5.0));
            let mut xe = SVector::<f64, NE>::zeros();
            xe.fixed_rows_mut::<3>(0).copy_from(&position);
            xe.fixed_rows_mut::<3>(3).copy_from(&theta);
            xe.fixed_rows_mut::<6>(6).copy_from(&nu);
            actuators(&mut rng, &mut xe.as_mut_slice()[12..]);
            let q = quaternion::from_euler(&theta);
            let mut xq = SVector::<f64, NQ>::zeros();
            xq.fixed_rows_mut::<3>(0).copy_from(&position);
            xq.fixed_rows_mut::<4>(3)
                .copy_from(&quaternion::to_array(&q));
            xq.fixed_rows_mut::<6>(7).copy_from(&nu);
            let act: SVector<f64, NE> = xe;
            xq.as_mut_slice()[13..].copy_from_slice(&act.as_slice()[12..]);

            let rotation: Matrix3<f64> = euler::rotation(&theta);
            let body = Body::new(
                0.0,
                Pose {
                    position,
                    attitude: Attitude::Euler(theta),
                },
                rotation,
                nu,
                &vessel.environment().current,
                &xe.as_slice()[12..],
            );
            let f = vessel.forces(&body, u.as_slice()).unwrap();
            let a = vessel.acceleration(&body, u.as_slice(), &w).unwrap();
            let m = vessel.mass_matrix();
            // M ν̇ + C + D + g = τ + τ_c + w, term by term.
            let lhs = m * a + f.coriolis + f.damping + f.restoring;
            let rhs = f.actuator + f.current_inertia + w;
            let scale = m.amax() * a.amax().max(1.0);
            assert!(
                (lhs - rhs).amax() <= 1e-11 * scale.max(rhs.amax()),
                "M nu_dot + C + D + g != tau + tau_c + w: {lhs} vs {rhs}"
            );
            // M⁻¹ is the inverse of M.
            let mi = vessel.inverse_mass_matrix();
            assert!((m * mi - nalgebra::Matrix6::identity()).amax() < 1e-10);
            // Feedback linearisation through the trait: w = M a* + C + D + g − τ − τ_c.
            let a_ref = Vector6::from_fn(|_, _| rng.uniform(-0.2, 0.2));
            let w_fl =
                m * a_ref + f.coriolis + f.damping + f.restoring - f.actuator - f.current_inertia;
            let a_fl = vessel.acceleration(&body, u.as_slice(), &w_fl).unwrap();
            assert!(
                rel_err(&a_fl, &a_ref) < 1e-10,
                "feedback linearisation: {a_fl} vs {a_ref}"
            );
            // The Euler and quaternion forms agree.
            let de = vessel_derivative(vessel, AttitudeForm::Euler, 0.0, &xe, &u, &w).unwrap();
            let dq = vessel_derivative(vessel, AttitudeForm::Quaternion, 0.0, &xq, &u, &w).unwrap();
            let nu_e: Vector6<f64> = de.fixed_rows::<6>(6).into_owned();
            let nu_q: Vector6<f64> = dq.fixed_rows::<6>(7).into_owned();
            assert!(rel_err(&nu_e, &nu_q) < 1e-10, "{nu_e} vs {nu_q}");
            assert!(rel_err(&nu_e, &a) < 1e-12);
            // The fused semi-implicit Euler step of the Euler form is the generic one.
            let form = Euler::<&V, NE, NU>::new_unchecked(&*vessel);
            assert!(check_fused_step(&form, &xe, &u, None));
            assert!(check_fused_step(&form, &xe, &u, Some(w)));
            assert!(check_fused_step(&*vessel, &xe, &u, None));
            assert!(check_fused_step(&*vessel, &xe, &u, Some(w)));
            for i in 12..NE {
                let (ve, vq) = (de[i], dq[i + 1]);
                assert!(
                    (ve - vq).abs() <= 1e-10 * ve.abs().max(1.0),
                    "actuator rate {i}"
                );
            }
        }
    }
}
