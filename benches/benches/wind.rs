//! Criterion benches of the wind loads: the relative wind plus an Isherwood, a Blendermann and a
//! user-table load evaluation, and one gust sample of 100 harmonics.
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use marine_core::random::Rng;
use marine_core::wind::gust::{GustRealisation, GustSpectrum};
use marine_core::wind::{
    AIR_DENSITY, Blendermann, CoefficientTable, Isherwood, ShipType, TableSymmetry,
    WindCoefficientModel, relative_wind,
};

fn bench_wind(c: &mut Criterion) {
    let ish = Isherwood::new(100.0, 30.0, 900.0, 300.0, 100.0, 100.0, 50.0, 2.0).unwrap();
    let bl = Blendermann::new(ShipType::OffshoreSupply, 240.0, 900.0, 7.0, -5.0, 76.2).unwrap();
    let n = 37;
    let g: Vec<f64> = (0..n)
        .map(|k| -std::f64::consts::PI + 2.0 * std::f64::consts::PI * k as f64 / (n - 1) as f64)
        .collect();
    let col = |i: usize| -> Vec<f64> {
        g.iter()
            .map(|&a| {
                let c = bl.coefficients(a).unwrap();
                let mut v = [c.cx, c.cy, c.ck, c.cn][i];
                if a == std::f64::consts::PI {
                    let c0 = bl.coefficients(-std::f64::consts::PI).unwrap();
                    v = [c0.cx, c0.cy, c0.ck, c0.cn][i];
                }
                v
            })
            .collect()
    };
    let (cx, cy, ck, cn) = (col(0), col(1), col(2), col(3));
    let table = CoefficientTable::new(&g, &cx, &cy, &ck, &cn, *bl.areas(), TableSymmetry::Periodic)
        .unwrap();
    let state = (3.0, 0.2, 0.4);
    c.bench_function("wind/isherwood_load", |b| {
        b.iter(|| {
            let (u, v, psi) = black_box(state);
            let r = relative_wind(u, v, psi, black_box(15.0), black_box(2.0)).unwrap();
            ish.load(&r, AIR_DENSITY).unwrap()
        })
    });
    c.bench_function("wind/blendermann_load", |b| {
        b.iter(|| {
            let (u, v, psi) = black_box(state);
            let r = relative_wind(u, v, psi, black_box(15.0), black_box(2.0)).unwrap();
            bl.load(&r, AIR_DENSITY).unwrap()
        })
    });
    c.bench_function("wind/table37_load", |b| {
        b.iter(|| {
            let (u, v, psi) = black_box(state);
            let r = relative_wind(u, v, psi, black_box(15.0), black_box(2.0)).unwrap();
            table.load(&r, AIR_DENSITY).unwrap()
        })
    });
    let s = GustSpectrum::froya(15.0, 10.0).unwrap();
    let gust: GustRealisation<f64, 100> =
        GustRealisation::new(&s, 1e-4, 1.0, &mut Rng::new(1)).unwrap();
    c.bench_function("wind/gust_100_harmonics", |b| {
        b.iter(|| gust.speed(black_box(123.4)))
    });
}

criterion_group!(benches, bench_wind);
criterion_main!(benches);
