"""The REMUS 100 with Prestero's coefficients: steady states from the tables, forms, errors."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from conftest import load_reference

import marine_dynamics as md
from marine_dynamics import MarineError, Simulator, models, trim

DEG = np.pi / 180.0


def test_straight_running_equilibrium() -> None:
    auv = models.remus100_prestero(gravity=306.0 / 30.51)  # W = B
    u_ss = auv.straight_running_speed(3.86)
    assert u_ss == pytest.approx(np.sqrt(3.86 / 1.62), rel=1e-12)
    _, w, _ = auv.mass_weight_buoyancy
    phi = np.arcsin(-0.543 / (0.0196 * w))
    x = np.zeros(12)
    x[3], x[6] = phi, u_ss
    np.testing.assert_allclose(auv.derivative(x, [0.0, 0.0, 3.86])[6:], 0.0, atol=1e-12)


def test_forms_agree_and_pickle() -> None:
    auv = models.remus100_prestero(current_speed=0.2, current_direction=0.5)
    x = np.array([1, -2, 5, 0.1, -0.15, 0.7, 1.4, 0.1, -0.05, 0.02, -0.03, 0.05])
    xq = np.concatenate([x[:3], md.kinematics.quaternion.from_euler(x[3:6]), x[6:]])
    u = np.array([0.1, -0.05, 3.0])
    np.testing.assert_allclose(auv.derivative(xq, u)[7:], auv.derivative(x, u)[6:], atol=1e-12)
    clone = pickle.loads(pickle.dumps(models.remus100_prestero(coefficients="unadjusted")))
    assert "coefficients='unadjusted'" in repr(clone)
    assert "coefficients='adjusted'" in repr(models.remus100_prestero())
    x2 = x.copy()
    x2[7] = 0.3
    assert not np.allclose(clone.derivative(x2, u), models.remus100_prestero().derivative(x2, u))
    traj = md.Simulator(auv, 0.05, "rk4", "quaternion").simulate(xq, np.tile(u, (20, 1)))
    assert traj.x.shape == (21, 13)


def test_bad_input() -> None:
    with pytest.raises(MarineError, match="coefficients must be one of"):
        models.remus100_prestero(coefficients="table_b1")
    with pytest.raises(MarineError, match="gravity"):
        models.remus100_prestero(gravity=0.0)
    with pytest.raises(MarineError, match="thrust"):
        models.remus100_prestero().straight_running_speed(-1.0)
    with pytest.raises(MarineError, match=r"\(12,\)"):
        models.remus100_prestero().derivative(np.zeros(5), np.zeros(3))


def test_derivative_matches_the_thesis_simulation_code() -> None:
    # tests/reference/prestero_thesis_remus.json: the equations of the thesis's REMUS.m
    # (Appendix E.1.2) with Appendix B's coefficients; states [nu; eta], fins [delta_s, delta_r].
    ref = load_reference("prestero_thesis_remus.json")
    auv = models.remus100_prestero(gravity=ref["parameters"]["g"])
    assert auv.mass_weight_buoyancy[2] == ref["parameters"]["B"]
    for case in ref["cases"]:
        xt = np.array(case["x_thesis"])
        want = np.array(case["xdot_thesis"])
        u = [case["delta_r"], case["delta_s"], 3.86]
        got = auv.derivative(np.concatenate([xt[6:], xt[:6]]), u)
        np.testing.assert_allclose(
            np.concatenate([got[6:], got[:6]]), want, rtol=0, atol=1e-12 * np.abs(want).max()
        )


def test_the_thesis_turn_rate_at_four_degrees_of_rudder() -> None:
    # Prestero 2001, 7.5.1 and 8.3: about 10 deg/s of yaw rate at about 4 deg of rudder, depth
    # held. Fly the model with a depth controller on the stern planes (positive delta_s pitches
    # the nose down), then trim from where it settled.
    auv = models.remus100_prestero()
    lim = 13.6 * DEG

    def controller(t: float, x: np.ndarray) -> list[float]:
        ds = float(np.clip(-0.3 * (x[2] - 5.0) + 1.5 * x[4] + 0.8 * x[10], -lim, lim))
        return [4 * DEG if t > 10 else 0.0, ds, 3.86]

    x0 = np.zeros(12)
    x0[2], x0[3], x0[6] = 5.0, -5 * DEG, 1.54  # Table 8.1's initial conditions
    run = Simulator(auv, 0.02).simulate_closed_loop(x0, controller, 2500)
    t = trim.trim(
        auv,
        run.x[-1],
        run.u[-1],
        free_states=["phi", "theta", "u", "v", "w", "p", "q", "r"],
        free_inputs=["delta_s"],
        constrained=["z", "phi", "theta", "u", "v", "w", "p", "q", "r"],
    )
    assert abs(t.x_dot[2]) < 1e-9  # depth held
    assert t.x_dot[5] / DEG == pytest.approx(-9.09, abs=0.01)  # to port, ~10 deg/s
    assert run.x[-1, 11] == pytest.approx(t["r"], abs=2e-3)
    # straight and level flight: the roll offset of 4.6.2
    x1 = np.zeros(12)
    x1[6] = 1.5
    level = trim.trim(
        auv,
        x1,
        [0.0, 0.0, 3.86],
        free_states=["phi", "theta", "u", "v", "w"],
        free_inputs=["delta_r", "delta_s"],
    )
    assert level["phi"] / DEG == pytest.approx(-5.3, abs=0.1)
