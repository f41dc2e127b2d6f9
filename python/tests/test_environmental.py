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
