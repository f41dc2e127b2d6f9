"""MSS ``CRAFT/AUV/models``: ``remus100``, ``npsauv`` and ``DSRV`` in MSS's state layouts and units
(``x = [nu; eta]``, propeller speeds in rpm), over the native models.

Every name is re-exported by :mod:`marine_dynamics.mss`; see each docstring for the differences
from MSS.
"""

from __future__ import annotations

import numpy as np

from .. import _native
from .. import unit_checks as _unit_checks
from .._native import MarineError
from .._types import ArrayLike, FloatArray
from ._common import _NU_MSS, _RHO_1026, _RPM_TO_RAD_S, _column, _finite_args, _wrap_call_forms

__all__ = [
    "DSRV",
    "npsauv",
    "remus100",
]


# MSS remus100 takes g from INS/functions/gravity.m at mu = 63.446827 deg N (WGS-84).
_G_MSS_REMUS100 = 9.821784864579081


def _remus100_model(Vc: float, betaVc: float, w_c: float) -> _native.Remus100:
    return _native.Remus100(
        _RHO_1026,
        _G_MSS_REMUS100,
        _NU_MSS,
        current_speed=Vc,
        current_direction=betaVc,
        current_vertical=w_c,
    )


def remus100(
    x: ArrayLike | None = None,
    ui: ArrayLike | None = None,
    Vc: float = 0.0,
    betaVc: float = 0.0,
    w_c: float = 0.0,
) -> tuple[FloatArray, float, FloatArray]:
    """``xdot, U, M = remus100(x, ui, Vc, betaVc, w_c)``: the REMUS 100 AUV in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.remus100`: it reorders the state,
    converts rpm to rad/s and calls the native model, built with MSS's constants
    ``rho = 1026`` kg/m^3, ``g = gravity(63.446827 deg)`` = 9.8217849 m/s^2 and
    ``nu = 1e-6`` m^2/s.

    Parameters
    ----------
    x : array_like, shape (12,) or (13,), optional
        MSS's state ``[nu; eta]``: ``[u, v, w, p, q, r, x, y, z, phi, theta, psi]`` (m/s, rad/s,
        m, rad), or with a unit quaternion ``[eta, eps1, eps2, eps3]`` in place of the Euler
        angles (13 states).
    ui : array_like, shape (3,), optional
        ``[delta_r, delta_s, n]``: rudder and stern-plane angles (rad) and propeller speed
        (**rpm**). Saturated as MSS: 20 deg, 1525 rpm.
    Vc : float
        Current speed (m/s), >= 0.
    betaVc : float
        Current direction (rad), towards which it flows.
    w_c : float
        Vertical current (m/s), positive down.

    Returns
    -------
    xdot : ndarray, shape (12,) or (13,)
        The state derivative in MSS's order ``[nu_dot; eta_dot]``.
    U : float
        Speed ``sqrt(u^2 + v^2 + w^2)`` (m/s).
    M : ndarray, shape (6, 6)
        The mass matrix ``M = M_RB + M_A``.

    Notes
    -----
    Deliberate differences from MSS (see the Rust ``marine_core::models::remus100`` docs):

    * The speed over ground in the surge damping is ``sqrt(u^2 + v^2)``; MSS has ``u^1``,
      wrong at every speed except 1 m/s and complex astern.
    * One density and one gravity for every term; MSS mixes ``rho = 1026`` (``remus100``,
      ``imlay61``, ``forceLiftDrag``) with 1025 (``spheroid``, ``crossFlowDrag``). The
      cross-flow drag uses the trapezoidal rule and a diameter-based Reynolds number.
    * The current is rotated into ``{b}`` with the full ``R(Theta)`` and
      ``nu_c_dot = -S(omega) v_c``; MSS rotates by the yaw only and keeps only the yaw-rate
      term. Both agree for ``phi = theta = 0`` and ``p = q = 0``.

    Raises
    ------
    MarineError
        For a state of another length, a non-unit quaternion, a non-finite value, or
        ``theta`` within 1e-6 rad of +-90 deg (Euler form).
    """
    xs = np.zeros(12) if x is None else _column(x)
    if xs.shape not in ((12,), (13,)):
        raise MarineError(
            f"x must have shape (12,) ([nu; eta]) or (13,) ([nu; p; q]), got {xs.shape}"
        )
    us = np.zeros(3) if ui is None else _column(ui)
    if us.shape != (3,):
        raise MarineError(f"ui must have shape (3,) ([delta_r, delta_s, n_rpm]), got {us.shape}")
    if not np.all(np.isfinite(us)):
        raise MarineError(f"ui must be finite, got {us.tolist()}")
    for name, v in (("Vc", Vc), ("betaVc", betaVc), ("w_c", w_c)):
        if not np.isfinite(v):
            raise MarineError(f"{name} must be finite, got {v}")
    if Vc < 0:
        raise MarineError(f"Vc must be >= 0, got {Vc}")
    _unit_checks.check_direction("betaVc", betaVc)
    model = _remus100_model(float(Vc), float(betaVc), float(w_c))
    ours = np.concatenate([xs[6:], xs[:6]])
    u = np.array([us[0], us[1], us[2] * _RPM_TO_RAD_S])
    f = model._derivative_unchecked(ours, u)
    n_eta = xs.size - 6
    return np.concatenate([f[n_eta:], f[:n_eta]]), model.speed(ours), model.mass_matrix()


def _npsauv_model(Vc: float, betaVc: float, w_c: float) -> _native.NpsAuv:
    return _native.NpsAuv(1025.0, 9.81, Vc, betaVc, w_c)


def npsauv(
    x: ArrayLike | None = None,
    ui: ArrayLike | None = None,
    Vc: float = 0.0,
    betaVc: float = 0.0,
    w_c: float = 0.0,
) -> tuple[FloatArray, float, FloatArray, FloatArray]:
    """``xdot, U, M, B_delta = npsauv(x, ui, Vc, betaVc, w_c)``: the NPS AUV II in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.npsauv` (``rho = 1025`` kg/m^3,
    ``g = 9.81`` m/s^2 as MSS): it reorders the state and converts rpm. ``npsauv()`` evaluates
    at ``x = 0``, ``ui = 0`` (MSS's ``[~,~,M,B_delta] = npsauv()``).

    Parameters
    ----------
    x : array_like, shape (17,), optional
        MSS's state ``[u, v, w, p, q, r, x, y, z, phi, theta, psi, delta_r, delta_s, delta_bp,
        delta_bs, n]`` (m/s, rad/s, m, rad, rad, **rpm**).
    ui : array_like, shape (5,), optional
        Commands ``[delta_r, delta_s, delta_bp, delta_bs, n]`` (rad, **rpm**).
    Vc, betaVc, w_c : float
        Current speed (m/s, >= 0), direction (rad) and vertical current (m/s).

    Returns
    -------
    xdot : ndarray, shape (17,)
        ``[nu_dot; eta_dot; delta_dot]`` (the propeller rate in rpm/s).
    U : float
        ``sqrt(u^2 + v^2 + w^2)`` (m/s).
    M : ndarray, shape (6, 6)
        ``M_RB + M_A``.
    B_delta : ndarray, shape (2, 4)
        The pitch/yaw input matrix of the control surfaces at ``n = 0``.

    Notes
    -----
    Deliberate differences from MSS (see ``marine_core::models::npsauv``): heave Coriolis and
    pitch Euler signs, the cross-flow pitch moment and trapezoidal integrals, saturated
    commands (no actuator wind-up), the current rotated with the full ``R(Theta)``. MSS
    returns ``B_delta`` only when called without arguments (else ``[]``); here always.

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, or ``theta`` near +-90 deg.
    """
    xs = np.zeros(17) if x is None else _column(x)
    us = np.zeros(5) if ui is None else _column(ui)
    if xs.shape != (17,):
        raise MarineError(f"x must have shape (17,) ([nu; eta; delta]), got {xs.shape}")
    if us.shape != (5,):
        raise MarineError(f"ui must have shape (5,) (4 fins rad, n rpm), got {us.shape}")
    _finite_args(Vc=Vc, betaVc=betaVc, w_c=w_c)
    if Vc < 0:
        raise MarineError(f"Vc must be >= 0, got {Vc}")
    _unit_checks.check_direction("betaVc", betaVc)
    model = _npsauv_model(float(Vc), float(betaVc), float(w_c))
    ours = np.concatenate([xs[6:12], xs[:6], xs[12:]])
    ours[16] *= _RPM_TO_RAD_S
    u = us.copy()
    u[4] *= _RPM_TO_RAD_S
    f = model._derivative_unchecked(ours, u)
    xdot = np.concatenate([f[6:12], f[:6], f[12:]])
    xdot[16] /= _RPM_TO_RAD_S
    return xdot, model.speed(ours), model.mass_matrix(), model.pitch_yaw_input_matrix()


def DSRV(x: ArrayLike, u: ArrayLike | float) -> tuple[FloatArray, float]:
    """``xdot, U = DSRV(x, u)``: the DSRV pitch-plane model in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.dsrv` at MSS's cruise speed 4.11 m/s.

    Parameters
    ----------
    x : array_like, shape (5,)
        MSS's state ``[w, q, x, z, theta]`` (m/s, rad/s, m, m, rad).
    u : float or array_like, shape (1,)
        Stern-plane angle ``delta_s`` (rad), saturated at 30 deg.

    Returns
    -------
    xdot : ndarray, shape (5,)
        ``[w_dot, q_dot, x_dot, z_dot, theta_dot]``.
    U : float
        ``sqrt(U0^2 + w^2)`` (m/s).

    Raises
    ------
    MarineError
        For wrong shapes or non-finite values.
    """
    xs = _column(x)
    if xs.shape != (5,):
        raise MarineError(f"x must have shape (5,) ([w, q, x, z, theta]), got {xs.shape}")
    us = np.asarray(u, dtype=np.float64).reshape(-1)
    if us.shape != (1,):
        raise MarineError(f"u must be a scalar or have shape (1,), got {us.shape}")
    ours = np.array([xs[2], xs[3], xs[4], xs[0], xs[1]])
    model = _native.Dsrv()
    f = model._derivative_unchecked(ours, us)
    return np.array([f[3], f[4], f[0], f[1], f[2]]), model.speed(ours)


_wrap_call_forms(globals(), __all__)
