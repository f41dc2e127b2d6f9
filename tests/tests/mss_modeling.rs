//! `marine-core` modeling functions against MSS reference vectors
//! (tests/reference/mss_modeling.json): `m2c`, `gvect`, `gRvect`, `Gmtrx`, `Dmtrx`, `thrConfig`.
//!
//! Every normal case is compared with a relative tolerance of 1e-12 and an absolute one of
//! 1e-14 times the largest expected element. Where the core differs from MSS on purpose (see
//! tests/reference/README.md and the doc comments of the core functions), the documented
//! difference is asserted instead.

use marine_core::damping::{Hydrostatics, linear_damping_from_time_constants};
use marine_core::nalgebra::{DMatrix, Matrix3, Matrix6, SMatrix, Vector2, Vector3, Vector6};
use marine_core::restoring::{restoring_euler, restoring_matrix, restoring_rotation};
use marine_core::thrusters::{ThrusterKind, configuration_matrix_3dof};
use marine_core::{Environment, Error, coriolis};
use marine_tests::{cases, list, load_reference, num};
use serde_json::Value;

fn reference() -> Value {
    load_reference("mss_modeling.json")
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::from_vec(list(v))
}

fn mat(v: &Value) -> DMatrix<f64> {
    let rows = v.as_array().expect("rows");
    let c = rows[0].as_array().expect("row").len();
    DMatrix::from_fn(rows.len(), c, |i, j| num(&rows[i][j]))
}

fn mat3(v: &Value) -> Matrix3<f64> {
    let m = mat(v);
    Matrix3::from_fn(|i, j| m[(i, j)])
}

fn mat6(v: &Value) -> Matrix6<f64> {
    let m = mat(v);
    Matrix6::from_fn(|i, j| m[(i, j)])
}

/// `|a − e| ≤ 1e-12 |e| + 1e-14 max|e|` element by element.
fn assert_close(actual: &DMatrix<f64>, expected: &DMatrix<f64>, what: &str) {
    assert_eq!(actual.shape(), expected.shape(), "{what}: shape");
    let scale = expected.amax();
    for (a, e) in actual.iter().zip(expected.iter()) {
        assert!(
            (a - e).abs() <= 1e-12 * e.abs() + 1e-14 * scale,
            "{what}: {a} vs {e}\nactual {actual}\nexpected {expected}"
        );
    }
}

fn dyn_of<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_fn(R, C, |i, j| m[(i, j)])
}

fn column(v: &Vector6<f64>) -> DMatrix<f64> {
    DMatrix::from_column_slice(6, 1, v.as_slice())
}

#[test]
fn m2c_six_dof_is_the_sagatun_fossen_theorem() {
    let r = reference();
    let mut n6 = 0;
    for c in cases(&r, "m2c", 11) {
        let nu = list(&c["args"][1]);
        if nu.len() != 6 {
            continue;
        }
        n6 += 1;
        let m = mat6(&c["args"][0]);
        let cm = coriolis::from_mass_matrix(&m, &Vector6::from_vec(nu));
        assert_close(&dyn_of(&cm), &mat(&c["out"]), "m2c 6-DOF");
    }
    assert_eq!(n6, 6);
}

/// MSS's 3-DOF `m2c` uses only `M₁₁`, `M₂₂`, `M₂₃` of the symmetrised M. The core keeps
/// `M₁₂ v + M₁₃ r` and `M₂₁ u` (doc comment of `from_mass_matrix_3dof`): equal to MSS when those
/// couplings are zero, and also when they are zeroed first; different (and equal to the 6-DOF
/// Kirchhoff force) when they are not.
#[test]
fn m2c_three_dof_and_the_dropped_couplings() {
    let r = reference();
    let (mut plain, mut coupled) = (0, 0);
    for c in cases(&r, "m2c", 11) {
        let nu = list(&c["args"][1]);
        if nu.len() != 3 {
            continue;
        }
        let nu = Vector3::from_vec(nu);
        let m = mat3(&c["args"][0]);
        let expected = mat(&c["out"]);
        let ms = (m + m.transpose()) * 0.5;
        let ours = coriolis::from_mass_matrix_3dof(&m, &nu);
        let mut zeroed = m;
        for (i, j) in [(0, 1), (1, 0), (0, 2), (2, 0)] {
            zeroed[(i, j)] = 0.0;
        }
        assert_close(
            &dyn_of(&coriolis::from_mass_matrix_3dof(&zeroed, &nu)),
            &expected,
            "m2c 3-DOF with the couplings MSS ignores set to zero",
        );
        if ms[(0, 1)] == 0.0 && ms[(0, 2)] == 0.0 {
            plain += 1;
            assert_close(&dyn_of(&ours), &expected, "m2c 3-DOF");
            continue;
        }
        coupled += 1;
        // The 6-DOF theorem on M placed in DOFs u, v, r reproduces the core's force.
        let mut m6 = Matrix6::<f64>::identity();
        let idx = [0, 1, 5];
        for (a, &i) in idx.iter().enumerate() {
            for (b, &j) in idx.iter().enumerate() {
                m6[(i, j)] = m[(a, b)];
            }
        }
        let nu6 = Vector6::new(nu.x, nu.y, 0.0, 0.0, 0.0, nu.z);
        let f6 = coriolis::force(&m6, &nu6);
        let f = ours * nu;
        for (a, &i) in idx.iter().enumerate() {
            assert!((f[a] - f6[i]).abs() <= 1e-9 * f6.amax(), "Kirchhoff force");
        }
        let mss_f = Matrix3::from_fn(|i, j| expected[(i, j)]) * nu;
        assert!((mss_f - f).amax() > 1.0, "MSS drops the couplings");
    }
    assert_eq!((plain, coupled), (3, 2));
}

#[test]
fn gvect_and_grvect() {
    let r = reference();
    for c in cases(&r, "gvect", 6) {
        let a = c["args"].as_array().unwrap();
        // MSS: gvect(W, B, theta, phi, r_bg, r_bb), theta before phi.
        let theta = Vector3::new(num(&a[3]), num(&a[2]), 0.0);
        let g = restoring_euler(num(&a[0]), num(&a[1]), &theta, &vec3(&a[4]), &vec3(&a[5]));
        assert_close(&column(&g), &mat_col(&c["out"]), "gvect");
    }
    for c in cases(&r, "gRvect", 7) {
        let a = c["args"].as_array().unwrap();
        let g = restoring_rotation(
            num(&a[0]),
            num(&a[1]),
            &mat3(&a[2]),
            &vec3(&a[3]),
            &vec3(&a[4]),
        );
        assert_close(&column(&g), &mat_col(&c["out"]), "gRvect");
    }
}

fn mat_col(v: &Value) -> DMatrix<f64> {
    let x = list(v);
    DMatrix::from_column_slice(x.len(), 1, &x)
}

/// MSS's `Gmtrx(…, r_bP)` is `H(r_bP)ᵀ G_CO H(r_bP)`, which is the core's `G_P` for
/// `r_p = −r_bP` (doc comment of `FloatingHydrostatics::restoring_matrix`); MSS's 1025 kg/m³ and
/// 9.81 m/s² are the `Environment` defaults.
#[test]
fn gmtrx_with_the_opposite_reference_point() {
    let r = reference();
    let env = Environment::<f64>::default();
    let mut moved = 0;
    for c in cases(&r, "Gmtrx", 6) {
        let a: Vec<f64> = c["args"].as_array().unwrap()[..5].iter().map(num).collect();
        let r_bp = vec3(&c["args"][5]);
        let expected = mat(&c["out"]);
        let g = restoring_matrix(&env, a[0], a[1], a[2], a[3], a[4], &(-r_bp)).unwrap();
        assert_close(&dyn_of(&g), &expected, "Gmtrx");
        if r_bp != Vector3::zeros() {
            moved += 1;
            let same_sign = restoring_matrix(&env, a[0], a[1], a[2], a[3], a[4], &r_bp).unwrap();
            assert!((dyn_of(&same_sign) - &expected).amax() > 1.0);
        }
    }
    assert_eq!(moved, 4);
}

fn hydrostatics(v: &Value) -> Hydrostatics<f64> {
    match v.as_array().unwrap().first() {
        Some(Value::Array(_)) => Hydrostatics::floating(mat6(v)),
        _ => {
            let h = list(v);
            assert_eq!(h.len(), 7);
            Hydrostatics::Submerged {
                weight: h[0],
                r_g: Vector3::new(h[1], h[2], h[3]),
                r_b: Vector3::new(h[4], h[5], h[6]),
            }
        }
    }
}

fn dmtrx(args: &[Value]) -> marine_core::Result<Matrix6<f64>> {
    linear_damping_from_time_constants(
        &vec3(&args[0]),
        &Vector2::from_vec(list(&args[1])),
        &mat6(&args[2]),
        &mat6(&args[3]),
        &hydrostatics(&args[4]),
    )
}

#[test]
fn dmtrx_and_its_complex_edge_case() {
    let r = reference();
    for c in cases(&r, "Dmtrx", 5) {
        let d = dmtrx(c["args"].as_array().unwrap()).unwrap();
        assert_close(&dyn_of(&d), &mat(&c["out"]), "Dmtrx");
    }
    // CG above CB: MSS returns a complex D; the core reports the cause.
    let edge = &r["edge_cases"]["Dmtrx"][0];
    assert!(edge["out"]["im"].is_array());
    assert!(matches!(
        dmtrx(edge["args"].as_array().unwrap()),
        Err(Error::OutOfRange {
            name: "W*(z_g - z_b)",
            ..
        })
    ));
}

fn kinds(v: &Value) -> Vec<ThrusterKind<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|k| match k {
            Value::String(s) if s == "M" => ThrusterKind::Main,
            Value::String(s) if s == "T" => ThrusterKind::Tunnel,
            x => ThrusterKind::Azimuth(num(x)),
        })
        .collect()
}

fn thr_config<const N: usize>(k: &[ThrusterKind<f64>], l_x: &[f64], l_y: &[f64]) -> DMatrix<f64> {
    let k: [ThrusterKind<f64>; N] = k.try_into().expect("N kinds");
    let l_x: [f64; N] = l_x.try_into().expect("N l_x");
    let l_y: [f64; N] = l_y.try_into().expect("N l_y");
    dyn_of(&configuration_matrix_3dof(&k, &l_x, &l_y).unwrap())
}

#[test]
fn thrconfig() {
    let r = reference();
    for c in cases(&r, "thrConfig", 6) {
        let a = c["args"].as_array().unwrap();
        let k = kinds(&a[0]);
        let (l_x, l_y) = (list(&a[1]), list(&a[2]));
        let b = match k.len() {
            1 => thr_config::<1>(&k, &l_x, &l_y),
            2 => thr_config::<2>(&k, &l_x, &l_y),
            3 => thr_config::<3>(&k, &l_x, &l_y),
            4 => thr_config::<4>(&k, &l_x, &l_y),
            n => panic!("no case has {n} thrusters"),
        };
        // A 3x1 result is written as a flat list.
        let expected = match &c["out"].as_array().unwrap()[0] {
            Value::Array(_) => mat(&c["out"]),
            _ => mat_col(&c["out"]),
        };
        assert_close(&b, &expected, "thrConfig");
    }
}
