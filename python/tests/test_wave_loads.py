"""marine_dynamics.waves: Morison and Froude-Krylov wave loads (issue 15 item 3).

Against closed forms computed here with numpy (an independent route from the Rust quadrature),
the Morison damping of the same member, and physical identities; errors name the argument.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marine_dynamics import MarineError, damping, waves

G = 9.81
RHO = 1025.0


def column(d: float, draft: float, cd: float | None = 1.0) -> damping.MorisonMember:
    """A vertical column at the origin from 2 m above the water to ``draft`` below."""
    return damping.MorisonMember([0.0, 0.0, (draft - 2.0) / 2.0], [0, 0, 1], d, draft + 2.0, cd)


def test_fixed_column_inertia_and_drag_closed_form() -> None:
    d, draft, cd, ca, a, w = 2.0, 20.0, 1.1, 0.9, 1.5, 0.6
    k = w * w / G
    m = waves.WaveMember(column(d, draft, cd), added_mass_coefficient=ca)
    t = np.linspace(0.0, 10.0, 41)
    tau = m.load(t, np.zeros(6), np.zeros(6), [a, w, 0.0, 0.0])
    assert tau.shape == (41, 6)
    th = -w * t
    area = math.pi * d * d / 4
    fi = RHO * (1 + ca) * area * w * w * a * (1 - math.exp(-k * draft)) / k * np.sin(th)
    fd = 0.5 * RHO * cd * d * w * w * a * a * (1 - math.exp(-2 * k * draft)) / (2 * k)
    fd = fd * np.abs(np.cos(th)) * np.cos(th)
    np.testing.assert_allclose(tau[:, 0], fi + fd, atol=1e-9 * np.max(np.abs(fi)))
    np.testing.assert_allclose(tau[:, [1, 2, 3, 5]], 0.0, atol=1e-6)
    # A scalar time gives shape (6,), equal to the row.
    one = m.load(t[7], np.zeros(6), np.zeros(6), [a, w, 0.0, 0.0])
    assert one.shape == (6,)
    np.testing.assert_allclose(one, tau[7], rtol=1e-14)


def test_still_water_is_the_morison_damping() -> None:
    brace = damping.MorisonMember([3.0, -1.0, 6.0], [1.0, 0.5, 0.7], 0.6, 4.0)
    m = waves.WaveMember(brace)
    eta = [10.0, 5.0, 0.5, 0.1, -0.05, 0.7]
    nu = np.array([0.9, -0.4, 0.2, 0.0, 0.0, 0.0])
    tau = m.load(1.0, eta, nu, [0.0, 0.8, 0.3, 0.0])
    np.testing.assert_allclose(tau, brace.force(nu), rtol=1e-12)
    assert np.all(m.load(1.0, eta, nu, [0.0, 0.8, 0.3, 0.0], excess=True) == 0.0)


def test_superposition_of_inertia_and_vectorised_poses() -> None:
    m = waves.WaveMember(damping.MorisonMember([-4.0, 3.0, 5.0], [1.0, -1.0, 0.3], 1.0, 16.0, 0.0))
    sea = np.array([[0.8, 0.5, 0.2, 0.3], [0.5, 0.9, -0.7, 1.1], [0.3, 1.4, 2.0, -0.4]])
    t = np.array([0.0, 1.7, 3.1])
    eta = np.array([[2.0, 1.0, 0.0, 0.04, -0.03, 0.6 + 0.1 * i] for i in range(3)])
    nu = np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.02])
    whole = m.load(t, eta, nu, sea)
    parts = sum(m.load(t, eta, nu, row) for row in sea)
    np.testing.assert_allclose(whole, parts, atol=1e-10 * np.max(np.abs(whole)))
    for i in range(3):
        np.testing.assert_allclose(whole[i], m.load(t[i], eta[i], nu, sea), rtol=1e-13)


def test_member_added_mass_closed_form() -> None:
    x0, d, ca = 6.0, 1.2, 0.8
    m = waves.WaveMember(damping.MorisonMember([x0, 0.0, 4.0], [0, 0, 1], d, 10.0), ca)
    ma = m.added_mass(np.zeros(6))
    mpl, ell = RHO * ca * math.pi * d * d / 4, 9.0  # wetted 0 .. 9 m
    assert ma.shape == (6, 6)
    np.testing.assert_allclose(np.diag(ma)[[0, 1, 2]], [mpl * ell, mpl * ell, 0.0], atol=1e-6)
    np.testing.assert_allclose(ma[4, 4], mpl * ell**3 / 3, rtol=1e-12)
    np.testing.assert_allclose(ma[5, 5], mpl * ell * x0 * x0, rtol=1e-12)
    np.testing.assert_array_equal(ma, ma.T)


def test_box_froude_krylov_closed_form() -> None:
    length, beam, draft, a, w = 40.0, 10.0, 5.0, 1.0, 0.8
    k = w * w / G
    hull = waves.BoxHull([0, 0, 0], length, beam, draft, order=8)
    t = np.linspace(0, 8, 17)
    tau = hull.load(t, np.zeros(6), [a, w, 0.0, 0.0])
    s = math.sin(k * length / 2)
    fx = -2 * RHO * G * a * beam * (1 - math.exp(-k * draft)) / k * s * np.sin(w * t)
    fz = -2 * RHO * G * a * beam * math.exp(-k * draft) / k * s * np.cos(w * t)
    scale = np.max(np.abs(fz))
    np.testing.assert_allclose(tau[:, 0], fx, atol=1e-9 * scale)
    np.testing.assert_allclose(tau[:, 2], fz, atol=1e-9 * scale)


def test_cylinder_heave_long_wave_and_sphere_volume() -> None:
    # Long waves: the bottom pressure on the water-plane area, rho g a pi R^2 e^{-kd}.
    r, draft, a, w = 2.0, 10.0, 1.3, 0.2
    k = w * w / G
    tau = waves.CylinderHull([0, 0, 0], r, draft).load(0.0, np.zeros(6), [a, w, 0.0, 0.0])
    np.testing.assert_allclose(
        tau[2], -RHO * G * a * math.pi * r * r * math.exp(-k * draft), rtol=1e-4
    )
    # A submerged sphere: rho V du/dt at its centre, du/dt = omega^2 a e^{-kz} sin(theta).
    w = 1.0
    k = w * w / G
    v = 4 / 3 * math.pi * 8.0
    body = waves.SubmergedVolume([0, 0, 10.0], v)
    t = 0.3
    tau = body.load(t, np.zeros(6), [1.0, w, 0.0, 0.0])
    np.testing.assert_allclose(
        tau[0], RHO * v * w * w * math.exp(-k * 10) * math.sin(-w * t), rtol=1e-12
    )
    np.testing.assert_allclose(tau[4], 10.0 * tau[0], rtol=1e-12)  # M_y = z F_x


def test_cylinder_surge_and_heave_through_bessel_j1() -> None:
    special = pytest.importorskip("scipy.special")
    r, draft, a, w = 8.0, 12.0, 1.3, 1.2
    k = w * w / G
    hull = waves.CylinderHull([0, 0, 0], r, draft, angles=48, order=8)
    t = np.linspace(0, 5, 11)
    tau = hull.load(t, np.zeros(6), [a, w, 0.0, 0.0])
    j1 = float(special.j1(k * r))
    fx = -2 * math.pi * r * RHO * G * a * j1 * (1 - math.exp(-k * draft)) / k * np.sin(w * t)
    fz = -2 * math.pi * r * RHO * G * a * j1 * math.exp(-k * draft) / k * np.cos(w * t)
    scale = np.max(np.abs(fx))
    np.testing.assert_allclose(tau[:, 0], fx, atol=1e-9 * scale)
    np.testing.assert_allclose(tau[:, 2], fz, atol=1e-9 * scale)


def test_pickle_round_trip() -> None:
    import pickle

    m = waves.WaveMember(column(1.0, 10.0), 0.7, order=4, segments=2)
    hull = waves.CylinderHull([1.0, 0, 0], 2.0, 6.0, angles=24)
    sea = [1.0, 0.7, 0.3, 0.1]
    for obj, args in ((m, (0.4, np.zeros(6), np.zeros(6), sea)), (hull, (0.4, np.zeros(6), sea))):
        back = pickle.loads(pickle.dumps(obj))
        np.testing.assert_array_equal(back.load(*args), obj.load(*args))


def test_errors_name_the_argument() -> None:
    m = waves.WaveMember(column(1.0, 10.0))
    z = np.zeros(6)
    with pytest.raises(MarineError, match="added_mass_coefficient"):
        waves.WaveMember(column(1.0, 10.0), added_mass_coefficient=-1.0)
    with pytest.raises(MarineError, match="order"):
        waves.WaveMember(column(1.0, 10.0), order=9)
    with pytest.raises(MarineError, match="segments"):
        waves.WaveMember(column(1.0, 10.0), segments=0)
    with pytest.raises(MarineError, match="member"):
        waves.WaveMember("leg")  # type: ignore[arg-type]
    with pytest.raises(MarineError, match="waves"):
        m.load(0.0, z, z, [1.0, 1.0, 0.0])
    with pytest.raises(MarineError, match=r"waves\[1\]"):
        m.load(0.0, z, z, [[1.0, 1.0, 0.0, 0.0], [-1.0, 1.0, 0.0, 0.0]])
    with pytest.raises(MarineError, match="eta"):
        m.load([0.0, 1.0], np.zeros((3, 6)), z, [1.0, 1.0, 0.0, 0.0])
    with pytest.raises(MarineError, match="nu"):
        m.load(0.0, z, [0.0, np.nan, 0, 0, 0, 0], [1.0, 1.0, 0.0, 0.0])
    with pytest.raises(MarineError, match="depth"):
        m.load(0.0, z, z, [1.0, 1.0, 0.0, 0.0], depth=-5.0)
    with pytest.raises(MarineError, match="t must"):
        m.load(np.zeros((2, 2)), z, z, [1.0, 1.0, 0.0, 0.0])
    with pytest.raises(MarineError, match="water_density"):
        m.load(0.0, z, z, [1.0, 1.0, 0.0, 0.0], water_density=-1.0)
    with pytest.raises(MarineError, match="beam"):
        waves.BoxHull([0, 0, 0], 10.0, -1.0, 2.0)
    with pytest.raises(MarineError, match="angles"):
        waves.CylinderHull([0, 0, 0], 1.0, 2.0, angles=2)
    with pytest.raises(MarineError, match="volume"):
        waves.SubmergedVolume([0, 0, 5.0], 0.0)
    with pytest.raises(MarineError, match="centre"):
        waves.BoxHull([0, 0], 10.0, 1.0, 2.0)


@settings(max_examples=40, deadline=None)
@given(
    row=st.lists(
        st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-5, 5)),
        min_size=4,
        max_size=4,
    ),
    t=st.floats(allow_nan=True, allow_infinity=True),
)
def test_hostile_waves_raise_or_are_finite(row: list[float], t: float) -> None:
    m = waves.WaveMember(column(1.0, 10.0))
    try:
        tau = m.load(t, np.zeros(6), np.zeros(6), row)
    except MarineError:
        return
    assert tau.shape == (6,) and np.all(np.isfinite(tau))
