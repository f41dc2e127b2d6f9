"""Side-by-side timing against PythonVehicleSimulator, in one process, model by model.

Run: ``.venv/bin/python benches/python/bench_vs_pvs.py --pvs PATH`` where PATH is a checkout of
PythonVehicleSimulator (the folder holding ``src/python_vehicle_simulator``; it needs numpy and
matplotlib importable). Every case uses semi-implicit Euler with h = 0.02 s and constant
commands, from the same initial state:

* PythonVehicleSimulator: its own loop, ``vehicle.dynamics(...)`` (velocities and actuator
  states, forward Euler) then ``attitudeEuler(...)`` (positions with the new velocities) per
  step -- how its ``simulate`` steps every vehicle.
* marine-dynamics: ``Simulator(model, 0.02, "semi_implicit_euler").simulate`` (velocities and
  actuator states first, then the pose with the new velocities: the same scheme).

The cases (PythonVehicleSimulator class -> marine-dynamics builder):

* ``remus100`` -> ``models.remus100()``: PythonVehicleSimulator's REMUS 100 has first-order
  actuator lags; ours follows MSS ``remus100.m`` without actuator states (a smaller model).
* ``otter`` -> ``models.otter()``: both with the two propeller-speed lags (0.1 s).
* ``supply`` -> ``models.supply_propelled()``: six propellers with 1 s lags, 3-DOF.
* ``torpedo`` -> ``models.torpedo()``: four fin servos and the shaft lag.

The figure is the cost of one step of each library's model. Both sides run in this one process
with the same numpy, alternately, ``--repeats`` times each; the script prints the machine, its
load, the numpy version and BLAS configuration variables, then per model the median and the
spread (min–max) of the repeats on each side and the ratio of the medians. It refuses to run
with a BLAS thread variable set unless ``--allow-blas-vars`` is given.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import marine_dynamics as md

RPM = 2.0 * np.pi / 60.0


BLAS_VARS = (
    "OMP_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS",
    "NUMEXPR_NUM_THREADS",
    "BLIS_NUM_THREADS",
)


def timed(fn: Callable[[], object]) -> float:
    """The wall time of one run of ``fn`` (s)."""
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def cpu_model() -> str:
    """The CPU model from /proc/cpuinfo, or the platform's processor string."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def header(pvs: Path) -> str:
    """Where and how the figures were measured."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?", "?", "?")
    blas = {v: os.environ[v] for v in BLAS_VARS if v in os.environ}
    return "\n".join(
        [
            f"machine: {cpu_model()}, {os.cpu_count()} logical CPUs, {platform.system()} "
            f"{platform.release()}",
            f"load average before the run: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"
            if not isinstance(load[0], str)
            else "load average: unknown",
            f"python {platform.python_version()}, numpy {np.__version__}, "
            f"marine-dynamics {md.__version__}, PythonVehicleSimulator at {pvs}",
            f"BLAS variables: {blas if blas else 'none set'}",
        ]
    )


def spread(times: list[float], n: int) -> str:
    """``median [min–max]`` of per-step times (µs)."""
    us = [t / n * 1e6 for t in times]
    return f"{statistics.median(us):8.3f} [{min(us):.3f}–{max(us):.3f}]"


@dataclass
class Case:
    """One model on both sides: PythonVehicleSimulator's vehicle and command, ours."""

    name: str
    pvs_vehicle: Callable[[], Any]
    pvs_command: np.ndarray
    pvs_actuators: np.ndarray
    model: Any
    command: np.ndarray
    initial: dict[str, float]


def cases(vehicles: Any) -> list[Case]:
    d5 = np.radians(5.0)
    n_auv = 1300.0  # rpm
    return [
        Case(
            "remus100",
            vehicles.remus100,
            np.array([d5, 0.0, n_auv]),
            np.array([d5, 0.0, n_auv]),
            md.models.remus100(),
            np.array([d5, 0.0, n_auv * RPM]),
            {},
        ),
        Case(
            "otter",
            vehicles.otter,
            np.array([90.0, 60.0]),
            np.array([90.0, 60.0]),
            md.models.otter(),
            np.array([90.0, 60.0]),
            {"n1": 90.0, "n2": 60.0},
        ),
        Case(
            "supply",
            vehicles.supply,
            np.array([50.0, 50.0, -50.0, -50.0, 100.0, 100.0]),
            np.array([50.0, 50.0, -50.0, -50.0, 100.0, 100.0]),
            md.models.supply_propelled(),
            np.array([50.0, 50.0, -50.0, -50.0, 100.0, 100.0]) * RPM,
            {f"n{i + 1}": v * RPM for i, v in enumerate([50.0, 50.0, -50.0, -50.0, 100.0, 100.0])},
        ),
        Case(
            "torpedo",
            vehicles.torpedo,
            np.array([d5, -d5, 0.0, 0.0, n_auv]),
            np.array([d5, -d5, 0.0, 0.0, n_auv]),
            md.models.torpedo(),
            np.array([d5, -d5, 0.0, 0.0, n_auv * RPM]),
            {
                "delta_r_top": d5,
                "delta_r_bottom": -d5,
                "n": n_auv * RPM,
            },
        ),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--pvs", type=Path, required=True, help="PythonVehicleSimulator checkout")
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--only", nargs="*", help="case names (default: all)")
    parser.add_argument(
        "--allow-blas-vars", action="store_true", help="run even with BLAS thread variables set"
    )
    args = parser.parse_args()
    if args.repeats < 1 or args.steps < 1:
        parser.error("--repeats and --steps must be >= 1")
    if not args.allow_blas_vars and any(v in os.environ for v in BLAS_VARS):
        names = ", ".join(v for v in BLAS_VARS if v in os.environ)
        parser.error(f"unset {names} (or pass --allow-blas-vars)")
    sys.path.insert(0, str(args.pvs / "src"))
    import python_vehicle_simulator.vehicles as vehicles  # type: ignore[import-not-found]
    from python_vehicle_simulator.lib.gnc import attitudeEuler  # type: ignore[import-not-found]

    h, n = 0.02, args.steps
    print(header(args.pvs))
    print(
        f"semi-implicit Euler, h = {h} s, {n} steps per run, {args.repeats} alternating runs "
        "per side; per-step time median [min–max] in µs"
    )
    print(f"{'model':10s} {'PythonVehicleSimulator':>30s} {'marine-dynamics':>26s} {'ratio':>7s}")
    for case in cases(vehicles):
        if args.only and case.name not in args.only:
            continue

        def pvs_run(case: Case = case) -> None:
            vehicle = case.pvs_vehicle()
            eta = np.zeros(6)
            nu = np.array([1.0, 0, 0, 0, 0, 0])
            u_actual = np.array(case.pvs_actuators, dtype=float)
            for _ in range(n):
                nu, u_actual = vehicle.dynamics(eta, nu, u_actual, case.pvs_command, h)
                eta = attitudeEuler(eta, nu, h)

        sim = md.Simulator(case.model, h, "semi_implicit_euler")
        x0 = np.zeros(sim.n_x)
        x0[sim.state_names.index("u")] = 1.0
        for state, value in case.initial.items():
            x0[sim.state_names.index(state)] = value
        u = np.tile(case.command, (n, 1))

        def md_run(sim: Any = sim, x0: np.ndarray = x0, u: np.ndarray = u) -> None:
            sim.simulate(x0, u)

        md_run()  # warm-up
        t_pvs: list[float] = []
        t_md: list[float] = []
        for _ in range(args.repeats):
            t_pvs.append(timed(pvs_run))
            t_md.append(timed(md_run))
        ratio = statistics.median(t_pvs) / statistics.median(t_md)
        print(f"{case.name:10s} {spread(t_pvs, n):>30s} {spread(t_md, n):>26s} {ratio:6.0f}x")


if __name__ == "__main__":
    main()
