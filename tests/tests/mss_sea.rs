//! `marine-core::waves::WaveResponse::fit` against MSS `mssExamples/exLinspec.m`'s least-squares
//! fit of Fossen's linear wave-response model (tests/reference/mss_sea_response.json: MSS
//! `waveSpectrum` run in GNU Octave 7.3, the same objective minimised by `fminbnd` because
//! Octave has no `lsqcurvefit`). Published comparison: Fossen (2021, §10.2.4) quotes λ ≈ 0.1 for
//! a JONSWAP sea; MSS's fit gives 0.1017 for γ = 3.3.

use marine_core::waves::{Spectrum, WaveResponse};
use marine_tests::{list, load_reference, num};

#[test]
fn fitted_lambda_and_sigma_match_mss_exlinspec() {
    let r = load_reference("mss_sea_response.json");
    let all = r["cases"].as_array().unwrap();
    assert_eq!(all.len(), 3);
    for c in all {
        let args = c["args"].as_array().unwrap();
        let t = args[0].as_i64().unwrap();
        let p = list(&args[1]);
        let s = Spectrum::from_mss(t, &p, 9.81).unwrap();
        // exLinspec: ω₀ = 0.8 rad/s (the parameter), grid 0:0.01:3.
        let m = WaveResponse::fit_with(&s, 0.8, 3.0).unwrap();
        let (lambda, sigma) = (num(&c["lambda"]), num(&c["sigma"]));
        let name = c["name"].as_str().unwrap();
        // σ = √(max S) on the same grid: the spectra agree with MSS to 1e-12 (mss_waves.rs).
        assert!(
            (m.sigma() / sigma - 1.0).abs() < 1e-11,
            "{name}: sigma {} vs {sigma}",
            m.sigma()
        );
        // λ: both minimise the same smooth objective; 1e-7 relative is the optimisers' tolerance.
        assert!(
            (m.lambda() / lambda - 1.0).abs() < 1e-7,
            "{name}: lambda {} vs {lambda}",
            m.lambda()
        );
        println!("{name}: lambda = {:.6} (MSS {lambda:.6})", m.lambda());
    }
}
