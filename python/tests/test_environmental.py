"""Environmental loads on a simulated model (``marine_dynamics.environmental``, issue 15 item 6).

Checked against the model's own ``derivative(x, u, w=...)`` with the load computed by hand:
the Earth-fixed force rotated into the body frame, ``w = [R^T f; R^T m]``.
"""

from __future__ import annotations

import doctest
import pickle

import numpy as np
import pytest

import marine_dynamics as md
from marine_dynamics import MarineError, Simulator, environmental, models
from marine_dynamics.environmental import earth_fixed_load
from marine_dynamics.kinematics import euler


def _x0() -> np.ndarray:
    return np.array([1.0, -2.0, 3.0, 0.05, -0.1, 0.7, 1.4, 0.1, -0.05, 0.01, 0.02, -0.03])


def _w(x: np.ndarray, f: np.ndarray, m: np.ndarray) -> np.ndarray:
    r = euler.rotation(x[3:6])
    return np.concatenate([r.T @ f, r.T @ m])


def test_earth_fixed_load_is_the_rotated_force() -> None:
    auv = models.remus100()
    f, m = np.array([30.0, -10.0, 4.0]), np.array([0.0, 1.0, -2.0])
    sim = Simulator(auv, 0.05, load=earth_fixed_load(f, m))
    x, u = _x0(), np.array([0.05, -0.02, 110.0])
    np.testing.assert_allclose(
        sim.rhs(0.0, x, u), auv.derivative(x, u, w=_w(x, f, m)), rtol=1e-12, atol=1e-12
    )
    # No load: the plain model.
    np.testing.assert_array_equal(Simulator(auv, 0.05).rhs(0.0, x, u), auv.derivative(x, u))


def test_loads_add_and_repr_and_len() -> None:
    a = earth_fixed_load([10.0, 0.0, 0.0])
    b = earth_fixed_load([0.0, 5.0, 0.0], [0.0, 0.0, 3.0])
    s = a + b
    assert len(s) == 2 and len(a) == 1
    assert "earth_fixed" in repr(s) and " + " in repr(s)
    auv = models.remus100()
    x, u = _x0(), np.array([0.0, 0.0, 100.0])
    w = _w(x, np.array([10.0, 5.0, 0.0]), np.array([0.0, 0.0, 3.0]))
    np.testing.assert_allclose(
        Simulator(auv, 0.05, load=s).rhs(0.0, x, u), auv.derivative(x, u, w=w), rtol=1e-12
    )
    with pytest.raises(MarineError, match="Load"):
        a + 1  # type: ignore[operator]


def test_runs_batches_quaternion_form_and_pickles() -> None:
    auv = models.remus100()
    load = earth_fixed_load([0.0, 40.0, 0.0])
    sim = Simulator(auv, 0.05, load=load)
    x0 = np.zeros(12)
    x0[6] = 1.5
    inputs = np.tile([0.0, 0.0, 100.0], (100, 1))
    traj = sim.simulate(x0, inputs)
    free = Simulator(auv, 0.05).simulate(x0, inputs)
    assert traj.x[-1, 1] > free.x[-1, 1] + 0.05  # pushed East
    batch = sim.simulate_batch(np.stack([x0, x0]), inputs)
    np.testing.assert_array_equal(batch[0], traj.x)
    np.testing.assert_array_equal(batch[1], traj.x)
    again = pickle.loads(pickle.dumps(sim))
    assert again.load is not None and repr(again.load) == repr(load)
    np.testing.assert_array_equal(again.simulate(x0, inputs).x, traj.x)
    s2 = pickle.loads(pickle.dumps(load + load))
    assert len(s2) == 2
    q = Simulator(auv, 0.05, attitude="quaternion", load=load)
    xq = q.simulate(np.r_[0, 0, 0, 1, 0, 0, 0, x0[6:]], inputs).x
    np.testing.assert_allclose(xq[-1, :3], traj.x[-1, :3], atol=1e-6)


def test_bad_loads_and_models_are_refused() -> None:
    with pytest.raises(MarineError, match="force"):
        earth_fixed_load([1.0, np.nan, 0.0])
    with pytest.raises(MarineError, match="force"):
        earth_fixed_load([1.0, 2.0])
    with pytest.raises(MarineError, match="moment"):
        earth_fixed_load([1.0, 2.0, 3.0], [np.inf, 0.0, 0.0])
    with pytest.raises(MarineError, match="load must be"):
        Simulator(models.remus100(), 0.05, load="wind")  # type: ignore[arg-type]
    with pytest.raises(MarineError, match="6-DOF"):
        Simulator(models.mariner(), 0.05, load=earth_fixed_load([1.0, 0.0, 0.0]))


def test_module_doctest() -> None:
    assert doctest.testmod(environmental).failed == 0
    assert md.environmental is environmental


def test_morison_load_in_a_sea_is_the_members_load() -> None:
    from marine_dynamics.damping import MorisonMember
    from marine_dynamics.waves import Sea, WaveMember

    sea = Sea(7, [2.5, 0.8, 3.3], direction=0.4, frequencies=30, seed=5)
    member = WaveMember(MorisonMember([0.0, 0.0, 0.3], [0.0, 0.0, 1.0], 0.2, 1.0, 1.1), 1.0)
    load = environmental.morison_load(sea, [member])
    auv = models.remus100()
    x, u = _x0(), np.array([0.0, 0.0, 100.0])
    x[2] = 0.2  # near the surface, so the member is wet
    comps = sea.components
    waves = comps[:, [0, 1, 3, 4]]  # [a, omega, direction, phase]
    for t in (0.0, 3.7):
        w = member.load(t, x[:6], x[6:], waves)
        assert np.linalg.norm(w) > 0.0
        got = Simulator(auv, 0.05, load=load).rhs(t, x, u)
        np.testing.assert_allclose(got, auv.derivative(x, u, w=w), rtol=1e-9, atol=1e-9)
    again = pickle.loads(pickle.dumps(load))
    np.testing.assert_array_equal(
        Simulator(auv, 0.05, load=again).rhs(1.0, x, u),
        Simulator(auv, 0.05, load=load).rhs(1.0, x, u),
    )
    with pytest.raises(MarineError, match="members"):
        environmental.morison_load(sea, [])


def test_wind_load_is_the_wind_modules_load() -> None:
    from marine_dynamics import wind

    otter = models.otter()
    params = [0.8, 2.0, 0.3, 0.0, 2.0]  # A_Fw, A_Lw, s_H, s_L, L_oa (m^2, m)
    load = environmental.wind_load("blendermann", params, 12.0, 2.0, ship_type=1)
    x = np.zeros(14)
    x[5], x[6], x[7] = 0.5, 1.2, 0.1
    u = np.array([50.0, 50.0])
    v_rw, gamma, _, _ = wind.relative_wind(x[6], x[7], x[5], 12.0, 2.0)
    w = np.ravel(wind.blendermann_load(gamma, v_rw, 1, *params))
    assert np.linalg.norm(w) > 0.0
    got = Simulator(otter, 0.05, load=load).rhs(0.0, x, u)
    np.testing.assert_allclose(got, otter.derivative(x, u, w=w), rtol=1e-9, atol=1e-9)
    gusty = environmental.wind_load(
        "blendermann", params, 12.0, 2.0, ship_type=1, gust=("froya", 12.0, 10.0), seed=3
    )
    a = Simulator(otter, 0.05, load=gusty).rhs(0.0, x, u)
    b = Simulator(otter, 0.05, load=gusty).rhs(40.0, x, u)
    assert not np.array_equal(a, b)  # the gust makes it time-varying
    again = pickle.loads(pickle.dumps(gusty))
    np.testing.assert_array_equal(Simulator(otter, 0.05, load=again).rhs(40.0, x, u), b)
    with pytest.raises(MarineError, match="ship_type"):
        environmental.wind_load("blendermann", params, 12.0, 2.0)
    with pytest.raises(MarineError, match="model"):
        environmental.wind_load("bogus", params, 12.0, 2.0)
    with pytest.raises(MarineError, match="parameters"):
        environmental.wind_load("isherwood", params, 12.0, 2.0)
    with pytest.raises(MarineError, match="speed"):
        environmental.wind_load("blendermann", params, -1.0, 2.0, ship_type=1)
