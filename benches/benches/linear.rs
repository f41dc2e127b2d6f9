//! Criterion benches of the linearisation (exact, dual numbers, vs central differences), the
//! trim of the Prestero REMUS 100 in level flight (exact and central-difference Jacobians), the
//! Nomoto factorisation, one ballast-loop simulation and one least-squares update.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::Environment;
use marine_core::ballast::{BallastController, BallastState, BallastSystem, BallastTank, Pump};
use marine_core::identification::LeastSquares;
use marine_core::linearization::{Linearize, central_differences_with};
use marine_core::models::remus100::Remus100;
use marine_core::models::remus100_prestero::{PRESTERO_THRUST, Remus100Prestero};
use marine_core::standard_models::SwayYaw;
use marine_core::trim::{TrimProblem, trim, trim_exact};
use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3, Vector6};

fn bench_linearize(c: &mut Criterion) {
    let auv = Remus100::new(Environment::default()).unwrap();
    let mut x0 = SVector::<f64, 12>::zeros();
    x0[6] = 1.5;
    let u0 = Vector3::new(0.05, -0.03, 120.0);
    c.bench_function("linearize/remus100_exact", |b| {
        b.iter(|| Linearize::<12, 3>::linearize(&auv, black_box(&x0), black_box(&u0)).unwrap())
    });
    c.bench_function("linearize/remus100_central_differences", |b| {
        b.iter(|| {
            central_differences_with(Remus100::new, &Environment::default(), black_box(&x0), &u0)
                .unwrap()
        })
    });
    let sy = SwayYaw::new(
        Matrix2::new(1.5e-2, -1.0e-4, -2.3e-4, 8.2e-4),
        Matrix2::new(1.16e-2, 4.99e-3, 2.64e-3, 1.66e-3),
        Vector2::new(-2.78e-3, 1.39e-3),
    )
    .unwrap();
    c.bench_function("standard_models/nomoto", |b| {
        b.iter(|| black_box(&sy).nomoto().unwrap())
    });
}

fn bench_trim(c: &mut Criterion) {
    // Straight and level flight of the 7 N buoyant Prestero REMUS 100: free φ, θ, u, v, w and
    // both fins; every rate but x, y constrained (4 iterations from u = 1.5 m/s).
    let auv = Remus100Prestero::new(Environment::default()).unwrap();
    let steady = [2, 3, 4, 5, 6, 7, 8, 9, 10, 11];
    let p = TrimProblem::from_indices(&[3, 4, 6, 7, 8], &[0, 1], &steady).unwrap();
    let mut x0 = SVector::<f64, 12>::zeros();
    x0[6] = 1.5;
    let u0 = Vector3::new(0.0, 0.0, PRESTERO_THRUST);
    c.bench_function("trim/prestero_level_flight_central_differences", |b| {
        b.iter(|| trim(&auv, black_box(&x0), black_box(&u0), &p).unwrap())
    });
    c.bench_function("trim/prestero_level_flight_exact", |b| {
        b.iter(|| trim_exact(&auv, black_box(&x0), black_box(&u0), &p).unwrap())
    });
}

fn bench_ballast_and_identification(c: &mut Criterion) {
    let t = |x: f64, y: f64| BallastTank::new(Vector3::new(x, y, 10.0), 100.0, 3000.0).unwrap();
    let sys = BallastSystem::new(
        [
            t(-20.0, -15.0),
            t(20.0, -15.0),
            t(20.0, 15.0),
            t(-20.0, 15.0),
        ],
        &Environment::default(),
    )
    .unwrap();
    let rho_g = 1025.0 * 9.81;
    let g_r = Matrix3::from_diagonal(&Vector3::new(
        rho_g * 400.0,
        rho_g * 75_000.0,
        rho_g * 90_000.0,
    ));
    let l = SMatrix::<f64, 4, 3>::from_row_slice(&[
        -1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 1.0, 1.0, -1.0, 0.0,
    ]);
    let pump = Pump::new(10.0, 1.0, 0.63).unwrap();
    let ctl = BallastController::new(
        sys,
        [pump; 3],
        l,
        g_r,
        [
            Vector3::from_element(0.02),
            Vector3::from_element(1e-4),
            Vector3::zeros(),
        ],
    )
    .unwrap();
    let v0 = sys
        .pretrim(&g_r, &Vector3::new(0.5, 0.0, 0.0))
        .unwrap()
        .volumes;
    let state = BallastState {
        volumes: v0,
        flows: SVector::zeros(),
        integral: Vector3::zeros(),
    };
    let eta_d = Vector3::new(0.5, 0.01, -0.005);
    c.bench_function("ballast/simulate_1000_rk4_steps", |b| {
        b.iter(|| {
            ctl.simulate(
                &state,
                black_box(&eta_d),
                &Vector3::zeros(),
                1.0,
                1000,
                1e-6,
            )
            .unwrap()
        })
    });
    let nu = Vector6::new(1.0, 0.1, -0.1, 0.05, 0.02, 0.1);
    let nu_dot = Vector6::new(0.1, 0.2, -0.1, 0.01, 0.03, -0.02);
    let tau = Vector6::new(10.0, 1.0, -2.0, 0.1, 0.5, 0.5);
    c.bench_function("identification/add_sample", |b| {
        let mut ls = LeastSquares::<f64>::new();
        b.iter(|| {
            ls.add(&Matrix3::identity(), black_box(&nu), &nu_dot, &tau)
                .unwrap()
        })
    });
}

criterion_group!(
    benches,
    bench_linearize,
    bench_trim,
    bench_ballast_and_identification
);
criterion_main!(benches);
