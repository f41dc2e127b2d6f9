"""marine_dynamics.waves and the MSS names of LIBRARY/environment.

Against the MSS reference vectors (tests/reference/mss_waves.json), the independent wavespectra
package (tests/reference/wavespectra_waves.json, made by tests/reference/make_wavespectra.py),
and physical identities; errors name the argument.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from conftest import load_reference

from marine_dynamics import MarineError, mss, waves
from marine_dynamics.mss import environment as mss_env
from marine_dynamics.waves import WaveSpectrum

MSS = load_reference("mss_waves.json")
WS = load_reference("wavespectra_waves.json")
TWO_PI = 2.0 * math.pi


def close(actual: np.ndarray, expected: np.ndarray, rtol: float = 1e-12) -> None:
    expected = np.asarray(expected, dtype=float)
    scale = float(np.max(np.abs(expected))) if expected.size else 0.0
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=1e-14 * scale)


# ---- MSS reference vectors through the MSS-name layer ----------------------------------------


@pytest.mark.parametrize("case", MSS["cases"]["waveSpectrum"], ids=lambda c: f"type{c['args'][0]}")
def test_wave_spectrum_matches_mss(case: dict) -> None:
    t, p, w, plot = case["args"]
    warns = t == 7 and p[2] != 0 and not 1 <= p[2] <= 7  # MSS prints a warning there too
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        close(mss.waveSpectrum(t, p, np.array(w), plot), case["out"])
    assert [issubclass(c.category, UserWarning) for c in caught] == ([True] if warns else [])
    # The native API gives the same numbers (the MSS layer is a thin adapter).
    s = WaveSpectrum.from_mss(t, p)
    w_mss = np.array(w)
    w_mss[0] = 1e-4
    np.testing.assert_array_equal(s.density(w_mss), s.density(w))


def test_torset_spectrum_matches_mss() -> None:
    for case in MSS["cases"]["torsetSpectrum"]:
        hs, w0, w = case["args"]
        close(mss.torsetSpectrum(hs, w0, w), case["out"])
        close(WaveSpectrum.torsethaugen(hs, w0).density(w), case["out"])


def test_wave_directional_spectrum_matches_mss_at_its_random_samples() -> None:
    for case in MSS["cases"]["waveDirectionalSpectrum"]:
        name, p, n, omega_max, spreading, n_dir = case["args"]
        s_m, omega_, amp_, s_, m_, mu = case["out"]
        omega_ = np.array(omega_)
        if spreading:
            mu_arr = np.array(mu)
            d_mu = math.pi / (n_dir - 1)
        else:
            mu_arr, d_mu = None, 1.0
        sm, amp, s, m = mss_env._directional_at(
            name, np.array(p, float), omega_, mu_arr, omega_max / n, d_mu
        )
        close(s, s_)
        close(np.atleast_1d(m), np.atleast_1d(m_))
        close(sm, np.array(s_m).reshape(sm.shape))
        close(amp, np.array(amp_).reshape(amp.shape))


def test_wave_directional_spectrum_random_layout() -> None:
    s_m, omega_, amp_, s_, m_, mu = mss.waveDirectionalSpectrum(
        "JONSWAP", [3, 0.7, 3.3], 120, 3.0, True, 16, rng=7
    )
    assert s_m.shape == (120, 16) and amp_.shape == (120, 16) and s_.shape == (120,)
    assert np.all(np.abs(omega_ - (np.arange(120) + 0.5) * 0.025) <= 0.0125)
    assert np.all(np.abs(mu) <= math.pi / 2)
    assert abs(float(np.sum(np.diff(mu) * (m_[1:] + m_[:-1]) / 2)) - 1.0) < 1e-12
    # Same seed, same realisation.
    again = mss.waveDirectionalSpectrum("JONSWAP", [3, 0.7, 3.3], 120, 3.0, True, 16, rng=7)
    np.testing.assert_array_equal(again[1], omega_)
    s_m1, _, _, _, m1, mu1 = mss.waveDirectionalSpectrum("Modified PM", [3, 0.7], 100, 4.0)
    assert s_m1.shape == (100, 1) and m1 == 1.0 and mu1 == 0.0
    with pytest.raises(MarineError, match="spectrumType"):
        mss.waveDirectionalSpectrum("Bretschneider", [3, 0.7], 100, 4.0)
    with pytest.raises(MarineError, match="gamma"):
        mss.waveDirectionalSpectrum("JONSWAP", [3, 0.7], 100, 4.0)
    with pytest.raises(MarineError, match="recommended"):
        mss.waveDirectionalSpectrum("JONSWAP", [9, 0.7, 3.3], 100, 4.0)


def test_hs2vw_vw2hs_encounter_match_mss() -> None:
    for c in MSS["cases"]["hs2vw"]:
        close(mss.hs2vw(c["args"][0]), c["out"])
    for c in MSS["cases"]["vw2hs"]:
        close(mss.vw2hs(c["args"][0]), c["out"])
    for c in MSS["cases"]["encounter"]:
        chi, u, om = c["args"]
        close(mss.encounter(chi, u, np.array(om)), c["out"])
    # Vectorised where MSS is scalar-only (vw2hs squares with ^).
    v = np.array([5.0, 10.0, 20.0])
    np.testing.assert_array_equal(mss.vw2hs(v), [mss.vw2hs(x) for x in v])
    assert isinstance(mss.hs2vw(2.0), float)


def test_mss_edge_cases_and_departures() -> None:
    e = MSS["edge_cases"]
    with pytest.raises(MarineError, match="spectrumType"):
        mss.waveSpectrum(9, [1, 1], [0.5, 1])
    with pytest.raises(MarineError, match=r"omega\[0\]: w must be >= 0"):
        mss.waveSpectrum(3, [3, 9], [-0.5, 0.5, 1])
    with pytest.warns(UserWarning, match="DNV"):
        s = mss.waveSpectrum(7, [3, 0.7, 9], [0.5, 0.7, 1])
    close(s, e["waveSpectrum"][2]["out"])
    np.testing.assert_array_equal(mss.torsetSpectrum(0, 0.7, [0.5, 1, 1.5]), [0, 0, 0])
    with pytest.raises(MarineError, match="Hs must be > 0"):
        mss.torsetSpectrum(-1, 0.7, [0.5, 1])
    with pytest.raises(MarineError, match="PlotFlag"):
        mss.waveSpectrum(3, [3, 9], [0.5], 1)
    with pytest.raises(MarineError, match="Parameter must have length 2"):
        mss.waveSpectrum(3, [3], [0.5])


# ---- wavespectra (independent; Hz, scipy's g) -------------------------------------------------


def test_pierson_moskowitz_matches_wavespectra() -> None:
    g = WS["source"]["g"]
    for c in WS["cases"]["pierson_moskowitz"]:
        wp = TWO_PI * c["fp"]
        # E(f) = alpha g^2 (2 pi)^-4 f^-5 exp(-5/4 (f/fp)^-4) is Bretschneider with
        # A = alpha g^2, B = (5/4) wp^4 in S(w) = E(f) / (2 pi).
        s = WaveSpectrum.bretschneider(c["alpha"] * g * g, 1.25 * wp**4)
        f = np.array(c["freq"])
        close(TWO_PI * s.density(TWO_PI * f), c["out"], rtol=1e-12)
        st = c["stats"]
        assert s.significant_height() == pytest.approx(st["hs"], rel=2e-4)
        assert s.mean_period() == pytest.approx(st["tm01"], rel=2e-4)
        assert s.peak_period == pytest.approx(st["tp"], rel=2e-3)


def test_jonswap_shape_matches_wavespectra_and_normalisation_is_dnvs() -> None:
    g = WS["source"]["g"]
    for c in WS["cases"]["jonswap"]:
        wp, gamma = TWO_PI * c["fp"], c["gamma"]
        # alpha g^2 w^-5 ... = A_gamma (5/16) Hs^2 wp^4 w^-5 ...: the Hs of that alpha.
        a_gamma = 1.0 - 0.287 * math.log(gamma)
        hs = math.sqrt(16.0 * c["alpha"] * g * g / (5.0 * a_gamma * wp**4))
        s = WaveSpectrum.jonswap(hs, wp, gamma)
        f = np.array(c["freq"])
        close(TWO_PI * s.density(TWO_PI * f), c["out"], rtol=1e-12)
        assert s.mean_period() == pytest.approx(c["stats"]["tm01"], rel=2e-4)
    for c in WS["cases"]["jonswap_hs"]:
        # wavespectra rescales numerically to 4 sqrt(m0) = Hs; DNV's A_gamma is approximate:
        # the ratio is constant over frequency and equals our m0 / (Hs^2/16).
        s = WaveSpectrum.jonswap(c["hs"], TWO_PI * c["fp"], c["gamma"])
        f = np.array(c["freq"])
        e = np.array(c["out"])
        keep = e > 1e-200  # both underflow to 0 at the lowest frequencies
        assert keep.sum() > 150
        ratio = TWO_PI * s.density(TWO_PI * f[keep]) / e[keep]
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-12)
        m0_ratio = s.moment(0) / (c["hs"] ** 2 / 16.0)
        assert ratio[0] == pytest.approx(m0_ratio, rel=5e-4)
        assert abs(ratio[0] - 1.0) < (0.02 if c["gamma"] > 5 else 0.005)


def test_cos_2s_matches_wavespectra_cartwright() -> None:
    for c in WS["cases"]["cartwright"]:
        mu = np.deg2rad(np.array(c["dir"]))
        close(waves.spreading(mu, "cos_2s", c["s"]), c["out"], rtol=1e-9)


# ---- API, vectorisation, identities, errors ---------------------------------------------------


def test_density_keeps_the_shape_and_matches_elementwise_calls() -> None:
    s = WaveSpectrum.torsethaugen(3.0, 0.7)
    w = np.linspace(0.0, 3.0, 24).reshape(2, 3, 4)
    d = s.density(w)
    assert d.shape == (2, 3, 4) and d.dtype == np.float64
    np.testing.assert_array_equal(d.ravel(), [s.density(x)[()] for x in w.ravel()])
    assert s.density(0.0).shape == () and s.density(0.0)[()] == 0.0
    assert s.density([]).shape == (0,)
    assert s.kind == "torsethaugen" and s.mss_type == 8
    assert "torsethaugen" in repr(s)


def test_moments_give_back_hs_and_periods() -> None:
    assert WaveSpectrum.jonswap(4.0, 0.6, 1.0).significant_height() == pytest.approx(4.0, rel=1e-12)
    assert WaveSpectrum.ittc_mean(3.0, 7.0).mean_period() == pytest.approx(7.0, rel=1e-4)
    assert WaveSpectrum.ittc_zero_crossing(3.0, 7.0).zero_crossing_period() == pytest.approx(
        7.0, rel=1e-3
    )
    assert WaveSpectrum.ittc_modal(3.0, 9.0).peak_period == pytest.approx(9.0, rel=2e-4)
    s = WaveSpectrum.jonswap_dnv(4.0, 0.8)
    assert s.density(0.8)[()] == pytest.approx(
        WaveSpectrum.jonswap(4.0, 0.8, waves.dnv_peak_enhancement(4.0, 0.8)).density(0.8)[()]
    )
    with pytest.raises(MarineError, match="k"):
        s.moment(4)


def test_encounter_and_its_inverse() -> None:
    w = np.linspace(0.1, 2.0, 20)
    head = waves.encounter_frequency(w, 5.0, math.pi)
    follow = waves.encounter_frequency(w, 5.0, 0.0)
    assert np.all(head > w) and np.all(follow < w)
    assert waves.encounter_frequency(9.81 / 5.0, 5.0, 0.0)[()] == pytest.approx(0.0, abs=1e-14)
    roots = waves.wave_frequencies(0.3, 5.0, 0.0)
    assert roots.shape == (3,)
    np.testing.assert_allclose(np.abs(waves.encounter_frequency(roots, 5.0, 0.0)), 0.3, rtol=1e-12)
    assert waves.wave_frequencies(0.3, 5.0, math.pi).shape == (1,)


def test_directional_density_is_the_outer_product() -> None:
    s = WaveSpectrum.jonswap(2.5, 0.8, 3.3)
    w, mu = np.linspace(0.3, 2.0, 5), np.linspace(-1.0, 1.0, 7)
    sd = waves.directional_density(s, w, mu, mu0=0.2)
    np.testing.assert_allclose(
        sd, np.outer(s.density(w), 2 / math.pi * np.cos(mu - 0.2) ** 2), rtol=1e-13
    )
    d = waves.spreading(np.linspace(-math.pi, math.pi, 20001), "cos_2s", 7.5)
    assert float(np.trapezoid(d, dx=2 * math.pi / 20000)) == pytest.approx(1.0, rel=1e-7)


def test_wind_formulas_are_inverse() -> None:
    v = np.array([0.0, 5.0, 12.5])
    np.testing.assert_allclose(
        waves.wind_speed_from_significant_height(waves.significant_height_from_wind(v)), v
    )


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: WaveSpectrum.jonswap(-1.0, 0.7), "Hs must be > 0"),
        (lambda: WaveSpectrum.jonswap(1.0, 0.7, 9.0), "gamma must be in"),
        (lambda: WaveSpectrum.jonswap(float("nan"), 0.7), "hs must be finite"),
        (lambda: WaveSpectrum.ittc_modal(1.0, 0.0), "T0 must be > 0"),
        (lambda: WaveSpectrum.from_mss(0, [1, 2]), "spectrumType"),
        (lambda: WaveSpectrum.from_mss(7, [1, 2]), "Parameter must have length 3"),
        (lambda: WaveSpectrum.from_mss(3, [[1, 2]]), "1-D"),
        (lambda: WaveSpectrum.jonswap(1.0, 0.7).density([0.5, float("nan")]), r"omega\[1\]"),
        (
            lambda: WaveSpectrum.jonswap(1.0, 0.7).density([0.5, -1.0]),
            r"omega\[1\]: w must be >= 0",
        ),
        (lambda: waves.spreading([0.1], "cos3", 2.0), "kind"),
        (lambda: waves.spreading([0.1], "cos_n", -2.0), "exponent"),
        (lambda: waves.encounter_frequency([1.0], float("inf"), 0.0), "speed"),
        (lambda: waves.encounter_frequency([-1.0], 1.0, 0.0), r"omega\[0\]"),
        (lambda: waves.wave_frequencies(0.0, 1.0, 0.0), "Omega_e must be > 0"),
        (lambda: waves.significant_height_from_wind(-1.0), "wind_speed"),
        (lambda: waves.wind_speed_from_significant_height([1.0, -2.0]), r"hs\[1\]"),
        (lambda: waves.dnv_peak_enhancement(0.0, 1.0), "hs and omega0"),
        (
            lambda: waves.directional_density(
                WaveSpectrum.jonswap(1.0, 0.7), [1.0], [0.0], mu0=float("nan")
            ),
            "mu0",
        ),
    ],
)
def test_errors_name_the_argument(call, match: str) -> None:
    with pytest.raises(MarineError, match=match):
        call()
