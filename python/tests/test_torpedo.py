"""The torpedo AUV with configurable fins: PythonVehicleSimulator reference cases, forms,
simulation, errors (tests/reference/pvs_torpedo.json, as tests/tests/pvs_torpedo.rs)."""

from __future__ import annotations

import copy
import pickle
from typing import Any

import numpy as np
import pytest
from conftest import load_reference

import marine_dynamics as md
from marine_dynamics import MarineError, models

RPM = 2.0 * np.pi / 60.0


@pytest.fixture(scope="module")
def reference() -> dict[str, Any]:
    return load_reference("pvs_torpedo.json")


def check(label: str, got: np.ndarray, want: np.ndarray) -> None:
    scale = float(np.max(np.abs(want)))
    err = np.abs(got - want)
    ok = (err <= 1e-9 * np.abs(want)) | (err <= 1e-12 * scale)
    assert ok.all(), f"{label}: {got}, PythonVehicleSimulator {want}"


def test_every_reference_case(reference: dict[str, Any]) -> None:
    cases = reference["cases"]
    assert len(cases) >= 6
    for c in cases:
        auv = models.torpedo(
            water_density=1026.0,
            gravity=9.81,
            current_speed=c["V_c"],
            current_direction=c["beta_c"],
        )
        act = np.asarray(c["actuators"], dtype=np.float64)
        act[4] *= RPM
        x = np.concatenate([c["eta"], c["nu"], act])
        f = auv.derivative(x, act)
        check(c["label"], f[6:12], np.asarray(c["nu_dot"]))
        check(c["label"], f[:6], np.asarray(c["eta_dot"]))
        np.testing.assert_allclose(f[12:], 0.0, atol=1e-12)
    m = models.torpedo(water_density=1026.0, gravity=9.81).mass_matrix()
    np.testing.assert_allclose(m, np.asarray(reference["mass_matrix"]), rtol=1e-12, atol=1e-12)


def x0() -> np.ndarray:
    x = np.zeros(17)
    x[2], x[6] = 5.0, 1.5
    return x


def to_quaternion(x: np.ndarray) -> np.ndarray:
    q = md.kinematics.quaternion.from_euler(x[3:6])
    return np.concatenate([x[:3], q, x[6:]])


def test_forms_and_servo_limits() -> None:
    auv = models.torpedo(current_speed=0.3, current_direction=0.7, current_vertical=0.02)
    assert len(auv.state_names) == 17 and len(auv.quaternion_state_names) == 18
    assert auv.input_names[-1] == "n_cmd"
    x = x0()
    x[12:16] = [0.1, -0.1, 0.05, -0.05]
    x[16] = 1200 * RPM
    u = np.array([0.2, -0.2, 0.1, -0.1, 1000 * RPM])
    fe = auv.derivative(x, u)
    fq = auv.derivative(to_quaternion(x), u)
    np.testing.assert_allclose(fq[7:], fe[6:], rtol=1e-12, atol=1e-12)
    t_fin, lim = auv.fin_servo
    assert (t_fin, lim) == (0.1, pytest.approx(np.deg2rad(15.0)))
    # Commands beyond the limit are saturated (and 1e4 rad/s, 63 x the limit, is reported).
    with pytest.warns(md.MarineWarning, match=r"u\[4\] = 10000 .*rpm"):
        f = auv.derivative(x, [1.0, -1.0, 1.0, -1.0, 1e4])
    assert f[12] == pytest.approx((lim - 0.1) / 0.1)
    assert f[16] == pytest.approx((1525 * RPM - 1200 * RPM) / 0.1)
    big = np.tile([1.0, -1.0, 1.0, -1.0, 1e4], (200, 1))
    with pytest.warns(md.MarineWarning, match="rpm"):  # 1e4 rad/s: far above the limit
        traj = md.Simulator(auv, 0.01, "rk4").simulate(x0(), big)
    assert np.all(np.abs(traj.x[:, 12:16]) <= lim + 1e-12)
    assert np.all(traj.x[:, 16] <= 1525 * RPM + 1e-9)


def test_custom_fins_and_pickling() -> None:
    g = np.pi / 4 * np.array([1.0, 3.0, 5.0, 7.0])
    fins = np.column_stack(
        [
            np.full(4, 0.00665),
            np.full(4, 0.6),
            np.zeros(4),
            np.full(4, -0.8),
            0.1 * np.cos(g),
            0.1 * np.sin(g),
            g,
        ]
    )
    auv = models.torpedo(fins=fins, fin_limit=np.deg2rad(25.0))
    np.testing.assert_allclose(auv.fins, fins, rtol=1e-15, atol=1e-15)
    assert auv.fin_servo[1] == pytest.approx(np.deg2rad(25.0))
    x = x0()
    x[12:16] = 0.1  # uniform X-tail deflection: roll only
    f = auv.derivative(x, x[12:])
    default = models.torpedo().derivative(np.r_[x[:12], np.zeros(5)], np.zeros(5))
    assert abs(f[9] - default[9]) > 1e-3  # a roll acceleration
    for a in (pickle.loads(pickle.dumps(auv)), copy.deepcopy(auv)):
        np.testing.assert_array_equal(a.derivative(x, x[12:]), f)
        assert repr(a) == repr(auv)


@pytest.mark.parametrize("attitude", ["euler", "quaternion"])
def test_simulate_dive_and_turn(attitude: str) -> None:
    sim = md.Simulator(models.torpedo(), 0.02, "rk4", attitude)
    start = x0() if attitude == "euler" else to_quaternion(x0())
    d = np.deg2rad(5.0)
    traj = sim.simulate(start, np.tile([d, -d, d, -d, 1400 * RPM], (500, 1)))
    assert traj.x.shape == (501, sim.n_x)
    assert np.all(np.isfinite(traj.x))
    assert sim.craft.speed(traj.x[-1]) > 1.5


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: models.torpedo(fins=np.zeros((4, 7))), r"fins\[0\]: area must be > 0"),
        (lambda: models.torpedo(fins=np.ones((3, 7))), r"fins must have shape \(4, 7\)"),
        (lambda: models.torpedo(fin_time_constant=0.0), "time_constant"),
        (lambda: models.torpedo(fin_limit=-0.1), "fin servo"),
        (lambda: models.torpedo(water_density=0.0), "water_density"),
        (lambda: models.torpedo(current_speed=-1.0), "current_speed"),
        (
            lambda: models.torpedo().derivative(np.zeros(12), np.zeros(5)),
            r"x must have shape \(17,\)",
        ),
        (
            lambda: models.torpedo().derivative(np.zeros(17), np.zeros(3)),
            r"u must have shape \(5,\)",
        ),
        (lambda: models.torpedo().derivative(np.r_[np.nan, np.zeros(16)], np.zeros(5)), "finite"),
    ],
)
def test_bad_input(build, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(MarineError, match=message):
        build()
