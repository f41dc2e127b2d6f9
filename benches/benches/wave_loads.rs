//! Criterion benchmarks of the wave loads (`marine_core::waves::loads`) on a 6-DOF vessel in a
//! sea of 100 regular components (issue 15: "environment loads on a 6-DOF vessel with 100
//! harmonics ≤ 1 µs per evaluation"). The sea is a slice of `RegularWave` behind a small local
//! `WaveField` wrapper (the library's irregular-sea type is written separately); the unit cost
//! of everything here is one evaluation of the 100-component kinematics at one point.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::Environment;
use marine_core::damping::{DragCoefficient, MorisonMember};
use marine_core::kinematics::pose::Pose;
use marine_core::waves::loads::{
    BoxHull, CylinderHull, Quadrature, SubmergedVolume, WaveMember, members_load,
};
use marine_core::waves::{RegularWave, WaveField, WaveKinematics};
use nalgebra::{Vector3, Vector6};

/// A sum of regular waves.
struct Sea<'a>(&'a [RegularWave]);

impl WaveField for Sea<'_> {
    fn elevation(&self, t: f64, x: f64, y: f64) -> f64 {
        self.0.iter().map(|w| w.elevation(t, x, y)).sum()
    }
    fn kinematics(&self, t: f64, p: &Vector3<f64>) -> WaveKinematics {
        let mut k = WaveKinematics::zero();
        for w in self.0 {
            let c = w.kinematics(t, p);
            k.elevation += c.elevation;
            k.velocity += c.velocity;
            k.acceleration += c.acceleration;
            k.dynamic_pressure += c.dynamic_pressure;
        }
        k
    }
}

/// 100 components from 0.3 to 2.3 rad/s, spread over ±60° around 30°, with deterministic
/// phases (a Weyl sequence), amplitudes from a Pierson–Moskowitz-like shape, H_s ≈ 3 m.
fn sea() -> Vec<RegularWave> {
    (0..100)
        .map(|i| {
            let w = 0.3 + 0.02 * i as f64;
            let a = 0.6 * (w / 0.6).powi(-5) * (-1.25 * (w / 0.6).powi(-4)).exp() + 1e-3;
            let beta = 0.52 + 1.05 * ((i as f64 * 0.618_034).fract() - 0.5) * 2.0;
            let phase = std::f64::consts::TAU * (i as f64 * 0.754_877).fract();
            RegularWave::new(a, w, beta, phase, f64::INFINITY, 9.81).unwrap()
        })
        .collect()
}

/// Four columns (D = 1.5 m, 2 m above to 12 m below the water line) of a small platform.
fn columns(quadrature: Quadrature) -> Vec<WaveMember> {
    [(10.0, 8.0), (10.0, -8.0), (-10.0, 8.0), (-10.0, -8.0)]
        .iter()
        .map(|&(x, y)| {
            let m = MorisonMember::new(
                Vector3::new(x, y, 5.0),
                Vector3::z(),
                1.5,
                14.0,
                DragCoefficient::Constant(1.0),
            )
            .unwrap();
            WaveMember::new(m, 1.0).unwrap().with_quadrature(quadrature)
        })
        .collect()
}

fn wave_loads(c: &mut Criterion) {
    let waves = sea();
    let field = Sea(&waves);
    let env = Environment::default();
    let pose = Pose::from_euler(&Vector6::new(3.0, -1.0, 0.2, 0.02, -0.01, 0.4)).unwrap();
    let nu = Vector6::new(1.0, 0.1, 0.05, 0.01, 0.02, 0.03);
    let p = Vector3::new(1.0, 2.0, 3.0);

    c.bench_function("sea kinematics at one point, 100 components", |b| {
        b.iter(|| field.kinematics(black_box(1.3), black_box(&p)))
    });
    c.bench_function("one component kinematics", |b| {
        b.iter(|| waves[7].kinematics(black_box(1.3), black_box(&p)))
    });
    for order in [8, 4, 2] {
        let ms = columns(Quadrature::new(order, 1).unwrap());
        c.bench_function(
            &format!("Morison, 4 members x {order} points, 100 components"),
            |b| {
                b.iter(|| {
                    members_load(
                        &ms,
                        &field,
                        black_box(1.3),
                        black_box(&pose),
                        &nu,
                        &env,
                        false,
                    )
                })
            },
        );
    }
    let ms = columns(Quadrature::new(8, 1).unwrap());
    let one = Sea(&waves[..1]);
    c.bench_function("Morison, 4 members x 8 points, 1 component", |b| {
        b.iter(|| {
            members_load(
                &ms,
                &one,
                black_box(1.3),
                black_box(&pose),
                &nu,
                &env,
                false,
            )
        })
    });
    let body = SubmergedVolume::new(Vector3::new(0.0, 0.0, 8.0), 50.0).unwrap();
    c.bench_function("Froude-Krylov submerged volume, 100 components", |b| {
        b.iter(|| body.load(&field, black_box(1.3), black_box(&pose), &env))
    });
    let cyl = CylinderHull::new(Vector3::zeros(), 4.0, 10.0).unwrap();
    c.bench_function(
        &format!(
            "Froude-Krylov cylinder hull ({} points), 100 components",
            cyl.points()
        ),
        |b| b.iter(|| cyl.load(&field, black_box(1.3), black_box(&pose), &env)),
    );
    let barge = BoxHull::new(Vector3::zeros(), 60.0, 16.0, 4.0)
        .unwrap()
        .with_quadrature(Quadrature::new(2, 1).unwrap());
    c.bench_function(
        &format!(
            "Froude-Krylov box hull ({} points), 100 components",
            barge.points()
        ),
        |b| b.iter(|| barge.load(&field, black_box(1.3), black_box(&pose), &env)),
    );
}

criterion_group!(benches, wave_loads);
criterion_main!(benches);
