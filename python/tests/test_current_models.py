"""Time-varying currents: Gauss-Markov processes, depth profiles, time series (issue 15, item 5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marine_dynamics import MarineError
from marine_dynamics.current import (
    CurrentSeries,
    GaussMarkovCurrent,
    GaussMarkovProcess,
    PowerLawProfile,
    TabulatedProfile,
    current_acceleration,
    current_acceleration_varying,
)


def test_stationary_variance_and_correlation_time_against_the_closed_form():
    mu, sigma, mean, h = 0.2, 0.1, 0.5, 0.5
    p = GaussMarkovProcess(mu, sigma, mean)
    var = sigma**2 / (2 * mu)
    assert p.stationary_variance == pytest.approx(var, rel=1e-15)
    assert p.correlation_time == pytest.approx(1 / mu, rel=1e-15)
    n = 400_000
    t = np.arange(n + 200) * h
    x = p.simulate(t, seed=3)[200:]  # 20 correlation times of burn-in
    a = math.exp(-mu * h)
    # Standard errors of the AR(1) estimators (see the Rust test); 5 sigma.
    se_var = var * math.sqrt(2 * (1 + a * a) / ((1 - a * a) * n))
    assert abs(x.var() - var) < 5 * se_var
    xc = x - x.mean()
    for lag in (1, 10, 20):
        r = np.dot(xc[:-lag], xc[lag:]) / n / x.var()
        a2k = a ** (2 * lag)
        se = math.sqrt(((1 + a * a) * (1 - a2k) / (1 - a * a) - 2 * lag * a2k) / n)
        assert abs(r - math.exp(-mu * lag * h)) < 5 * se, lag
    np.testing.assert_allclose(
        p.autocovariance([0.0, 5.0, -5.0]),
        var * np.exp(-mu * np.array([0.0, 5.0, 5.0])),
        rtol=1e-15,
    )


def test_coefficients_closed_form_and_euler():
    p = GaussMarkovProcess(0.3, 0.2)
    a, s = p.coefficients(0.7)
    assert a == pytest.approx(math.exp(-0.21), rel=1e-15)
    assert s**2 == pytest.approx(0.04 * (1 - math.exp(-0.42)) / 0.6, rel=1e-14)
    e = GaussMarkovProcess(0.3, 0.2, method="euler")
    assert e.coefficients(0.7) == pytest.approx((1 - 0.21, 0.2 * math.sqrt(0.7)), rel=1e-15)
    w = GaussMarkovProcess(0.0, 0.2)
    assert w.stationary_variance == math.inf
    assert w.coefficients(4.0) == (1.0, 0.4)


def test_seeded_reproducible_and_limited():
    p = GaussMarkovProcess(0.05, 1.0, 0.5, limits=(0.0, 1.0))
    t = np.linspace(0, 1000, 5001)
    x = p.simulate(t, seed=1)
    np.testing.assert_array_equal(x, p.simulate(t, seed=1))
    assert not np.array_equal(x, p.simulate(t, seed=2))
    assert x[0] == 0.5
    assert x.min() >= 0.0 and x.max() <= 1.0
    assert x.min() < 0.02 and x.max() > 0.98
    c = GaussMarkovProcess(0.05, 1.0, 0.5, limits=(0.0, 1.0), limiter="clamp").simulate(t)
    assert c.min() >= 0.0 and c.max() <= 1.0


def test_current_record_series_and_rate():
    gm = GaussMarkovCurrent(
        speed=GaussMarkovProcess(0.01, 0.02, 0.5, limits=(0.0, 1.0)),
        direction=GaussMarkovProcess(0.0, 0.01, 0.3),
        seed=5,
    )
    t = np.arange(0.0, 100.0, 0.5)
    rec = gm.simulate(t)
    assert rec.speed.shape == rec.direction.shape == rec.vertical.shape == (t.size,)
    assert (rec.speed[0], rec.direction[0], rec.vertical[0]) == (0.5, 0.3, 0.0)
    np.testing.assert_array_equal(rec.vertical, 0.0)
    rec2 = gm.simulate(t)
    np.testing.assert_array_equal(rec.speed, rec2.speed)
    v = rec.velocity_ned
    np.testing.assert_allclose(v[:, 0], rec.speed * np.cos(rec.direction), rtol=1e-15)
    series = rec.series()
    np.testing.assert_allclose(series.velocity(t[:-1]), v[:-1], atol=1e-15)
    # The rate is the derivative of the interpolant: a central difference inside a segment.
    tm = t[:-1] + 0.2
    e = 1e-6
    fd = (series.velocity(tm + e) - series.velocity(tm - e)) / (2 * e)
    np.testing.assert_allclose(series.rate(tm), fd, atol=1e-7)


def test_power_law_and_wind_profiles():
    p = PowerLawProfile.tidal(1.2, 0.4, 100.0)
    z = np.array([0.0, 10.0, 50.0, 99.0])
    f = ((100.0 - z) / 100.0) ** (1 / 7)
    np.testing.assert_allclose(p.factor(z), f, rtol=1e-15)
    np.testing.assert_allclose(p.velocity(z)[:, 0], 1.2 * math.cos(0.4) * f, rtol=1e-15)
    assert p.factor(-1.0)[0] == 1.0 and p.factor(150.0)[0] == 0.0
    zz = np.array([5.0, 40.0, 90.0])
    e = 1e-6
    fd = (p.velocity(zz + e) - p.velocity(zz - e)) / (2 * e)
    np.testing.assert_allclose(p.shear(zz), fd, atol=1e-8)
    w = PowerLawProfile.wind_generated(0.3, 1.0)
    np.testing.assert_allclose(w.factor([0.0, 25.0, 60.0]), [1.0, 0.5, 0.0], atol=1e-15)
    np.testing.assert_allclose(w.slope([25.0]), [-1 / 50], rtol=1e-15)


def test_tabulated_profile():
    tab = TabulatedProfile([0.0, 10.0, 40.0], [1.0, 0.6, 0.2], np.radians([350.0, 10.0, 40.0]))
    v = tab.velocity([5.0])[0]
    assert np.hypot(v[0], v[1]) == pytest.approx(0.8, rel=1e-15)
    assert v[1] == pytest.approx(0.0, abs=1e-15)  # half-way from 350 deg to 10 deg is north
    zz = np.array([3.0, 20.0])
    e = 1e-6
    fd = (tab.velocity(zz + e) - tab.velocity(zz - e)) / (2 * e)
    np.testing.assert_allclose(tab.shear(zz), fd, atol=1e-8)
    np.testing.assert_allclose(tab.velocity([100.0]), tab.velocity([40.0]), atol=1e-15)


def test_current_acceleration_varying_formula():
    rng = np.random.default_rng(0)
    ang = rng.uniform(-1, 1, 3)
    cz, sz = math.cos(ang[2]), math.sin(ang[2])
    cy, sy = math.cos(ang[1]), math.sin(ang[1])
    cx, sx = math.cos(ang[0]), math.sin(ang[0])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    r = rz @ ry @ rx
    nu = np.array([1.0, 0.2, 0.3, 0.1, -0.2, 0.05])
    vc, vcd = np.array([0.4, -0.3, 0.02]), np.array([0.01, 0.02, -0.003])
    got = current_acceleration_varying(nu, r, vc, vcd)
    expected = np.concatenate([r.T @ vcd - np.cross(nu[3:], r.T @ vc), np.zeros(3)])
    np.testing.assert_allclose(got, expected, atol=1e-15)
    np.testing.assert_allclose(
        current_acceleration_varying(nu, r, vc, np.zeros(3)),
        current_acceleration(nu, r, vc),
        atol=0,
    )


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: GaussMarkovProcess(-0.1, 0.1), "mu"),
        (lambda: GaussMarkovProcess(0.1, math.nan), "sigma"),
        (lambda: GaussMarkovProcess(0.1, 0.1, 0.0, limits=(1.0, -1.0)), "limits"),
        (lambda: GaussMarkovProcess(0.1, 0.1, 5.0, limits=(0.0, 1.0)), "mean"),
        (lambda: GaussMarkovProcess(0.1, 0.1, limiter="bounce"), "limiter"),
        (lambda: GaussMarkovProcess(0.1, 0.1, method="rk4"), "method"),
        (lambda: GaussMarkovProcess(0.1, 0.1).simulate([0.0, 1.0, 1.0]), "t"),
        (lambda: GaussMarkovProcess(0.1, 0.1).simulate([[0.0, 1.0]]), "t"),
        (lambda: GaussMarkovProcess(0.1, 0.1, 0.5, (0, 1)).simulate([0.0], x0=2.0), "x0"),
        (lambda: GaussMarkovProcess(0.1, 0.1).coefficients(0.0), "h"),
        (
            lambda: GaussMarkovCurrent(
                GaussMarkovProcess(0.1, 0.1, 0.5, (0, 1)), initial=(2, 0, 0)
            ),
            "initial.speed",
        ),
        (lambda: GaussMarkovCurrent(GaussMarkovProcess(0.1, 0.1)), "speed.min"),
        (lambda: PowerLawProfile(1.0, 0.0, depth=-5.0), "depth"),
        (lambda: PowerLawProfile(-1.0, 0.0, depth=5.0), "speed"),
        (lambda: PowerLawProfile(1.0, 0.0, 5.0).velocity([math.inf]), "z"),
        (lambda: TabulatedProfile([0.0, 0.0], [1.0, 1.0], [0.0, 0.0]), "depth"),
        (lambda: TabulatedProfile([0.0, 1.0], [1.0, -1.0], [0.0, 0.0]), "speed"),
        (lambda: TabulatedProfile([0.0, 1.0], [1.0], [0.0, 0.0]), "speed"),
        (lambda: CurrentSeries([0.0, 1.0], [1.0, 1.0], [0.0, math.nan]), "direction"),
        (lambda: CurrentSeries([1.0, 0.0], [1.0, 1.0], [0.0, 0.0]), "time"),
        (
            lambda: current_acceleration_varying(np.zeros(6), np.eye(3), np.zeros(3), [1, 2]),
            "v_c_ned_dot",
        ),
    ],
)
def test_bad_input_raises_marine_error_naming_the_argument(call, name):
    with pytest.raises(MarineError, match=name.replace(".", r"\.")):
        call()


@settings(max_examples=60, deadline=None)
@given(
    mu=st.floats(allow_nan=True, allow_infinity=True),
    sigma=st.floats(allow_nan=True, allow_infinity=True),
    h=st.floats(allow_nan=True, allow_infinity=True),
)
def test_hostile_parameters_never_crash(mu, sigma, h):
    try:
        p = GaussMarkovProcess(mu, sigma, 0.0, (-1.0, 1.0))
    except MarineError:
        return
    try:
        x = p.simulate([0.0, abs(h) if math.isfinite(h) else 1.0], seed=1)
    except MarineError:
        return
    assert np.all(np.abs(x) <= 1.0)


@settings(max_examples=60, deadline=None)
@given(
    rows=st.lists(
        st.tuples(st.floats(-1e3, 1e3), st.floats(-1.0, 5.0), st.floats(-10.0, 10.0)),
        min_size=0,
        max_size=6,
    ),
    z=st.floats(allow_nan=False, allow_infinity=False, min_value=-1e4, max_value=1e4),
)
def test_hostile_tables_never_crash(rows, z):
    d, s, b = (np.array([r[i] for r in rows], dtype=float) for i in range(3))
    try:
        tab = TabulatedProfile(d, s, b)
    except MarineError:
        return
    v = tab.velocity([z])
    assert np.all(np.isfinite(v))
    assert np.hypot(v[0, 0], v[0, 1]) <= s.max() + 1e-12
