"""Ocean-current effects (Fossen 2021, Sec. 10.3; Antonelli Sec. 2.4.3; ``marine_core::current``).

For a current constant and irrotational in ``{n}`` with velocity ``v_c_ned`` (m/s), added mass
and damping act on the relative velocity ``nu_r = nu - nu_c`` with ``nu_c = [R^T v_c_ned; 0]``
and ``nu_c_dot = [-S(w) R^T v_c_ned; 0]``. ``R`` is the rotation from ``{b}`` to ``{n}`` (from
Euler angles or a quaternion alike).

Every result is checked in the native binding: finite arguments whose result overflows raise
:class:`~marine_dynamics.MarineError` naming the function and its inputs.
"""

from __future__ import annotations

from . import _native
from . import unit_checks as _unit_checks
from ._types import ArrayLike, FloatArray

__all__ = [
    "current_acceleration",
    "current_velocity",
    "current_velocity_ned",
    "disturbance_regressor",
    "persistent_regressor_body",
    "persistent_regressor_ned",
    "relative_velocity",
]


def current_velocity_ned(speed: float, direction: float, vertical: float = 0.0) -> FloatArray:
    """Current velocity in ``{n}``: ``[V_c cos(beta_c), V_c sin(beta_c), w_c]`` (m/s).

    Parameters
    ----------
    speed : float
        ``V_c`` (m/s), >= 0.
    direction : float
        ``beta_c`` (rad), the direction the current flows towards, from north towards east.
    vertical : float
        ``w_c`` (m/s, positive down).

    Returns
    -------
    ndarray, shape (3,)
    """
    _unit_checks.check_direction("direction", direction)
    return _native.current_velocity_ned(speed, direction, vertical)


def current_velocity(R: ArrayLike, v_c_ned: ArrayLike) -> FloatArray:  # noqa: N803
    """Current velocity in ``{b}`` as a 6-vector, ``nu_c = [R^T v_c_ned; 0, 0, 0]`` (m/s).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        Rotation from ``{b}`` to ``{n}``.
    v_c_ned : array_like, shape (3,)
        Current velocity in ``{n}`` (m/s).

    Returns
    -------
    ndarray, shape (6,)
    """
    return _native.current_velocity_body(R, v_c_ned)


def relative_velocity(nu: ArrayLike, R: ArrayLike, v_c_ned: ArrayLike) -> FloatArray:  # noqa: N803
    """Relative velocity ``nu_r = nu - [R^T v_c_ned; 0]`` (m/s, rad/s) (Antonelli eq. 2.41).

    Parameters
    ----------
    nu : array_like, shape (6,)
        Body velocity (m/s, rad/s).
    R : array_like, shape (3, 3)
        Rotation from ``{b}`` to ``{n}``.
    v_c_ned : array_like, shape (3,)
        Current velocity in ``{n}`` (m/s).

    Returns
    -------
    ndarray, shape (6,)
    """
    return _native.current_relative_velocity(nu, R, v_c_ned)


def current_acceleration(nu: ArrayLike, R: ArrayLike, v_c_ned: ArrayLike) -> FloatArray:  # noqa: N803
    """Rate of the body-frame current velocity ``nu_c_dot = [-S(w) R^T v_c_ned; 0]`` (m/s^2).

    From ``d/dt R^T = -S(w) R^T`` for a current constant in ``{n}``.

    Parameters
    ----------
    nu : array_like, shape (6,)
        Body velocity; only ``w = [p, q, r]`` (rad/s) is used.
    R : array_like, shape (3, 3)
        Rotation from ``{b}`` to ``{n}``.
    v_c_ned : array_like, shape (3,)
        Current velocity in ``{n}`` (m/s).

    Returns
    -------
    ndarray, shape (6,)
    """
    return _native.current_acceleration(nu, R, v_c_ned)


def disturbance_regressor(R: ArrayLike) -> FloatArray:  # noqa: N803
    """Regressor ``Phi_C = diag(R^T, R^T)`` of a disturbance constant in ``{n}`` (Antonelli 2.43).

    ``tau_C = Phi_C(R) theta_C`` with ``theta_C`` the force (N) and moment (N m) in ``{n}``.

    Returns
    -------
    ndarray, shape (6, 6)
    """
    return _native.current_disturbance_regressor(R)


def persistent_regressor_body(R: ArrayLike) -> FloatArray:  # noqa: N803
    """The 6x10 regressor of restoring plus a current constant in ``{b}`` (Antonelli eq. 2.55).

    ``g(R) + tau_C = Phi(R) theta`` with
    ``theta = [W - B, x_g W - x_b B, y_g W - y_b B, z_g W - z_b B, tau_C (6)]``.

    Returns
    -------
    ndarray, shape (6, 10)
    """
    return _native.current_persistent_regressor_body(R)


def persistent_regressor_ned(R: ArrayLike) -> FloatArray:  # noqa: N803
    """The 6x9 regressor of restoring plus a current constant in ``{n}`` (Antonelli eq. 2.56).

    ``theta = [r_g W - r_b B (3), f_C - (W - B) e3 (3), m_C (3)]``.

    Returns
    -------
    ndarray, shape (6, 9)
    """
    return _native.current_persistent_regressor_ned(R)
