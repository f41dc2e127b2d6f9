"""marine_dynamics.wind and the MSS names isherwood72, blendermann94.

Against the MSS reference vectors (tests/reference/mss_wind.json, MSS in GNU Octave), closed
forms (Blendermann at 0, 45, 90, 180 deg; the gust variances), symmetry and hostile input.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import load_reference
from hypothesis import given, settings
from hypothesis import strategies as st

from marine_dynamics import MarineError, wind
from marine_dynamics.mss import environment as mss_env

MSS = load_reference("mss_wind.json")


def close(actual: object, expected: object, rtol: float = 1e-12, atol: float = 1e-9) -> None:
    np.testing.assert_allclose(np.asarray(actual), np.asarray(expected), rtol=rtol, atol=atol)


def test_isherwood72_matches_mss_cases() -> None:
    cases = MSS["cases"]["isherwood72"]
    assert len(cases) == 225
    for c in cases:
        a, out = c["args"], c["out"]
        tau, cx, cy, cn = mss_env.isherwood72(*a)
        assert tau.shape == (3,)
        close(tau, out[:3], atol=1e-8)
        close([cx, cy, cn], out[3:], atol=1e-13)


def test_isherwood72_vectorised_and_beyond_pi() -> None:
    cases = MSS["cases"]["isherwood72"][:30]
    g = np.array([c["args"][0] for c in cases])
    tau, cx, _cy, _cn = mss_env.isherwood72(g, *cases[0]["args"][1:])
    assert tau.shape == (3, 30) and cx.shape == (30,)
    close(tau.T, [c["out"][:3] for c in cases], atol=1e-8)
    for c in MSS["edge_cases"]["isherwood72"]:
        tau, *_ = mss_env.isherwood72(*c["args"])
        close(tau, np.array(c["out"][:3]) * [1, -1, -1], atol=1e-8)  # documented difference


def test_blendermann94_matches_mss_cases() -> None:
    cases = MSS["cases"]["blendermann94"]
    assert len(cases) == 850
    for c in cases[::7]:
        a, out = c["args"], c["out"]
        tau, cx, cy, ck, cn = mss_env.blendermann94(*a)
        close(tau, out[:3], atol=1e-8)
        close([cx, cy, ck, cn], out[3:], atol=1e-13)


def test_blendermann_closed_forms_and_roll() -> None:
    p = wind.blendermann_parameters("offshore_supply")
    assert p == wind.blendermann_parameters(11)
    af, al, sh, sl, loa = 240.0, 900.0, 7.0, -5.0, 76.2
    g = np.array([0.0, math.pi / 4, math.pi / 2, math.pi])
    c = wind.blendermann_coefficients(g, "offshore_supply", af, al, sh, sl, loa)
    assert c.shape == (4, 4)
    d = 1 - 0.5 * p["delta"] * (1 - p["cd_l_af_bow"] * af / al / p["cd_t"])
    close(c[0, 0], -p["cd_l_af_bow"])
    close(c[1, 1], p["cd_t"] * math.sin(math.pi / 4) / d)
    close(c[2, 1], p["cd_t"])
    close(c[2, 3], sl / loa * p["cd_t"])
    close(c[3, 0], p["cd_l_af_stern"])
    t = wind.blendermann_load(g, 20.0, "offshore_supply", af, al, sh, sl, loa)
    close(t[:, 3], p["kappa"] * sh * t[:, 1], atol=1e-6)  # K = kappa s_H Y
    q = 0.5 * wind.AIR_DENSITY * 400.0
    close(t[2, 1], q * p["cd_t"] * al)
    neg = wind.blendermann_coefficients(-g[1:3], 11, af, al, sh, sl, loa)
    close(neg[:, 1:], -c[1:3, 1:])
    close(neg[:, 0], c[1:3, 0])


def test_relative_wind_and_directions() -> None:
    vr, gr, ur, vv = wind.relative_wind([0.0, 5.0], 0.0, 0.0, 5.0, math.pi / 2)
    close(gr, [math.pi / 2, math.pi / 4])
    close(vr, [5.0, math.sqrt(50)])
    close(vr * np.cos(gr), ur)
    close(-vr * np.sin(gr), vv, atol=1e-12)
    close(
        wind.direction_towards([0.0, math.pi / 2, math.pi]),
        [math.pi, -math.pi / 2, 0.0],
        atol=1e-15,
    )
    with pytest.raises(MarineError, match="wind_speed"):
        wind.relative_wind(0.0, 0.0, 0.0, -1.0, 0.0)


def test_isherwood_symmetry_and_shapes() -> None:
    g = np.linspace(-math.pi, math.pi, 37).reshape(1, 37)
    c = wind.isherwood_coefficients(g, 100, 30, 900, 300, 100, 100, 50, 2)
    assert c.shape == (1, 37, 4)
    close(c[0, :, 0], c[0, ::-1, 0])
    close(c[0, :, 1], -c[0, ::-1, 1], atol=1e-15)
    assert np.all(c[..., 2] == 0.0)
    t = wind.isherwood_load(g, 10.0, 100, 30, 900, 300, 100, 100, 50, 2)
    assert t.shape == (1, 37, 6)
    with pytest.raises(MarineError, match="beam"):
        wind.isherwood_coefficients(0.0, 100, -1, 900, 300, 100, 100, 50, 2)
    with pytest.raises(MarineError, match="gamma_rw"):
        wind.isherwood_coefficients([0.0, np.nan], 100, 30, 900, 300, 100, 100, 50, 2)


def test_coefficient_table() -> None:
    g = np.linspace(0, math.pi, 19)
    c = wind.blendermann_coefficients(g, 4, 300, 1200, 8, 2, 150)
    t = wind.CoefficientTable(g, *c.T, mirrored=True)
    close(t.coefficients(-g), c * [1, -1, -1, -1])
    mid = t.coefficients(0.5 * (g[3] + g[4]))
    close(mid, 0.5 * (c[3] + c[4]))
    full = wind.CoefficientTable([-math.pi, 0.0, math.pi / 2], cx=[1.0, -1.0, 0.0])
    close(full.coefficients(math.pi / 2 + (math.pi / 2) / 2)[0], 0.5)  # wrap segment
    with pytest.raises(MarineError, match="angles"):
        wind.CoefficientTable([0.0, 2.0, 1.0], cx=[0, 0, 0])
    with pytest.raises(MarineError, match="cy"):
        wind.CoefficientTable([0.0, 1.0], cy=[0.0])
    with pytest.raises(MarineError):
        wind.CoefficientTable([0.0, 1.0], mirrored=True)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=0, max_size=6),
    st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=0, max_size=6),
    st.floats(allow_nan=True, allow_infinity=True),
)
def test_table_hostile(angles: list[float], values: list[float], gamma: float) -> None:
    try:
        t = wind.CoefficientTable(angles, cx=values)
    except MarineError:
        return
    try:
        out = t.coefficients(gamma)
    except MarineError:
        assert not math.isfinite(gamma)
        return
    assert np.all(np.isfinite(out))
    assert out[0] <= max(values) + 1e-9 and out[0] >= min(values) - 1e-9


def test_profiles() -> None:
    z = np.array([1.0, 10.0, 50.0])
    close(wind.power_law_profile(12.0, z, 0.12), 12.0 * (z / 10) ** 0.12)
    close(wind.logarithmic_profile(12.0, z, 1e-3), 12.0 * (1 + np.log(z / 10) / np.log(1e4)))
    close(wind.froya_profile(20.0, 10.0), 20.0)
    close(wind.froya_turbulence_intensity(20.0, [10.0]), [0.06 * 1.86])
    with pytest.raises(MarineError, match="z"):
        wind.logarithmic_profile(12.0, [1.0, 1e-5], 1e-3)


def test_gust_spectra_and_realisation() -> None:
    from scipy.integrate import quad

    for spec, kw in (("harris", {"kappa": 0.0026}), ("froya", {"z": 20.0})):
        v = wind.gust_variance(spec, 15.0, **kw)

        def s(x: float, spec: str = spec, kw: dict = kw) -> float:  # type: ignore[type-arg]
            return float(wind.gust_spectrum(np.array([x]), spec, 15.0, **kw)[0])

        num = sum(quad(s, a, b, limit=200)[0] for a, b in ((0, 1e-3), (1e-3, 1), (1, np.inf)))
        close(num, v, rtol=1e-6)
    t = np.arange(0.0, 40000.0, 1.0)
    u = wind.gust_realisation(t, "froya", 15.0, z=20.0, n=400, seed=3)
    assert np.array_equal(u, wind.gust_realisation(t, "froya", 15.0, z=20.0, n=400, seed=3))
    assert not np.array_equal(u, wind.gust_realisation(t, "froya", 15.0, z=20.0, n=400, seed=4))
    # The band [1e-4, 2] Hz holds ~97 % of the variance (Simpson amplitudes per bin, so it does
    # not depend on where the random frequencies fall); a 40 000 s record's sample variance
    # scatters by well under 1 % around that.
    total = wind.gust_variance("froya", 15.0, z=20.0)
    ratios = [
        np.var(wind.gust_realisation(t, "froya", 15.0, z=20.0, n=400, seed=s)) / total
        for s in range(6)
    ]
    assert all(0.93 < r < 1.01 for r in ratios), ratios
    with pytest.raises(MarineError, match="kappa"):
        wind.gust_spectrum([0.1], "harris", 10.0)
    with pytest.raises(MarineError):
        wind.gust_spectrum([-0.1], "froya", 10.0)
