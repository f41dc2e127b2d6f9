"""MSS ``CRAFT/SHIP/models``: ``osv``, ``mariner``, ``container``, ``Lcontainer``, ``tanker``,
``navalvessel``, ``frigate``, ``zeefakkel``, the DP models ``supply`` and ``rig``
(``semisubModels``) and ``clarke83``, in MSS's state layouts and units (shaft speeds in rpm, the
Mariner's surge as the perturbation from ``U0``), over the ship builders of
:mod:`marine_dynamics.models`.

Every name is re-exported by :mod:`marine_dynamics.mss`; see each docstring for the differences
from MSS.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from .. import _native
from .. import unit_checks as _unit_checks
from .._native import MarineError
from .._types import ArrayLike, FloatArray
from ._common import (
    _RHO_1026,
    _RPM_TO_RAD_S,
    _column,
    _finite_args,
    _ship_input,
    _ship_state,
    _wrap_call_forms,
)

__all__ = [
    "Lcontainer",
    "clarke83",
    "container",
    "frigate",
    "mariner",
    "navalvessel",
    "osv",
    "rig",
    "supply",
    "tanker",
    "zeefakkel",
]


def _osv_model(Vc: float, betaVc: float) -> _native.Osv:
    return _native.Osv(1025.0, 9.81, Vc, betaVc)


def osv(
    x: ArrayLike | None = None,
    ui: ArrayLike | None = None,
    Vc: float = 0.0,
    betaVc: float = 0.0,
) -> tuple[FloatArray, float, FloatArray]:
    """``xdot, U, M = osv(x, ui, Vc, betaVc)``: the offshore supply vessel in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.osv` with MSS's parameters
    (``rho = 1025`` kg/m^3, ``g = 9.81`` m/s^2). ``osv()`` evaluates at rest; it does not print
    or plot MSS's main data (use the model's accessors).

    Parameters
    ----------
    x : array_like, shape (12,), optional
        MSS's state ``[nu; eta]``.
    ui : array_like, shape (6,), optional
        ``[n1, n2, n3, n4, alpha1, alpha2]``: propeller speeds in **rpm** (MSS's help says rps,
        but its thrust coefficients ``K_max / n_max^2`` use ``n_max`` in rpm) and azimuth
        angles (rad).
    Vc, betaVc : float
        Current speed (m/s, >= 0) and direction (rad).

    Returns
    -------
    xdot : ndarray, shape (12,)
        ``[nu_dot; eta_dot]``.
    U : float
        ``sqrt(u^2 + v^2)`` (m/s).
    M : ndarray, shape (6, 6)
        ``M_RB + M_A``.

    Notes
    -----
    Deliberate differences from MSS: ``C_A(nu_r)``, trapezoidal cross-flow integrals, surge
    damping odd in ``u_r``, the current rotated with the full ``R(Theta)``. MSS's parameters
    live in a ``persistent`` variable; :func:`marine_dynamics.models.osv` builds vessels with
    their own parameters.

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, or ``theta`` near +-90 deg.
    """
    xs = np.zeros(12) if x is None else _column(x)
    us = np.zeros(6) if ui is None else _column(ui)
    if xs.shape != (12,):
        raise MarineError(f"x must have shape (12,) ([nu; eta]), got {xs.shape}")
    if us.shape != (6,):
        raise MarineError(f"ui must have shape (6,) (n1..n4 rpm, alpha1, alpha2), got {us.shape}")
    _finite_args(Vc=Vc, betaVc=betaVc)
    if Vc < 0:
        raise MarineError(f"Vc must be >= 0, got {Vc}")
    _unit_checks.check_direction("betaVc", betaVc)
    model = _osv_model(float(Vc), float(betaVc))
    ours = np.concatenate([xs[6:], xs[:6]])
    u = us.copy()
    u[:4] *= _RPM_TO_RAD_S
    f = model._derivative_unchecked(ours, u)
    return np.concatenate([f[6:], f[:6]]), model.speed(ours), model.mass_matrix()


_MSS_NAVAL_RHO = 1014.0  # navalvessel.m: const.rho_water


# Ship models built once per argument value (they are immutable).
_SHIP_MODELS: dict[tuple[str, float], Any] = {}


_ShipModel = TypeVar("_ShipModel")


def _ship_model(kind: str, arg: float, build: Callable[[float], _ShipModel]) -> _ShipModel:
    key = (kind, arg)
    model = _SHIP_MODELS.get(key)
    if model is None:
        if len(_SHIP_MODELS) > 256:
            _SHIP_MODELS.clear()
        model = build(arg)
        _SHIP_MODELS[key] = model
    return model


def _mariner_model(U0: float) -> _native.Mariner:
    return _ship_model("mariner", U0, _native.Mariner)


def mariner(x: ArrayLike, ui: ArrayLike, U0: float = 7.7175) -> tuple[FloatArray, float]:
    """``xdot, U = mariner(x, ui, U0)``: the Mariner-class cargo ship in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.mariner`: it maps MSS's perturbation
    state to the model's total-speed state and back.

    Parameters
    ----------
    x : array_like, shape (7,)
        MSS's state ``[u, v, r, x, y, psi, delta]`` with ``u`` the surge **perturbation** from
        ``U0`` (m/s) and ``delta`` MSS's internal rudder angle (rad), which is minus the model's.
    ui : float or array_like, shape (1,)
        Commanded rudder angle (rad); a positive command turns to starboard.
    U0 : float
        Nominal speed (m/s), > 0; MSS default 7.7175 m/s.

    Returns
    -------
    xdot : ndarray, shape (7,)
        The derivative in MSS's order.
    U : float
        Speed ``sqrt((U0 + u)^2 + v^2)`` (m/s).

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, ``U0 <= 0`` or a state with ``U = 0``.
    """
    xs = _ship_state(x, 7, "[u v r x y psi delta], u the perturbation from U0")
    d_c = _ship_input(ui, 1, "the rudder command")
    if not np.isfinite(U0):
        raise MarineError(f"U0 must be finite, got {U0}")
    model = _mariner_model(float(U0))
    ours = np.array([xs[3], xs[4], xs[5], U0 + xs[0], xs[1], xs[2], -xs[6]])
    f = model._derivative_unchecked(ours, d_c)
    return np.array([f[3], f[4], f[5], f[0], f[1], f[2], -f[6]]), model.speed(ours)


def _container_model() -> _native.Container:
    return _ship_model("container", 9.81, _native.Container)


def container(x: ArrayLike, ui: ArrayLike) -> tuple[FloatArray, float]:
    """``xdot, U = container(x, ui)``: the Son & Nomoto container ship in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.container` (reorders the state, converts
    the shaft speeds between rpm and rad/s).

    Parameters
    ----------
    x : array_like, shape (10,)
        ``[u, v, r, x, y, psi, p, phi, delta, n]`` (m/s, rad/s, m, rad, rad, **rpm**).
    ui : array_like, shape (2,)
        ``[delta_c, n_c]``: rudder command (rad), shaft speed command (**rpm**).

    Returns
    -------
    xdot : ndarray, shape (10,)
        The derivative in MSS's order (``n_dot`` in rpm/s).
    U : float
        Speed ``sqrt(u^2 + v^2)`` (m/s).

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, ``U = 0`` or ``n <= 0`` (MSS: ``error``).
    """
    xs = _ship_state(x, 10, "[u v r x y psi p phi delta n_rpm]")
    us = _ship_input(ui, 2, "[delta_c, n_c_rpm]")
    model = _container_model()
    ours = np.array(
        [xs[3], xs[4], xs[7], xs[5], xs[0], xs[1], xs[6], xs[2], xs[8], xs[9] * _RPM_TO_RAD_S]
    )
    f = model._derivative_unchecked(ours, [us[0], us[1] * _RPM_TO_RAD_S])
    back = [f[4], f[5], f[7], f[0], f[1], f[3], f[6], f[2], f[8], f[9] / _RPM_TO_RAD_S]
    return np.array(back), model.speed(ours)


def _lcontainer_model(U0: float) -> _native.LinearContainer:
    return _ship_model("Lcontainer", U0, _native.LinearContainer)


def Lcontainer(x: ArrayLike, ui: ArrayLike, U0: float = 7.0) -> tuple[FloatArray, float]:
    """``xdot, U = Lcontainer(x, ui, U0)``: the linearised container ship in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.linear_container`. MSS ignores ``x[0]``
    and moves the ship at ``U0``; the adapter passes ``u = U0`` to the model.

    Parameters
    ----------
    x : array_like, shape (9,)
        ``[u, v, r, x, y, psi, p, phi, delta]`` (``u`` unused).
    ui : float or array_like, shape (1,)
        Commanded rudder angle (rad).
    U0 : float
        Service speed (m/s), > 0; MSS default 7 m/s.

    Returns
    -------
    xdot : ndarray, shape (9,)
        The derivative in MSS's order (``xdot[0] = 0``).
    U : float
        Speed ``sqrt(U0^2 + v^2)`` (m/s).

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values or ``U0 <= 0``.
    """
    xs = _ship_state(x, 9, "[u v r x y psi p phi delta]")
    d_c = _ship_input(ui, 1, "the rudder command")
    if not np.isfinite(U0):
        raise MarineError(f"U0 must be finite, got {U0}")
    model = _lcontainer_model(float(U0))
    ours = np.array([xs[3], xs[4], xs[7], xs[5], U0, xs[1], xs[6], xs[2], xs[8]])
    f = model._derivative_unchecked(ours, d_c)
    back = [f[4], f[5], f[7], f[0], f[1], f[3], f[6], f[2], f[8]]
    return np.array(back), model.speed(xs[1])


def _tanker_model(h: float) -> _native.Tanker:
    return _ship_model("tanker", h, _native.Tanker)


def tanker(x: ArrayLike, ui: ArrayLike) -> tuple[FloatArray, float]:
    """``xdot, U = tanker(x, ui)``: the Van Berlekom & Goddard tanker in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.tanker` built at the depth ``ui[2]``.

    Parameters
    ----------
    x : array_like, shape (8,)
        ``[u, v, r, x, y, psi, delta, n]`` (m/s, rad/s, m, rad, rad, **rpm**).
    ui : array_like, shape (3,)
        ``[delta_c, n_c, h]``: rudder command (rad), shaft speed command (**rpm**), water depth
        (m).

    Returns
    -------
    xdot : ndarray, shape (8,)
        The derivative in MSS's order (``n_dot`` in rpm/s).
    U : float
        Speed ``sqrt(u^2 + v^2)`` (m/s).

    Notes
    -----
    MSS rejects ``h < 18.5`` m; this adapter rejects ``h <= 18.46`` m (the draft), where the
    shallow-water parameter ``z = T/(h - T)`` is infinite or negative. For a reversed shaft
    with ``c^2 = c_un u n + c_nn n^2 < 0`` MSS turns complex; the model uses no rudder inflow.

    Raises
    ------
    MarineError
        For wrong shapes, non-finite values, ``h`` at or below the draft, or ``u <= 0``.
    """
    xs = _ship_state(x, 8, "[u v r x y psi delta n_rpm]")
    us = _ship_input(ui, 3, "[delta_c, n_c_rpm, h]")
    model = _tanker_model(float(us[2]))
    ours = np.array([xs[3], xs[4], xs[5], xs[0], xs[1], xs[2], xs[6], xs[7] * _RPM_TO_RAD_S])
    f = model._derivative_unchecked(ours, [us[0], us[1] * _RPM_TO_RAD_S])
    back = [f[3], f[4], f[5], f[0], f[1], f[2], f[6], f[7] / _RPM_TO_RAD_S]
    return np.array(back), model.speed(ours)


def _navalvessel_model() -> _native.NavalVessel:
    return _ship_model("navalvessel", _MSS_NAVAL_RHO, lambda rho: _native.NavalVessel(rho, 9.81))


def navalvessel(x: ArrayLike, tau: ArrayLike) -> tuple[FloatArray, float]:
    """``xdot, U = navalvessel(x, tau)``: the Blanke & Christensen naval vessel in MSS's layout.

    A thin adapter over :func:`marine_dynamics.models.navalvessel` built with MSS's
    ``rho = 1014`` kg/m^3 and ``g = 9.81`` m/s^2.

    Parameters
    ----------
    x : array_like, shape (6,)
        ``[u, v, p, r, phi, psi]`` (m/s, rad/s, rad).
    tau : array_like, shape (4,)
        External ``[Xe, Ye, Ke, Ne]`` (N, N m).

    Returns
    -------
    xdot : ndarray, shape (6,)
        ``[u_dot, v_dot, p_dot, r_dot, phi_dot, psi_dot]``.
    U : float
        Speed ``sqrt(u^2 + v^2)`` (m/s).

    Notes
    -----
    Deliberate differences from MSS: the ``N_phi|uv|`` term is ``N_phi|uv| phi |u v|`` (MSS:
    ``phi |u phi|``, contradicting the coefficient's name and the sway and roll terms), and
    ``psi_dot = r cos(phi)`` (MSS: ``r``).

    Raises
    ------
    MarineError
        For wrong shapes or non-finite values.
    """
    xs = _ship_state(x, 6, "[u v p r phi psi]")
    ts = _ship_input(tau, 4, "[Xe, Ye, Ke, Ne]")
    model = _navalvessel_model()
    ours = np.array([0.0, 0.0, xs[4], xs[5], xs[0], xs[1], xs[2], xs[3]])
    f = model._derivative_unchecked(ours, ts)
    return np.array([f[4], f[5], f[6], f[7], f[2], f[3]]), model.speed(ours)


def _norrbin_model(name: str, U: float) -> _native.Norrbin:
    build = _native.Norrbin.frigate if name == "frigate" else _native.Norrbin.zeefakkel
    return _ship_model(name, U, build)


def _norrbin_call(
    name: str, r: float, U: float, delta: float, delta_c: float, d_r: float
) -> tuple[float, float, float]:
    for arg, v in (("r", r), ("U", U), ("delta", delta), ("delta_c", delta_c), ("d_r", d_r)):
        if not np.isfinite(v):
            raise MarineError(f"{arg} must be finite, got {v}")
    model = _norrbin_model(name, float(U))
    return float(r), model.acceleration(r, delta, d_r), model.rudder_rate(delta, delta_c)


def frigate(
    r: float, U: float, delta: float, delta_c: float, d_r: float = 0.0
) -> tuple[float, float, float]:
    """``psi_dot, r_dot, delta_dot = frigate(r, U, delta, delta_c, d_r)``: Norrbin frigate model.

    A thin adapter over :func:`marine_dynamics.models.frigate` (``T r_dot + n3 r^3 + r =
    K delta + d_r``, parameters interpolated at ``U``; rudder 30 deg, 10 deg/s, 1 s).

    Parameters
    ----------
    r : float
        Yaw rate (rad/s).
    U : float
        Speed (m/s), 5-12.
    delta : float
        Rudder angle (rad).
    delta_c : float
        Commanded rudder angle (rad).
    d_r : float
        Disturbance in the units of ``K delta`` (rad/s); MSS's help text calls it a moment.

    Returns
    -------
    psi_dot, r_dot, delta_dot : float
        rad/s, rad/s^2, rad/s.

    Raises
    ------
    MarineError
        For ``U`` outside 5-12 m/s or a non-finite argument.
    """
    return _norrbin_call("frigate", r, U, delta, delta_c, d_r)


def zeefakkel(
    r: float, U: float, delta: float, delta_c: float, d_r: float = 0.0
) -> tuple[float, float, float]:
    """``psi_dot, r_dot, delta_dot = zeefakkel(r, U, delta, delta_c, d_r)``: Norrbin Zeefakkel.

    A thin adapter over :func:`marine_dynamics.models.zeefakkel` (``T r_dot + 0.4 r^3 + r =
    K delta + d_r``, parameters interpolated at ``U``; rudder 30 deg, 10 deg/s, 1 s).

    Parameters
    ----------
    r : float
        Yaw rate (rad/s).
    U : float
        Speed (m/s), 1-7.
    delta : float
        Rudder angle (rad).
    delta_c : float
        Commanded rudder angle (rad).
    d_r : float
        Disturbance in the units of ``K delta`` (rad/s).

    Returns
    -------
    psi_dot, r_dot, delta_dot : float
        rad/s, rad/s^2, rad/s.

    Raises
    ------
    MarineError
        For ``U`` outside 1-7 m/s or a non-finite argument.
    """
    return _norrbin_call("zeefakkel", r, U, delta, delta_c, d_r)


def supply(
    x: ArrayLike | None = None, tau: ArrayLike | None = None
) -> tuple[FloatArray, float, FloatArray, FloatArray]:
    """``xdot, U, M, D = supply(x, tau)``: the linear supply-vessel DP model (MSS ``supply``).

    A thin adapter over :func:`marine_dynamics.models.supply`; MSS's state order
    ``[x, y, psi, u, v, r]`` is the model's. Called without arguments it uses ``x = 0``,
    ``tau = 0`` (MSS: ``[~,~,M,D] = supply()``).

    Parameters
    ----------
    x : array_like, shape (6,), optional
        ``[x, y, psi, u, v, r]`` (m, m, rad, m/s, m/s, rad/s).
    tau : array_like, shape (3,), optional
        ``[X, Y, N]`` (N, N, N m).

    Returns
    -------
    xdot : ndarray, shape (6,)
    U : float
        ``sqrt(u^2 + v^2)`` (m/s).
    M, D : ndarray, shape (3, 3)
        Mass and damping matrices.

    Raises
    ------
    MarineError
        For wrong shapes or non-finite values.
    """
    m = _native.Supply()
    xs = np.zeros(6) if x is None else x
    ts = np.zeros(3) if tau is None else tau
    return m._derivative_unchecked(xs, ts), m.speed(xs), m.mass_matrix(), m.damping_matrix()


def clarke83(
    U: float,
    L: float,
    B: float,
    T: float,
    Cb: float,
    R66: float,
    xg: float,
    T_surge: float | None = None,
) -> tuple[FloatArray, FloatArray]:
    """``M, N = clarke83(U, L, B, T, Cb, R66, xg, T_surge)``: Clarke (1983) linear matrices.

    A thin adapter over :func:`marine_dynamics.models.clarke83` (``rho = 1025`` as MSS); ``N`` is
    evaluated at ``U + 0.001`` m/s exactly as MSS does.

    Parameters
    ----------
    U : float
        Speed (m/s), >= 0.
    L, B, T : float
        Length, beam, draft (m).
    Cb : float
        Block coefficient, in (0, 1].
    R66 : float
        Yaw radius of gyration (m).
    xg : float
        CG position (m).
    T_surge : float, optional
        Surge time constant (s); default ``L`` (MSS).

    Returns
    -------
    M, N : ndarray, shape (3, 3)
        ``M nu_dot + N(U) nu = tau`` in surge, sway, yaw.

    Raises
    ------
    MarineError
        For invalid dimensions or a negative or non-finite speed.
    """
    if not (np.isfinite(U) and U >= 0.0):
        raise MarineError(f"U must be finite and >= 0, got {U}")
    m = _native.Clarke83(L, B, T, Cb, R66, xg, T_surge)
    return m.mass_matrix(), m.damping_matrix(U + 0.001)


def rig() -> tuple[
    FloatArray,
    FloatArray,
    FloatArray,
    FloatArray,
    FloatArray,
    FloatArray,
    FloatArray,
    float,
    float,
    float,
]:
    """``M, D, G, MRB, MA, rCG, rCB, T_z, T_phi, T_theta = rig()``: MSS's semi-submersible.

    A thin adapter over :func:`marine_dynamics.models.semisub` with ``mss_rig=True``,
    ``rho = 1026`` kg/m^3 and ``g = 9.81`` (MSS ``data_rig.m``): MSS's numbers exactly, including
    its dimensionally wrong waterplane moments (``GM_T = 53.7 m``, roll period 11.6 s). Use
    ``models.semisub()`` for the corrected rig.

    Returns
    -------
    M, D, G, MRB, MA : ndarray, shape (6, 6)
    rCG, rCB : ndarray, shape (3,)
        CG and CB relative to the CO at the keel (m).
    T_z, T_phi, T_theta : float
        Heave, roll and pitch periods (s).
    """
    m = _native.Semisub(True, _RHO_1026, 9.81)
    rg, rb = m.centers()
    tz, tphi, ttheta = m.natural_periods()
    return (
        m.mass_matrix(),
        m.damping_matrix(),
        m.restoring_matrix(),
        m.rigid_body_mass_matrix(),
        m.added_mass_matrix(),
        rg,
        rb,
        tz,
        tphi,
        ttheta,
    )


_wrap_call_forms(globals(), __all__)
