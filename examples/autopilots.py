"""Generic controllers against the ``Model`` base class (mirrors ``examples/autopilots.rs``).

1. One PD heading autopilot for any vessel: it finds psi, r, the rudder (or the twin shafts, or
   the yaw moment) from ``model.roles`` and ``model.input_roles``, never from a layout, and turns
   REMUS 100, NPS AUV II, Otter (no rudder: differential shaft speeds), the torpedo AUV and a
   TOML craft by 30 deg.
2. A feedback-linearising surge/yaw-rate controller for the REMUS 100 in a current: Newton on
   the actuators so that the model's own ``derivative`` gives the wanted surge and yaw
   accelerations.

Run with ``python examples/autopilots.py`` after ``make demo`` (or any install).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import marine_dynamics as md
from marine_dynamics import models


def fleet() -> list[md.Model]:
    """The vessels of the example (each a ``Model``)."""
    return [
        models.remus100(),
        models.npsauv(),
        models.otter(payload_mass=0.0, payload_position=[0.0, 0.0, 0.0]),
        models.torpedo(),
        md.Craft.from_toml(Path(__file__).with_name("auv.toml")),
    ]


def heading_autopilot(model: md.Model, x: np.ndarray, psi_d: float) -> np.ndarray:
    """``s = sat(K_p (psi_d - psi) - K_d r)`` on every rudder (times its sign and limit), on the
    shafts of a twin-screw craft (differentially, by their yaw sign) or on the yaw moment of a
    force-driven craft; shafts at 60 % of their limit, 20 N of surge force for a craft."""
    states = model.roles["states"]
    psi, r = x[states["psi"]], x[states["r"]]
    e = math.remainder(psi_d - psi, 2.0 * math.pi)
    s = min(max(1.5 * e - 3.0 * r, -1.0), 1.0)
    u = np.zeros(model.n_u)
    bounds, signs, yaw = model.input_bounds, model.input_signs, model.input_yaw_signs
    for i, role in enumerate(model.input_roles):
        limit = min(bounds[i][1], -bounds[i][0])
        if role == "rudder":
            u[i] = signs[i] * s * limit
        elif role == "shaft":
            u[i] = (0.6 + 0.3 * yaw[i] * s) * limit
        elif role == "X":
            u[i] = 20.0
        elif role == "N":
            u[i] = 5.0 * s
    return u


def turn_fleet(duration: float = 60.0) -> list[tuple[str, float, float]]:
    """Turns every vessel by 30 deg from a straight run at 1 m/s for ``duration`` s; returns
    ``(model_name, heading change, overshoot)`` (rad) per vessel."""
    dt, target = 0.02, math.radians(30.0)
    turns = []
    for model in fleet():
        sim = md.Simulator(model, dt)
        x = np.zeros(model.n_x)
        x[model.roles["states"]["u"]] = 1.0
        overshoot = 0.0
        ipsi = model.roles["states"]["psi"]
        for k in range(round(duration / dt)):
            x = sim.step(x, heading_autopilot(model, x, target), k * dt)
            overshoot = max(overshoot, x[ipsi] - target)
        turns.append((model.model_name, float(x[ipsi]), overshoot))
    return turns


def track_remus(duration: float = 30.0) -> list[tuple[float, float, float, float, float]]:
    """REMUS 100 in a 0.3 m/s current under feedback linearisation of surge and yaw rate:
    ``[u_dot, r_dot](x, u) = [u_ref_dot + k (u_ref - u), r_ref_dot + k (r_ref - r)]`` solved for
    the rudder and shaft by Newton on the model's ``derivative``. Returns
    ``(t, u, u_ref, r, r_ref)`` every second."""
    auv = models.remus100(current_speed=0.3, current_direction=1.0)
    states, inputs = auv.roles["states"], auv.roles["inputs"]
    iu, ir = states["u"], states["r"]
    ird, ish = inputs["rudder"], inputs["shaft"]
    (rd_min, rd_max), (_, n_max) = auv.input_bounds[ird], auv.input_bounds[ish]
    sim = md.Simulator(auv, 0.01)
    x = np.zeros(auv.n_x)
    x[iu] = 1.2
    u = np.zeros(auv.n_u)
    u[ish] = 100.0
    gain, dt, samples = 1.0, 0.01, []
    for step in range(round(duration / dt) + 1):
        t = step * dt
        s, ds = min(t / 10.0, 1.0), (0.1 if t < 10.0 else 0.0)
        u_ref, du_ref, r_ref, dr_ref = 1.2 + 0.6 * s, 0.6 * ds, 0.05 * s, 0.05 * ds
        if step % 100 == 0:
            samples.append((t, float(x[iu]), u_ref, float(x[ir]), r_ref))
        want = np.array([du_ref + gain * (u_ref - x[iu]), dr_ref + gain * (r_ref - x[ir])])
        for _ in range(20):
            res = auv.derivative(x, u, t)[[iu, ir]] - want
            if np.max(np.abs(res)) < 1e-12:
                break
            jac = np.zeros((2, 2))
            for col, i in enumerate((ird, ish)):
                up = u.copy()
                h = 1e-6 * max(abs(u[i]), 1e-3)
                up[i] += h
                jac[:, col] = (auv.derivative(x, up, t)[[iu, ir]] - want - res) / h
            try:
                delta = np.linalg.solve(jac, res)
            except np.linalg.LinAlgError:
                break
            u[ird] = min(max(u[ird] - delta[0], rd_min), rd_max)
            u[ish] = min(max(u[ish] - delta[1], 0.0), n_max)
        x = sim.step(x, u, t)
    return samples


def main() -> None:
    print("Heading autopilot, 30 deg turn from a straight run (60 s):")
    for name, change, overshoot in turn_fleet(60.0):
        print(
            f"  {name:<10} heading change {math.degrees(change):6.2f} deg, "
            f"overshoot {math.degrees(max(overshoot, 0.0)):5.2f} deg"
        )
    print("REMUS 100, feedback-linearising surge/yaw-rate tracking in a 0.3 m/s current:")
    for t, u, u_ref, r, r_ref in track_remus(30.0)[::5]:
        print(f"  t = {t:4.0f} s: u = {u:.4f} (ref {u_ref:.4f}) m/s, r = {r:.5f} (ref {r_ref:.5f})")


if __name__ == "__main__":
    main()
