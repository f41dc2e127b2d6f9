//! Criterion benchmarks of the environment on a model (issue 15: "the environment adds ≤ 30 %
//! to an RK4 step of the OSV"): the OSV's RK4 step alone, under a wind load with a 100-harmonic
//! gust, and under the Morison loads of four columns in a 100-harmonic short-crested sea
//! (`environmental::{Disturbed, WindLoad, MorisonWaveLoad}`).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::Environment;
use marine_core::damping::{DragCoefficient, MorisonMember};
use marine_core::environmental::{Disturbed, MorisonWaveLoad, WindLoad};
use marine_core::integrators::FixedStep;
use marine_core::models::osv::{Osv, OsvParameters};
use marine_core::random::Rng;
use marine_core::simulation::step;
use marine_core::waves::loads::{Quadrature, WaveMember};
use marine_core::waves::{DirectionSampling, SeaSpec, Spectrum, Spreading};
use marine_core::wind::gust::{GustSpectrum, Harmonic, harmonics};
use marine_core::wind::{AIR_DENSITY, Blendermann, ShipType};
use nalgebra::{SVector, Vector3};

const RPM: f64 = std::f64::consts::PI / 30.0;

fn bench(c: &mut Criterion) {
    let ship = Osv::new(OsvParameters::default(), Environment::default()).unwrap();
    let x = SVector::<f64, 12>::from_column_slice(&[
        10.0, -5.0, 0.3, 0.03, -0.02, 0.4, 3.0, 0.2, 0.05, 0.01, -0.005, 0.02,
    ]);
    let u = SVector::<f64, 6>::from_column_slice(&[
        50.0 * RPM,
        -40.0 * RPM,
        120.0 * RPM,
        110.0 * RPM,
        0.1,
        -0.2,
    ]);
    // Wind: Blendermann's offshore supply vessel (MSS type 11 areas of the OSV's size), 15 m/s
    // with a 100-harmonic Frøya gust.
    let mut gust = [Harmonic::default(); 100];
    harmonics(
        &GustSpectrum::froya(15.0, 10.0).unwrap(),
        0.001,
        0.5,
        &mut Rng::new(3),
        &mut gust,
    )
    .unwrap();
    let wind = WindLoad {
        coefficients: Blendermann::new(
            ShipType::from_mss(11).unwrap(),
            300.0,
            900.0,
            8.0,
            -5.0,
            83.0,
        )
        .unwrap(),
        speed: 15.0,
        direction: 2.5,
        gust,
        air_density: AIR_DENSITY,
    };
    // Waves: JONSWAP H_s = 3 m, 100 harmonics, cos-2s spreading; four vertical columns of 2 m
    // diameter through the waterline, two Gauss points each.
    let sea = SeaSpec::new(Spectrum::jonswap(3.0, 0.7, 3.3).unwrap(), 0.5)
        .frequencies(100)
        .spreading(Spreading::cos_2s(4.0).unwrap(), DirectionSampling::Random)
        .build(&mut Rng::new(1))
        .unwrap();
    let members: Vec<WaveMember<f64>> = [(-30.0, -8.0), (-30.0, 8.0), (30.0, -8.0), (30.0, 8.0)]
        .iter()
        .map(|&(px, py)| {
            let m = MorisonMember::new(
                Vector3::new(px, py, 3.0),
                Vector3::new(0.0, 0.0, 1.0),
                2.0,
                10.0,
                DragCoefficient::Constant(1.0),
            )
            .unwrap();
            WaveMember::new(m, 1.0)
                .unwrap()
                .with_quadrature(Quadrature::new(2, 1).unwrap())
        })
        .collect();
    let waves = MorisonWaveLoad {
        field: sea,
        members,
        env: Environment::default(),
        excess: false,
    };
    c.bench_function("environment/osv_rk4_step", |b| {
        b.iter(|| {
            step(
                &ship,
                FixedStep::Rk4,
                0.0,
                0.1,
                black_box(&x),
                black_box(&u),
            )
            .unwrap()
        })
    });
    let windy = Disturbed::new(ship.clone(), &wind);
    c.bench_function("environment/osv_rk4_step_wind_gust100", |b| {
        b.iter(|| {
            step(
                &windy,
                FixedStep::Rk4,
                3.0,
                0.1,
                black_box(&x),
                black_box(&u),
            )
            .unwrap()
        })
    });
    let wavy = Disturbed::new(ship.clone(), &waves);
    c.bench_function("environment/osv_rk4_step_morison4x2_sea100", |b| {
        b.iter(|| {
            step(
                &wavy,
                FixedStep::Rk4,
                3.0,
                0.1,
                black_box(&x),
                black_box(&u),
            )
            .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
