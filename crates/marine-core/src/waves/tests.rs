//! Physical identities of the spectra: moments give back `H_s` and the periods, JONSWAP with
//! `γ = 1` is Bretschneider, the peaks are where they should be.

use super::*;
use crate::Error;
use approx::assert_relative_eq;
use core::f64::consts::PI;

const G: f64 = 9.81;

/// `∫ ωᵏ S dω` by the trapezoid rule in `ln ω` over `[10⁻³, 10³] ω₀` (100 000 points), plus
/// the power-law tail `Σ K ω_pᴺ W^(k+1−N)/(N − 1 − k)` beyond `W = 10³ ω₀` (where
/// `S = Σ K (ω/ω_p)^(−N) (1 − (N/M)(ω/ω_p)^(−M))` to second order).
fn brute_moment(s: &Spectrum, k: i32) -> f64 {
    let n = 100_000;
    let (lo, hi) = ((1e-3f64).ln(), (1e3f64).ln());
    let h = (hi - lo) / n as f64;
    let w0 = s.peak_frequency();
    let body = (0..=n)
        .map(|i| {
            let w = w0 * (lo + h * i as f64).exp();
            let v = w.powi(k + 1) * s.density(w).unwrap();
            if i == 0 || i == n { 0.5 * v } else { v }
        })
        .sum::<f64>()
        * h;
    let top = w0 * 1e3;
    let kk = f64::from(k);
    // S ≈ K x^(−N) (1 − (N/M) x^(−M)) there: the power law and its first correction.
    let tail: f64 = s
        .peaks()
        .map(|p| {
            let c = p.n / p.m;
            p.scale * p.omega_p.powf(p.n) * top.powf(kk + 1.0 - p.n) / (p.n - 1.0 - kk)
                - p.scale * c * p.omega_p.powf(p.n + p.m) * top.powf(kk + 1.0 - p.n - p.m)
                    / (p.n + p.m - 1.0 - kk)
        })
        .sum();
    body + tail
}

fn m0_ratio(s: &Spectrum, hs: f64) -> f64 {
    s.moment(0).unwrap() / (hs * hs / 16.0)
}

#[test]
fn ittc_moments_give_back_hs_and_their_period_to_the_rounding_of_the_constants() {
    for hs in [0.5, 2.0, 6.0, 14.0] {
        for t in [4.0, 8.0, 15.0] {
            // The rounded constants of Lloyd (1998): m₀ = Hs²/16.008, /15.977, /16.098.
            let a = Spectrum::ittc_modal(hs, t).unwrap();
            assert_relative_eq!(
                m0_ratio(&a, hs),
                16.0 * 487.0 / (4.0 * 1949.0),
                max_relative = 1e-13
            );
            assert!((m0_ratio(&a, hs) - 1.0).abs() < 7e-4);
            assert!((a.peak_period() / t - 1.0).abs() < 2e-4, "T0");
            let b = Spectrum::ittc_mean(hs, t).unwrap();
            assert!((m0_ratio(&b, hs) - 1.0).abs() < 1.5e-3);
            assert!((b.mean_period().unwrap() / t - 1.0).abs() < 1e-4, "T1");
            let c = Spectrum::ittc_zero_crossing(hs, t).unwrap();
            assert!((m0_ratio(&c, hs) - 1.0).abs() < 7e-3);
            assert!(
                (c.zero_crossing_period().unwrap() / t - 1.0).abs() < 1e-3,
                "Tz"
            );
            for s in [a, b, c] {
                assert_relative_eq!(s.significant_height().unwrap(), hs, max_relative = 3.5e-3);
            }
        }
    }
}

#[test]
fn jonswap_m0_is_hs_squared_over_16_within_dnv_normalisation() {
    // DNV's A_γ = 1 − 0.287 ln γ is approximate: measured |m₀/(H_s²/16) − 1| ≤ 0.25 % for γ ≤ 5,
    // 1.8 % at γ = 7 (the limits asserted are a little wider).
    for hs in [1.0, 4.0, 12.0] {
        for w0 in [0.4, 0.7, 1.2] {
            for (gamma, tol) in [
                (1.0, 1e-13),
                (2.0, 4e-3),
                (3.3, 4e-3),
                (5.0, 4e-3),
                (7.0, 2e-2),
            ] {
                let s = Spectrum::jonswap(hs, w0, gamma).unwrap();
                assert!(
                    (m0_ratio(&s, hs) - 1.0).abs() < tol,
                    "gamma {gamma}: {}",
                    m0_ratio(&s, hs)
                );
                assert_relative_eq!(
                    s.moment(0).unwrap(),
                    brute_moment(&s, 0),
                    max_relative = 1e-8
                );
            }
        }
    }
}

#[test]
fn torsethaugen_m0_is_hs_squared_over_16_within_its_approximate_normalisation() {
    let mut worst: f64 = 0.0;
    for hs in [0.5, 1.0, 2.5, 5.0, 9.0, 14.0] {
        for tp in [3.0, 5.0, 8.0, 11.0, 15.0, 20.0] {
            let Ok(s) = Spectrum::torsethaugen(hs, 2.0 * PI / tp, G) else {
                continue;
            };
            let r = m0_ratio(&s, hs);
            worst = worst.max((r - 1.0).abs());
            for k in 0..=2 {
                let (a, b) = (s.moment(k).unwrap(), brute_moment(&s, k));
                assert!(
                    (a / b - 1.0).abs() < 1e-6,
                    "Hs {hs} Tp {tp} k {k}: {a} vs {b} {:?}",
                    s.peaks().collect::<Vec<_>>()
                );
            }
            assert!(
                s.moment(3).is_err() || hs > 1.95,
                "m3 diverges for N = 0.5√Hs + 3.2 ≤ 4"
            );
        }
    }
    std::println!("Torsethaugen worst m0 error {worst}");
    assert!(worst < 0.05, "worst m0 error {worst}");
}

#[test]
fn jonswap_with_gamma_one_is_the_bretschneider_spectrum_of_the_same_hs_and_peak() {
    for (hs, w0) in [(2.0f64, 0.6f64), (5.5, 0.9), (0.3, 2.0)] {
        let j = Spectrum::jonswap(hs, w0, 1.0).unwrap();
        let b =
            Spectrum::bretschneider(5.0 / 16.0 * hs * hs * w0.powi(4), 1.25 * w0.powi(4)).unwrap();
        let tz = 2.0 * PI / w0 * 0.710;
        let ittc = Spectrum::ittc_zero_crossing(hs, tz).unwrap();
        for i in 1..200 {
            let w = 0.02 * i as f64;
            assert_relative_eq!(
                j.density(w).unwrap(),
                b.density(w).unwrap(),
                max_relative = 1e-12,
                epsilon = 1e-300
            );
            // The ITTC T_z form with T_z = 0.710 T₀ (Fossen 2021, eq. 10.61) is the same shape
            // up to its rounded constants.
            assert_relative_eq!(
                j.density(w).unwrap(),
                ittc.density(w).unwrap(),
                max_relative = 1e-2,
                epsilon = 1e-12
            );
        }
        for k in 0..=3 {
            assert_relative_eq!(
                j.moment(k).unwrap(),
                b.moment(k).unwrap(),
                max_relative = 1e-12
            );
        }
    }
}

#[test]
fn bretschneider_closed_form_moments() {
    // m_k = (A/4) B^((k−4)/4) Γ((4 − k)/4).
    let (a, b) = (0.78f64, 0.31f64);
    let s = Spectrum::bretschneider(a, b).unwrap();
    let gammas = [1.0, 1.225_416_702_465_178, PI.sqrt(), 3.625_609_908_221_908];
    for (k, g) in gammas.iter().enumerate() {
        let exact = a / 4.0 * b.powf((k as f64 - 4.0) / 4.0) * g;
        assert_relative_eq!(s.moment(k as i32).unwrap(), exact, max_relative = 1e-13);
        assert_relative_eq!(
            s.moment(k as i32).unwrap(),
            brute_moment(&s, k as i32),
            max_relative = 1e-6
        );
    }
    assert!(matches!(
        s.moment(4),
        Err(Error::OutOfRange { name: "k", .. })
    ));
}

#[test]
fn single_peaked_spectra_peak_at_their_peak_frequency() {
    let spectra = [
        Spectrum::bretschneider(1.0, 0.4).unwrap(),
        Spectrum::pierson_moskowitz(12.0, G).unwrap(),
        Spectrum::ittc_modal(3.0, 9.0).unwrap(),
        Spectrum::jonswap_fetch(15.0, 100e3, G).unwrap(),
        Spectrum::jonswap(3.0, 0.7, 3.3).unwrap(),
        Spectrum::jonswap_dnv(6.0, 0.8).unwrap(),
    ];
    for s in spectra {
        let wp = s.peak_frequency();
        let top = s.density(wp).unwrap();
        for d in [1e-4, 1e-3, 1e-2, 0.1] {
            assert!(
                s.density(wp * (1.0 + d)).unwrap() < top
                    && s.density(wp * (1.0 - d)).unwrap() < top
            );
        }
        assert_relative_eq!(s.peak_period(), 2.0 * PI / wp);
    }
    // Torsethaugen: the maximum of the sum is near ω₀.
    for (hs, tp) in [(3.0, 6.0), (3.0, 14.0), (8.0, 10.0)] {
        let s = Spectrum::torsethaugen(hs, 2.0 * PI / tp, G).unwrap();
        let w_max = (1..4000)
            .map(|i| 1e-3 * i as f64)
            .max_by(|a, b| s.density(*a).unwrap().total_cmp(&s.density(*b).unwrap()))
            .unwrap();
        assert!(
            (w_max / s.peak_frequency() - 1.0).abs() < 0.03,
            "Hs {hs} Tp {tp}: {w_max}"
        );
    }
}

#[test]
fn pierson_moskowitz_height_is_the_wind_formula() {
    for v in [5.0, 10.0, 20.0] {
        let s = Spectrum::pierson_moskowitz(v, G).unwrap();
        // H_s = 2√(A/B) = 2 √(8.1e-3/0.74) V²/g = 0.2092 V²/g.
        assert_relative_eq!(
            s.significant_height().unwrap(),
            2.0 * (8.1e-3f64 / 0.74).sqrt() * v * v / G,
            max_relative = 1e-13
        );
        let hs = significant_height_from_wind(v, G).unwrap();
        assert_relative_eq!(s.significant_height().unwrap(), hs, max_relative = 5e-3);
    }
}

#[test]
fn dnv_gamma_formula_and_mss_dispatch() {
    assert_eq!(dnv_peak_enhancement(4.0, 2.0 * PI / 6.0), 5.0); // κ = 3
    assert_eq!(dnv_peak_enhancement(1.0, 2.0 * PI / 6.0), 1.0); // κ = 6
    assert_relative_eq!(
        dnv_peak_enhancement(4.0, 2.0 * PI / 8.0),
        (5.75f64 - 1.15 * 4.0).exp()
    );
    let a = Spectrum::from_mss(7, &[4.0, 0.8, 0.0], G).unwrap();
    assert_eq!(a, Spectrum::jonswap_dnv(4.0, 0.8).unwrap());
    assert_eq!(Spectrum::from_mss(7, &[4.0, 0.8, 9.0], G).unwrap(), a);
    assert_eq!(
        Spectrum::from_mss(7, &[4.0, 0.8, 3.3], G).unwrap(),
        Spectrum::jonswap(4.0, 0.8, 3.3).unwrap()
    );
    assert_eq!(
        Spectrum::from_mss(2, &[10.0], G).unwrap().kind().mss_type(),
        2
    );
    assert!(matches!(
        Spectrum::from_mss(9, &[1.0, 1.0], G),
        Err(Error::UnknownName {
            name: "spectrumType",
            ..
        })
    ));
    assert!(matches!(
        Spectrum::from_mss(3, &[1.0], G),
        Err(Error::Shape {
            name: "Parameter",
            expected: 2,
            got: 1
        })
    ));
    assert!(matches!(
        Spectrum::from_mss(3, &[-1.0, 8.0], G),
        Err(Error::OutOfRange { name: "Hs", .. })
    ));
    assert!(matches!(
        Spectrum::from_mss(7, &[1.0, 0.5, f64::NAN], G),
        Err(Error::NonFinite { name: "gamma" })
    ));
    assert!(matches!(
        Spectrum::jonswap(1.0, 0.5, 0.5),
        Err(Error::OutOfRange { name: "gamma", .. })
    ));
}

#[test]
fn density_rejects_bad_frequencies_and_is_zero_at_zero() {
    let s = Spectrum::torsethaugen(3.0, 0.7, G).unwrap();
    assert_eq!(s.density(0.0).unwrap(), 0.0);
    assert!(matches!(
        s.density(-0.1),
        Err(Error::OutOfRange { name: "w", .. })
    ));
    assert!(matches!(
        s.density(f64::NAN),
        Err(Error::NonFinite { name: "w" })
    ));
    assert_eq!(s.peaks().count(), 2);
}

#[test]
fn spectra_work_in_f32() {
    let s = Spectrum::<f32>::jonswap(3.0, 0.7, 3.3).unwrap();
    let d = Spectrum::<f64>::jonswap(3.0, 0.7, 3.3).unwrap();
    assert_relative_eq!(
        s.density(0.8).unwrap() as f64,
        d.density(0.8).unwrap(),
        max_relative = 1e-5
    );
    let t = Spectrum::<f32>::torsethaugen(3.0, 0.5, 9.81).unwrap();
    assert!((t.significant_height().unwrap() / 3.0 - 1.0).abs() < 0.05);
}
