"""Hostile scalar and array arguments of the building-block bindings (issue #14 item 5).

Scalar parameters (``mass``, ``azimuth``, ``water_density``, ``steps`` ...) reject ``bool``
with ``TypeError`` and an integer beyond the float64 range or a non-finite value with
``MarineError``, each naming the argument in the message itself (not ``OverflowError``, not
``True`` read as ``1.0``). Results that overflow on finite input raise ``MarineError`` naming the
function; exceptions raised by user objects propagate unchanged; loops over user input are
bounded.
"""

from __future__ import annotations

import inspect
import itertools
import json
import math
import subprocess
import sys
import textwrap
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest

import marine_dynamics as md
from marine_dynamics import (
    MarineError,
    added_mass,
    ballast,
    current,
    damping,
    hydrodynamics,
    identification,
    kinematics,
    restoring,
    rigid_body,
    thrusters,
    unit_checks,
)
from marine_dynamics.kinematics import euler, geodetic, quaternion

HUGE = 10**400  # beyond float64: float(HUGE) raises OverflowError


@pytest.fixture(autouse=True)
def _no_unit_warnings() -> Iterator[None]:
    with unit_checks.unit_checks("ignore"):
        yield


def _scalar_functions() -> list[tuple[str, Callable[..., Any], list[str]]]:
    """Public free functions whose required parameters are all annotated ``float``."""
    out = []
    for mod in (damping, restoring, hydrodynamics, added_mass, rigid_body, thrusters, current):
        for name in getattr(mod, "__all__", []):
            f = getattr(mod, name)
            if not inspect.isfunction(f):
                continue
            params = [
                p
                for p in inspect.signature(f).parameters.values()
                if p.default is inspect.Parameter.empty
                and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
            ]
            if params and all(p.annotation in ("float", float) for p in params):
                label = f"{mod.__name__.rsplit('.', 1)[-1]}.{name}"
                out.append((label, f, [p.name for p in params]))
    return out


SCALAR_FUNCTIONS = _scalar_functions()
CASES = [(label, f, names, i) for label, f, names in SCALAR_FUNCTIONS for i in range(len(names))]
IDS = [f"{label}-{names[i]}" for label, _, names, i in CASES]


def test_the_sweep_covers_the_scalar_functions() -> None:
    labels = {label for label, _, _ in SCALAR_FUNCTIONS}
    assert len(labels) >= 15, labels
    assert {"thrusters.direction_from_angles", "current.current_velocity_ned"} <= labels


def _args(names: list[str], i: int, bad: object) -> list[object]:
    return [bad if k == i else 0.5 for k in range(len(names))]


@pytest.mark.parametrize(("label", "f", "names", "i"), CASES, ids=IDS)
def test_bool_is_a_type_error_naming_the_argument(
    label: str, f: Callable[..., Any], names: list[str], i: int
) -> None:
    for bad in (True, np.True_):
        with pytest.raises(TypeError, match=rf"\b{names[i]}\b.*bool"):
            f(*_args(names, i, bad))


@pytest.mark.parametrize(("label", "f", "names", "i"), CASES, ids=IDS)
def test_huge_integer_is_a_marine_error_naming_the_argument(
    label: str, f: Callable[..., Any], names: list[str], i: int
) -> None:
    for bad in (HUGE, -HUGE):
        with pytest.raises(MarineError, match=rf"\b{names[i]}\b.*float64 range"):
            f(*_args(names, i, bad))


@pytest.mark.parametrize(("label", "f", "names", "i"), CASES, ids=IDS)
def test_nan_is_a_marine_error_naming_the_argument(
    label: str, f: Callable[..., Any], names: list[str], i: int
) -> None:
    with pytest.raises(MarineError, match=rf"\b{names[i]}\b"):
        f(*_args(names, i, math.nan))


def test_large_finite_integers_are_numbers() -> None:
    # 10**30 is within the float64 range: an integer, not an error.
    np.testing.assert_allclose(
        thrusters.direction_from_angles(10**30, 0), thrusters.direction_from_angles(1e30, 0.0)
    )
    np.testing.assert_allclose(restoring.metacentric_radius(10**30, 10**30), 1.0)


# -- optional and keyword scalars -------------------------------------------------------------


def _ballast_args() -> tuple[Any, ...]:
    pos = np.array([[-20.0, -15.0, 10.0], [20.0, -15.0, 10.0], [20.0, 15.0, 10.0]])
    pumps = np.tile([10.0, 1.0, 0.63], (3, 1))
    g_r = np.diag([1e6, 1e8, 1e8])
    return (pos, np.ones(3), np.ones(3), pumps, np.eye(3), g_r, np.ones((3, 3)), np.zeros(3))


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda v: restoring.metacentric_radius(1.0, 1.0) if v is None else None, ""),
        (lambda v: damping.reynolds_number(1.0, 1.0, kinematic_viscosity=v), "kinematic_viscosity"),
        (lambda v: added_mass.sphere(1.0, water_density=v), "water_density"),
        (lambda v: ballast.ballast_force(_ballast_args()[0], np.ones(3), gravity=v), "gravity"),
        (lambda v: ballast.simulate(*_ballast_args(), np.zeros(3), dt=v, steps=1), "dt"),
        (lambda v: ballast.simulate(*_ballast_args(), np.zeros(3), tol=v, steps=1), "tol"),
        (lambda v: current.current_velocity_ned(1.0, 0.0, vertical=v), "vertical"),
    ],
    ids=["-", "kinematic_viscosity", "water_density", "gravity", "dt", "tol", "vertical"],
)
def test_keyword_scalars(call: Callable[[Any], Any], name: str) -> None:
    if not name:
        return
    with pytest.raises(TypeError, match=rf"{name}.*bool"):
        call(True)
    with pytest.raises(MarineError, match=rf"{name}.*float64 range"):
        call(HUGE)
    with pytest.raises(MarineError, match=name):
        call(math.inf)


def test_ballast_steps_are_counts_naming_the_argument() -> None:
    args = (*_ballast_args(), np.zeros(3))
    with pytest.raises(MarineError, match=r"steps must be an integer in \[0, 10000000\], got -1"):
        ballast.simulate(*args, steps=-1)
    with pytest.raises(MarineError, match="steps"):
        ballast.simulate(*args, steps=HUGE)
    with pytest.raises(TypeError, match="steps must be an integer, got bool"):
        ballast.simulate(*args, steps=True)
    with pytest.raises(TypeError, match="steps must be an integer, got float"):
        ballast.simulate(*args, steps=10.0)
    assert ballast.simulate(*args, steps=np.int64(3))["status"] in (
        "converged",
        "not_converged",
        "unreachable",
        "pumps_saturated",
        "tank_limit",
    )


def test_ballast_flow_matrix_must_be_finite() -> None:
    pos, areas, vmax, pumps, _, g_r, gains, v0 = _ballast_args()
    flow = np.eye(3)
    flow[1, 1] = math.nan
    with pytest.raises(MarineError, match="flow_matrix must be finite"):
        ballast.simulate(pos, areas, vmax, pumps, flow, g_r, gains, v0, np.zeros(3), steps=1)


def test_identification_tolerance() -> None:
    r = np.tile(np.eye(3), (30, 1, 1))
    z = np.zeros((30, 6))
    with pytest.raises(TypeError, match=r"tolerance.*bool"):
        identification.identify(r, z, z, z, tolerance=True)
    with pytest.raises(MarineError, match=r"tolerance.*float64 range"):
        identification.identify(r, z, z, z, tolerance=HUGE)


def test_geodetic_scalars() -> None:
    with pytest.raises(MarineError):
        geodetic.llh_to_ecef(True, 0.0, 0.0)
    with pytest.raises(MarineError):
        geodetic.llh_to_ecef(0.0, HUGE, 0.0)
    with pytest.raises(TypeError, match=r"mu.*bool"):
        md._native.geodetic_llh_to_ecef(0.0, True, 0.0)
    with pytest.raises(MarineError, match=r"h .*float64 range"):
        md._native.geodetic_llh_to_ecef(0.0, 0.0, HUGE)


# -- array arguments of the kinematics --------------------------------------------------------


@pytest.mark.parametrize("bad", [10**30, True, HUGE, [True, False, True], [10**30, 0, HUGE]])
def test_kinematics_reject_scalars_bools_and_huge_integers(bad: object) -> None:
    for f in (
        euler.rotation,
        euler.transformation,
        kinematics.quaternion.from_euler,
        md.skew,
        md.h_matrix,
    ):
        with pytest.raises(MarineError):
            f(bad)


# -- non-finite results on finite input -------------------------------------------------------

BIG = 1.7e308
ROT45 = [0.0, 0.0, math.pi / 4]


@pytest.mark.parametrize(
    ("call", "function"),
    [
        (lambda: euler.eta_dot([0, 0, 0, *ROT45], [BIG, -BIG, 0, 0, 0, 0]), "euler_eta_dot"),
        (
            lambda: euler.body_velocity([0, 0, 0, *ROT45], [BIG, -BIG, 0, 0, 0, 0]),
            "euler_body_velocity",
        ),
        (
            lambda: quaternion.angular_velocity(quaternion.from_euler(ROT45), [BIG, 0, 0, -BIG]),
            "quat_angular_velocity",
        ),
        (lambda: thrusters.column([BIG, BIG, 0.0], [1.0, -1.0, 0.0]), "thruster_column"),
        (
            lambda: thrusters.configuration_matrix([[BIG, BIG, 0.0]], [[1.0, -1.0, 0.0]]),
            "thrusters_configuration_matrix",
        ),
        (
            lambda: thrusters.configuration_matrix_3dof([1.0, 1.0], [BIG, BIG], [-BIG, -BIG]),
            "thrusters_configuration_matrix_3dof",
        ),
        (
            lambda: thrusters.ThrusterConfiguration(np.full((6, 2), BIG), [10.0, 10.0]),
            "thrusters_matrix_bk",
        ),
    ],
    ids=lambda v: v if isinstance(v, str) else "",
)
def test_overflowing_results_raise_naming_the_function(
    call: Callable[[], Any], function: str
) -> None:
    with pytest.raises(MarineError, match=rf"{function}.*not finite"):
        call()


def test_thruster_tau_overflow() -> None:
    config = thrusters.ThrusterConfiguration(np.full((6, 2), 1e308))
    with pytest.raises(MarineError, match=r"thrusters_tau.*not finite"):
        config.tau([1e308, 1e308])


def _craft() -> md.Craft:
    body = {"mass": 30.0, "r_g": [0.0, 0.0, 0.0], "inertia_cg": np.diag([1.0, 2, 2]).tolist()}
    return md.Craft.from_json(json.dumps({"rigid_body": body}))


def test_craft_methods_refuse_non_finite_results() -> None:
    craft = _craft()
    nu = np.full(6, 1e307)
    with pytest.raises(MarineError, match=r"Craft.coriolis.*not finite"):
        craft.coriolis(nu)
    with pytest.raises(MarineError, match=r"Craft.kinetic_energy.*not finite"):
        craft.kinetic_energy(nu)
    np.testing.assert_allclose(craft.kinetic_energy(np.array([1.0, 0, 0, 0, 0, 0])), 15.0)


# -- exceptions raised by user objects --------------------------------------------------------


@pytest.mark.parametrize("exc", [KeyboardInterrupt, MemoryError])
def test_exceptions_in_user_objects_propagate(exc: type[BaseException]) -> None:
    class HostileArray:
        def __array__(self, dtype: object = None, copy: object = None) -> np.ndarray:
            raise exc("from __array__")

    class HostileInt(int):
        def __float__(self) -> float:
            raise exc("from __float__")

    class HostileIterable:
        def __iter__(self) -> Iterator[object]:
            raise exc("from __iter__")

    with pytest.raises(exc, match="from __array__"):
        euler.rotation(HostileArray())
    with pytest.raises(exc, match="from __array__"):
        thrusters.column(HostileArray(), [1.0, 0.0, 0.0])
    with pytest.raises(exc, match="from __array__"):
        current.relative_velocity(np.zeros(6), np.eye(3), HostileArray())
    with pytest.raises(exc, match="from __float__"):
        thrusters.direction_from_angles(HostileInt(1), 0.0)
    with pytest.raises(exc, match="from __float__"):
        restoring.metacentric_radius(HostileInt(1), 1.0)
    with pytest.raises(exc, match="from __float__"):
        thrusters.configuration_matrix_3dof([HostileInt(1)], [0.0], [0.0])
    with pytest.raises(exc, match="from __float__"):
        hydrodynamics.cross_flow_drag(1.0, 0.5, 0.1, np.zeros(6), model=HostileInt(1))
    with pytest.raises(exc, match="from __iter__"):
        thrusters.configuration_matrix_3dof(HostileIterable(), [0.0], [0.0])


def test_thruster_kinds_reject_bools_and_huge_integers() -> None:
    with pytest.raises(MarineError, match=r"kinds\[1\]"):
        thrusters.configuration_matrix_3dof(["main", True], [0.0, 1.0], [0.0, 1.0])
    with pytest.raises(MarineError, match=r"kinds\[0\]"):
        thrusters.configuration_matrix_3dof([HUGE], [0.0], [0.0])
    b = thrusters.configuration_matrix_3dof(["main", np.float32(0.5)], [0.0, 1.0], [0.0, 1.0])
    assert b.shape == (3, 2)


def test_endless_thruster_kinds_are_bounded() -> None:
    with pytest.raises(MarineError, match="kinds must have at most"):
        thrusters.configuration_matrix_3dof(itertools.repeat(0.0), [0.0], [0.0])


def test_cross_flow_drag_model_rejects_bool() -> None:
    with pytest.raises(MarineError, match="model must be"):
        hydrodynamics.cross_flow_drag(1.0, 0.5, 0.1, np.zeros(6), model=True)


def test_unit_checks_let_huge_integers_reach_the_argument_checks() -> None:
    # The rpm/degree checks run before the native call: a huge integer must not escape from
    # them as OverflowError.
    with unit_checks.unit_checks("warn"):
        with pytest.raises(MarineError, match="azimuth"):
            thrusters.direction_from_angles(HUGE, 0.0)
        with pytest.raises(MarineError, match="direction"):
            current.current_velocity_ned(1.0, -HUGE)
        sim = md.Simulator(md.models.remus100(), 0.1)
        with pytest.raises(MarineError):
            sim.step(np.zeros(sim.n_x), [0.0, 0.0, HUGE])


def test_long_ballast_simulation_answers_ctrl_c() -> None:
    # 10^7 steps with 8 tanks and 6 pumps take seconds; Ctrl-C (here interrupt_main, 0.3 s in)
    # must stop the call within a fraction of that, not when the loop ends, and stop the
    # worker thread's loop as well (it polls a flag the interrupt sets).
    code = """
        import _thread, signal, sys, threading, time
        import numpy as np
        # A parent that ignores SIGINT passes that on, and interrupt_main then does nothing.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        from marine_dynamics import ballast
        n, m = 8, 6
        pos = np.c_[np.linspace(-20, 20, n), np.tile([-15.0, 15.0], n // 2), np.full(n, 10.0)]
        flow = np.zeros((n, m))
        for j in range(m):
            flow[j, j], flow[j + 1, j] = 1.0, -1.0
        args = (pos, np.ones(n), np.full(n, 5.0), np.tile([10.0, 1.0, 0.63], (m, 1)), flow,
                np.diag([1e6, 1e8, 1e8]), np.ones((3, 3)), np.ones(n), np.zeros(3))
        t = time.perf_counter()
        ballast.simulate(*args, steps=10**5, dt=0.01)
        per_step = (time.perf_counter() - t) / 10**5
        threading.Timer(0.3, _thread.interrupt_main).start()
        t = time.perf_counter()
        try:
            ballast.simulate(*args, steps=10**7, dt=0.01)
        except KeyboardInterrupt:
            waited = time.perf_counter() - t
            # The worker thread must have stopped too (Linux names it in /proc; -1: no /proc).
            import glob, os
            def workers():
                names = glob.glob(f"/proc/{os.getpid()}/task/*/comm")
                if not names:
                    return -1
                alive = 0
                for name in names:
                    try:
                        with open(name) as f:
                            alive += f.read().strip() == "ballast_simulat"
                    except OSError:
                        pass  # a thread that just ended
                return alive
            deadline = time.perf_counter() + 1.0
            while workers() > 0 and time.perf_counter() < deadline:
                time.sleep(0.01)
            print("interrupted", waited, per_step * 10**7, workers())
            sys.stdout.flush()
    """
    r = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stderr
    word, waited, full, workers = r.stdout.split()
    assert word == "interrupted"
    assert float(waited) < max(2.0, 0.5 * float(full)), r.stdout
    assert int(workers) <= 0, f"the abandoned worker thread still runs: {r.stdout}"


# -- scalars of the Simulator and the trials (issue 14 item 5 leftovers) ----------------------


def _message_names(exc: pytest.ExceptionInfo[BaseException], name: str) -> None:
    # The message itself names the argument (not only a "while processing" note).
    assert str(exc.value).startswith(f"{name} "), str(exc.value)


def test_simulator_scalars_name_the_argument_in_the_message() -> None:
    m = md.models.remus100()
    sim = md.Simulator(m, 0.1)
    x, u = np.zeros(12), np.zeros(3)
    calls = [
        (lambda v: md.Simulator(m, v), "dt"),
        (lambda v: sim.step(x, u, v), "t"),
        (lambda v: sim.rhs(v, x, u), "t"),
        (lambda v: sim.simulate(x, np.zeros((2, 3)), v), "t0"),
        (lambda v: sim.simulate_batch(np.zeros((2, 12)), np.zeros((2, 3)), v), "t0"),
        (lambda v: m.derivative(x, u, v), "t"),
    ]
    for call, name in calls:
        with pytest.raises(MarineError, match="float64 range") as e:
            call(HUGE)
        _message_names(e, name)
        with pytest.raises(TypeError, match="bool") as t:
            call(True)
        _message_names(t, name)
        with pytest.raises(MarineError, match="finite") as e:
            call(math.nan)
        _message_names(e, name)


def _ship() -> tuple[Any, np.ndarray]:
    x0 = np.zeros(10)
    x0[4], x0[9] = 7.0, 10.0
    return md.models.container(), x0


@pytest.mark.parametrize(
    ("trial", "name"),
    [
        ("turning_circle", "rudder"),
        ("turning_circle", "t_execute"),
        ("turning_circle", "t_final"),
        ("turning_circle", "dt"),
        ("turning_circle", "length"),
        ("zigzag", "heading"),
        ("pullout", "t_release"),
        ("spiral", "t_hold"),
        ("reverse_spiral", "kp"),
        ("reverse_spiral", "rudder_limit"),
        ("stopping", "stop_speed"),
    ],
)
def test_trial_scalars_name_the_argument_in_the_message(trial: str, name: str) -> None:
    ship, x0 = _ship()
    extra: dict[str, Any] = {
        "turning_circle": {"t_final": 3.0, "dt": 0.5},
        "zigzag": {"t_final": 3.0, "dt": 0.5},
        "pullout": {"t_final": 3.0, "dt": 0.5},
        "spiral": {"rudders": [0.1], "t_hold": 2.0, "dt": 0.5},
        "reverse_spiral": {"yaw_rates": [0.01], "kp": 1.0, "ki": 0.1, "t_hold": 2.0, "dt": 0.5},
        "stopping": {"astern": [0.0, -10.0], "t_final": 3.0, "dt": 0.5},
    }[trial]
    f = getattr(md.maneuvering, trial)
    with pytest.raises(MarineError, match="float64 range") as e:
        f(ship, x0, **{**extra, name: HUGE})
    _message_names(e, name)
    with pytest.raises(TypeError, match="bool") as t:
        f(ship, x0, **{**extra, name: True})
    _message_names(t, name)


def test_imo_scalars_name_the_argument_in_the_message() -> None:
    from marine_dynamics import maneuvering

    with pytest.raises(MarineError, match="float64 range") as e:
        maneuvering.imo_check(HUGE, 5.0)
    _message_names(e, "length")
    with pytest.raises(MarineError, match="float64 range") as e:
        maneuvering.imo_check(100.0, 5.0, advance=-HUGE)
    _message_names(e, "advance")
    with pytest.raises(TypeError, match="bool") as t:
        maneuvering.imo_check(100.0, 5.0, stopping_lengths=True)
    _message_names(t, "stopping_lengths")
    with pytest.raises(MarineError, match="float64 range") as e:
        maneuvering.zigzag10_limits(HUGE)
    _message_names(e, "l_over_v")
    assert maneuvering.imo_check(100.0, 5.0, advance=300.0).passes


def test_trial_layout_entries_name_the_argument() -> None:
    ship, x0 = _ship()
    layout = [3, 4, 5, 0, 1, 2, 0]
    layout[2] = HUGE
    with pytest.raises(MarineError, match="layout psi") as e:
        md.maneuvering.turning_circle(ship, x0, t_final=3.0, dt=0.5, layout=layout)
    _message_names(e, "layout psi")


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: geodetic.llh_to_ecef(HUGE, 0.0, 0.0), "longitude"),
        (lambda: geodetic.llh_to_ecef(0.0, [0.1, -HUGE], 0.0), "latitude"),
        (lambda: geodetic.ecef_to_llh(7e6, 0.0, np.array([HUGE], dtype=object)), "z"),
        (lambda: geodetic.llh_to_flat(0.0, 0.0, 0.0, 0.0, HUGE, 0.0), "mu0"),
        (lambda: geodetic.flat_to_llh(0.0, 0.0, 0.0, 0.0, 0.0, -HUGE), "h_ref"),
        (lambda: geodetic.rotation_ned_to_ecef(HUGE, 0.0), "longitude"),
        (lambda: geodetic.rotation_ned_to_ecef(0.0, 10**5000), "latitude"),
    ],
    ids=["llh_to_ecef", "array", "object-array", "llh_to_flat", "flat_to_llh", "rll", "rll-5000"],
)
def test_geodetic_huge_integers_name_the_argument(call: Callable[[], Any], name: str) -> None:
    with pytest.raises(MarineError, match="float64 range") as e:
        call()
    _message_names(e, name)


def test_current_results_are_checked_in_the_binding() -> None:
    ones = np.ones((3, 3))
    big = [1e308, 1e308, 0.0]
    with pytest.raises(MarineError, match=r"current_velocity_body.*not finite.*R and v_c_ned"):
        md._native.current_velocity_body(ones, big)
    with pytest.raises(MarineError, match=r"current_relative_velocity.*not finite.*nu, R"):
        current.relative_velocity(np.zeros(6), ones, big)
    with pytest.raises(MarineError, match=r"current_acceleration.*not finite.*nu, R"):
        current.current_acceleration([0, 0, 0, 1e300, 1e300, 1e300], ones, [1e300, 1e300, 0])
    with pytest.raises(MarineError, match=r"current_velocity_body.*not finite"):
        current.current_velocity(ones, big)
    # Finite results pass unchanged.
    np.testing.assert_allclose(current.current_velocity(np.eye(3), [1.0, 2.0, 0.0])[:3], [1, 2, 0])
