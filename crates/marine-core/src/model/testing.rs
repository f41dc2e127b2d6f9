//! Checks every [`Vessel`] must pass, shared by the tests of each model: the term-by-term
//! identity `M ν̇ + C + D + g = τ + τ_c + w` (with a current), exact feedback linearisation
//! through the trait, and agreement of the Euler and quaternion forms.

use nalgebra::{Const, Matrix3, SVector, Vector3, Vector6};

use super::{AttitudeForm, Body, Euler, Model, Quaternion, Vessel, vessel_derivative};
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

/// The quaternion form `[p; q(Θ); ν; x_act]` (`NQ = NE + 1` states) of the Euler-angle state
/// `x = [p; Θ; ν; x_act]`, with `q(Θ)` the unit quaternion of the zyx angles (scalar first).
pub(crate) fn to_quaternion_state<const NE: usize, const NQ: usize>(
    x: &SVector<f64, NE>,
) -> SVector<f64, NQ> {
    assert_eq!(NQ, NE + 1, "the quaternion form has one state more");
    let q = quaternion::from_euler(&Vector3::new(x[3], x[4], x[5]));
    let mut xq = SVector::<f64, NQ>::zeros();
    xq.fixed_rows_mut::<3>(0).copy_from(&x.fixed_rows::<3>(0));
    xq.fixed_rows_mut::<4>(3)
        .copy_from(&quaternion::to_array(&q));
    xq.as_mut_slice()[7..].copy_from_slice(&x.as_slice()[6..]);
    xq
}

/// A draw uniform in the box `[lo_i, hi_i)`, component by component in order.
pub(crate) fn uniform_in<const N: usize>(
    rng: &mut Rng,
    bounds: &[(f64, f64); N],
) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| rng.uniform(bounds[i].0, bounds[i].1))
}

/// What the shared checks of one 6-DOF model ([`check_vessel_case`]) need: the random inputs
/// and actuator states to draw, the current and speed of [`check_vessel`], one general state
/// and input for the pointwise checks, and the tolerance on `ν̇` between the two forms.
pub(crate) struct VesselCase<const NE: usize, const NU: usize> {
    /// Typical surge speed (m/s).
    pub(crate) speed: f64,
    /// The current of the checks with a current.
    pub(crate) current: Current<f64>,
    /// The box `(lo, hi)` of each random input.
    pub(crate) inputs: [(f64, f64); NU],
    /// The box `(lo, hi)` of each random actuator state (the states after `[η; ν]`).
    pub(crate) actuators: Vec<(f64, f64)>,
    /// A general Euler-angle state `x = [η; ν; x_act]` and input for the pointwise checks.
    pub(crate) x: SVector<f64, NE>,
    pub(crate) u: SVector<f64, NU>,
    /// The absolute tolerance on `ν̇` and the actuator rates between the two forms (the
    /// relative one is `1e-12`).
    pub(crate) epsilon: f64,
    /// The model's state names (Euler and quaternion forms) and input names, if it publishes
    /// them.
    pub(crate) names: Option<[&'static [&'static str]; 3]>,
}

impl<const NE: usize, const NU: usize> VesselCase<NE, NU> {
    /// The case at surge speed `speed` (m/s), general state `x` and input `u`, random inputs
    /// in the boxes `inputs`, no actuator states, in the current `V_c = 0.5 m/s`, `β_c = 2 rad`,
    /// `w_c = 0.05 m/s`, and `ν̇` to `1e-12` between the forms.
    pub(crate) fn new(
        speed: f64,
        x: SVector<f64, NE>,
        u: SVector<f64, NU>,
        inputs: [(f64, f64); NU],
    ) -> Self {
        Self {
            speed,
            current: Current {
                speed: 0.5,
                direction: 2.0,
                vertical: 0.05,
            },
            inputs,
            actuators: Vec::new(),
            x,
            u,
            epsilon: 1e-12,
            names: None,
        }
    }

    /// The published state names of the Euler and quaternion forms and the input names, to
    /// check against the signatures.
    pub(crate) fn names(
        mut self,
        euler: &'static [&'static str],
        quaternion: &'static [&'static str],
        inputs: &'static [&'static str],
    ) -> Self {
        self.names = Some([euler, quaternion, inputs]);
        self
    }

    /// The random actuator states in the boxes `actuators`.
    pub(crate) fn actuators(mut self, actuators: Vec<(f64, f64)>) -> Self {
        self.actuators = actuators;
        self
    }

    /// No vertical current (a surface vessel).
    pub(crate) fn on_the_surface(mut self) -> Self {
        self.current.vertical = 0.0;
        self
    }

    /// `ν̇` to `epsilon` (absolute) between the forms.
    pub(crate) fn epsilon(mut self, epsilon: f64) -> Self {
        self.epsilon = epsilon;
        self
    }
}

/// The checks every 6-DOF model passes, on `vessel`:
/// * [`check_vessel`] at 50 random states drawn from `case` (the identity
///   `M ν̇ + C + D + g = τ + τ_c + w`, `M M⁻¹ = I`, feedback linearisation, both forms, the
///   fused steps), in the vessel's own current and then in `case.current`;
/// * the views `Euler`/`Quaternion` and the direct `Model` impls are one model (bit for bit);
/// * in `case.current`, the Euler and quaternion derivatives at `case.x` agree: `ν̇` and the
///   actuator rates (`case.epsilon`, relative `1e-12`), `ṗ` (`1e-12`), and `q̇ = T(q) ω`
///   (`1e-14`);
/// * the state names of both forms and the input names are those given ([`VesselCase::names`]).
pub(crate) fn check_vessel_case<V, const NE: usize, const NQ: usize, const NU: usize>(
    vessel: &mut V,
    case: &VesselCase<NE, NU>,
) where
    V: Vessel<f64> + Model<f64, NE, NU> + Model<f64, NQ, NU>,
{
    assert_eq!(case.actuators.len() + 12, NE, "one box per actuator state");
    check_vessel::<V, NE, NQ, NU>(
        vessel,
        case.current,
        case.speed,
        50,
        |r| uniform_in(r, &case.inputs),
        |r, a| {
            for (v, (lo, hi)) in a.iter_mut().zip(&case.actuators) {
                *v = r.uniform(*lo, *hi);
            }
        },
    );
    let (x, u) = (&case.x, &case.u);
    let xq = to_quaternion_state::<NE, NQ>(x);
    // The views and the direct impls are one model.
    let fe = Model::<f64, NE, NU>::derivative(&*vessel, 0.0, x, u).unwrap();
    let fq = Model::<f64, NQ, NU>::derivative(&*vessel, 0.0, &xq, u).unwrap();
    let euler_view = Euler::<&V, NE, NU>::new_unchecked(&*vessel);
    assert_eq!(euler_view.derivative(0.0, x, u).unwrap(), fe);
    let quaternion_view = Quaternion::<&V, NQ, NU>::new_unchecked(&*vessel);
    assert_eq!(quaternion_view.derivative(0.0, &xq, u).unwrap(), fq);
    // The Euler and quaternion derivatives agree (the vessel is in `case.current` now).
    for i in 0..NE - 6 {
        approx::assert_relative_eq!(
            fe[6 + i],
            fq[7 + i],
            epsilon = case.epsilon,
            max_relative = 1e-12
        );
    }
    for i in 0..3 {
        approx::assert_relative_eq!(fe[i], fq[i], epsilon = 1e-12);
    }
    // q̇ is consistent with the Euler-angle rates: T(q) ω from the same ω.
    let q = quaternion::from_euler(&Vector3::new(x[3], x[4], x[5]));
    let omega = Vector3::new(x[9], x[10], x[11]);
    let qd = quaternion::derivative(&q, &omega);
    approx::assert_relative_eq!(fq.fixed_rows::<4>(3).into_owned(), qd, epsilon = 1e-14);
    if let Some([euler_names, quaternion_names, input_names]) = case.names {
        check_names::<V, NE, NQ, NU>(vessel, euler_names, quaternion_names, input_names);
    }
}

/// The derivative of a model on `f32` at the surge speed `surge` (m/s, every other state zero
/// but the actuator states `actuators`) under `u`, asserted finite.
pub(crate) fn finite_f32_derivative<M, const NX: usize, const NU: usize>(
    model: &M,
    surge: f32,
    actuators: &[f32],
    u: &SVector<f32, NU>,
) -> SVector<f32, NX>
where
    M: Model<f32, NX, NU>,
{
    let k = model.position_len();
    let mut x = SVector::<f32, NX>::zeros();
    if model.quaternion_index().is_some() {
        x[3] = 1.0;
    }
    x[k] = surge;
    x.as_mut_slice()[k + 6..k + 6 + actuators.len()].copy_from_slice(actuators);
    let f = model.derivative(0.0, &x, u).unwrap();
    assert!(f.iter().all(|v| v.is_finite()), "{f}");
    f
}

/// Asserts the state names of both forms and the input names of the signature.
pub(crate) fn check_names<M, const NE: usize, const NQ: usize, const NU: usize>(
    model: &M,
    euler_names: &[&str],
    quaternion_names: &[&str],
    input_names: &[&str],
) where
    M: Model<f64, NE, NU> + Model<f64, NQ, NU>,
{
    let sig = Model::<f64, NE, NU>::signature(model);
    let names: Vec<&str> = sig.states().map(|q| q.name).collect();
    assert_eq!(names, euler_names);
    let names: Vec<&str> = Model::<f64, NQ, NU>::signature(model)
        .states()
        .map(|q| q.name)
        .collect();
    assert_eq!(names, quaternion_names);
    let inputs: Vec<&str> = sig.inputs.iter().map(|s| s.quantity.name).collect();
    assert_eq!(inputs, input_names);
}

/// Asserts that each input `i` of `steps` (set to the value given, and the actuator state
/// `x[12 + i]` with it where the model has actuator states) changes the derivative at `(x0, u0)`
/// in the direction of the signature's sign: a rudder `ṙ`, a stern or bow plane `q̇`, a shaft
/// `u̇`.
pub(crate) fn check_input_signs<M, const NE: usize, const NU: usize>(
    model: &M,
    x0: &SVector<f64, NE>,
    u0: &SVector<f64, NU>,
    steps: &[(usize, f64)],
) where
    M: Model<f64, NE, NU>,
{
    use super::Role;
    let sig = model.signature();
    let rates = |i: usize, v: f64| {
        let mut x = *x0;
        if NE > 12 {
            x[12 + i] = v;
        }
        let mut u = *u0;
        u[i] = v;
        model.derivative(0.0, &x, &u).unwrap()
    };
    let base = model.derivative(0.0, x0, u0).unwrap();
    for &(i, v) in steps {
        let spec = &sig.inputs[i];
        let f = rates(i, v);
        let effect = match spec.quantity.role {
            Role::Rudder => f[11] - base[11],
            Role::SternPlane | Role::BowPlane => f[10] - base[10],
            Role::Shaft => f[6] - base[6],
            role => panic!("input {i}: no sign check for {role:?}"),
        };
        assert!(
            effect * f64::from(spec.sign) > 0.0,
            "input {i}: effect {effect}, sign {}",
            spec.sign
        );
    }
}

/// Simulates `model` from the Euler state `x0` and from its quaternion form under the constant
/// input `u` (RK4, `steps` steps of `h` s), asserts that the end states agree (positions to
/// `position_tol` m, angles to `1e-9` rad, velocities to `1e-8`) and returns the Euler one.
pub(crate) fn check_same_trajectory<M, const NE: usize, const NQ: usize, const NU: usize>(
    model: &M,
    x0: &SVector<f64, NE>,
    u: &SVector<f64, NU>,
    h: f64,
    steps: usize,
    position_tol: f64,
) -> SVector<f64, NE>
where
    M: Model<f64, NE, NU> + Model<f64, NQ, NU>,
{
    use crate::integrators::FixedStep;
    use crate::simulation::simulate;
    let xq0 = to_quaternion_state::<NE, NQ>(x0);
    let inputs = vec![*u; steps];
    let mut oe = vec![SVector::<f64, NE>::zeros(); steps + 1];
    let mut oq = vec![SVector::<f64, NQ>::zeros(); steps + 1];
    simulate(model, FixedStep::Rk4, 0.0, h, x0, &inputs, &mut oe).unwrap();
    simulate(model, FixedStep::Rk4, 0.0, h, &xq0, &inputs, &mut oq).unwrap();
    let (e, q) = (oe[steps], oq[steps]);
    let th = quaternion::to_euler(
        &quaternion::from_array(&nalgebra::Vector4::new(q[3], q[4], q[5], q[6])).unwrap(),
    );
    for i in 0..3 {
        assert!(
            (e[i] - q[i]).abs() < position_tol,
            "position {i}: {} vs {}",
            e[i],
            q[i]
        );
        assert!((e[3 + i] - th[i]).abs() < 1e-9, "angle {i}");
    }
    for i in 0..6 {
        assert!((e[6 + i] - q[7 + i]).abs() < 1e-8, "velocity {i}");
    }
    e
}
