"""MSS ``CRAFT/USV/models``: ``otter`` with MSS's state ``x = [nu; eta]`` and the actual shaft
speeds as input, over :func:`marine_dynamics.models.otter`.

Every name is re-exported by :mod:`marine_dynamics.mss`.
"""

from __future__ import annotations

import numpy as np

from .. import _native
from .. import unit_checks as _unit_checks
from .._native import MarineError
from .._types import ArrayLike, FloatArray
from ._common import _column, _wrap_call_forms

__all__ = [
    "otter",
]


def otter(
    x: ArrayLike | None = None,
    n: ArrayLike | None = None,
    mp: float = 25.0,
    rp: ArrayLike | None = None,
    V_c: float = 0.0,
    beta_c: float = 0.0,
) -> tuple[FloatArray, float, FloatArray, FloatArray, float, float]:
    """``xdot, U, M, B_prop, n_min, n_max = otter(x, n, mp, rp, V_c, beta_c)``: the Otter USV.

    A thin adapter over :func:`marine_dynamics.models.otter` in MSS's layout: it puts MSS's
    actual shaft speeds ``n`` into the model's two shaft states, calls the native model
    (``rho = 1025`` kg/m^3, ``g = 9.81`` m/s^2 as MSS) and reorders the result. Called without
    arguments it uses MSS's defaults: ``x = 0``, ``n = 0``, ``mp = 25`` kg, ``rp = 0``.

    Parameters
    ----------
    x : array_like, shape (12,), optional
        MSS's state ``[nu; eta]``: ``[u, v, w, p, q, r, x, y, z, phi, theta, psi]`` (m/s, rad/s,
        m, rad).
    n : array_like, shape (2,), optional
        Actual shaft speeds ``[n1, n2]`` of the port and starboard propellers (rad/s),
        saturated to ``[n_min, n_max]`` as MSS.
    mp : float
        Payload mass (kg), in [0, 45].
    rp : array_like, shape (3,), optional
        Payload position (m) from the CO; default ``[0, 0, 0]``.
    V_c : float
        Current speed (m/s), >= 0.
    beta_c : float
        Current direction (rad), towards which it flows.

    Returns
    -------
    xdot : ndarray, shape (12,)
        ``[nu_dot; eta_dot]`` in MSS's order.
    U : float
        Speed ``sqrt(u^2 + v^2 + w^2)`` (m/s).
    M : ndarray, shape (6, 6)
        The mass matrix ``M = M_RB + M_A``.
    B_prop : ndarray, shape (2, 2)
        The propeller input matrix ``k_pos [1, 1; y_pont, -y_pont]`` (MSS returns it only when
        called without arguments; here always).
    n_min, n_max : float
        The shaft-speed limits (rad/s).

    Notes
    -----
    Deliberate differences from MSS (see the Rust ``marine_core::models::otter`` docs):
    ``eta_dot = J(eta) nu`` at the state's attitude (MSS evaluates ``J`` at the trim-shifted
    ``eta - eta_0``, so with a payload its ``eta_dot`` differs); the current is rotated with the
    full ``R(Theta)`` (MSS: by the yaw angle only; equal for ``phi = theta = 0``); the
    cross-flow drag uses the trapezoidal rule; ``mp`` outside [0, 45] kg raises.

    Raises
    ------
    MarineError
        For a state or ``n`` of another shape, non-finite values, a payload outside
        [0, 45] kg, a negative current speed, or ``theta`` within 1e-6 rad of +-90 deg.
    """
    xs = np.zeros(12) if x is None else _column(x)
    if xs.shape != (12,):
        raise MarineError(f"x must have shape (12,) ([nu; eta]), got {xs.shape}")
    ns = np.zeros(2) if n is None else _column(n)
    if ns.shape != (2,):
        raise MarineError(f"n must have shape (2,) ([n1, n2] in rad/s), got {ns.shape}")
    rps = np.zeros(3) if rp is None else np.asarray(rp, dtype=np.float64)
    for name, v in (("mp", mp), ("V_c", V_c), ("beta_c", beta_c)):
        if not np.isfinite(v):
            raise MarineError(f"{name} must be finite, got {v}")
    _unit_checks.check_direction("beta_c", beta_c)
    model = _native.Otter(
        float(mp),
        rps,
        1025.0,
        9.81,
        current_speed=float(V_c),
        current_direction=float(beta_c),
    )
    ours = np.concatenate([xs[6:], xs[:6], ns])
    f = model._derivative_unchecked(ours, ns)
    n_min, n_max = model.propeller_limits
    return (
        np.concatenate([f[6:12], f[:6]]),
        model.speed(ours),
        model.mass_matrix(),
        model.input_matrix(),
        n_min,
        n_max,
    )


_wrap_call_forms(globals(), __all__)
