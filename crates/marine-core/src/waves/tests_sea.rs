//! Tests of `sea` (sea-state realisations) and `response` (the linear wave-response model),
//! each against an independent route: the Airy formulas of `RegularWave`, the spectrum's closed
//! form moments, the closed-form directional moments of the spreading functions, the dispersion
//! relation, nalgebra's matrix exponential, quadrature of the noise covariance, long records.

use super::*;
use crate::Error;
use crate::random::Rng;
use approx::assert_relative_eq;
use core::f64::consts::PI;
use nalgebra::{Matrix2, Vector2, Vector3};

const G: f64 = 9.81;

fn jonswap() -> Spectrum {
    Spectrum::jonswap(3.0, 0.7, 3.3).unwrap()
}

#[test]
fn same_seed_same_sea_bit_for_bit_and_different_seed_different() {
    let spec = SeaSpec::new(jonswap(), 0.4)
        .frequencies(80)
        .spreading(Spreading::cos_2s(4.0).unwrap(), DirectionSampling::Random);
    let a = spec.build(&mut Rng::new(17)).unwrap();
    let b = spec.build(&mut Rng::new(17)).unwrap();
    let c = spec.build(&mut Rng::new(18)).unwrap();
    let p = Vector3::new(12.0, -4.0, 3.0);
    for i in 0..50 {
        let t = 0.37 * i as f64;
        assert_eq!(
            a.elevation(t, 1.0, 2.0).to_bits(),
            b.elevation(t, 1.0, 2.0).to_bits()
        );
        assert_eq!(a.kinematics(t, &p), b.kinematics(t, &p));
        assert_ne!(a.elevation(t, 1.0, 2.0), c.elevation(t, 1.0, 2.0));
    }
    // The no_std path gives the same components.
    let mut buf = [SeaComponent::still(); 80];
    spec.fill(&mut Rng::new(17), &mut buf).unwrap();
    assert_eq!(&buf[..], a.components());
    assert_eq!(
        SeaView::new(&buf).elevation(3.0, 1.0, 1.0),
        a.elevation(3.0, 1.0, 1.0)
    );
}

/// The sum over components equals the sum of `RegularWave::kinematics` (field.rs's formulas).
#[test]
fn kinematics_are_the_sum_of_regular_waves() {
    for &h in &[12.0, 60.0, f64::INFINITY] {
        let spec = SeaSpec::new(jonswap(), -0.8)
            .frequencies(40)
            .depth(h)
            .spreading(Spreading::cos_n(2.0).unwrap(), DirectionSampling::Grid(3));
        let sea = spec.build(&mut Rng::new(5)).unwrap();
        assert_eq!(sea.components().len(), 120);
        for &(t, x, y, z) in &[
            (0.0, 0.0, 0.0, 0.0),
            (7.3, 30.0, -12.0, 4.0),
            (100.0, -5.0, 2.0, -1.0),
            (3.0, 1.0, 1.0, 50.0),
        ] {
            let p = Vector3::new(x, y, z);
            let mut sum = WaveKinematics::zero();
            for c in sea.components() {
                let w = c.to_wave(G).unwrap();
                let k = w.kinematics(t, &p);
                sum.elevation += k.elevation;
                sum.velocity += k.velocity;
                sum.acceleration += k.acceleration;
                sum.dynamic_pressure += k.dynamic_pressure;
            }
            let k = sea.kinematics(t, &p);
            let tol = 1e-12 * (1.0 + sum.velocity.norm() + sum.acceleration.norm());
            assert!((k.elevation - sum.elevation).abs() < 1e-12, "{h} {t}");
            assert!((k.velocity - sum.velocity).norm() < tol);
            assert!((k.acceleration - sum.acceleration).norm() < tol);
            assert!(
                (k.dynamic_pressure - sum.dynamic_pressure).abs()
                    < 1e-11 * (1.0 + sum.dynamic_pressure.abs())
            );
            assert_eq!(k.elevation, sea.elevation(t, x, y));
        }
    }
}

/// Every component satisfies `ω² = g k tanh kh` (k from `k cos β, k sin β`), and in deep water
/// each component's kinematics decay as `e^{−kz}` with `k = ω²/g`.
#[test]
fn dispersion_relation_and_exponential_decay() {
    for &h in &[8.0, f64::INFINITY] {
        let sea = SeaSpec::new(jonswap(), 1.1)
            .frequencies(30)
            .depth(h)
            .build(&mut Rng::new(2))
            .unwrap();
        for c in sea.components() {
            let k = c.kx.hypot(c.ky);
            let th = if h.is_finite() { (k * h).tanh() } else { 1.0 };
            assert_relative_eq!(c.omega * c.omega, G * k * th, max_relative = 1e-13);
            if !h.is_finite() {
                let one = core::slice::from_ref(c);
                let v = SeaView::new(one);
                let (t, x, y) = (4.2, 3.0, -1.0);
                let k0 = v.kinematics(t, &Vector3::new(x, y, 0.0));
                let kd = c.omega * c.omega / G;
                for &z in &[1.0, 5.0, 20.0] {
                    let kz = v.kinematics(t, &Vector3::new(x, y, z));
                    let e = (-kd * z).exp();
                    assert_relative_eq!(
                        kz.velocity.norm(),
                        k0.velocity.norm() * e,
                        max_relative = 1e-12
                    );
                    assert_relative_eq!(
                        kz.acceleration.norm(),
                        k0.acceleration.norm() * e,
                        max_relative = 1e-12
                    );
                    assert_relative_eq!(
                        kz.dynamic_pressure,
                        k0.dynamic_pressure * e,
                        max_relative = 1e-12,
                        epsilon = 1e-300
                    );
                }
            }
        }
    }
}

/// A long record's variance gives back the spectrum's `H_s` within 3 % (`m₀ = H_s²/16`).
#[test]
fn long_record_has_the_spectrums_significant_height() {
    for (s, seed) in [
        (jonswap(), 1u64),
        (Spectrum::ittc_modal(2.0, 9.0).unwrap(), 2),
        (Spectrum::torsethaugen(4.0, 0.6, G).unwrap(), 3),
    ] {
        let hs = s.significant_height().unwrap();
        let sea = SeaSpec::new(s, 0.0)
            .frequencies(200)
            .build(&mut Rng::new(seed))
            .unwrap();
        // 6 h at 0.5 s: the record variance of a sum of harmonics → Σ aᵢ²/2.
        let n = 43_200;
        let (mut s1, mut s2) = (0.0, 0.0);
        for i in 0..n {
            let z = sea.elevation(0.5 * i as f64, 0.0, 0.0);
            s1 += z;
            s2 += z * z;
        }
        let var = s2 / n as f64 - (s1 / n as f64).powi(2);
        let hs_rec = 4.0 * var.sqrt();
        assert!(
            (hs_rec / hs - 1.0).abs() < 0.03,
            "{:?}: {hs_rec} vs {hs}",
            s.kind()
        );
        assert!((sea.significant_height() / hs - 1.0).abs() < 0.03);
    }
}

/// The frequencies are distinct and each lies in its own band (no repetition), and the default
/// range ends where `S = 10⁻³ max S`.
#[test]
fn frequencies_in_their_bands_and_default_range() {
    let spec = SeaSpec::new(jonswap(), 0.0).frequencies(64);
    let (lo, hi) = spec.frequency_range().unwrap();
    let smax = jonswap().density(jonswap().peak_frequency()).unwrap();
    assert_relative_eq!(
        jonswap().density(lo).unwrap(),
        1e-3 * smax,
        max_relative = 1e-6
    );
    assert_relative_eq!(
        jonswap().density(hi).unwrap(),
        1e-3 * smax,
        max_relative = 1e-6
    );
    let sea = spec.build(&mut Rng::new(4)).unwrap();
    let dw = (hi - lo) / 64.0;
    let mut offsets = 0.0;
    for (i, c) in sea.components().iter().enumerate() {
        let band = lo + dw * i as f64;
        assert!(c.omega >= band && c.omega < band + dw);
        offsets += (c.omega - band) / dw;
        assert_relative_eq!(
            c.amplitude,
            (2.0 * jonswap().density(c.omega).unwrap() * dw).sqrt(),
            max_relative = 1e-14
        );
    }
    // Uniform offsets inside the bands, not all at the centre (mean ½ ± 5/√(12·64)).
    assert!((offsets / 64.0 - 0.5).abs() < 0.19);
    let centred = sea
        .components()
        .iter()
        .enumerate()
        .filter(|(i, c)| (c.omega - (lo + dw * (*i as f64 + 0.5))).abs() < 1e-12)
        .count();
    assert_eq!(centred, 0);
}

/// `∫ D(μ) cos μ dμ`: `s/(s+1)` for cos-2s (Longuet-Higgins et al. 1963), `8/(3π)` for cos².
fn first_circular_moment(d: &Spreading) -> f64 {
    match d.kind() {
        SpreadingKind::Cos2s => d.exponent() / (d.exponent() + 1.0),
        _ => 8.0 / (3.0 * PI),
    }
}

/// Short-crested seas carry the spreading's directional moments: the energy-weighted mean
/// direction is `μ₀` and the mean resultant length `Σ a² cos(β − μ₀)/Σ a²` is `∫ D cos μ dμ`.
/// Random directions are i.i.d. draws from `D`, so the moments of one realisation scatter: the
/// bound is 5 standard errors of the weighted mean, estimated from the realisation itself. The
/// grid's are deterministic up to the random offsets inside the bands.
#[test]
fn short_crested_directional_moments() {
    let mu0 = 0.6;
    for d in [
        Spreading::cos_2s(5.0).unwrap(),
        Spreading::cos_2s(1.0).unwrap(),
        Spreading::mss(),
    ] {
        let want = first_circular_moment(&d);
        for sampling in [DirectionSampling::Random, DirectionSampling::Grid(36)] {
            let n = if sampling == DirectionSampling::Random {
                4000
            } else {
                100
            };
            let sea = SeaSpec::new(jonswap(), mu0)
                .frequencies(n)
                .spreading(d, sampling)
                .build(&mut Rng::new(8))
                .unwrap();
            let w: Vec<f64> = sea
                .components()
                .iter()
                .map(|c| c.amplitude * c.amplitude)
                .collect();
            let e: f64 = w.iter().sum();
            let mu: Vec<f64> = sea
                .components()
                .iter()
                .map(|c| c.dir.1.atan2(c.dir.0) - mu0)
                .collect();
            let c = w.iter().zip(&mu).map(|(w, m)| w * m.cos()).sum::<f64>() / e;
            let s = w.iter().zip(&mu).map(|(w, m)| w * m.sin()).sum::<f64>() / e;
            let se = |f: &dyn Fn(f64) -> f64, mean: f64| {
                (w.iter()
                    .zip(&mu)
                    .map(|(w, m)| (w * (f(*m) - mean)).powi(2))
                    .sum::<f64>())
                .sqrt()
                    / e
            };
            let (tol_c, tol_s) = match sampling {
                DirectionSampling::Random => (
                    5.0 * se(&|m: f64| m.cos(), c),
                    5.0 * se(&|m: f64| m.sin(), s),
                ),
                _ => (0.005, 0.005),
            };
            assert!(
                s.abs() < tol_s,
                "{:?} {sampling:?}: mean sin {s} (tol {tol_s})",
                d.kind()
            );
            assert!(
                (c - want).abs() < tol_c,
                "{:?} {sampling:?}: R1 {c} vs {want} (tol {tol_c})",
                d.kind()
            );
            assert!(tol_c < 0.1, "{tol_c}");
            if let DirectionSampling::Grid(_) = sampling {
                // The grid sea has the spectrum's energy (Σ D Δμ = 1 to quadrature accuracy).
                let m0 = jonswap().moment(0).unwrap();
                assert!((sea.variance() / m0 - 1.0).abs() < 0.05);
            }
        }
    }
}

#[test]
fn sea_rejects_bad_input() {
    let s = jonswap();
    let mut rng = Rng::new(0);
    assert!(SeaSpec::new(s, 0.0).frequencies(0).build(&mut rng).is_err());
    assert!(SeaSpec::new(s, f64::NAN).build(&mut rng).is_err());
    assert!(SeaSpec::new(s, 0.0).depth(-1.0).build(&mut rng).is_err());
    assert!(
        SeaSpec::new(s, 0.0)
            .depth(f64::NAN)
            .build(&mut rng)
            .is_err()
    );
    assert!(SeaSpec::new(s, 0.0).gravity(0.0).build(&mut rng).is_err());
    assert!(
        SeaSpec::new(s, 0.0)
            .range(1.0, 0.5)
            .build(&mut rng)
            .is_err()
    );
    assert!(
        SeaSpec::new(s, 0.0)
            .range(-1.0, 0.5)
            .build(&mut rng)
            .is_err()
    );
    assert!(
        SeaSpec::new(s, 0.0)
            .range(0.1, f64::INFINITY)
            .build(&mut rng)
            .is_err()
    );
    assert!(
        SeaSpec::new(s, 0.0)
            .spreading(Spreading::mss(), DirectionSampling::Grid(0))
            .build(&mut rng)
            .is_err()
    );
    let mut buf = [SeaComponent::still(); 3];
    assert!(matches!(
        SeaSpec::new(s, 0.0).frequencies(4).fill(&mut rng, &mut buf),
        Err(Error::Shape { name: "out", .. })
    ));
    // f32 works too.
    let s32 = Spectrum::<f32>::jonswap(2.0, 0.8, 3.3).unwrap();
    let sea32 = SeaSpec::new(s32, 0.0f32)
        .frequencies(50)
        .build(&mut Rng::new(1))
        .unwrap();
    assert!((sea32.significant_height() / 2.0 - 1.0).abs() < 0.05);
    assert!(
        sea32
            .kinematics(1.0, &Vector3::new(0.0, 0.0, 2.0))
            .velocity
            .norm()
            .is_finite()
    );
}

// ---------------------------------------------------------------- linear wave-response model

#[test]
fn magnitude_peaks_at_omega0_with_sigma_squared() {
    let m = WaveResponse::new(0.9, 0.15, 1.7).unwrap();
    assert_relative_eq!(m.magnitude_squared(0.9), 1.7 * 1.7, max_relative = 1e-14);
    for i in 1..2000 {
        let w = 0.002 * i as f64;
        assert!(m.magnitude_squared(w) <= m.magnitude_squared(0.9) * (1.0 + 1e-14));
    }
    // The fit: ω₀ at the spectrum's peak, |h(jω₀)|² = S(ω₀) (the grid contains ω₀).
    let s = jonswap();
    let f = WaveResponse::fit(&s).unwrap();
    assert_eq!(f.omega0(), s.peak_frequency());
    assert_relative_eq!(
        f.magnitude_squared(f.omega0()),
        s.density(s.peak_frequency()).unwrap(),
        max_relative = 1e-12
    );
    // λ is a local least-squares minimum: the cost grows on both sides.
    let cost = |l: f64| {
        let m = WaveResponse::new(f.omega0(), l, f.sigma()).unwrap();
        (0..301)
            .map(|i| {
                let w = 3.75 * 0.7 * i as f64 / 300.0;
                (m.magnitude_squared(w) - s.density(w).unwrap()).powi(2)
            })
            .sum::<f64>()
    };
    assert!(
        cost(f.lambda() * 1.01) > cost(f.lambda()) && cost(f.lambda() * 0.99) > cost(f.lambda())
    );
    // PM (ITTC) fits a broader filter than JONSWAP γ = 3.3 (MSS exLinspec: 0.257 vs 0.102).
    let pm = WaveResponse::fit(&Spectrum::ittc_modal(3.0, 2.0 * PI / 0.7).unwrap()).unwrap();
    assert!(pm.lambda() > 2.0 * f.lambda());
    assert!(WaveResponse::new(0.0, 0.1, 1.0).is_err());
    assert!(WaveResponse::new(1.0, -0.1, 1.0).is_err());
    assert!(WaveResponse::new(1.0, 0.1, f64::NAN).is_err());
}

/// `∫₀^∞ |h|² dω = π λ ω₀ σ²` by quadrature (substitution ω = tan u on [0, π/2)).
#[test]
fn variance_closed_form_matches_quadrature() {
    for &(w0, l, s) in &[
        (0.8, 0.1, 2.0),
        (1.3, 0.4, 0.5),
        (0.5, 1.0, 1.0),
        (0.5, 2.0, 1.0),
    ] {
        let m = WaveResponse::new(w0, l, s).unwrap();
        let n = 400_000;
        let h = (PI / 2.0) / n as f64;
        let mut sum = 0.0;
        for i in 1..n {
            let u = h * i as f64;
            let w = u.tan();
            sum += m.magnitude_squared(w) / u.cos().powi(2);
        }
        // The end u = π/2 (ω = ∞), half weight: the integrand's limit is K².
        sum += 0.5 * m.gain().powi(2);
        assert_relative_eq!(sum * h, m.variance(), max_relative = 1e-6);
        // And P_∞ solves the Lyapunov equation A P + P Aᵀ + π E Eᵀ = 0.
        let (a, e) = m.state_space();
        let p = m.stationary_covariance();
        let r = a * p + p * a.transpose() + e * e.transpose() * PI;
        assert!(r.norm() < 1e-12 * p.norm());
    }
}

#[test]
fn exact_discretisation_against_expm_and_quadrature() {
    for &(w0, l) in &[(0.8, 0.1), (1.2, 1.0), (0.6, 1.7)] {
        let m = WaveResponse::new(w0, l, 1.3).unwrap();
        let (a, e) = m.state_space();
        for &dt in &[0.01, 0.2, 1.5] {
            let phi = m.transition(dt);
            let expm = (a * dt).exp();
            assert!((phi - expm).norm() < 1e-12, "{w0} {l} {dt}");
            // Q_d = ∫₀^Δt e^{Aτ} π E Eᵀ e^{Aᵀτ} dτ by Simpson (2000 intervals).
            let n = 2000;
            let hq = dt / n as f64;
            let mut q = Matrix2::zeros();
            for i in 0..=n {
                let g = m.transition(hq * i as f64) * e;
                let wgt = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                q += g * g.transpose() * (PI * wgt);
            }
            q *= hq / 3.0;
            let d = m.discretize(dt).unwrap();
            assert!(
                (d.noise_covariance() - q).norm() < 1e-9 * q.norm(),
                "{w0} {l} {dt}"
            );
        }
    }
    assert!(
        WaveResponse::new(0.8, 0.1, 1.0)
            .unwrap()
            .discretize(0.0)
            .is_err()
    );
    assert!(
        WaveResponse::new(0.8, 0.1, 1.0)
            .unwrap()
            .discretize(f64::NAN)
            .is_err()
    );
}

/// A long simulated record has the closed-form stationary variance and lag correlation
/// `E[y_{k+1} y_k]/E[y²] = Φ₂₂` (P_∞ diagonal).
#[test]
fn simulated_record_has_the_stationary_statistics() {
    let m = WaveResponse::fit(&jonswap()).unwrap();
    let d = m.discretize(0.5).unwrap();
    let mut rng = Rng::new(21);
    let mut x = d.stationary_state(&mut rng);
    let n = 1_000_000;
    let (mut s2, mut s11, mut prev) = (0.0, 0.0, x.y);
    for _ in 0..n {
        x = d.step(&x, &mut rng);
        s2 += x.y * x.y;
        s11 += x.y * prev;
        prev = x.y;
    }
    let var = s2 / n as f64;
    // Standard error of the variance ≈ σ² √(1/(λω₀T)) ≈ 0.5 %; 3 % is 6σ.
    assert!(
        (var / m.variance() - 1.0).abs() < 0.03,
        "{var} vs {}",
        m.variance()
    );
    let rho = s11 / s2;
    assert!((rho - d.transition()[(1, 1)]).abs() < 0.02, "{rho}");
    // Reproducible record.
    let mut r1 = Rng::new(3);
    let mut r2 = Rng::new(3);
    let (mut x1, mut x2) = (Vector2::zeros(), Vector2::zeros());
    let (mut a, mut b) = ([0.0; 64], [0.0; 64]);
    d.record(&mut x1, &mut r1, &mut a);
    d.record(&mut x2, &mut r2, &mut b);
    assert_eq!(a, b);
}

#[test]
fn wave_frequency_motion_per_dof() {
    let m = WaveResponse::fit(&jonswap()).unwrap();
    let gains = [0.0, 0.5, 1.0, 0.05, 0.0, 0.0];
    let mut wf = WaveFrequencyMotion::uniform(m, gains, 0.5).unwrap();
    let mut rng = Rng::new(9);
    wf.reset_stationary(&mut rng);
    let n = 200_000;
    let mut s2 = [0.0; 6];
    for _ in 0..n {
        let e = wf.step(&mut rng);
        for i in 0..6 {
            s2[i] += e[i] * e[i];
        }
    }
    for i in 0..6 {
        let want = gains[i] * gains[i] * m.variance();
        if want == 0.0 {
            assert_eq!(s2[i], 0.0);
        } else {
            assert!((s2[i] / n as f64 / want - 1.0).abs() < 0.06, "dof {i}");
        }
    }
    // Independent noise per DOF: sway and heave (same model) are uncorrelated.
    let mut wf2 = WaveFrequencyMotion::uniform(m, [0.0, 1.0, 1.0, 0.0, 0.0, 0.0], 0.5).unwrap();
    let (mut c, mut v) = (0.0, 0.0);
    for _ in 0..n {
        let e = wf2.step(&mut rng);
        c += e[1] * e[2];
        v += e[1] * e[1];
    }
    assert!((c / v).abs() < 0.05);
    assert!(WaveFrequencyMotion::uniform(m, [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0], 0.5).is_err());
    assert!(WaveFrequencyMotion::uniform(m, gains, -1.0).is_err());
    wf.reset();
    assert_eq!(wf.eta(), nalgebra::Vector6::zeros());
}
