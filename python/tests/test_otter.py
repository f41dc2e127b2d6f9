"""The Otter USV: MSS reference cases from Python, Euler/quaternion forms, simulation, errors.

``mss.otter`` is checked against tests/reference/mss_otter.json with the tolerance of
tests/tests/mss_otter.rs (see tests/reference/README.md for the patched MSS it came from).
"""

from __future__ import annotations

import copy
import pickle
from typing import Any

import numpy as np
import pytest
from conftest import load_reference

import marine_dynamics as md
from marine_dynamics import MarineError, models, mss


@pytest.fixture(scope="module")
def reference() -> dict[str, Any]:
    return load_reference("mss_otter.json")


def check(label: str, got: np.ndarray, want: np.ndarray) -> None:
    """As tests/tests/mss_otter.rs: |err| <= 1e-9 |want| or <= 1e-12 max|want|."""
    assert got.shape == want.shape, label
    scale = float(np.max(np.abs(want)))
    err = np.abs(got - want)
    ok = (err <= 1e-9 * np.abs(want)) | (err <= 1e-12 * scale)
    assert ok.all(), f"{label}: xdot = {got}, MSS {want}"


def test_every_mss_case(reference: dict[str, Any]) -> None:
    cases = reference["cases"]["otter"]
    assert len(cases) >= 8
    for case in cases:
        x, n, mp, rp, v_c, beta_c = case["args"]
        xdot, speed, m, b_prop, n_min, n_max = mss.otter(x, n, mp, rp, v_c, beta_c)
        check(case["label"], xdot, np.asarray(case["out"][0], dtype=np.float64))
        assert speed == pytest.approx(case["out"][1], rel=1e-12)
        np.testing.assert_allclose(m, np.asarray(case["out"][2]), rtol=1e-12, atol=1e-12)
        assert b_prop.shape == (2, 2) and n_min < 0 < n_max


def test_mss_defaults(reference: dict[str, Any]) -> None:
    d = reference["defaults"]
    xdot, speed, m, b_prop, n_min, n_max = mss.otter()
    assert xdot.shape == (12,) and speed == 0.0
    np.testing.assert_allclose(m, np.asarray(d["mass_matrix"]), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(b_prop, np.asarray(d["B_prop"]), rtol=1e-14)
    assert n_min == pytest.approx(d["n_min"], rel=1e-14)
    assert n_max == pytest.approx(d["n_max"], rel=1e-14)


def state() -> np.ndarray:
    return np.array(
        [1.0, -2.0, 0.05, 0.04, -0.03, 0.7, 1.4, 0.1, -0.05, 0.02, -0.03, 0.05, 70.0, 90.0]
    )


def to_quaternion(x: np.ndarray) -> np.ndarray:
    q = md.kinematics.quaternion.from_euler(x[3:6])
    return np.concatenate([x[:3], q, x[6:]])


def test_forms_names_and_limits() -> None:
    usv = models.otter(30.0, [0.1, -0.05, -0.3], current_speed=0.4, current_direction=1.0)
    x = state()
    u = [60.0, -20.0]
    fe = usv.derivative(x, u)
    fq = usv.derivative(to_quaternion(x), u)
    np.testing.assert_allclose(fq[7:], fe[6:], rtol=1e-12, atol=1e-10)
    np.testing.assert_allclose(fq[:3], fe[:3], rtol=1e-12, atol=1e-12)
    assert usv.state_names[-2:] == ["n1", "n2"] and len(usv.state_names) == 14
    assert len(usv.quaternion_state_names) == 15
    assert usv.input_names == ["n1_cmd", "n2_cmd"]
    n_min, n_max = usv.propeller_limits
    # Commands beyond the limits are saturated: the shaft rates are (sat(cmd) - n)/T_n (and
    # 1e4 rad/s, 96 x the limit, is reported as a probable rpm).
    with pytest.warns(md.MarineWarning, match="rpm"):
        f = usv.derivative(x, [1e4, -1e4])
    assert f[12] == pytest.approx((n_max - 70.0) / 0.1)
    assert f[13] == pytest.approx((n_min - 90.0) / 0.1)
    assert usv.draft == pytest.approx(85.0 / 1025.0 / 0.4, rel=1e-12)
    np.testing.assert_array_equal(usv.payload_position, [0.1, -0.05, -0.3])


@pytest.mark.parametrize("attitude", ["euler", "quaternion"])
def test_simulate_turn(attitude: str) -> None:
    sim = md.Simulator(models.otter(), 0.02, "rk4", attitude)
    assert (sim.n_x, sim.n_u) == ((14, 2) if attitude == "euler" else (15, 2))
    x0 = np.zeros(14)
    if attitude == "quaternion":
        x0 = to_quaternion(x0)
    u = np.tile([100.0, 50.0], (1500, 1))
    traj = sim.simulate(x0, u)
    assert traj.x.shape == (1501, sim.n_x)
    n_min, n_max = sim.craft.propeller_limits
    assert np.all(traj.x[:, -2:] <= n_max + 1e-9) and np.all(traj.x[:, -2:] >= n_min - 1e-9)
    # It turns to starboard (port propeller faster) and holds its speed.
    assert sim.craft.speed(traj.x[-1]) > 1.0
    batch = sim.simulate_batch(np.stack([x0, x0]), u)
    np.testing.assert_array_equal(batch[1], traj.x)


def test_euler_and_quaternion_trajectories_agree() -> None:
    usv = models.otter(20.0, [0.05, 0.0, -0.3], current_speed=0.3, current_direction=0.8)
    u = np.vstack([np.tile([90.0, 40.0], (500, 1)), np.tile([30.0, 95.0], (500, 1))])
    x0 = np.zeros(14)
    x0[6] = 1.0
    te = md.Simulator(usv, 0.02, "rk4", "euler").simulate(x0, u).x
    tq = md.Simulator(usv, 0.02, "rk4", "quaternion").simulate(to_quaternion(x0), u).x
    np.testing.assert_allclose(tq[:, :3], te[:, :3], atol=1e-6)
    np.testing.assert_allclose(tq[:, 7:], te[:, 6:], atol=1e-6)
    assert abs(te[500, 5]) > 0.5  # it turned


def test_pickling() -> None:
    usv = models.otter(10.0, [0.1, 0.0, -0.2], current_speed=0.2, propeller_time_constant=0.2)
    x, u = state(), [50.0, 40.0]
    for a in (pickle.loads(pickle.dumps(usv)), copy.deepcopy(usv)):
        np.testing.assert_array_equal(a.derivative(x, u), usv.derivative(x, u))
        assert repr(a) == repr(usv)


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: models.otter(-1.0), "payload_mass"),
        (lambda: models.otter(46.0), "payload_mass"),
        (lambda: models.otter(float("nan")), "payload_mass"),
        (lambda: models.otter(10.0, [0.0, np.inf, 0.0]), "payload_position"),
        (lambda: models.otter(10.0, [0.0, 0.0]), r"payload_position must have shape \(3,\)"),
        (lambda: models.otter(water_density=-1.0), "water_density"),
        (lambda: models.otter(current_speed=-0.5), "current_speed"),
        (lambda: models.otter(propeller_time_constant=0.0), "time_constant"),
        (lambda: mss.otter(np.zeros(12), [0.0, 0.0], -5.0), "payload_mass"),
        (lambda: mss.otter(np.zeros(10)), r"x must have shape \(12,\)"),
        (lambda: mss.otter(np.zeros(12), [1.0]), r"n must have shape \(2,\)"),
        (lambda: mss.otter(np.zeros(12), [np.nan, 0.0]), "finite"),
    ],
)
def test_bad_input(build, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(MarineError, match=message):
        build()


def test_bad_state() -> None:
    usv = models.otter()
    with pytest.raises(MarineError, match=r"x must have shape \(14,\)"):
        usv.derivative(np.zeros(12), [0.0, 0.0])
    with pytest.raises(MarineError, match=r"u must have shape \(2,\)"):
        usv.derivative(np.zeros(14), [0.0, 0.0, 0.0])
    with pytest.raises(MarineError, match="finite"):
        usv.derivative(np.r_[np.nan, np.zeros(13)], [0.0, 0.0])
    with pytest.raises(MarineError, match="quaternion"):
        usv.derivative(np.zeros(15), [0.0, 0.0])
