//! Tests of the generic craft: physical identities along independent routes.

use super::*;
use crate::damping::QuadraticDamping;
use crate::integrators::{FixedStep, QuaternionNormalized, TryFnSystem};
use crate::kinematics::pose::Pose;
use crate::kinematics::{euler, quaternion};
use crate::model::{Euler, Model, Quaternion};
use crate::rigid_body::CoriolisForm;
use approx::assert_relative_eq;
use nalgebra::{Matrix3, SVector, Vector3, Vector6};
use proptest::prelude::*;

/// A 1.6 m AUV-like craft with a full, coupled 6×6 added mass, CG below CB.
fn auv(with_damping: bool, with_restoring: bool) -> Craft {
    let inertia = Matrix3::new(0.2, 0.01, -0.02, 0.01, 3.5, 0.03, -0.02, 0.03, 3.6);
    let body = RigidBody::new(30.0, Vector3::new(0.01, -0.005, 0.02), inertia).unwrap();
    // A symmetric positive definite M_A with couplings (kg, kg·m, kg·m²).
    let a = Matrix6::new(
        1.0, 0.1, 0.0, 0.0, 0.05, 0.1, //
        0.1, 30.0, 0.2, 0.1, 0.0, -1.5, //
        0.0, 0.2, 30.0, 0.0, 1.4, 0.0, //
        0.0, 0.1, 0.0, 0.1, 0.0, 0.0, //
        0.05, 0.0, 1.4, 0.0, 3.5, 0.05, //
        0.1, -1.5, 0.0, 0.0, 0.05, 3.6,
    );
    let mut c = Craft::new(body)
        .with_added_mass(AddedMass::new(a).unwrap())
        .unwrap();
    if with_damping {
        c = c
            .with_linear_damping(
                LinearDamping::from_derivatives(&Vector6::new(
                    -5.0, -20.0, -20.0, -1.0, -8.0, -8.0,
                ))
                .unwrap(),
            )
            .with_nonlinear_damping(NonlinearDamping::Diagonal(
                QuadraticDamping::new(Vector6::new(-3.9, -130.0, -130.0, -0.1, -9.7, -9.7))
                    .unwrap(),
            ));
    }
    if with_restoring {
        let w = 30.0 * 9.81;
        c = c.with_restoring(Restoring::Submerged(
            SubmergedBody::new(
                w,
                w + 2.0,
                Vector3::new(0.01, -0.005, 0.02),
                Vector3::zeros(),
            )
            .unwrap(),
        ));
    }
    c
}

fn state() -> impl Strategy<Value = (Vector6<f64>, Vector6<f64>)> {
    (
        prop::array::uniform6(-1.0..1.0f64),
        prop::array::uniform6(-1.5..1.5f64),
    )
        .prop_map(|(e, n)| {
            let eta = Vector6::new(
                e[0] * 10.0,
                e[1] * 10.0,
                e[2] * 10.0,
                e[3],
                e[4] * 1.2,
                e[5] * 3.0,
            );
            (eta, Vector6::from(n))
        })
}

fn x12(eta: &Vector6<f64>, nu: &Vector6<f64>) -> SVector<f64, 12> {
    let mut x = SVector::<f64, 12>::zeros();
    x.fixed_rows_mut::<6>(0).copy_from(eta);
    x.fixed_rows_mut::<6>(6).copy_from(nu);
    x
}

proptest! {
    #[test]
    fn acceleration_satisfies_the_equations_of_motion((eta, nu) in state(), f in prop::array::uniform6(-50.0..50.0f64)) {
        // Residual check on the form with the parts written separately (current included).
        let env = Environment {
            current: crate::Current { speed: 0.4, direction: 0.7, vertical: 0.05 },
            ..Default::default()
        };
        let craft = auv(true, true).with_environment(env).unwrap();
        let f = Vector6::from(f);
        let pose = Pose::from_euler(&eta).unwrap();
        let nu_dot = craft.acceleration_at(&pose, &nu, &f).unwrap();
        let r = pose.rotation();
        let vc = env.current.velocity_ned();
        let nu_r = crate::current::relative_velocity(&nu, &r, &vc);
        let nu_r_dot = nu_dot - crate::current::current_acceleration(&nu, &r, &vc);
        let lhs = craft.rigid_body().mass_matrix() * nu_dot
            + craft.rigid_body().coriolis(&nu, CoriolisForm::FossenFjellstadA) * nu
            + craft.added_mass().mass_matrix() * nu_r_dot
            + craft.added_mass().coriolis(&nu_r) * nu_r
            + craft.damping(&nu_r) * nu_r
            + craft.restoring(&pose);
        assert_relative_eq!(lhs, f, epsilon = 1e-9, max_relative = 1e-9);
    }

    #[test]
    fn euler_and_quaternion_derivatives_agree((eta, nu) in state()) {
        let craft = auv(true, true);
        let f = Vector6::new(10.0, 1.0, -2.0, 0.1, 0.5, -0.3);
        let de = craft.derivative_euler(&x12(&eta, &nu), &f).unwrap();
        let pose = Pose::from_euler(&eta).unwrap();
        let mut xq = SVector::<f64, 13>::zeros();
        xq.fixed_rows_mut::<7>(0).copy_from(&pose.to_quaternion_array());
        xq.fixed_rows_mut::<6>(7).copy_from(&nu);
        let dq = craft.derivative_quaternion(&xq, &f).unwrap();
        assert_relative_eq!(de.fixed_rows::<3>(0).into_owned(), dq.fixed_rows::<3>(0).into_owned(), epsilon = 1e-10);
        assert_relative_eq!(de.fixed_rows::<6>(6).into_owned(), dq.fixed_rows::<6>(7).into_owned(), epsilon = 1e-9, max_relative = 1e-9);
        // The quaternion rate maps back to the body rates.
        let q = quaternion::from_array(&xq.fixed_rows::<4>(3).into_owned()).unwrap();
        let w = quaternion::angular_velocity(&q, &dq.fixed_rows::<4>(3).into_owned());
        assert_relative_eq!(w, nu.fixed_rows::<3>(3).into_owned(), epsilon = 1e-12);
    }

    #[test]
    fn equations_hold_at_any_point((eta, nu) in state(), rp in prop::array::uniform3(-1.0..1.0f64)) {
        let craft = auv(true, true);
        let r_p = Vector3::from(rp);
        let f = Vector6::new(10.0, 1.0, -2.0, 0.1, 0.5, -0.3);
        let pose = Pose::from_euler(&eta).unwrap();
        let nu_dot = craft.acceleration_at(&pose, &nu, &f).unwrap();
        let (m_p, c_p, d_p, g_p) = craft.matrices_at_point(&r_p, &pose, &nu);
        let h = h_matrix(&r_p);
        let (nu_p, nu_p_dot) = (h * nu, h * nu_dot);
        let tau_p = h_matrix_inverse(&r_p).transpose() * f;
        assert_relative_eq!(m_p * nu_p_dot + c_p * nu_p + d_p * nu_p + g_p, tau_p, epsilon = 1e-9, max_relative = 1e-9);
        // M_P is the rigid body and added mass built about P.
        let rb_p = craft.rigid_body().at_point(&r_p).unwrap();
        let ma_p = craft.added_mass().to_point(&r_p).unwrap();
        assert_relative_eq!(m_p, rb_p.mass_matrix() + ma_p.mass_matrix(), epsilon = 1e-9);
    }

    #[test]
    fn earth_fixed_model_reproduces_the_body_model((eta, nu) in state()) {
        let craft = auv(true, true);
        let f = Vector6::new(10.0, 1.0, -2.0, 0.1, 0.5, -0.3);
        let pose = Pose::from_euler(&eta).unwrap();
        let nu_dot = craft.acceleration_at(&pose, &nu, &f).unwrap();
        let j = euler::jacobian(&eta).unwrap();
        let jd = jacobian_derivative(&eta, &nu).unwrap();
        let eta_dot = j * nu;
        let eta_ddot = j * nu_dot + jd * nu;
        let e = earth_fixed_model(&craft, &eta, &nu).unwrap();
        let lhs = e.mass * eta_ddot + e.coriolis * eta_dot + e.damping * eta_dot + e.restoring;
        assert_relative_eq!(lhs, e.force_map * f, epsilon = 1e-8, max_relative = 1e-8);
        // Property (1): M* symmetric positive definite.
        assert_relative_eq!(e.mass, e.mass.transpose(), epsilon = 1e-9, max_relative = 1e-9);
        prop_assert!(e.mass.cholesky().is_some());
        // Property (3): D* > 0.
        let s = Vector6::new(0.3, -0.2, 0.5, 0.1, 0.7, -0.4);
        prop_assert!((s.transpose() * e.damping * s)[(0, 0)] > 0.0);
    }

    #[test]
    fn jacobian_derivative_matches_finite_differences((eta, nu) in state()) {
        // Along the motion η(t + h) ≈ η + h J(η) ν.
        let h = 1e-6;
        let eta_dot = euler::jacobian(&eta).unwrap() * nu;
        let jp = euler::jacobian(&(eta + eta_dot * h)).unwrap();
        let jm = euler::jacobian(&(eta - eta_dot * h)).unwrap();
        assert_relative_eq!(jacobian_derivative(&eta, &nu).unwrap(), (jp - jm) / (2.0 * h), epsilon = 1e-5);
    }

    #[test]
    fn m_star_dot_minus_two_c_star_is_skew((eta, nu) in state(), s in prop::array::uniform6(-1.0..1.0f64)) {
        // Property (2), with Ṁ* from finite differences along η̇ = J ν.
        let craft = auv(false, false);
        let h = 1e-6;
        let eta_dot = euler::jacobian(&eta).unwrap() * nu;
        let mp = earth_fixed_model(&craft, &(eta + eta_dot * h), &nu).unwrap().mass;
        let mm = earth_fixed_model(&craft, &(eta - eta_dot * h), &nu).unwrap().mass;
        let md = (mp - mm) / (2.0 * h);
        let e = earth_fixed_model(&craft, &eta, &nu).unwrap();
        let s = Vector6::from(s);
        let q = (s.transpose() * (md - e.coriolis * 2.0) * s)[(0, 0)];
        prop_assert!(q.abs() < 1e-5 * (1.0 + md.amax()), "sᵀ(Ṁ* − 2C*)s = {q}");
    }
}

fn integrate_energy(craft: &Craft, quaternion_form: bool, steps: usize) -> (f64, f64, f64) {
    let nu0 = Vector6::new(1.0, 0.3, -0.2, 0.2, -0.1, 0.3);
    let f = Vector6::zeros();
    let h = 0.01;
    let rk4 = FixedStep::Rk4;
    let e0 = craft.kinetic_energy(&nu0);
    let (mut e_max, mut e_end) = (e0, e0);
    if quaternion_form {
        let mut x = SVector::<f64, 13>::zeros();
        x[3] = 1.0;
        x.fixed_rows_mut::<6>(7).copy_from(&nu0);
        let mut sys = QuaternionNormalized::vessel(TryFnSystem(|_t: f64, x: &SVector<f64, 13>| {
            craft.derivative_quaternion(x, &f)
        }));
        for k in 0..steps {
            x = rk4.step(&mut sys, k as f64 * h, &x, h).unwrap();
            e_end = craft.kinetic_energy(&x.fixed_rows::<6>(7).into_owned());
            e_max = e_max.max(e_end);
        }
    } else {
        let mut x = x12(&Vector6::zeros(), &nu0);
        let mut sys = TryFnSystem(|_t: f64, x: &SVector<f64, 12>| craft.derivative_euler(x, &f));
        for k in 0..steps {
            x = rk4.step(&mut sys, k as f64 * h, &x, h).unwrap();
            e_end = craft.kinetic_energy(&x.fixed_rows::<6>(6).into_owned());
            e_max = e_max.max(e_end);
        }
    }
    (e0, e_max, e_end)
}

#[test]
fn kinetic_energy_is_conserved_without_damping_and_decays_with_it() {
    // Quaternion form: no Euler singularity however the body tumbles.
    let (e0, e_max, e_end) = integrate_energy(&auv(false, false), true, 2000);
    assert!(
        (e_max - e0).abs() / e0 < 1e-8 && (e_end - e0).abs() / e0 < 1e-8,
        "{e0} {e_max} {e_end}"
    );
    let (e0, e_max, e_end) = integrate_energy(&auv(true, false), true, 2000);
    assert!(e_max <= e0 * (1.0 + 1e-12));
    assert!(e_end < 0.2 * e0);
    // Euler form over a short run (pitch stays away from 90°).
    let (e0, _, e_end) = integrate_energy(&auv(false, false), false, 300);
    assert!((e_end - e0).abs() / e0 < 1e-8);
}

#[test]
fn a_damped_craft_drifts_with_the_current() {
    // No thrust: after a long time the craft moves with the water (ν_r → 0).
    let env = Environment {
        current: crate::Current {
            speed: 0.5,
            direction: 1.0,
            vertical: 0.0,
        },
        ..Default::default()
    };
    let craft = auv(true, false).with_environment(env).unwrap();
    let f = Vector6::zeros();
    let mut x = x12(&Vector6::zeros(), &Vector6::zeros());
    let mut sys = TryFnSystem(|_t: f64, x: &SVector<f64, 12>| craft.derivative_euler(x, &f));
    for k in 0..20_000 {
        x = FixedStep::Rk4
            .step(&mut sys, k as f64 * 0.01, &x, 0.01)
            .unwrap();
    }
    let eta = x.fixed_rows::<6>(0).into_owned();
    let v_n = euler::rotation(&eta.fixed_rows::<3>(3).into_owned()) * x.fixed_rows::<3>(6);
    assert_relative_eq!(v_n, env.current.velocity_ned(), epsilon = 1e-4);
}

#[test]
fn a_neutral_submerged_craft_rights_itself() {
    // CG 2 cm below CB, W = B: released at 20° roll with damping, it comes back upright.
    let body = RigidBody::new(
        30.0,
        Vector3::new(0.0, 0.0, 0.02),
        Matrix3::from_diagonal(&Vector3::new(0.2, 3.5, 3.5)),
    )
    .unwrap();
    let w = 30.0 * 9.81;
    let craft = Craft::new(body)
        .with_linear_damping(
            LinearDamping::from_derivatives(&Vector6::new(-5.0, -5.0, -5.0, -1.0, -1.0, -1.0))
                .unwrap(),
        )
        .with_restoring(Restoring::Submerged(
            SubmergedBody::new(w, w, Vector3::new(0.0, 0.0, 0.02), Vector3::zeros()).unwrap(),
        ));
    let f = Vector6::zeros();
    let mut x = x12(
        &Vector6::new(0.0, 0.0, 0.0, 20f64.to_radians(), 0.0, 0.0),
        &Vector6::zeros(),
    );
    let mut sys = TryFnSystem(|_t: f64, x: &SVector<f64, 12>| craft.derivative_euler(x, &f));
    for k in 0..6000 {
        x = FixedStep::Rk4
            .step(&mut sys, k as f64 * 0.01, &x, 0.01)
            .unwrap();
    }
    assert!(x[3].abs() < 1e-3, "roll {}", x[3]);
}

#[test]
fn bad_input() {
    let craft = auv(true, true);
    let pose = Pose::from_euler(&Vector6::zeros()).unwrap();
    let mut nu = Vector6::zeros();
    nu[2] = f64::NAN;
    assert_eq!(
        craft.acceleration_at(&pose, &nu, &Vector6::zeros()),
        Err(Error::NonFinite { name: "nu" })
    );
    // A form of the wrong size is refused when built.
    assert!(matches!(
        Euler::<_, 12, 5>::new(&craft),
        Err(Error::Shape {
            name: "u",
            expected: 6,
            got: 5,
        })
    ));
    assert!(Quaternion::<_, 13, 6>::new(&craft).is_ok());
    // An added mass that makes M indefinite is refused.
    let body = RigidBody::new(1.0, Vector3::zeros(), Matrix3::identity()).unwrap();
    let bad = AddedMass::new_unchecked(Matrix6::from_diagonal_element(-2.0));
    assert_eq!(
        Craft::new(body).with_added_mass(bad).err(),
        Some(Error::NotPositiveDefinite { name: "M" })
    );
    // The Euler form reports the singularity.
    let x = x12(
        &Vector6::new(0.0, 0.0, 0.0, 0.0, core::f64::consts::FRAC_PI_2, 0.0),
        &Vector6::zeros(),
    );
    assert!(matches!(
        craft.derivative_euler(&x, &Vector6::zeros()),
        Err(Error::EulerSingularity { .. })
    ));
    let bad_env = Environment {
        gravity: 0.0,
        ..Default::default()
    };
    assert!(craft.with_environment(bad_env).is_err());
}

#[test]
fn single_precision_craft() {
    let body = RigidBody::new(
        30.0f32,
        Vector3::zeros(),
        Matrix3::from_diagonal(&Vector3::new(0.2, 3.5, 3.5)),
    )
    .unwrap();
    let craft = Craft::new(body)
        .with_added_mass(
            AddedMass::from_diagonal_derivatives(Vector6::new(
                -1.0f32, -30.0, -30.0, 0.0, -3.5, -3.5,
            ))
            .unwrap(),
        )
        .unwrap();
    let pose = Pose::from_euler(&Vector6::zeros()).unwrap();
    let a = craft
        .acceleration_at(
            &pose,
            &Vector6::zeros(),
            &Vector6::new(31.0f32, 0.0, 0.0, 0.0, 0.0, 0.0),
        )
        .unwrap();
    assert!((a[0] - 1.0).abs() < 1e-5);
}

#[test]
fn dyn_vessel() {
    let v: Box<dyn Vessel> = Box::new(auv(true, true));
    let model = Euler::<_, 12, 6>::new(v).unwrap();
    let mut x = SVector::<f64, 12>::zeros();
    x[2] = 1.0;
    let u = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let a = model.derivative(0.0, &x, &u).unwrap();
    assert!(a[6] > 0.0);
    assert_eq!(model.signature().n_u(), 6);
    assert_eq!(model.signature().name, "craft");
}

#[test]
fn terms_satisfy_the_equations_of_motion_with_a_current() {
    let mut craft = auv(true, true);
    let current = crate::Current {
        speed: 0.3,
        direction: 1.5,
        vertical: 0.02,
    };
    crate::model::testing::check_vessel::<_, 12, 13, 6>(
        &mut craft,
        current,
        1.5,
        40,
        |r| Vector6::from_fn(|i, _| r.uniform(-10.0, 10.0) * if i < 3 { 3.0 } else { 1.0 }),
        |_, _| {},
    );
    // The old trait split was wrong with a current; the forces are now exact, and the
    // earth-fixed model still has its matrices.
    let eta = Vector6::new(0.0, 0.0, 1.0, 0.1, 0.05, 0.3);
    let nu = Vector6::new(1.0, 0.1, 0.0, 0.0, 0.01, 0.02);
    assert!(earth_fixed_model(&craft, &eta, &nu).is_ok());
}

#[test]
fn dual_numbers_give_exact_jacobian_columns() {
    // The whole craft runs on forward-mode dual numbers: ∂ν̇/∂u from one evaluation equals
    // central finite differences of the f64 model (the groundwork for exact linearisation).
    use num_dual::Dual64;
    let d = |x: f64| Dual64::from_re(x);
    let body = RigidBody::new(
        d(30.0),
        Vector3::new(d(0.01), d(-0.005), d(0.02)),
        Matrix3::new(0.2, 0.01, -0.02, 0.01, 3.5, 0.03, -0.02, 0.03, 3.6).map(d),
    )
    .unwrap();
    let w = 30.0 * 9.81;
    let craft_d = Craft::new(body)
        .with_added_mass(
            AddedMass::from_diagonal_derivatives(
                Vector6::new(-1.0, -30.0, -30.0, -0.1, -3.5, -3.5).map(d),
            )
            .unwrap(),
        )
        .unwrap()
        .with_linear_damping(
            LinearDamping::from_derivatives(
                &Vector6::new(-5.0, -20.0, -20.0, -1.0, -8.0, -8.0).map(d),
            )
            .unwrap(),
        )
        .with_nonlinear_damping(NonlinearDamping::Diagonal(
            QuadraticDamping::new(Vector6::new(-3.9, -130.0, -130.0, -0.1, -9.7, -9.7).map(d))
                .unwrap(),
        ))
        .with_restoring(Restoring::Submerged(
            SubmergedBody::new(
                d(w),
                d(w + 2.0),
                Vector3::new(d(0.01), d(-0.005), d(0.02)),
                Vector3::zeros(),
            )
            .unwrap(),
        ));
    let craft_f = Craft::new(
        RigidBody::new(
            30.0,
            Vector3::new(0.01, -0.005, 0.02),
            Matrix3::new(0.2, 0.01, -0.02, 0.01, 3.5, 0.03, -0.02, 0.03, 3.6),
        )
        .unwrap(),
    )
    .with_added_mass(
        AddedMass::from_diagonal_derivatives(Vector6::new(-1.0, -30.0, -30.0, -0.1, -3.5, -3.5))
            .unwrap(),
    )
    .unwrap()
    .with_linear_damping(
        LinearDamping::from_derivatives(&Vector6::new(-5.0, -20.0, -20.0, -1.0, -8.0, -8.0))
            .unwrap(),
    )
    .with_nonlinear_damping(NonlinearDamping::Diagonal(
        QuadraticDamping::new(Vector6::new(-3.9, -130.0, -130.0, -0.1, -9.7, -9.7)).unwrap(),
    ))
    .with_restoring(Restoring::Submerged(
        SubmergedBody::new(
            w,
            w + 2.0,
            Vector3::new(0.01, -0.005, 0.02),
            Vector3::zeros(),
        )
        .unwrap(),
    ));
    let x = x12(
        &Vector6::new(1.0, 2.0, 3.0, 0.1, -0.2, 0.5),
        &Vector6::new(1.5, 0.1, -0.05, 0.02, 0.03, 0.1),
    );
    let f = Vector6::new(10.0, 0.0, 0.0, 0.0, 0.0, 0.5);
    for j in [3usize, 4, 6, 7, 11] {
        let mut xd = x.map(d);
        xd[j] = Dual64::new(x[j], 1.0);
        let dd = craft_d.derivative_euler(&xd, &f.map(d)).unwrap();
        let exact = dd.map(|v| v.eps);
        let h = 1e-6;
        let (mut xp, mut xm) = (x, x);
        xp[j] += h;
        xm[j] -= h;
        let fd = (craft_f.derivative_euler(&xp, &f).unwrap()
            - craft_f.derivative_euler(&xm, &f).unwrap())
            / (2.0 * h);
        assert_relative_eq!(exact, fd, epsilon = 1e-6, max_relative = 1e-6);
        assert_relative_eq!(
            dd.map(|v| v.re),
            craft_f.derivative_euler(&x, &f).unwrap(),
            epsilon = 1e-12
        );
    }
}

#[test]
fn position_rate_is_the_leading_part_of_the_derivative() {
    // Semi-implicit Euler uses position_rate for the pose update: it must equal the full
    // derivative there, for the craft and for REMUS 100, in both attitude forms.
    use crate::model::Model;
    use crate::models::remus100::Remus100;
    let craft = auv(true, true);
    let remus = Remus100::new(Environment::default()).unwrap();
    let x = x12(
        &Vector6::new(1.0, 2.0, 3.0, 0.1, -0.2, 0.5),
        &Vector6::new(1.5, 0.1, -0.05, 0.02, 0.03, 0.1),
    );
    let pose = Pose::from_euler(&x.fixed_rows::<6>(0).into_owned()).unwrap();
    let mut xq = SVector::<f64, 13>::zeros();
    xq.fixed_rows_mut::<7>(0)
        .copy_from(&pose.to_quaternion_array());
    xq.fixed_rows_mut::<6>(7).copy_from(&x.fixed_rows::<6>(6));
    let tau = Vector6::new(10.0, 0.0, 0.0, 0.0, 0.0, 0.5);
    let u3 = nalgebra::Vector3::new(0.05, -0.02, 100.0);
    let d = Model::<f64, 12, 6>::derivative(&craft, 0.0, &x, &tau).unwrap();
    let p = Model::<f64, 12, 6>::position_rate(&craft, 0.0, &x, &tau).unwrap();
    assert_eq!(d.fixed_rows::<6>(0), p.fixed_rows::<6>(0));
    let d = Model::<f64, 13, 6>::derivative(&craft, 0.0, &xq, &tau).unwrap();
    let p = Model::<f64, 13, 6>::position_rate(&craft, 0.0, &xq, &tau).unwrap();
    assert_relative_eq!(
        d.fixed_rows::<7>(0).into_owned(),
        p.fixed_rows::<7>(0).into_owned(),
        epsilon = 1e-15
    );
    let d = Model::<f64, 12, 3>::derivative(&remus, 0.0, &x, &u3).unwrap();
    let p = Model::<f64, 12, 3>::position_rate(&remus, 0.0, &x, &u3).unwrap();
    assert_relative_eq!(
        d.fixed_rows::<6>(0).into_owned(),
        p.fixed_rows::<6>(0).into_owned(),
        epsilon = 1e-15
    );
    let d = Model::<f64, 13, 3>::derivative(&remus, 0.0, &xq, &u3).unwrap();
    let p = Model::<f64, 13, 3>::position_rate(&remus, 0.0, &xq, &u3).unwrap();
    assert_relative_eq!(
        d.fixed_rows::<7>(0).into_owned(),
        p.fixed_rows::<7>(0).into_owned(),
        epsilon = 1e-15
    );
}

#[test]
fn own_form_derivative_equals_the_shared_one_bit_for_bit() {
    // `Craft` supplies its own form derivative (no `Body` round trip); it must be the shared
    // vessel derivative to the last bit, in both forms, with and without a current and a `w`,
    // and for every restoring kind and Coriolis option.
    use crate::model::{AttitudeForm, testing::Rng, vessel_derivative};
    let mut rng = Rng::new(11);
    let floating = crate::restoring::FloatingHydrostatics::new(0.05, 0.4, 0.3, 2.0, -0.1).unwrap();
    let linear = nalgebra::Matrix6::from_fn(|i, j| if i == j { 10.0 + i as f64 } else { 0.5 });
    let crafts = [
        auv(true, true),
        auv(false, false),
        auv(true, true).with_restoring(Restoring::Floating(floating)),
        auv(true, false).with_restoring(Restoring::Linear(linear)),
        auv(true, true).with_added_mass_coriolis(CoriolisOption::WithoutMunkMoment),
    ];
    for mut craft in crafts {
        for current in [
            crate::Current::default(),
            crate::Current {
                speed: 0.4,
                direction: 0.7,
                vertical: 0.05,
            },
        ] {
            craft.set_current(current).unwrap();
            for _ in 0..50 {
                let eta = Vector6::from_fn(|i, _| {
                    rng.uniform(-1.0, 1.0) * if i < 3 { 10.0 } else { 1.2 }
                });
                let nu = Vector6::from_fn(|_, _| rng.uniform(-1.5, 1.5));
                let u = Vector6::from_fn(|_, _| rng.uniform(-20.0, 20.0));
                let w = Vector6::from_fn(|_, _| rng.uniform(-5.0, 5.0));
                let mut xe = SVector::<f64, 12>::zeros();
                xe.fixed_rows_mut::<6>(0).copy_from(&eta);
                xe.fixed_rows_mut::<6>(6).copy_from(&nu);
                let q = quaternion::from_euler(&Vector3::new(eta[3], eta[4], eta[5]));
                let mut xq = SVector::<f64, 13>::zeros();
                xq.fixed_rows_mut::<3>(0).copy_from(&eta.fixed_rows::<3>(0));
                xq[3] = q.w;
                xq[4] = q.i;
                xq[5] = q.j;
                xq[6] = q.k;
                xq.fixed_rows_mut::<6>(7).copy_from(&nu);
                for w in [Vector6::zeros(), w] {
                    let own =
                        Model::<f64, 12, 6>::derivative_forced(&craft, 0.0, &xe, &u, &w).unwrap();
                    let shared =
                        vessel_derivative(&craft, AttitudeForm::Euler, 0.0, &xe, &u, &w).unwrap();
                    assert_eq!(own.map(f64::to_bits), shared.map(f64::to_bits));
                    let own =
                        Model::<f64, 13, 6>::derivative_forced(&craft, 0.0, &xq, &u, &w).unwrap();
                    let shared =
                        vessel_derivative(&craft, AttitudeForm::Quaternion, 0.0, &xq, &u, &w)
                            .unwrap();
                    assert_eq!(own.map(f64::to_bits), shared.map(f64::to_bits));
                }
                let plain = Model::<f64, 12, 6>::derivative(&craft, 0.0, &xe, &u).unwrap();
                let shared =
                    vessel_derivative(&craft, AttitudeForm::Euler, 0.0, &xe, &u, &Vector6::zeros())
                        .unwrap();
                assert_eq!(plain, shared);
            }
        }
        // The errors are the shared ones, with the same names.
        let mut bad = SVector::<f64, 12>::zeros();
        bad[7] = f64::NAN;
        let e = Model::<f64, 12, 6>::derivative(&craft, 0.0, &bad, &Vector6::zeros()).unwrap_err();
        assert!(
            matches!(e, crate::error::Error::NonFinite { name: "x" }),
            "{e:?}"
        );
        let mut nan_w = Vector6::zeros();
        nan_w[2] = f64::INFINITY;
        let e = Model::<f64, 12, 6>::derivative_forced(
            &craft,
            0.0,
            &SVector::zeros(),
            &Vector6::zeros(),
            &nan_w,
        )
        .unwrap_err();
        assert!(
            matches!(e, crate::error::Error::NonFinite { name: "w" }),
            "{e:?}"
        );
    }
}
