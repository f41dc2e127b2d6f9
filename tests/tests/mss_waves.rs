//! `marine-core::waves` against MSS reference vectors (tests/reference/mss_waves.json, MSS
//! `LIBRARY/environment` at commit 736a3d1 in GNU Octave 7.3): `waveSpectrum` (all eight
//! types), `torsetSpectrum`, `waveDirectionalSpectrum`, `hs2vw`, `vw2hs`, `encounter`.
//!
//! Every case is compared with a relative tolerance of 1e-12 and an absolute one of 1e-14 times
//! the largest expected element; where the core differs from MSS on purpose (the edge cases;
//! tests/reference/README.md) the documented difference is asserted instead.

use std::f64::consts::PI;

use marine_core::Error;
use marine_core::waves::{
    Spectrum, Spreading, encounter_frequency, significant_height_from_wind,
    wind_speed_from_significant_height,
};
use marine_tests::{cases, list, load_reference, num};
use serde_json::Value;

const G: f64 = 9.81;

fn reference() -> Value {
    load_reference("mss_waves.json")
}

/// `|a − e| ≤ 1e-12 |e| + 1e-14 max|e|` element by element.
fn assert_close(actual: &[f64], expected: &[f64], what: &str) {
    assert_eq!(actual.len(), expected.len(), "{what}: length");
    let scale = expected.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        assert!(
            (a - e).abs() <= 1e-12 * e.abs() + 1e-14 * scale,
            "{what}[{i}]: {a} vs {e} (rel {:e})",
            (a - e).abs() / e.abs()
        );
    }
}

fn spectrum_values(s: &Spectrum, w: &[f64]) -> Vec<f64> {
    w.iter().map(|&w| s.density(w).unwrap()).collect()
}

#[test]
fn wave_spectrum_every_type() {
    let r = reference();
    let mut types = [0usize; 9];
    for (k, c) in cases(&r, "waveSpectrum", 22).iter().enumerate() {
        let args = c["args"].as_array().unwrap();
        let t = args[0].as_i64().unwrap();
        let p = list(&args[1]);
        let w = list(&args[2]);
        assert_eq!(w[0], 0.0, "the grids start at 0 (MSS: 1e-4)");
        let s = Spectrum::from_mss(t, &p, G).unwrap();
        assert_eq!(i64::from(s.kind().mss_type()), t);
        assert_close(
            &spectrum_values(&s, &w),
            &list(&c["out"]),
            &format!("waveSpectrum case {k} type {t} {p:?}"),
        );
        types[t as usize] += 1;
    }
    assert!(
        types[1..].iter().all(|&n| n >= 2),
        "2+ parameter sets per type: {types:?}"
    );
}

#[test]
fn torset_spectrum() {
    let r = reference();
    for c in cases(&r, "torsetSpectrum", 2) {
        let a = c["args"].as_array().unwrap();
        let s = Spectrum::torsethaugen(num(&a[0]), num(&a[1]), G).unwrap();
        assert_close(
            &spectrum_values(&s, &list(&a[2])),
            &list(&c["out"]),
            "torsetSpectrum",
        );
    }
}

/// `trapz(mu, M)` as MSS computes it.
fn trapz(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| 0.5 * (x[1] - x[0]) * (y[0] + y[1]))
        .sum()
}

#[test]
fn wave_directional_spectrum_from_its_random_frequencies_and_directions() {
    let r = reference();
    for c in cases(&r, "waveDirectionalSpectrum", 3) {
        let a = c["args"].as_array().unwrap();
        let name = a[0].as_str().unwrap();
        let p = list(&a[1]);
        let n_freq = a[2].as_u64().unwrap() as f64;
        let omega_max = num(&a[3]);
        let spreading = a[4].as_bool().unwrap();
        let n_dir = a[5].as_u64().unwrap() as f64;
        let out = c["out"].as_array().unwrap();
        let omega = list(&out[1]);
        let mu = list(&out[5]);
        // The spectrum MSS picks for each name (Modified PM: T_z = 0.710 · 2π/ω₀, Fossen 2021 eq. 10.61).
        let s = match name {
            "Modified PM" => Spectrum::ittc_zero_crossing(p[0], 0.710 * 2.0 * PI / p[1]).unwrap(),
            "JONSWAP" => Spectrum::from_mss(7, &p, G).unwrap(),
            _ => Spectrum::torsethaugen(p[0], p[1], G).unwrap(),
        };
        let sv = spectrum_values(&s, &omega);
        assert_close(&sv, &list(&out[3]), &format!("{name}: S"));
        // M(μ) = (2/π) cos² μ renormalised by MSS's trapezoid over its own directions.
        let (m, d_mu) = if spreading {
            let d = Spreading::mss();
            let m: Vec<f64> = mu.iter().map(|&x| d.density(x).unwrap()).collect();
            let norm = trapz(&mu, &m);
            assert!(
                (norm - 1.0).abs() < 0.1 && norm != 1.0,
                "MSS's renormalisation: {norm}"
            );
            (
                m.iter().map(|v| v / norm).collect::<Vec<_>>(),
                PI / (n_dir - 1.0),
            )
        } else {
            (vec![1.0], 1.0)
        };
        assert_close(&m, &list(&out[4]), &format!("{name}: M"));
        let d_omega = omega_max / n_freq;
        let sm: Vec<f64> = sv
            .iter()
            .flat_map(|s| m.iter().map(move |m| s * m))
            .collect();
        let flat =
            |v: &Value| -> Vec<f64> { v.as_array().unwrap().iter().flat_map(list).collect() };
        assert_close(&sm, &flat(&out[0]), &format!("{name}: S_M"));
        let amp: Vec<f64> = sm
            .iter()
            .map(|v| (2.0 * v * d_omega * d_mu).sqrt())
            .collect();
        assert_close(&amp, &flat(&out[2]), &format!("{name}: Amp"));
    }
}

#[test]
fn hs2vw_vw2hs() {
    let r = reference();
    for c in cases(&r, "hs2vw", 4) {
        let v = wind_speed_from_significant_height(num(&c["args"][0]), G).unwrap();
        assert_close(&[v], &[num(&c["out"])], "hs2vw");
    }
    for c in cases(&r, "vw2hs", 4) {
        let h = significant_height_from_wind(num(&c["args"][0]), G).unwrap();
        assert_close(&[h], &[num(&c["out"])], "vw2hs");
    }
}

#[test]
fn encounter_including_following_seas() {
    let r = reference();
    let mut negative = 0;
    for c in cases(&r, "encounter", 15) {
        let a = c["args"].as_array().unwrap();
        let (chi, u) = (num(&a[0]), num(&a[1]));
        let we: Vec<f64> = list(&a[2])
            .iter()
            .map(|&w| encounter_frequency(w, u, chi, G).unwrap())
            .collect();
        let expected = list(&c["out"]);
        negative += expected.iter().filter(|v| **v < 0.0).count();
        assert_close(&we, &expected, &format!("encounter chi {chi} U {u}"));
    }
    assert!(
        negative > 10,
        "the cases include overtaken waves (ω_e < 0): {negative}"
    );
}

#[test]
fn edge_cases_and_documented_departures() {
    let r = reference();
    let e = &r["edge_cases"]["waveSpectrum"];
    // Unknown type: an error in both.
    assert!(e[0]["error"].as_str().unwrap().contains("spectrumType"));
    assert!(matches!(
        Spectrum::from_mss(9, &[1.0, 1.0], G),
        Err(Error::UnknownName {
            name: "spectrumType",
            ..
        })
    ));
    // A negative frequency: MSS returns −S(|ω|); here an error naming "w".
    let mss = list(&e[1]["out"]);
    assert_eq!(mss[0], -mss[1]);
    let s = Spectrum::from_mss(3, &[3.0, 9.0], G).unwrap();
    assert!(matches!(
        s.density(-0.5),
        Err(Error::OutOfRange { name: "w", .. })
    ));
    assert_close(
        &spectrum_values(&s, &[0.5, 1.0]),
        &mss[1..],
        "ITTC T0 at 0.5, 1",
    );
    // γ outside [1, 7]: DNV's γ, as MSS.
    let s = Spectrum::from_mss(7, &[3.0, 0.7, 9.0], G).unwrap();
    assert_close(
        &spectrum_values(&s, &[0.5, 0.7, 1.0]),
        &list(&e[2]["out"]),
        "JONSWAP gamma = 9",
    );
    // Torsethaugen with H_s = 0: MSS returns zeros, here an error naming "Hs".
    assert_eq!(
        list(&r["edge_cases"]["torsetSpectrum"][0]["out"]),
        vec![0.0; 3]
    );
    assert!(matches!(
        Spectrum::torsethaugen(0.0, 0.7, G),
        Err(Error::OutOfRange { name: "Hs", .. })
    ));
}
