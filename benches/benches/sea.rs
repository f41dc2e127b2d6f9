//! Sea-state evaluation with 100 harmonics (issue 15: "environment loads on a 6-DOF vessel with
//! 100 harmonics ≤ 1 µs per evaluation"): elevation and full kinematics, deep and finite water,
//! and one step of the 6-DOF wave-frequency motion η_WF.

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::random::Rng;
use marine_core::waves::{
    DirectionSampling, SeaSpec, Spectrum, Spreading, WaveField, WaveFrequencyMotion, WaveResponse,
};
use nalgebra::Vector3;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let s = Spectrum::jonswap(3.0, 0.7, 3.3).unwrap();
    let spec = SeaSpec::new(s, 0.5)
        .frequencies(100)
        .spreading(Spreading::cos_2s(4.0).unwrap(), DirectionSampling::Random);
    let deep = spec.build(&mut Rng::new(1)).unwrap();
    let finite = spec.depth(30.0).build(&mut Rng::new(1)).unwrap();
    let p = Vector3::new(12.0, -3.0, 4.0);
    let mut t = 0.0f64;
    c.bench_function("sea_elevation_100", |b| {
        b.iter(|| {
            t += 0.01;
            black_box(deep.elevation(black_box(t), black_box(12.0), black_box(-3.0)))
        })
    });
    c.bench_function("sea_kinematics_100_deep", |b| {
        b.iter(|| {
            t += 0.01;
            black_box(deep.kinematics(black_box(t), black_box(&p)))
        })
    });
    c.bench_function("sea_kinematics_100_finite_depth", |b| {
        b.iter(|| {
            t += 0.01;
            black_box(finite.kinematics(black_box(t), black_box(&p)))
        })
    });
    // Calibration on this machine: 100 calls of std's cos on the same phases (the floor of a
    // library-trig implementation), to report the sea's cost as a ratio.
    let phases: Vec<f64> = deep.components().iter().map(|c| c.phase).collect();
    let omegas: Vec<f64> = deep.components().iter().map(|c| c.omega).collect();
    c.bench_function("baseline_100_std_cos", |b| {
        b.iter(|| {
            t += 0.01;
            let tt = black_box(t);
            let mut z = 0.0;
            for (p, w) in phases.iter().zip(&omegas) {
                z += (p - w * tt).cos();
            }
            black_box(z)
        })
    });
    let m = WaveResponse::fit(&s).unwrap();
    let mut wf = WaveFrequencyMotion::uniform(m, [0.1, 0.1, 1.0, 0.05, 0.02, 0.01], 0.1).unwrap();
    let mut rng = Rng::new(2);
    c.bench_function("wave_frequency_motion_step_6dof", |b| {
        b.iter(|| black_box(wf.step(&mut rng)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
