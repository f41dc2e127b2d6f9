"""marine_dynamics.waves.Sea, WaveResponse and wave_frequency_motion (issue 15 item 2).

Independent routes: the spectrum's own moments (H_s), scipy.signal.welch with the chi-square
band of the number of averaged segments, the dispersion relation and e^{-kz} decay, the
closed-form directional moments of the spreading functions, MSS exLinspec's fitted lambda
(tests/reference/mss_sea_response.json, Octave), the closed-form variance of the 2nd-order
filter; errors name the argument.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import load_reference
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import signal, stats

from marine_dynamics import MarineError
from marine_dynamics.waves import Sea, WaveResponse, WaveSpectrum, wave_frequency_motion

G = 9.81
JONSWAP = (7, [3.0, 0.7, 3.3])
ITTC = (3, [2.5, 9.0])


def test_same_seed_same_sea_and_different_seed_different() -> None:
    t = np.linspace(0.0, 600.0, 1201)
    a = Sea(*JONSWAP, seed=4, spreading="cos_2s", exponent=3.0).elevation(t, 5.0, 2.0)
    b = Sea(*JONSWAP, seed=4, spreading="cos_2s", exponent=3.0).elevation(t, 5.0, 2.0)
    c = Sea(*JONSWAP, seed=5, spreading="cos_2s", exponent=3.0).elevation(t, 5.0, 2.0)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)
    # Vectorised over any shape.
    assert Sea(*JONSWAP).elevation(t[:1200].reshape(3, 400)).shape == (3, 400)


@pytest.mark.parametrize("spec", [JONSWAP, ITTC, (8, [4.0, 0.6])])
def test_long_record_has_the_spectrum_significant_height(spec) -> None:
    hs = WaveSpectrum.from_mss(*spec).significant_height()
    sea = Sea(*spec, frequencies=300, seed=11)
    z = sea.elevation(np.arange(0.0, 40_000.0, 0.5))
    assert abs(4.0 * z.std() / hs - 1.0) < 0.03


# Segments long enough that the Hann window's leakage on the steep low-frequency flank stays
# below the band (with 128 s segments it lifts the ITTC estimate at S = 1 % of the peak 2x).
@pytest.mark.parametrize("spec,nperseg", [(ITTC, 1024), (JONSWAP, 512)])
def test_welch_spectrum_inside_the_chi_square_band(spec, nperseg) -> None:
    """Welch (Hann, no overlap: K independent segments) ~ S chi2(2K)/(2K) per bin."""
    s = WaveSpectrum.from_mss(*spec)
    dt = 0.5
    n = 2**17
    sea = Sea(*spec, frequencies=4000, seed=2)
    z = sea.elevation(np.arange(n) * dt)
    f, p = signal.welch(z, fs=1.0 / dt, window="hann", nperseg=nperseg, noverlap=0)
    omega = 2.0 * math.pi * f
    s_est = p / (2.0 * math.pi)  # m^2/Hz -> m^2 s/rad
    k = n // nperseg
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], 2 * k) / (2 * k)
    s_true = s.density(omega)
    lo_w, hi_w = sea.omega_range
    use = (s_true > 0.01 * s_true.max()) & (omega > lo_w) & (omega < hi_w)
    ratio = s_est[use] / s_true[use]
    assert use.sum() > 20
    inside = np.mean((ratio > lo) & (ratio < hi))
    assert inside >= 0.95, (inside, ratio.min(), ratio.max(), lo, hi)


def test_kinematics_dispersion_and_deep_water_decay() -> None:
    for depth in (10.0, math.inf):
        sea = Sea(*JONSWAP, frequencies=40, depth=depth, seed=1)
        _, w, k, _, _ = sea.components.T
        th = np.tanh(k * depth) if math.isfinite(depth) else 1.0
        np.testing.assert_allclose(w**2, G * k * th, rtol=1e-13)
    # One harmonic at a time (omega_range narrow, 1 component): |v(z)| = |v(0)| e^{-kz}.
    one = Sea(*JONSWAP, frequencies=1, omega_range=(0.69, 0.71), seed=3)
    k = one.components[0, 2]
    t = np.linspace(0.0, 20.0, 7)
    v0 = np.linalg.norm(one.kinematics(t, [1.0, 2.0, 0.0]).velocity, axis=1)
    for z in (1.0, 4.0, 15.0):
        kz = one.kinematics(t, [1.0, 2.0, z])
        np.testing.assert_allclose(
            np.linalg.norm(kz.velocity, axis=1), v0 * math.exp(-k * z), rtol=1e-12
        )
    kin = Sea(*JONSWAP).kinematics(t, [0.0, 0.0, 3.0])
    assert kin.velocity.shape == (7, 3) and kin.acceleration.shape == (7, 3)
    assert kin.elevation.shape == (7,) and kin.dynamic_pressure.shape == (7,)
    np.testing.assert_array_equal(kin.elevation, Sea(*JONSWAP).elevation(t))


@pytest.mark.parametrize(
    "kind,exponent,r1", [("cos_2s", 4.0, 4.0 / 5.0), ("cos_n", 2.0, 8.0 / (3.0 * math.pi))]
)
@pytest.mark.parametrize("directions", [None, 24])
def test_short_crested_directional_moments(kind, exponent, r1, directions) -> None:
    mu0 = -1.0
    n = 4000 if directions is None else 100
    sea = Sea(
        *JONSWAP,
        direction=mu0,
        frequencies=n,
        spreading=kind,
        exponent=exponent,
        directions=directions,
        seed=6,
    )
    a, _, _, beta, _ = sea.components.T
    wgt = a**2 / np.sum(a**2)
    c = np.sum(wgt * np.cos(beta - mu0))
    s = np.sum(wgt * np.sin(beta - mu0))
    # Five standard errors of the weighted means (the directions, or for the grid their offsets
    # inside the bands, are random).
    tol_c = 5.0 * math.sqrt(np.sum((wgt * (np.cos(beta - mu0) - c)) ** 2))
    tol_s = 5.0 * math.sqrt(np.sum((wgt * np.sin(beta - mu0)) ** 2))
    if directions is not None:
        assert len(sea) == 100 * directions
        # (For the stratified grid this bound is conservative.)
    assert abs(s) < tol_s
    assert abs(c - r1) < tol_c


def test_response_fit_matches_mss_exlinspec() -> None:
    ref = load_reference("mss_sea_response.json")
    for case in ref["cases"]:
        kind, params = case["args"]
        m = WaveResponse.fit(kind, params, omega0=0.8, omega_max=3.0)
        assert m.lambda_ == pytest.approx(case["lambda"], rel=1e-7)
        assert m.sigma == pytest.approx(case["sigma"], rel=1e-11)
    # Fossen's lambda ~ 0.1 for JONSWAP; the default fit uses the spectrum's own peak.
    m = WaveResponse.fit(*JONSWAP)
    assert 0.08 < m.lambda_ < 0.12
    assert m.magnitude_squared(m.omega0) == pytest.approx(
        WaveSpectrum.from_mss(*JONSWAP).density(0.7), rel=1e-12
    )


def test_response_record_variance_and_spectrum() -> None:
    m = WaveResponse(0.8, 0.1, 1.5)
    assert m.variance() == pytest.approx(math.pi * 0.1 * 0.8 * 1.5**2, rel=1e-15)
    y = m.simulate(2**19, 0.25, seed=3)
    assert abs(y.var() / m.variance() - 1.0) < 0.03
    f, p = signal.welch(y, fs=4.0, window="hann", nperseg=1024, noverlap=0)
    omega = 2.0 * math.pi * f
    use = (omega > 0.3) & (omega < 2.0)
    k = len(y) // 1024
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], 2 * k) / (2 * k)
    ratio = p[use] / (2.0 * math.pi) / m.magnitude_squared(omega[use])
    assert np.mean((ratio > lo) & (ratio < hi)) >= 0.95
    assert np.array_equal(y, m.simulate(2**19, 0.25, seed=3))
    a, e = m.state_space()
    np.testing.assert_allclose(a, [[0.0, 1.0], [-0.64, -0.16]])
    np.testing.assert_allclose(e, [0.0, m.gain])


def test_wave_frequency_motion() -> None:
    m = WaveResponse.fit(*JONSWAP)
    gains = [0.0, 0.2, 1.0, 0.05, 0.0, 0.0]
    eta = wave_frequency_motion(m, gains, 0.5, 100_000, seed=1)
    assert eta.shape == (100_001, 6)
    assert np.all(eta[:, [0, 4, 5]] == 0.0)
    for i in (1, 2, 3):
        assert abs(eta[:, i].var() / (gains[i] ** 2 * m.variance()) - 1.0) < 0.08
    six = wave_frequency_motion([m] * 6, gains, 0.5, 10, seed=1)
    np.testing.assert_array_equal(six, eta[:11])
    with pytest.raises(MarineError, match="gains"):
        wave_frequency_motion(m, [1.0] * 5, 0.5, 10)
    with pytest.raises(MarineError, match="responses"):
        wave_frequency_motion([m] * 5, gains, 0.5, 10)
    with pytest.raises(MarineError, match="dt"):
        wave_frequency_motion(m, gains, -0.5, 10)


def test_bad_input_names_the_argument() -> None:
    with pytest.raises(MarineError, match="parameters"):
        Sea(7, [-3.0, 0.7, 3.3])
    with pytest.raises(MarineError, match="depth"):
        Sea(*JONSWAP, depth=-1.0)
    with pytest.raises(MarineError, match="frequencies"):
        Sea(*JONSWAP, frequencies=0)
    with pytest.raises(MarineError, match="spreading"):
        Sea(*JONSWAP, spreading="gauss")
    with pytest.raises(MarineError, match="directions"):
        Sea(*JONSWAP, directions=4)
    with pytest.raises(MarineError, match="omega_range"):
        Sea(*JONSWAP, omega_range=(1.0, 0.5))
    with pytest.raises(MarineError, match="direction"):
        Sea(*JONSWAP, direction=math.nan)
    with pytest.raises(MarineError, match="t"):
        Sea(*JONSWAP).elevation([0.0, math.nan])
    with pytest.raises(MarineError, match="point"):
        Sea(*JONSWAP).kinematics([0.0], [0.0, 0.0])
    with pytest.raises(MarineError, match="lambda_"):
        WaveResponse(0.8, -0.1, 1.0)
    with pytest.raises(MarineError, match="dt"):
        WaveResponse(0.8, 0.1, 1.0).simulate(10, 0.0)


@settings(max_examples=60, deadline=None)
@given(
    direction=st.floats(allow_nan=True, allow_infinity=True),
    depth=st.floats(allow_nan=True, allow_infinity=True),
    exponent=st.floats(allow_nan=True, allow_infinity=True),
)
def test_hostile_constructor_arguments(direction: float, depth: float, exponent: float) -> None:
    try:
        sea = Sea(
            *JONSWAP,
            direction=direction,
            depth=depth,
            spreading="cos_2s",
            exponent=exponent,
            frequencies=8,
        )
    except MarineError:
        return
    z = sea.elevation(np.linspace(0.0, 10.0, 5))
    assert np.all(np.isfinite(z))
