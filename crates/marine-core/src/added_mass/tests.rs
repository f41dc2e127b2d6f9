//! Property tests of the added-mass terms: Kirchhoff/Imlay oracle, skew symmetry, energy,
//! Munk-moment removal, transformations, closed forms, bad inputs.

use super::*;
use crate::coriolis::{self, from_mass_matrix};
use crate::rigid_body::tests::{arb_body_with, arb_nu, arb_vec6};
use crate::rigid_body::{CoriolisForm, RigidBody};
use approx::assert_relative_eq;
use nalgebra::{Matrix6, Vector3, Vector6};
use proptest::prelude::*;

/// A random symmetric positive semidefinite `M_A = s B Bᵀ` (rank 6 or, with `rank < 6`, lower).
fn arb_added_mass() -> impl Strategy<Value = Matrix6<f64>> {
    (
        proptest::collection::vec(-1.0..1.0f64, 36),
        -1.0..3.0f64,
        1usize..=6,
    )
        .prop_map(|(b, ls, rank)| {
            let mut b = Matrix6::from_column_slice(&b);
            for j in rank..6 {
                b.set_column(j, &Vector6::zeros());
            }
            let m = b * b.transpose() * 10f64.powf(ls);
            (m + m.transpose()) * 0.5
        })
}

fn scale(m: &Matrix6<f64>, nu: &Vector6<f64>) -> f64 {
    1.0 + m.amax() * nu.norm() * 6.0
}

/// Seed slides p. 25 (and Antonelli §2.4.1, whose (6, 1) element `−X_v̇ v` is a typo for
/// `−Y_v̇ v`): `C_A` of a diagonal `M_A`, element by element.
fn seed_p25_diagonal_ca(d: &Vector6<f64>, nu: &Vector6<f64>) -> Matrix6<f64> {
    let (xu, yv, zw, kp, mq, nr) = (d[0], d[1], d[2], d[3], d[4], d[5]);
    let (u, v, w, p, q, r) = (nu[0], nu[1], nu[2], nu[3], nu[4], nu[5]);
    #[rustfmt::skip]
    let c = Matrix6::new(
        0.0, 0.0, 0.0, 0.0, -zw * w, yv * v,
        0.0, 0.0, 0.0, zw * w, 0.0, -xu * u,
        0.0, 0.0, 0.0, -yv * v, xu * u, 0.0,
        0.0, -zw * w, yv * v, 0.0, -nr * r, mq * q,
        zw * w, 0.0, -xu * u, nr * r, 0.0, -kp * p,
        -yv * v, xu * u, 0.0, -mq * q, kp * p, 0.0,
    );
    c
}

/// Seed slides p. 56: `M_A = H(r_g)ᵀ M_A^CG H(r_g)` for a diagonal `M_A^CG`, element by element.
fn seed_p56_transformed(d: &Vector6<f64>, r: &Vector3<f64>) -> Matrix6<f64> {
    let (xu, yv, zw, kp, mq, nr) = (d[0], d[1], d[2], d[3], d[4], d[5]);
    let (xg, yg, zg) = (r.x, r.y, r.z);
    #[rustfmt::skip]
    let m = Matrix6::new(
        -xu, 0.0, 0.0, 0.0, -zg * xu, yg * xu,
        0.0, -yv, 0.0, zg * yv, 0.0, -xg * yv,
        0.0, 0.0, -zw, -yg * zw, xg * zw, 0.0,
        0.0, zg * yv, -yg * zw, -zg * zg * yv - yg * yg * zw - kp, xg * yg * zw, xg * zg * yv,
        -zg * xu, 0.0, xg * zw, xg * yg * zw, -zg * zg * xu - xg * xg * zw - mq, yg * zg * xu,
        yg * xu, -xg * yv, 0.0, xg * zg * yv, yg * zg * xu, -yg * yg * xu - xg * xg * yv - nr,
    );
    m
}

proptest! {
    #[test]
    fn random_psd_matrices_are_accepted(m in arb_added_mass()) {
        let ma = AddedMass::new(m).unwrap();
        prop_assert_eq!(ma.mass_matrix(), &m);
    }

    #[test]
    fn ca_is_skew_symmetric_with_and_without_munk(m in arb_added_mass(), nu in arb_nu(), x in arb_vec6(5.0)) {
        let ma = AddedMass::new(m).unwrap();
        let s = scale(&m, &nu);
        for opt in [CoriolisOption::Full, CoriolisOption::WithoutMunkMoment] {
            let c = ma.coriolis_with(&nu, opt);
            prop_assert!((c + c.transpose()).amax() <= 1e-12 * s);
            prop_assert!(x.dot(&(c * x)).abs() <= 1e-11 * s * x.norm_squared());
        }
    }

    /// `M_A ν̇ + C_A(ν) ν = −τ_A` with `τ_A` from Imlay's component form of Kirchhoff's equations.
    #[test]
    fn matrix_form_equals_kirchhoff_component_form(m in arb_added_mass(), nu in arb_nu(), nu_dot in arb_vec6(2.0)) {
        let ma = AddedMass::new(m).unwrap();
        let tau_a = kirchhoff_component_form(&ma.derivatives(), &nu, &nu_dot);
        let lhs = ma.mass_matrix() * nu_dot + ma.coriolis(&nu) * nu;
        let tol = 1e-11 * scale(&m, &nu) * (1.0 + nu.norm() + nu_dot.norm());
        prop_assert!((lhs + tau_a).amax() <= tol, "{} vs {}", lhs, -tau_a);
        prop_assert!((ma.forces(&nu, &nu_dot) + tau_a).amax() <= tol);
    }

    /// Kirchhoff's equations in vector form (seed slides p. 18) with `∂T/∂ν = M_A ν`.
    #[test]
    fn matrix_form_equals_kirchhoff_vector_form(m in arb_added_mass(), nu in arb_nu(), nu_dot in arb_vec6(2.0)) {
        let ma = AddedMass::new(m).unwrap();
        let dt = m * nu;
        let (d1, d2) = (dt.fixed_rows::<3>(0).into_owned(), dt.fixed_rows::<3>(3).into_owned());
        let (v1, v2) = (nu.fixed_rows::<3>(0).into_owned(), nu.fixed_rows::<3>(3).into_owned());
        let ddt = m * nu_dot;
        let t1 = ddt.fixed_rows::<3>(0) + v2.cross(&d1);
        let t2 = ddt.fixed_rows::<3>(3) + v2.cross(&d2) + v1.cross(&d1);
        let kirchhoff = Vector6::new(t1.x, t1.y, t1.z, t2.x, t2.y, t2.z);
        let tol = 1e-11 * scale(&m, &nu) * (1.0 + nu.norm() + nu_dot.norm());
        prop_assert!((ma.forces(&nu, &nu_dot) - kirchhoff).amax() <= tol);
    }

    #[test]
    fn diagonal_ca_is_the_seed_p25_matrix(d in proptest::array::uniform6(-50.0..0.0f64), nu in arb_nu()) {
        let d = Vector6::from(d);
        let ma = AddedMass::from_diagonal_derivatives(d).unwrap();
        let c = ma.coriolis(&nu);
        prop_assert!((c - seed_p25_diagonal_ca(&d, &nu)).amax() <= 1e-12 * scale(ma.mass_matrix(), &nu));
    }

    #[test]
    fn to_co_is_the_seed_p56_matrix(d in proptest::array::uniform6(-50.0..0.0f64),
                                    r in proptest::array::uniform3(-2.0..2.0f64)) {
        let (d, r) = (Vector6::from(d), Vector3::from(r));
        let ma = AddedMass::from_diagonal_derivatives(d).unwrap().to_co(&r).unwrap();
        let e = seed_p56_transformed(&d, &r);
        prop_assert!((ma.mass_matrix() - e).amax() <= 1e-12 * (1.0 + e.amax()));
        // The transformed matrix is still valid, and moving it back recovers the diagonal one.
        prop_assert!(AddedMass::new(*ma.mass_matrix()).is_ok());
        let back = ma.to_point(&r).unwrap();
        prop_assert!((back.mass_matrix() - Matrix6::from_diagonal(&(-d))).amax() <= 1e-10 * (1.0 + e.amax()));
    }

    /// `C_A` of the matrix moved to CO gives the force of `C_A` at the point, moved to CO:
    /// `C_A,CO(ν) ν = H(r)ᵀ C_A,P(H(r) ν) H(r) ν`.
    #[test]
    fn ca_transforms_as_a_force(m in arb_added_mass(), nu in arb_nu(), r in proptest::array::uniform3(-2.0..2.0f64)) {
        let r = Vector3::from(r);
        let ma_p = AddedMass::new(m).unwrap();
        let ma_co = ma_p.to_co(&r).unwrap();
        let h = crate::math::h_matrix(&r);
        let nu_p = h * nu;
        let f_co = ma_co.coriolis(&nu) * nu;
        let f_p = h.transpose() * (ma_p.coriolis(&nu_p) * nu_p);
        prop_assert!((f_co - f_p).amax() <= 1e-10 * scale(&m, &nu) * (1.0 + r.norm()).powi(3) * nu.norm());
        // Kinetic energy is the same whichever point describes the motion.
        let t = ma_co.kinetic_energy(&nu);
        prop_assert!((t - ma_p.kinetic_energy(&nu_p)).abs() <= 1e-10 * (1.0 + t.abs()) * (1.0 + r.norm()).powi(2));
    }

    /// An asymmetric `M_A` (within the tolerance) is symmetrised for `C_A`, the energy and the
    /// validation, but kept as given for `M_A ν̇`.
    #[test]
    fn asymmetric_input_is_symmetrised_for_ca(m in arb_added_mass(), e in proptest::collection::vec(-1.0..1.0f64, 36), nu in arb_nu()) {
        let skew_part = Matrix6::from_column_slice(&e);
        let skew_part = (skew_part - skew_part.transpose()) * (0.01 * m.amax());
        let ma = AddedMass::with_asymmetry_tolerance(m + skew_part, 0.05).unwrap();
        prop_assert_eq!(*ma.mass_matrix(), m + skew_part);
        let c_sym = from_mass_matrix(&m, &nu);
        prop_assert!((ma.coriolis(&nu) - c_sym).amax() <= 1e-12 * scale(&m, &nu));
        prop_assert!((ma.symmetric_part() - m).amax() <= 1e-12 * m.amax());
    }

}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Energy of body plus fluid, `½ νᵀ (M_RB + M_A) ν`, is constant along RK4 of
    /// `(M_RB + M_A) ν̇ = −[C_RB(ν) + C_A(ν)] ν`, with and without the Munk moments.
    #[test]
    fn total_energy_constant_along_rk4(((mass, r, ig), mad, nu0) in (arb_body_with(0.3..1.5), proptest::array::uniform6(0.1..1.0f64), arb_nu())) {
        let body = RigidBody::new(mass, r, ig).unwrap();
        // Added mass of the order of the body's: a diagonal at the CG, moved to CO.
        let d = Vector6::new(mad[0] * mass, mad[1] * mass, mad[2] * mass,
                             mad[3] * ig[(0, 0)], mad[4] * ig[(1, 1)], mad[5] * ig[(2, 2)]);
        let ma = AddedMass::new(Matrix6::from_diagonal(&d)).unwrap().to_co(&r).unwrap();
        let m = body.mass_matrix() + ma.mass_matrix();
        let chol = m.cholesky().unwrap();
        let t0 = coriolis::kinetic_energy(&m, &nu0);
        for (form, opt) in [(CoriolisForm::SagatunFossen, CoriolisOption::Full),
                            (CoriolisForm::LinearVelocityIndependent, CoriolisOption::WithoutMunkMoment)] {
            let f = |x: &Vector6<f64>| chol.solve(&(-((body.coriolis(x, form) + ma.coriolis_with(x, opt)) * x)));
            let h = 1e-3;
            let mut nu = nu0;
            for _ in 0..1000 {
                let k1 = f(&nu);
                let k2 = f(&(nu + k1 * (h / 2.0)));
                let k3 = f(&(nu + k2 * (h / 2.0)));
                let k4 = f(&(nu + k3 * h));
                nu += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            }
            let t1 = coriolis::kinetic_energy(&m, &nu);
            prop_assert!((t1 - t0).abs() <= 1e-7 * t0, "{:?}/{:?}: {} -> {}", form, opt, t0, t1);
        }
    }
}

#[test]
fn munk_removal_zeroes_exactly_the_remus_elements() {
    // Diagonal M_A as imlay61 returns it for a spheroid: exactly MSS's eight elements change.
    let ma =
        AddedMass::from_diagonal_derivatives(Vector6::new(-1.5, -35.0, -35.0, -0.1, -4.0, -4.0))
            .unwrap();
    let nu = Vector6::new(1.5, 0.2, -0.1, 0.05, 0.1, -0.2);
    let full = ma.coriolis(&nu);
    let without = ma.coriolis_with(&nu, CoriolisOption::WithoutMunkMoment);
    // MSS remus100.m (1-based): CA(5,3), CA(3,5), CA(5,1), CA(1,5), CA(6,1), CA(1,6), CA(6,2), CA(2,6).
    let mss = [
        (5, 3),
        (3, 5),
        (5, 1),
        (1, 5),
        (6, 1),
        (1, 6),
        (6, 2),
        (2, 6),
    ];
    for i in 0..6 {
        for j in 0..6 {
            if mss.contains(&(i + 1, j + 1)) {
                assert_eq!(without[(i, j)], 0.0);
                assert!(full[(i, j)] != 0.0, "({i}, {j})");
            } else {
                assert_eq!(without[(i, j)], full[(i, j)], "({i}, {j})");
            }
        }
    }
    // The removed pitch and yaw moments are the Munk moments.
    let diff = (full - without) * nu;
    assert_relative_eq!(diff[4], (1.5 - 35.0) * nu[0] * nu[2], epsilon = 1e-12);
    assert_relative_eq!(diff[5], (35.0 - 1.5) * nu[0] * nu[1], epsilon = 1e-12);
    // The roll-row and angular terms stay.
    assert_relative_eq!((without * nu)[3], (full * nu)[3], epsilon = 1e-12);
}

#[test]
fn sphere_closed_form() {
    let env = crate::Environment::<f64>::default();
    let (rad, rho) = (0.3, env.water_density);
    let ma = sphere(rad, rho).unwrap();
    let half_displaced = 0.5 * rho * 4.0 / 3.0 * core::f64::consts::PI * rad.powi(3);
    assert_relative_eq!(
        *ma.mass_matrix(),
        Matrix6::from_diagonal(&Vector6::new(
            half_displaced,
            half_displaced,
            half_displaced,
            0.0,
            0.0,
            0.0
        )),
        epsilon = 1e-12
    );
    // A sphere has no added-mass Coriolis force at its centre: the translational added mass is
    // isotropic, so ν₂ × (a ν₁) + … reduces to a ω × v and v × a v = 0 in rotation.
    let nu = Vector6::new(1.0, -0.5, 0.3, 0.2, -0.1, 0.4);
    let f = ma.coriolis_force(&nu);
    let w = Vector3::new(0.2, -0.1, 0.4);
    let v = Vector3::new(1.0, -0.5, 0.3);
    let fw = w.cross(&v) * half_displaced;
    assert_relative_eq!(
        f,
        Vector6::new(fw.x, fw.y, fw.z, 0.0, 0.0, 0.0),
        epsilon = 1e-12
    );
    // Same sphere built about a point it is not centred on.
    let r = Vector3::new(0.0, 0.0, 0.5);
    let at_co = ma.to_co(&r).unwrap();
    assert_relative_eq!(
        at_co.mass_matrix()[(3, 3)],
        half_displaced * 0.25,
        epsilon = 1e-12
    ); // a z²
    assert!(sphere(0.0, rho).is_err());
    assert_eq!(sphere(1.0, f64::NAN), Err(Error::NonFinite { name: "rho" }));
}

#[test]
fn cylinder_matches_antonelli() {
    let (m, rad, len, rho) = (31.9, 0.095, 1.6, 1025.0);
    let ma = cylinder(m, rad, len, rho).unwrap();
    let d = ma.derivatives();
    let pi = core::f64::consts::PI;
    assert_relative_eq!(d[(0, 0)], -0.1 * m, epsilon = 1e-12);
    assert_relative_eq!(d[(1, 1)], -pi * rho * rad * rad * len, epsilon = 1e-12);
    assert_relative_eq!(d[(2, 2)], -pi * rho * rad * rad * len, epsilon = 1e-12);
    assert_eq!(d[(3, 3)], 0.0);
    assert_relative_eq!(
        d[(4, 4)],
        -pi * rho * rad * rad * len.powi(3) / 12.0,
        epsilon = 1e-12
    );
    assert_relative_eq!(
        d[(5, 5)],
        -pi * rho * rad * rad * len.powi(3) / 12.0,
        epsilon = 1e-12
    );
    assert_eq!(d - Matrix6::from_diagonal(&d.diagonal()), Matrix6::zeros());
    // Strip theory: M_q̇ = ∫ x² (π ρ r²) dx over [−L/2, L/2], by a midpoint sum.
    let n = 2000;
    let dx = len / n as f64;
    let strip: f64 = (0..n)
        .map(|i| {
            let x = -len / 2.0 + (i as f64 + 0.5) * dx;
            x * x * pi * rho * rad * rad * dx
        })
        .sum();
    assert_relative_eq!(-d[(4, 4)], strip, max_relative = 1e-6);
    for (args, name) in [
        ((0.0, rad, len, rho), "mass"),
        ((m, -1.0, len, rho), "radius"),
        ((m, rad, 0.0, rho), "length"),
        ((m, rad, len, 0.0), "rho"),
    ] {
        match cylinder(args.0, args.1, args.2, args.3) {
            Err(Error::OutOfRange { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn bad_inputs_give_named_errors() {
    let good = Matrix6::from_diagonal(&Vector6::new(5.0, 40.0, 40.0, 1.0, 8.0, 8.0));
    let mut nan = good;
    nan[(2, 3)] = f64::NAN;
    assert_eq!(AddedMass::new(nan), Err(Error::NonFinite { name: "m_a" }));
    let neg = Matrix6::from_diagonal(&Vector6::new(5.0, 40.0, -40.0, 1.0, 8.0, 8.0));
    match AddedMass::new(neg) {
        Err(Error::NotPositiveSemidefinite {
            name: "m_a",
            min_eigenvalue,
        }) => assert_relative_eq!(min_eigenvalue, -40.0, epsilon = 1e-9),
        other => panic!("{other:?}"),
    }
    // Positive diagonal but indefinite through coupling.
    let mut coupled = good;
    coupled[(1, 5)] = 30.0;
    coupled[(5, 1)] = 30.0;
    assert!(matches!(
        AddedMass::new(coupled),
        Err(Error::NotPositiveSemidefinite { .. })
    ));
    let mut asym = good;
    asym[(1, 5)] = 2.0;
    asym[(5, 1)] = 2.5;
    assert!(matches!(
        AddedMass::new(asym),
        Err(Error::NotSymmetric { name: "m_a", .. })
    ));
    assert!(AddedMass::with_asymmetry_tolerance(asym, 0.02).is_ok());
    assert!(matches!(
        AddedMass::with_asymmetry_tolerance(asym, -1.0),
        Err(Error::OutOfRange {
            name: "tolerance",
            ..
        })
    ));
    // Derivatives with the wrong sign (positive X_u̇ = +5) fail with the argument's name.
    assert!(matches!(
        AddedMass::from_diagonal_derivatives(Vector6::new(5.0, -40.0, -40.0, -1.0, -8.0, -8.0)),
        Err(Error::NotPositiveSemidefinite {
            name: "derivatives",
            ..
        })
    ));
    assert_eq!(
        AddedMass::new(good)
            .unwrap()
            .to_co(&Vector3::new(f64::NAN, 0.0, 0.0)),
        Err(Error::NonFinite { name: "r_p" })
    );
    let msg = format!("{}", AddedMass::new(neg).unwrap_err());
    assert!(msg.contains("m_a") && msg.contains("semidefinite"), "{msg}");
    // Zero added mass is valid (PSD).
    assert!(AddedMass::new(Matrix6::<f64>::zeros()).is_ok());
    assert_eq!(
        AddedMass::<f64>::zero().coriolis(&Vector6::repeat(1.0)),
        Matrix6::zeros()
    );
}

#[test]
fn single_precision() {
    let ma = AddedMass::<f32>::from_diagonal_derivatives(Vector6::new(
        -5.0, -40.0, -40.0, -1.0, -8.0, -8.0,
    ))
    .unwrap()
    .to_co(&Vector3::new(0.1, 0.0, 0.05))
    .unwrap();
    let nu = Vector6::<f32>::new(1.0, 0.1, 0.2, 0.05, 0.1, -0.1);
    let nu_dot = Vector6::<f32>::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.05);
    let c = ma.coriolis(&nu);
    assert_eq!((c + c.transpose()).amax(), 0.0);
    let tau_a = kirchhoff_component_form(&ma.derivatives(), &nu, &nu_dot);
    assert_relative_eq!(ma.forces(&nu, &nu_dot), -tau_a, epsilon = 1e-4);
    assert!(sphere(0.5f32, 1025.0).is_ok());
}

#[test]
fn munk_free_force_equals_the_matrix_product() {
    let mut rng = crate::model::testing::Rng::new(0x9e37_79b9);
    let mut rnd = move || rng.uniform(-1.0, 1.0);
    for _ in 0..200 {
        let m_a = nalgebra::Matrix6::from_fn(|_, _| rnd() * 40.0);
        let nu = nalgebra::Vector6::from_fn(|_, _| rnd() * 2.0);
        let full = coriolis_without_munk(&crate::coriolis::from_mass_matrix(&m_a, &nu)) * nu;
        let fast = coriolis_force_without_munk(&m_a, &nu);
        approx::assert_relative_eq!(fast, full, epsilon = 1e-12, max_relative = 1e-12);
    }
}
