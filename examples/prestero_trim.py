"""Trim the REMUS 100 of Prestero's thesis, linearise it there, and fly its 4-degree turn.

    python examples/prestero_trim.py            # prints the trims and the eigenvalues
    python examples/prestero_trim.py --plot     # also plots the closed-loop turn (matplotlib)

1. Straight and level flight at the thesis thrust (3.86 N): the vehicle is 7 N buoyant and
   rolled by its propeller torque, so it trims nose down with stern planes and a little rudder.
2. The linear model at that trim: open-loop unstable, as the thesis says.
3. The steady turn at 4 deg of rudder with depth held: about 9 deg/s of yaw rate (the thesis
   reports about 10 deg/s at sea and in its own simulation), found by a closed-loop run with a
   depth controller and refined by the trim.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np

from marine_dynamics import Simulator, linear, models, trim

DEG = np.pi / 180.0
FIN_LIMIT = 13.6 * DEG  # Prestero (2001), Table 2.2


def level_flight(auv: object) -> trim.TrimResult:
    """Straight and level flight: free roll, pitch, velocities and both fins."""
    x0 = np.zeros(12)
    x0[6] = 1.5
    return trim.trim(
        auv,
        x0,
        [0.0, 0.0, 3.86],
        free_states=["phi", "theta", "u", "v", "w"],
        free_inputs=["delta_r", "delta_s"],
    )


def depth_controller(
    rudder: float, depth: float = 5.0
) -> Callable[[float, np.ndarray], list[float]]:
    """``u(t, x)``: rudder after 10 s, stern planes holding ``depth`` (positive nose down)."""

    def controller(t: float, x: np.ndarray) -> list[float]:
        ds = -0.3 * (x[2] - depth) + 1.5 * x[4] + 0.8 * x[10]
        return [rudder if t > 10.0 else 0.0, float(np.clip(ds, -FIN_LIMIT, FIN_LIMIT)), 3.86]

    return controller


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", action="store_true", help="plot the closed-loop turn")
    args = parser.parse_args()

    auv = models.remus100_prestero()
    level = level_flight(auv)
    print("straight and level flight (trim):")
    for name in ("u", "w", "phi", "theta", "delta_r", "delta_s"):
        value = level[name]
        unit = "m/s" if name in ("u", "w") else "deg"
        print(f"  {name:8s} {value if unit == 'm/s' else value / DEG:8.3f} {unit}")

    lin = linear.linearize(auv, level.x, level.u)
    eig = np.linalg.eigvals(lin.A[6:, 6:])
    print("eigenvalues of the velocity dynamics at the trim (1/s):")
    print("  " + ", ".join(f"{e.real:+.3f}{e.imag:+.3f}j" for e in sorted(eig, key=np.real)))

    x0 = np.zeros(12)
    x0[2], x0[3], x0[6] = 5.0, -5 * DEG, 1.54  # Table 8.1's initial conditions, 5 m deep
    run = Simulator(auv, 0.02).simulate_closed_loop(x0, depth_controller(4 * DEG), 2500)
    turn = trim.trim(
        auv,
        run.x[-1],
        run.u[-1],
        free_states=["phi", "theta", "u", "v", "w", "p", "q", "r"],
        free_inputs=["delta_s"],
        constrained=["z", "phi", "theta", "u", "v", "w", "p", "q", "r"],
    )
    print("steady turn at 4 deg rudder, depth held (trim from the closed-loop run):")
    print(f"  heading rate {turn.x_dot[5] / DEG:+.2f} deg/s (thesis: about 10 deg/s)")
    speed = np.linalg.norm(turn.x[6:9])
    print(f"  speed {speed:.3f} m/s, stern planes {turn['delta_s'] / DEG:.2f} deg")
    print(f"  closed loop after 50 s: yaw rate {run.x[-1, 11] / DEG:+.2f} deg/s")

    if args.plot:
        import matplotlib.pyplot as plt

        _fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].plot(run.x[:, 1], run.x[:, 0])
        ax[0].set_xlabel("East (m)")
        ax[0].set_ylabel("North (m)")
        ax[0].set_aspect("equal")
        ax[1].plot(run.t, run.x[:, 11] / DEG, label="r (deg/s)")
        ax[1].plot(run.t, run.x[:, 2], label="z (m)")
        ax[1].set_xlabel("t (s)")
        ax[1].legend()
        plt.show()


if __name__ == "__main__":
    main()
