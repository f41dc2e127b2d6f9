//! Checks of the wind module by independent routes: closed forms, symmetry, numerical
//! integration and derivatives, and a simulated drift against the hand-computed equilibrium.

use super::gust::{GustRealisation, GustSpectrum, gust_speed, harmonics, realisation_variance};
use super::profile::{froya, froya_turbulence_intensity, logarithmic, power_law};
use super::*;
use crate::Error;
use crate::random::Rng;
use approx::assert_relative_eq;
use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

#[test]
fn air_density_is_the_ideal_gas_at_iso_sea_level() {
    // ρ = p / (R_s T), p = 101 325 Pa, T = 288.15 K, R_s = 287.05 J/(kg K).
    let rho = 101_325.0 / (287.05 * 288.15);
    assert!((rho - AIR_DENSITY).abs() < 5e-4, "{rho}");
}

// ---------------------------------------------------------------- relative wind

#[test]
fn relative_wind_cases_by_hand() {
    // Still air, moving ahead at 3 m/s: wind from dead ahead at 3 m/s.
    let r = relative_wind(3.0, 0.0, 0.7, 0.0, 0.0).unwrap();
    assert_eq!((r.speed, r.angle), (3.0, 0.0));
    // Heading North, at rest, wind towards South (from North): from ahead.
    let r = relative_wind(0.0, 0.0, 0.0, 10.0, PI).unwrap();
    assert_relative_eq!(r.speed, 10.0, epsilon = 1e-12);
    assert_relative_eq!(r.angle, 0.0, epsilon = 1e-12);
    // Wind towards North: from astern, +π (not −π).
    let r = relative_wind(0.0, 0.0, 0.0, 10.0, 0.0).unwrap();
    assert_eq!(r.angle, PI);
    // Wind towards West (from East, the starboard side of a North-going ship): −π/2.
    let r = relative_wind(0.0, 0.0, 0.0, 10.0, -FRAC_PI_2).unwrap();
    assert_relative_eq!(r.angle, -FRAC_PI_2, epsilon = 1e-12);
    // Moving ahead at 5 in a 5 m/s wind blowing towards East: from 45° on the port bow.
    let r = relative_wind(5.0, 0.0, 0.0, 5.0, FRAC_PI_2).unwrap();
    assert_relative_eq!(r.angle, FRAC_PI_4, epsilon = 1e-12);
    assert_relative_eq!(r.speed, 50f64.sqrt(), epsilon = 1e-12);
    // A vessel drifting with the air sees no wind.
    let r = relative_wind(0.0, 4.0, 0.0, 4.0, FRAC_PI_2).unwrap();
    assert!(r.speed < 1e-15, "{r:?}");
    let r = relative_wind(0.0, 0.0, 0.0, 0.0, 1.0).unwrap();
    assert_eq!((r.speed, r.angle), (0.0, 0.0));
}

#[test]
fn relative_wind_identities() {
    let mut rng = Rng::new(1);
    for _ in 0..1000 {
        let u = 10.0 * rng.uniform::<f64>() - 5.0;
        let v = 4.0 * rng.uniform::<f64>() - 2.0;
        let psi = 20.0 * rng.uniform::<f64>() - 10.0;
        let vw = 25.0 * rng.uniform::<f64>();
        let beta = 20.0 * rng.uniform::<f64>() - 10.0;
        let r = relative_wind(u, v, psi, vw, beta).unwrap();
        assert!(r.angle > -PI && r.angle <= PI);
        assert_relative_eq!(r.speed * r.angle.cos(), r.u, epsilon = 1e-9);
        assert_relative_eq!(-r.speed * r.angle.sin(), r.v, epsilon = 1e-9);
        // The wind velocity in {n} rotated into {b}: u_w = u − u_rw etc., |v_w| = V_w.
        let (uw, vwb) = (u - r.u, v - r.v);
        assert_relative_eq!(uw.hypot(vwb), vw, epsilon = 1e-9);
        // Rotating heading and wind direction together changes nothing.
        let s = relative_wind(u, v, psi + 1.3, vw, beta + 1.3).unwrap();
        assert_relative_eq!(s.speed, r.speed, epsilon = 1e-9);
        assert_relative_eq!(s.u, r.u, epsilon = 1e-9);
    }
    assert_eq!(direction_towards(0.0), PI);
    assert_relative_eq!(direction_towards(FRAC_PI_2), -FRAC_PI_2, epsilon = 1e-15);
    assert!(matches!(
        relative_wind(0.0, 0.0, 0.0, -1.0, 0.0),
        Err(Error::OutOfRange {
            name: "wind_speed",
            ..
        })
    ));
    assert!(matches!(
        relative_wind(f64::NAN, 0.0, 0.0, 1.0, 0.0),
        Err(Error::NonFinite { name: "u" })
    ));
}

// ---------------------------------------------------------------- loads

#[test]
fn wind_load_by_hand() {
    let c = WindCoefficients {
        cx: -0.5,
        cy: 0.8,
        ck: 0.1,
        cn: -0.05,
    };
    let a = WindAreas::new(100.0, 400.0, 50.0, 8.0).unwrap();
    let t = wind_load(&c, 20.0, &a, 1.2);
    let q = 0.5 * 1.2 * 400.0; // ½ ρ V² = 240 Pa
    assert_relative_eq!(t[0], q * -0.5 * 100.0, epsilon = 1e-9);
    assert_relative_eq!(t[1], q * 0.8 * 400.0, epsilon = 1e-9);
    assert_eq!((t[2], t[4]), (0.0, 0.0));
    assert_relative_eq!(t[3], q * 0.1 * 400.0 * 8.0, epsilon = 1e-9);
    assert_relative_eq!(t[5], q * -0.05 * 400.0 * 50.0, epsilon = 1e-9);
    assert!(WindAreas::new(0.0, 1.0, 1.0, 0.0).is_err());
    assert!(WindAreas::new(1.0, 1.0, 1.0, -1.0).is_err());
}

// ---------------------------------------------------------------- Isherwood

fn isherwood_ship() -> Isherwood {
    // MSS exWindForce.m's merchant ship.
    Isherwood::new(100.0, 30.0, 900.0, 300.0, 100.0, 100.0, 50.0, 2.0).unwrap()
}

#[test]
fn isherwood_at_the_table_angles_is_the_regression() {
    let ship = isherwood_ship();
    let x = [
        1.0,
        0.18,
        2.0 / 3.0,
        100.0 / 30.0,
        1.0,
        0.5,
        2.0,
        100.0 / 900.0,
    ];
    for (a, b) in ship.regressors().iter().zip(x) {
        assert_relative_eq!(*a, b, epsilon = 1e-15);
    }
    for k in 0..19 {
        let g = ISHERWOOD_ANGLES_DEG[k].to_radians();
        let c = ship.coefficients(g).unwrap();
        let a = ISHERWOOD_A[k];
        let b = ISHERWOOD_B[k];
        let cc = ISHERWOOD_C[k];
        let cx = -(a[0]
            + a[1] * x[1]
            + a[2] * x[2]
            + a[3] * x[3]
            + a[4] * x[4]
            + a[5] * x[5]
            + a[6] * x[6]);
        let cy = b[0]
            + b[1] * x[1]
            + b[2] * x[2]
            + b[3] * x[3]
            + b[4] * x[4]
            + b[5] * x[5]
            + b[6] * x[7];
        let cn = cc[0] + cc[1] * x[1] + cc[2] * x[2] + cc[3] * x[3] + cc[4] * x[4] + cc[5] * x[5];
        assert_relative_eq!(c.cx, cx, epsilon = 1e-12);
        assert_relative_eq!(c.cy, cy, epsilon = 1e-12);
        assert_relative_eq!(c.cn, cn, epsilon = 1e-12);
        assert_eq!(c.ck, 0.0);
    }
}

#[test]
fn isherwood_physics_and_symmetry() {
    let ship = isherwood_ship();
    let c0 = ship.coefficients(0.0).unwrap();
    let c180 = ship.coefficients(PI).unwrap();
    let c90 = ship.coefficients(FRAC_PI_2).unwrap();
    assert!(c0.cx < 0.0, "a head wind pushes the ship astern");
    assert!(c180.cx > 0.0, "a following wind pushes it ahead");
    assert_eq!((c0.cy, c0.cn, c180.cy, c180.cn), (0.0, 0.0, 0.0, 0.0));
    assert!(c90.cy > 0.5, "a wind from port pushes to starboard");
    let mut rng = Rng::new(2);
    for _ in 0..500 {
        let g = PI * rng.uniform::<f64>();
        let p = ship.coefficients(g).unwrap();
        let m = ship.coefficients(-g).unwrap();
        let w = ship.coefficients(g + 2.0 * PI).unwrap();
        assert_eq!(p.cx, m.cx);
        assert_eq!((p.cy, p.cn), (-m.cy, -m.cn));
        assert_relative_eq!(p.cy, w.cy, epsilon = 1e-12);
        // Linear between the 10° nodes: the value is the chord of its two neighbours.
        let d = g.to_degrees();
        let (lo, hi) = ((d / 10.0).floor() * 10.0, (d / 10.0).floor() * 10.0 + 10.0);
        let hi = hi.min(180.0);
        if hi > lo {
            let a = ship.coefficients(lo.to_radians()).unwrap();
            let b = ship.coefficients(hi.to_radians()).unwrap();
            let t = (d - lo) / (hi - lo);
            assert_relative_eq!(p.cy, a.cy + (b.cy - a.cy) * t, epsilon = 1e-9);
        }
    }
    assert!(Isherwood::new(100.0, 0.0, 900.0, 300.0, 100.0, 100.0, 50.0, 2.0).is_err());
    assert!(Isherwood::new(100.0, 30.0, 900.0, 300.0, 100.0, 100.0, 50.0, -1.0).is_err());
    assert!(ship.coefficients(f64::NAN).is_err());
}

// ---------------------------------------------------------------- Blendermann

#[test]
fn blendermann_closed_forms() {
    for ship in ShipType::ALL {
        assert_eq!(
            ShipType::from_mss(i64::from(ship.mss_number())).unwrap(),
            ship
        );
        assert_eq!(ShipType::from_name(ship.name()).unwrap(), ship);
        let p = ship.parameters();
        let (af, al, sh, sl, l) = (160.7, 434.8, 5.1, 1.48, 55.0);
        let b = Blendermann::new(ship, af, al, sh, sl, l).unwrap();
        let hm = al / l;
        let c0 = b.coefficients(0.0).unwrap();
        assert_relative_eq!(c0.cx, -p.cd_l_af_bow, epsilon = 1e-15);
        assert_eq!(c0.cy, 0.0);
        let c90 = b.coefficients(FRAC_PI_2).unwrap();
        // sin 2γ = 0 at 90°: d = 1, C_Y = CD_t, C_N = s_L/L CD_t, C_K = κ s_H/H_M CD_t.
        assert_relative_eq!(c90.cy, p.cd_t, epsilon = 1e-12);
        assert_relative_eq!(c90.cn, sl / l * p.cd_t, epsilon = 1e-12);
        assert_relative_eq!(c90.ck, p.kappa * sh / hm * p.cd_t, epsilon = 1e-12);
        let c180 = b.coefficients(PI).unwrap();
        assert_relative_eq!(c180.cx, p.cd_l_af_stern, epsilon = 1e-12);
        // 45°: sin² 2γ = 1, d = 1 − δ/2 (1 − CD_l/CD_t).
        let d = 1.0 - 0.5 * p.delta * (1.0 - p.cd_l_af_bow * af / al / p.cd_t);
        let c45 = b.coefficients(FRAC_PI_4).unwrap();
        assert_relative_eq!(c45.cy, p.cd_t * FRAC_PI_4.sin() / d, epsilon = 1e-12);
        assert_relative_eq!(
            c45.cx,
            -p.cd_l_af_bow * FRAC_PI_4.cos() / d,
            epsilon = 1e-12
        );
        assert_relative_eq!(
            c45.cn,
            (sl / l + 0.18 * FRAC_PI_4) * c45.cy,
            epsilon = 1e-12
        );
        // Mirror symmetry (here C_N too, unlike MSS).
        for g in [0.1, 0.7, 1.9, 3.0] {
            let (p, m) = (b.coefficients(g).unwrap(), b.coefficients(-g).unwrap());
            assert_eq!(p.cx, m.cx);
            assert_eq!((p.cy, p.ck, p.cn), (-m.cy, -m.ck, -m.cn));
        }
    }
    assert!(ShipType::from_mss(0).is_err() && ShipType::from_mss(18).is_err());
    assert!(ShipType::from_name("yacht").is_err());
}

// ---------------------------------------------------------------- tables

#[test]
fn table_reproduces_a_model_at_its_nodes_and_interpolates_linearly() {
    let b = Blendermann::new(ShipType::OffshoreSupply, 200.0, 700.0, 6.0, -2.0, 80.0).unwrap();
    let n = 37;
    let g: Vec<f64> = (0..n)
        .map(|k| -PI + 2.0 * PI * k as f64 / (n - 1) as f64)
        .collect();
    let cols: Vec<[f64; 4]> = g
        .iter()
        .map(|&a| {
            let c = b.coefficients(a).unwrap();
            [c.cx, c.cy, c.ck, c.cn]
        })
        .collect();
    let col = |i: usize| cols.iter().map(|r| r[i]).collect::<Vec<_>>();
    let (cx, cy, ck, cn) = (col(0), col(1), col(2), col(3));
    // −π and π rows of Blendermann differ by rounding only; make them equal for the 2π span.
    let mut cx2 = cx.clone();
    cx2[n - 1] = cx2[0];
    let mut cy2 = cy.clone();
    cy2[n - 1] = cy2[0];
    let mut ck2 = ck.clone();
    ck2[n - 1] = ck2[0];
    let mut cn2 = cn.clone();
    cn2[n - 1] = cn2[0];
    let t = CoefficientTable::new(
        &g,
        &cx2,
        &cy2,
        &ck2,
        &cn2,
        *b.areas(),
        TableSymmetry::Periodic,
    )
    .unwrap();
    for k in 1..n - 1 {
        let c = t.coefficients(g[k]).unwrap();
        assert_eq!([c.cx, c.cy, c.ck, c.cn], cols[k]);
        // Periodicity.
        let w = t.coefficients(g[k] + 4.0 * PI).unwrap();
        assert_relative_eq!(w.cy, c.cy, epsilon = 1e-12);
        // Midpoint = average of the two rows.
        let m = t.coefficients(0.5 * (g[k] + g[k + 1])).unwrap();
        assert_relative_eq!(m.cn, 0.5 * (cn2[k] + cn2[k + 1]), epsilon = 1e-12);
    }
    // The mirrored half table gives the same values.
    let h = n / 2;
    let tm = CoefficientTable::new(
        &g[h..],
        &cx[h..],
        &cy[h..],
        &ck[h..],
        &cn[h..],
        *b.areas(),
        TableSymmetry::Mirrored,
    )
    .unwrap();
    let mut buf = [WindCoefficients::default(); 64];
    let angles: Vec<f64> = (0..64).map(|k| -3.1 + 0.0984 * k as f64).collect();
    tm.coefficients_into(&angles, &mut buf).unwrap();
    for (a, c) in angles.iter().zip(&buf) {
        let p = t.coefficients(*a).unwrap();
        assert_relative_eq!(c.cx, p.cx, epsilon = 1e-12);
        assert_relative_eq!(c.cy, p.cy, epsilon = 1e-12);
        assert_relative_eq!(c.cn, p.cn, epsilon = 1e-12);
        // And close to the model itself (10° grid, smooth curves).
        let e = b.coefficients(*a).unwrap();
        assert!((c.cy - e.cy).abs() < 0.05, "{a}: {} vs {}", c.cy, e.cy);
    }
    assert!(matches!(
        tm.coefficients_into(&angles, &mut buf[..3]),
        Err(Error::Shape { .. })
    ));
}

#[test]
fn table_periodic_wrap_segment_and_validation() {
    // Table on [0, 3π/2]; the segment (3π/2, 2π) runs back linearly to the row at 0.
    let g = [0.0, FRAC_PI_2, PI, 1.5 * PI];
    let cx = [-1.0, 0.0, 1.0, 0.0];
    let cy = [0.0, 1.0, 0.0, -1.0];
    let z = [0.0; 4];
    let a = WindAreas::new(1.0, 1.0, 1.0, 0.0).unwrap();
    let t = CoefficientTable::new(&g, &cx, &cy, &z, &z, a, TableSymmetry::Periodic).unwrap();
    let c = t.coefficients(1.75 * PI).unwrap();
    assert_relative_eq!(c.cx, -0.5, epsilon = 1e-12);
    assert_relative_eq!(c.cy, -0.5, epsilon = 1e-12);
    let c = t.coefficients(-0.25 * PI).unwrap();
    assert_relative_eq!(c.cy, -0.5, epsilon = 1e-12);
    // Validation.
    let bad = |g: &[f64], v: &[f64], s| CoefficientTable::new(g, v, v, v, v, a, s).err();
    assert!(matches!(
        bad(&[0.0], &[0.0], TableSymmetry::Periodic),
        Some(Error::Shape { .. })
    ));
    assert!(matches!(
        bad(&[0.0, 1.0, 1.0], &[0.0; 3], TableSymmetry::Periodic),
        Some(Error::OutOfRange { name: "angles", .. })
    ));
    assert!(matches!(
        bad(&[0.0, 7.0], &[0.0; 2], TableSymmetry::Periodic),
        Some(Error::OutOfRange { name: "angles", .. })
    ));
    assert!(matches!(
        bad(&[0.0, f64::NAN], &[0.0; 2], TableSymmetry::Periodic),
        Some(Error::NonFinite { .. })
    ));
    assert!(matches!(
        bad(&[0.0, 1.0], &[0.0, f64::INFINITY], TableSymmetry::Periodic),
        Some(Error::NonFinite { name: "cx" })
    ));
    assert!(matches!(
        bad(&[0.0, 1.0], &[0.0; 2], TableSymmetry::Mirrored),
        Some(Error::OutOfRange { .. })
    ));
    assert!(matches!(
        bad(&[-PI, PI], &[0.0, 1.0], TableSymmetry::Periodic),
        Some(Error::OutOfRange { .. })
    ));
    assert!(matches!(
        CoefficientTable::new(&g, &cx[..3], &cy, &z, &z, a, TableSymmetry::Periodic),
        Err(Error::Shape { name: "cx", .. })
    ));
}

// ---------------------------------------------------------------- profiles

#[test]
fn profiles() {
    assert_eq!(power_law(12.0, 10.0, 10.0, 0.12).unwrap(), 12.0);
    // d ln U / d ln z = α, by a central difference.
    let (z, h) = (35.0f64, 1e-4);
    let du = (power_law(12.0, 10.0, z * (1.0 + h), 0.12).unwrap().ln()
        - power_law(12.0, 10.0, z * (1.0 - h), 0.12).unwrap().ln())
        / ((1.0 + h).ln() - (1.0 - h).ln());
    assert_relative_eq!(du, 0.12, epsilon = 1e-8);
    // Logarithmic = DNV's form U(H) [1 + ln(z/H) / ln(H/z0)].
    for z in [0.01, 1.0, 5.0, 10.0, 50.0, 200.0] {
        let dnv = 12.0 * (1.0 + (z / 10.0f64).ln() / (10.0f64 / 1e-3).ln());
        assert_relative_eq!(
            logarithmic(12.0, 10.0, z, 1e-3).unwrap(),
            dnv,
            epsilon = 1e-12
        );
    }
    assert_eq!(logarithmic(12.0, 10.0, 1e-3, 1e-3).unwrap(), 0.0);
    assert!(logarithmic(12.0, 10.0, 1e-4, 1e-3).is_err());
    assert!(logarithmic(12.0, 1e-3, 1.0, 1e-3).is_err());
    assert!(power_law(-1.0, 10.0, 1.0, 0.1).is_err());
    assert!(power_law(1.0, 0.0, 1.0, 0.1).is_err());
    // Frøya: U(10 m, 1 h) = U₀; the 10-minute mean at 10 m inverts by the quadratic
    // a U₀² + b U₀ + c = 0 with a = −0.41·0.06·0.043 ln(1/6), b = 1 − 0.41·0.06 ln(1/6), c = −U_10min.
    assert_relative_eq!(froya(25.0, 10.0, 3600.0).unwrap(), 25.0, epsilon = 1e-12);
    let u10min = 30.0;
    let l = (600.0f64 / 3600.0).ln();
    let (a, b) = (-0.41 * 0.06 * 0.043 * l, 1.0 - 0.41 * 0.06 * l);
    let u0 = (-b + (b * b + 4.0 * a * u10min).sqrt()) / (2.0 * a);
    assert_relative_eq!(froya(u0, 10.0, 600.0).unwrap(), u10min, epsilon = 1e-12);
    // Height: [1 + C ln(z/10)], C = 0.0573 √(1 + 0.148 U₀), at the one-hour mean.
    let c = 0.0573 * (1.0 + 0.148 * 20.0f64).sqrt();
    assert_relative_eq!(
        froya(20.0, 50.0, 3600.0).unwrap(),
        20.0 * (1.0 + c * 5f64.ln()),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        froya_turbulence_intensity(20.0, 10.0).unwrap(),
        0.06 * 1.86,
        epsilon = 1e-14
    );
    assert!(froya(20.0, 10.0, 7200.0).is_err());
}

// ---------------------------------------------------------------- gust spectra

/// `∫₀^∞ S df` by the trapezoid rule in `ln f` over `[10⁻⁸, 10³]` Hz (200 000 points), plus
/// `S(10⁻⁸)·10⁻⁸` below and the `f^(−5/3)` tail `1.5 f S(f)` above.
fn brute_variance(s: &GustSpectrum) -> f64 {
    let n = 200_000;
    let (lo, hi) = ((1e-8f64).ln(), (1e3f64).ln());
    let h = (hi - lo) / n as f64;
    let body: f64 = (0..=n)
        .map(|i| {
            let f = (lo + h * i as f64).exp();
            let v = f * s.density(f).unwrap();
            if i == 0 || i == n { 0.5 * v } else { v }
        })
        .sum::<f64>()
        * h;
    body + 1e-8 * s.density(1e-8).unwrap() + 1.5 * 1e3 * s.density(1e3).unwrap()
}

#[test]
fn gust_spectra_variances_closed_form_vs_quadrature() {
    for (u, k) in [(10.0, 0.0026), (25.0, 0.002)] {
        let s = GustSpectrum::harris(u, k).unwrap();
        let v = s.variance();
        assert_relative_eq!(brute_variance(&s), v, max_relative = 1e-5);
        // Harris's constant 4 · 2^(−1/3) √π Γ(1/3)/(2Γ(5/6)) ≈ 6.677.
        assert!(
            (v / (k * u * u) - 6.677).abs() < 1e-3,
            "{}",
            v / (k * u * u)
        );
    }
    for (u, z) in [(10.0, 10.0), (20.0, 10.0), (30.0, 50.0)] {
        let s = GustSpectrum::froya(u, z).unwrap();
        assert_relative_eq!(brute_variance(&s), s.variance(), max_relative = 1e-5);
        // S(ω) per rad/s integrates to the same variance: S(ω) dω = S(f) df.
        let w = 0.3;
        assert_relative_eq!(
            s.density_angular(w).unwrap() * 2.0 * PI,
            s.density(w / (2.0 * PI)).unwrap(),
            epsilon = 1e-12
        );
    }
    // The Frøya spectrum and the Frøya turbulence intensity are two fits to the same data: the
    // spectrum's standard deviation is within 25 % of I_u U(z) for typical storms.
    for (u, z) in [(15.0f64, 10.0f64), (25.0, 10.0), (25.0, 40.0)] {
        let sd = GustSpectrum::<f64>::froya(u, z).unwrap().variance().sqrt();
        let iso = froya_turbulence_intensity(u, z).unwrap() * froya(u, z, 3600.0).unwrap();
        assert!((sd / iso - 1.0).abs() < 0.25, "U0 {u} z {z}: {sd} vs {iso}");
    }
    assert!(GustSpectrum::harris(0.0, 0.002).is_err());
    assert!(
        GustSpectrum::froya(10.0, 10.0)
            .unwrap()
            .density(-1.0)
            .is_err()
    );
}

#[test]
fn gust_realisation_has_the_spectrum_variance() {
    let s = GustSpectrum::froya(20.0, 10.0).unwrap();
    let (f0, f1) = (1e-4, 2.0);

    let g: GustRealisation<f64, 1000> = GustRealisation::new(&s, f0, f1, &mut Rng::new(9)).unwrap();
    // Σ a²/2 is Simpson's rule for ∫_{f0}^{f1} S df on the bins (0.5 % here), whatever the seed.
    let n = 400_000;
    let h = (f1 - f0) / n as f64;
    let band: f64 = (0..n)
        .map(|i| s.density(f0 + (i as f64 + 0.5) * h).unwrap())
        .sum::<f64>()
        * h;
    assert_relative_eq!(g.variance(), band, max_relative = 5e-3);
    for seed in [1, 2, 3] {
        let o: GustRealisation<f64, 1000> =
            GustRealisation::new(&s, f0, f1, &mut Rng::new(seed)).unwrap();
        assert_relative_eq!(o.variance(), g.variance(), max_relative = 1e-12);
    }
    // The band holds 92 % of the variance: ≈ S(0)·10⁻⁴ = 0.13 m²/s² lies below 10⁻⁴ Hz and
    // the f^(−5/3) tail above 2 Hz holds ≈ 1.5 f S(f) = 0.4 m²/s².
    let below = 1e-4 * s.density(0.0).unwrap();
    let above = 1.5 * f1 * s.density(f1).unwrap();
    assert_relative_eq!(band + below + above, s.variance(), max_relative = 0.01);
    // The time average of u_g² over a long record (10 000 s ≫ 1/Δf = 500 s): within 5 %.
    let (dt, steps) = (0.25, 40_000);
    let (mut m1, mut m2) = (0.0, 0.0);
    for k in 0..steps {
        let u = g.speed(k as f64 * dt);
        m1 += u;
        m2 += u * u;
    }
    let (m1, m2) = (m1 / steps as f64, m2 / steps as f64);
    assert!(
        (m2 / g.variance() - 1.0).abs() < 0.05,
        "{m2} vs {}",
        g.variance()
    );
    assert!(m1.abs() < 0.1 * g.variance().sqrt(), "{m1}");
    // Reproducible; another seed differs; the slice API gives the same.
    let g2: GustRealisation<f64, 1000> =
        GustRealisation::new(&s, f0, f1, &mut Rng::new(9)).unwrap();
    assert_eq!(g, g2);
    let mut buf = [gust::Harmonic::default(); 1000];
    harmonics(&s, f0, f1, &mut Rng::new(9), &mut buf).unwrap();
    assert_eq!(gust_speed(&buf, 123.0), g.speed(123.0));
    assert_eq!(realisation_variance(&buf), g.variance());
    harmonics(&s, f0, f1, &mut Rng::new(10), &mut buf).unwrap();
    assert_ne!(gust_speed(&buf, 123.0), g.speed(123.0));
    assert!(harmonics(&s, 1.0, 1.0, &mut Rng::new(1), &mut buf).is_err());
    assert!(harmonics(&s, 0.0, 1.0, &mut Rng::new(1), &mut buf[..0]).is_err());
    // f32 works too.
    let s32 = GustSpectrum::<f32>::harris(10.0, 0.0026).unwrap();
    let g32: GustRealisation<f32, 50> =
        GustRealisation::new(&s32, 1e-3, 1.0, &mut Rng::new(3)).unwrap();
    assert!(g32.speed(5.0).is_finite());
}

// ---------------------------------------------------------------- drift

/// A vessel heading North in a head wind (blowing towards South) drifts astern until the
/// damping balances the wind: `d₁₁ u = −k (V + u)²`, `k = ½ ρ_a A_F |C_X(0)|`, so with
/// `s = V + u`: `k s² + d₁₁ s − d₁₁ V = 0`, `s = (−d₁₁ + √(d₁₁² + 4 k d₁₁ V)) / 2k`.
fn drift_in_head_wind<M: WindCoefficientModel<f64>>(model: &M, wind: f64) -> (f64, f64, SVector6) {
    use crate::integrators::FixedStep;
    use crate::models::supply::Supply;
    use crate::simulation::simulate_closed_loop;
    use nalgebra::{SVector, Vector3};
    let ship = Supply::<f64>::new(crate::Environment::default()).unwrap();
    let d11: f64 = ship.damping_matrix()[(0, 0)];
    let cx0 = model.coefficients(0.0).unwrap().cx;
    assert!(cx0 < 0.0);
    let k = 0.5 * AIR_DENSITY * model.areas().frontal_area() * -cx0;
    let s = (-d11 + (d11 * d11 + 4.0 * k * d11 * wind).sqrt()) / (2.0 * k);
    let predicted = s - wind;
    // 1500 s = 17 surge time constants M₁₁/D₁₁ ≈ 88 s. Not much longer: heading into the wind
    // is an unstable equilibrium (C_N′(0) > 0 turns the bow away from the wind), and the
    // rounding of sin(π) ≈ 1.2e-16 in the wind direction seeds a yaw drift that grows ≈ 25× per
    // 250 s and is visible after ≈ 2500 s.
    let n = 3000;
    let mut inputs = vec![Vector3::zeros(); n];
    let mut out = vec![SVector::<f64, 6>::zeros(); n + 1];
    simulate_closed_loop(
        &ship,
        FixedStep::Rk4,
        0.0,
        0.5,
        &SVector::zeros(),
        |_t, x| {
            let r = relative_wind(x[3], x[4], x[2], wind, PI)?;
            let tau = model.load(&r, AIR_DENSITY)?;
            Ok(Vector3::new(tau[0], tau[1], tau[5]))
        },
        &mut inputs,
        &mut out,
    )
    .unwrap();
    (predicted, out[n][3], out[n])
}

type SVector6 = nalgebra::SVector<f64, 6>;

#[test]
fn supply_vessel_drifts_at_the_predicted_speed() {
    let osv = Blendermann::new(ShipType::OffshoreSupply, 240.0, 900.0, 7.0, -5.0, 76.2).unwrap();
    let ish = Isherwood::new(76.2, 18.0, 900.0, 240.0, 300.0, 160.0, 45.0, 1.0).unwrap();
    for (name, (predicted, u, x)) in [
        ("blendermann", drift_in_head_wind(&osv, 25.0)),
        ("isherwood", drift_in_head_wind(&ish, 25.0)),
    ] {
        assert!(predicted < -0.1, "{name}: {predicted}");
        assert_relative_eq!(u, predicted, max_relative = 1e-6);
        // It drifts straight astern (South): no sway, no yaw.
        assert!(
            x[4].abs() < 1e-6 && x[5].abs() < 1e-8 && x[2].abs() < 1e-6,
            "{name}: {x}"
        );
        assert!(x[0] < 0.0);
    }
}

#[test]
fn a_beam_wind_pushes_to_leeward() {
    // Wind towards East on a North-going ship at rest: from port, so Y > 0 (towards East).
    let osv = Blendermann::new(ShipType::OffshoreSupply, 240.0, 900.0, 7.0, -5.0, 76.2).unwrap();
    let r = relative_wind(0.0, 0.0, 0.0, 20.0, FRAC_PI_2).unwrap();
    let t = osv.load(&r, AIR_DENSITY).unwrap();
    assert!(t[1] > 0.0 && t[3] > 0.0, "{t}");
    // s_L < 0 (centroid aft): the bow turns into the wind (towards port, N < 0).
    assert!(t[5] < 0.0);
    assert!(osv.load(&r, 0.0).is_err());
}
