"""Issue 14 item 4: no silent unit traps (rpm for rad/s, degrees for rad), and the small
correctness helpers of item 8 from Python."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest

from marine_dynamics import (
    MarineError,
    MarineWarning,
    Simulator,
    damping,
    linear,
    models,
    mss,
    unit_checks,
)


def test_marine_warning_is_a_user_warning() -> None:
    assert issubclass(MarineWarning, UserWarning)


def test_rpm_passed_as_rad_s_warns_in_every_simulator_path() -> None:
    m = models.remus100()
    sim = Simulator(m, 0.05)
    x0 = np.zeros(12)
    x0[6] = 1.0
    ok = np.array([0.0, 0.0, 120.0])  # rad/s, below the 159.7 rad/s limit
    rpm = np.array([0.0, 0.0, 1200.0])  # "1200 rpm" as rad/s: 7.5 x the limit
    sim.step(x0, ok)
    sim.simulate(x0, np.tile(ok, (3, 1)))
    with pytest.warns(MarineWarning, match=r"u\[2\] = 1200 .*rpm"):
        sim.step(x0, rpm)
    with pytest.warns(MarineWarning, match="rpm"):
        sim.rhs(0.0, x0, rpm)
    with pytest.warns(MarineWarning, match="rpm"):
        sim.simulate(x0, np.tile(rpm, (3, 1)))
    with pytest.warns(MarineWarning, match="rpm"):
        sim.simulate_batch(np.tile(x0, (2, 1)), np.tile(rpm, (2, 3, 1)))
    with pytest.warns(MarineWarning, match="rpm"):
        sim.simulate_closed_loop(x0, lambda t, x: rpm, 2)
    # Twice the limit (a saturating command, not a unit slip) is silent; so is 5 x exactly.
    sim.step(x0, [0.0, 0.0, 2 * 159.0])
    sim.step(x0, [0.0, 0.0, 5 * 159.69])


def test_unit_checks_configurable() -> None:
    sim = Simulator(models.otter(), 0.05)
    x0 = np.zeros(14)
    bad = np.array([1000.0, 0.0])  # Otter limit about 104 rad/s
    with unit_checks.unit_checks("raise"), pytest.raises(MarineError, match="rpm"):
        sim.step(x0, bad)
    with unit_checks.unit_checks("ignore"):
        sim.step(x0, bad)
    assert unit_checks.get_unit_checks() == "warn"
    with warnings.catch_warnings():
        warnings.simplefilter("error", MarineWarning)
        with pytest.raises(MarineWarning):
            sim.step(x0, bad)
    with pytest.raises(MarineError, match="mode"):
        unit_checks.set_unit_checks("loud")


def test_other_shaft_models_and_models_without_shafts() -> None:
    for build, n_x, moving, u in (
        (models.container, 10, {4: 5.0, 9: 10.0}, [0.0, 200.0]),
        (models.tanker, 8, {3: 5.0, 7: 5.0}, [0.0, 80.0]),
        (models.npsauv, 17, {6: 1.0}, [0, 0, 0, 0, 1500.0]),
    ):
        sim = Simulator(build(), 0.1)
        x0 = np.zeros(n_x)
        for i, v in moving.items():
            x0[i] = v
        with pytest.warns(MarineWarning, match="rpm"):
            sim.rhs(0.0, x0, u)
    # A craft takes forces (N), never a shaft speed: no check.
    assert unit_checks.shaft_inputs(models.supply()) == ()


def test_direction_in_degrees_warns() -> None:
    with pytest.warns(MarineWarning, match="current_direction = 170"):
        models.remus100(current_speed=0.5, current_direction=170)
    with pytest.warns(MarineWarning, match="degrees"):
        models.otter(current_direction=-400.0)
    models.remus100(current_speed=0.5, current_direction=-6.0)  # in [-2 pi, 2 pi]: silent


def test_mss_layer_keeps_mss_units_silently() -> None:
    # MSS's remus100 takes rpm: 1200 rpm is a normal command there.
    x = np.zeros(12)
    x[0] = 1.0
    xdot, _, _ = mss.remus100(x, [0.0, 0.0, 1200.0])
    assert np.all(np.isfinite(xdot))


def test_pd_rule_and_vessel_parallel_rate_from_python() -> None:
    assert damping.time_constant_from_natural_period(100.0, 0.1) == pytest.approx(159.15494309)
    assert damping.time_constant_from_natural_period(150.0, 0.1) == pytest.approx(238.73241463)
    with pytest.raises(MarineError, match="zeta"):
        damping.time_constant_from_natural_period(100.0, 0.0)
    eta_p = np.array([10.0, -5.0, 0, 0, 0, 0.3])
    nu = np.array([1.0, 0, 0, 0, 0, 0.1])
    np.testing.assert_allclose(
        linear.vessel_parallel_rate(eta_p, nu), [0.5, -1.0, 0, 0, 0, 0.1], 0, 1e-15
    )


def test_directions_elsewhere_warn() -> None:
    from marine_dynamics import current, thrusters

    with pytest.warns(MarineWarning, match="direction = 170"):
        current.current_velocity_ned(1.0, 170.0)
    with pytest.warns(MarineWarning, match="azimuth"):
        thrusters.direction_from_angles(90.0, 0.0)
    x = np.zeros(12)
    with pytest.warns(MarineWarning, match="betaVc"):
        mss.remus100(x, [0.0, 0.0, 0.0], 0.5, 170.0)
    with pytest.warns(MarineWarning, match="beta_c"):
        mss.otter(x, [0.0, 0.0], 25.0, [0.0, 0.0, 0.0], 0.5, 200.0)


def test_maneuvering_trials_check_the_base_input() -> None:
    from marine_dynamics import maneuvering

    ship = models.container()
    x0 = np.zeros(10)
    x0[4], x0[9] = 7.0, 10.0
    with pytest.warns(MarineWarning, match="rpm"):
        maneuvering.turning_circle(
            ship, x0, 0.3, t_execute=1.0, t_final=3.0, dt=0.5, base_input=[0.0, 100.0]
        )


# -- the native check (issue 14 item 4 and the Simulator's fast path) -------------------------


# (builder, state, index of a shaft input): states at which every model's derivative is finite.
def _shaft_cases() -> list[tuple[str, Any, np.ndarray, int]]:
    def state(n_x: int, moving: dict[int, float]) -> np.ndarray:
        x = np.zeros(n_x)
        for i, v in moving.items():
            x[i] = v
        return x

    return [
        ("remus100", models.remus100(), state(12, {6: 1.0}), 2),
        ("npsauv", models.npsauv(), state(17, {6: 1.0}), 4),
        ("torpedo", models.torpedo(), state(17, {6: 1.0}), 4),
        ("otter", models.otter(), state(14, {}), 1),
        ("container", models.container(), state(10, {4: 5.0, 9: 10.0}), 1),
        ("tanker", models.tanker(), state(8, {3: 5.0, 7: 5.0}), 1),
        ("supply_propelled", models.supply_propelled(), state(12, {}), 5),
    ]


SHAFT_CASES = _shaft_cases()


@pytest.mark.parametrize(("name", "model", "x", "i"), SHAFT_CASES, ids=[c[0] for c in SHAFT_CASES])
def test_model_derivative_checks_shaft_commands(name: str, model: Any, x: Any, i: int) -> None:
    lim = dict(model.shaft_inputs)[i]
    u = np.zeros(model.n_u)
    u[i] = unit_checks.SHAFT_FACTOR * lim  # exactly the factor: silent (warnings are errors)
    model.derivative(x, u)
    u[i] = -unit_checks.SHAFT_FACTOR * lim * 1.001
    with pytest.warns(MarineWarning, match=rf"u\[{i}\] = .* times the model's limit") as rec:
        f_warn = model.derivative(x, u)
    # The warning points at the caller of derivative (this file), not at the package.
    assert rec[0].filename == __file__
    with unit_checks.unit_checks("raise"), pytest.raises(MarineError, match="rpm"):
        model.derivative(x, u)
    with unit_checks.unit_checks("ignore"):
        np.testing.assert_array_equal(model.derivative(x, u), f_warn)


def test_shaft_inputs_are_the_models_own_limits() -> None:
    remus = models.remus100()
    assert unit_checks.shaft_inputs(remus) == ((2, remus.input_limits[1]),)
    assert remus.shaft_inputs == [(2, remus.input_limits[1])]
    otter = models.otter()
    lim = max(abs(v) for v in otter.propeller_limits)
    assert unit_checks.shaft_inputs(otter) == ((0, lim), (1, lim))
    supply = models.supply_propelled()
    assert unit_checks.shaft_inputs(supply) == tuple(enumerate(np.abs(supply.shaft_limits)))
    assert unit_checks.shaft_inputs(models.container()) == (
        (1, models.container().max_shaft_speed),
    )
    torpedo = models.torpedo()
    assert unit_checks.shaft_inputs(torpedo) == ((4, torpedo.shaft_dynamics[1]),)
    # Models without shaft-speed commands, and objects that are not models.
    for m in (models.supply(), models.mariner(), models.frigate(8.0)):
        assert m.shaft_inputs == [] and unit_checks.shaft_inputs(m) == ()
    assert unit_checks.shaft_inputs(object()) == ()


def test_warnings_point_at_the_caller_in_every_simulator_path() -> None:
    sim = Simulator(models.remus100(), 0.05)
    x0 = np.zeros(12)
    x0[6] = 1.0
    rpm = np.array([0.0, 0.0, 1200.0])
    calls = [
        lambda: sim.step(x0, rpm),
        lambda: sim.rhs(0.0, x0, rpm),
        lambda: sim.simulate(x0, np.tile(rpm, (3, 1))),
        lambda: sim.simulate_batch(np.tile(x0, (2, 1)), np.tile(rpm, (3, 1))),
        lambda: sim.simulate_closed_loop(x0, lambda t, x: rpm, 1),
    ]
    for call in calls:
        with pytest.warns(MarineWarning, match=r"u\[2\] = 1200 ") as rec:
            call()
        assert rec[0].filename == __file__


def test_simulate_scans_every_row_and_raises_before_running() -> None:
    sim = Simulator(models.supply_propelled(), 0.02, "semi_implicit_euler")
    x0 = np.zeros(12)
    cmd = np.array([50, 50, -50, -50, 100, 100]) * 2 * np.pi / 60
    u = np.tile(cmd, (5000, 1))
    traj = sim.simulate(x0, u)
    # A float64 array is used as given (no copy); other input is converted once.
    assert traj.u is u and traj.u.shape == (5000, 6)
    listed = sim.simulate(x0, np.tile([0, 0, 0, 0, 1, 1], (4, 1)).tolist())
    assert listed.u.dtype == np.float64 and listed.u.shape == (4, 6)
    lim = dict(sim.craft.shaft_inputs)
    u[-1, 3] = -6 * lim[3]  # one command in the last row
    with pytest.warns(MarineWarning, match=r"u\[3\] = .* 6 times"):
        sim.simulate(x0, u)
    with unit_checks.unit_checks("raise"), pytest.raises(MarineError, match=r"u\[3\]"):
        sim.simulate(x0, u)
    batch = np.stack([np.tile(cmd, (10, 1)), np.tile(cmd, (10, 1))])
    batch[1, 4, 0] = 7 * lim[0]
    with pytest.warns(MarineWarning, match=r"u\[0\] = .* 7 times"):
        sim.simulate_batch(np.zeros((2, 12)), batch)


def test_mss_layer_is_silent_even_for_large_commands_in_its_units() -> None:
    # MSS's remus100 takes rpm and saturates: 10^5 rpm is a (saturated) MSS command, not a
    # rad/s slip; the mss layer never reports the idiomatic API's rad/s check.
    x = np.zeros(12)
    x[0] = 1.0
    xdot, _, _ = mss.remus100(x, [0.0, 0.0, 1e5])
    assert np.all(np.isfinite(xdot))
