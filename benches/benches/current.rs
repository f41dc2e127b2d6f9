//! Criterion benches of the time-varying current: one Gauss–Markov current step (three exact
//! updates and three normal draws), the body-frame current and its rate from a depth-scaled
//! time series plus a tabulated profile (`current_in_body_field`), and the constant-current
//! rate it generalises.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::Current;
use marine_core::current::{
    CurrentSeries, DepthScaled, GaussMarkov, GaussMarkovCurrent, PowerLaw, TabulatedProfile,
    current_acceleration, current_in_body_field,
};
use marine_core::kinematics::euler;
use nalgebra::{Vector3, Vector6};

fn bench(c: &mut Criterion) {
    let speed = GaussMarkov::new(0.01, 0.02, 0.5, 0.0, 1.0).unwrap();
    let dir = GaussMarkov::new(0.0, 0.01, 0.3, -10.0, 10.0).unwrap();
    let vert = GaussMarkov::new(0.1, 0.001, 0.0, -0.05, 0.05).unwrap();
    let c0 = Current {
        speed: 0.5,
        direction: 0.3,
        vertical: 0.0,
    };
    let mut g = GaussMarkovCurrent::new(speed, dir, vert, c0, 1).unwrap();
    c.bench_function("current/gauss_markov_step", |b| {
        b.iter(|| black_box(g.step(black_box(0.1)).unwrap()))
    });

    let mut g = GaussMarkovCurrent::new(speed, dir, vert, c0, 2).unwrap();
    let (mut s, mut d, mut v) = (vec![0.0; 1000], vec![0.0; 1000], vec![0.0; 1000]);
    g.record(0.5, &mut s, &mut d, &mut v).unwrap();
    let times: Vec<f64> = (0..1000).map(|k| 0.5 * k as f64).collect();
    let series = CurrentSeries::new(&times, &s, &d, &v).unwrap();
    let z = [0.0, 15.0, 25.0, 50.0, 80.0, 120.0];
    let (sp, b) = (
        [0.3, 0.2, 0.25, 0.1, 0.05, 0.0],
        [1.0, 1.4, 2.0, 2.2, 2.3, 2.3],
    );
    let table = TabulatedProfile::new(&z, &sp, &b).unwrap();
    let field = (
        DepthScaled {
            surface: series,
            law: PowerLaw::tidal(150.0).unwrap(),
        },
        table,
    );
    let r = euler::rotation(&Vector3::new(0.05, -0.1, 0.8));
    let nu = Vector6::new(1.5, 0.1, 0.2, 0.01, 0.02, 0.05);
    let p = Vector3::new(10.0, 5.0, 30.0);
    c.bench_function("current/in_body_field_series_profile", |bch| {
        bch.iter(|| {
            black_box(current_in_body_field(
                black_box(&field),
                black_box(123.4),
                &p,
                &r,
                &nu,
            ))
        })
    });
    let vc = c0.velocity_ned();
    c.bench_function("current/constant_acceleration", |bch| {
        bch.iter(|| black_box(current_acceleration(black_box(&nu), &r, &vc)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
