"""Ocean-current effects (Fossen 2021, Sec. 10.3; Antonelli Sec. 2.4.3; ``marine_core::current``).

For a current constant and irrotational in ``{n}`` with velocity ``v_c_ned`` (m/s), added mass
and damping act on the relative velocity ``nu_r = nu - nu_c`` with ``nu_c = [R^T v_c_ned; 0]``
and ``nu_c_dot = [-S(w) R^T v_c_ned; 0]``. ``R`` is the rotation from ``{b}`` to ``{n}`` (from
Euler angles or a quaternion alike).

Every result is checked in the native binding: finite arguments whose result overflows raise
:class:`~marine_dynamics.MarineError` naming the function and its inputs.

Currents that vary (Rust ``marine_core::current::{gauss_markov, profile, varying}``):

* :class:`GaussMarkovProcess`: Fossen's first-order Gauss-Markov process
  ``x' = -mu (x - mean) + w`` (``E[w(t) w(s)] = sigma^2 delta(t - s)``) with limits, the exact
  or Euler discretisation and Fossen's limiter (a step leaving the limits is reversed);
  stationary variance ``sigma^2/(2 mu)``, correlation time ``1/mu``.
* :class:`GaussMarkovCurrent`: speed, direction and vertical component as three such processes
  driven by one seeded generator; ``simulate(t)`` gives numpy arrays.
* :class:`PowerLawProfile`, :class:`TabulatedProfile`: depth profiles (the 1/7 power law and the
  linear wind-generated profile of DNV-RP-C205 Sec. 4.1.4; measured rows), with the shear
  ``d v_c_ned / dz``.
* :class:`CurrentSeries`: a current given at sample times, linearly interpolated, with its
  time derivative.
* :func:`current_acceleration_varying`:
  ``nu_c_dot = [-S(w) R^T v_c_ned + R^T v_c_ned_dot; 0]`` for a current that varies along the
  path, ``v_c_ned_dot = d v_c/dt + (d v_c/dz) z_dot``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import _native
from . import unit_checks as _unit_checks
from ._types import ArrayLike, FloatArray

__all__ = [
    "CurrentRecord",
    "CurrentSeries",
    "GaussMarkovCurrent",
    "GaussMarkovProcess",
    "PowerLawProfile",
    "TabulatedProfile",
    "current_acceleration",
    "current_acceleration_varying",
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


def current_acceleration_varying(
    nu: ArrayLike,
    R: ArrayLike,  # noqa: N803
    v_c_ned: ArrayLike,
    v_c_ned_dot: ArrayLike,
) -> FloatArray:
    """Rate of the body-frame current ``nu_c_dot = [-S(w) R^T v_c_ned + R^T v_c_ned_dot; 0]``.

    For a current that varies in time and with depth, ``v_c_ned_dot`` (m/s^2) is its rate along
    the vehicle's path, ``d v_c/dt + (d v_c/dz) z_dot`` with ``z_dot`` the vehicle's vertical
    speed in ``{n}`` (see :class:`PowerLawProfile` and :class:`CurrentSeries` for the two
    parts). With ``v_c_ned_dot = 0`` it is :func:`current_acceleration`.

    Returns
    -------
    ndarray, shape (6,)
    """
    return _native.current_acceleration_varying(nu, R, v_c_ned, v_c_ned_dot)


def _1d(name: str, value: ArrayLike) -> FloatArray:
    """``value`` as a 1-D float array (a scalar becomes one element)."""
    a = np.asarray(value)
    if a.ndim == 0:
        a = a.reshape(1)
    return a  # the native call checks dtype, shape and finiteness, naming ``name``


class GaussMarkovProcess:
    """A first-order Gauss-Markov process ``x' = -mu (x - mean) + w`` with limits (Fossen 2021,
    Sec. 10.3: ``V_c' + mu V_c = w``, ``V_min <= V_c <= V_max``).

    Parameters
    ----------
    mu : float
        Rate ``mu >= 0`` (1/s); the correlation time is ``1/mu``; 0 gives a random walk.
    sigma : float
        White-noise intensity ``sigma >= 0`` (unit/sqrt(s)): ``E[w(t) w(s)] = sigma^2 delta``.
    mean : float
        The mean ``x_bar`` (0 is Fossen's equation), within the limits.
    limits : (float, float)
        ``(x_min, x_max)``, either may be infinite.
    limiter : {"reverse", "clamp"}
        ``"reverse"`` is Fossen's: a step that leaves the limits is taken backwards
        (``x_{k+1} = x_k - (x_{k+1} - x_k)``), then clamped if that leaves them too.
    method : {"exact", "euler"}
        ``"exact"``:
        ``x_{k+1} = mean + e^{-mu h}(x_k - mean) + sigma sqrt((1 - e^{-2 mu h})/(2 mu)) n_k``;
        ``"euler"``: Fossen's Euler step ``x_k - mu h (x_k - mean) + sigma sqrt(h) n_k``.

    Raises
    ------
    MarineError
        For a negative or non-finite ``mu`` or ``sigma``, ``limits`` not ordered, a ``mean``
        outside them, an unknown ``limiter`` or ``method``.
    """

    def __init__(
        self,
        mu: float,
        sigma: float,
        mean: float = 0.0,
        limits: tuple[float, float] = (-math.inf, math.inf),
        limiter: str = "reverse",
        method: str = "exact",
    ) -> None:
        lower, upper = limits
        variance, time = _native.gauss_markov_check(mu, sigma, mean, lower, upper, limiter, method)
        self._params = (
            float(mu),
            float(sigma),
            float(mean),
            float(lower),
            float(upper),
            limiter,
            method,
        )
        self._variance = variance
        self._time = time

    @property
    def mu(self) -> float:
        """``mu`` (1/s)."""
        return self._params[0]

    @property
    def sigma(self) -> float:
        """``sigma`` (unit/sqrt(s))."""
        return self._params[1]

    @property
    def mean(self) -> float:
        """The mean ``x_bar``."""
        return self._params[2]

    @property
    def limits(self) -> tuple[float, float]:
        """``(x_min, x_max)``."""
        return (self._params[3], self._params[4])

    @property
    def stationary_variance(self) -> float:
        """``sigma^2 / (2 mu)`` of the unlimited process (``inf`` for ``mu = 0``)."""
        return self._variance

    @property
    def correlation_time(self) -> float:
        """``1 / mu`` (s)."""
        return self._time

    def autocovariance(self, tau: ArrayLike) -> FloatArray:
        """The stationary autocovariance ``sigma^2/(2 mu) exp(-mu |tau|)`` at lags ``tau`` (s)."""
        return _native.gauss_markov_autocovariance(self._params, _1d("tau", tau))

    def coefficients(self, h: float) -> tuple[float, float]:
        """``(a, s)`` of the step ``x_{k+1} = mean + a (x_k - mean) + s n_k`` of ``h`` (s)."""
        return _native.gauss_markov_coefficients(self._params, h)

    def simulate(self, t: ArrayLike, x0: float | None = None, seed: int = 0) -> FloatArray:
        """One realisation at the times ``t`` (1-D, strictly increasing, s), ``x[0] = x0``
        (default: the mean), seeded: the same seed gives the same numbers.

        Returns
        -------
        ndarray, shape (len(t),)
        """
        return _native.gauss_markov_simulate(
            self._params, _1d("t", t), self.mean if x0 is None else x0, seed
        )

    def __repr__(self) -> str:
        mu, sigma, mean, lo, hi, limiter, method = self._params
        return (
            f"GaussMarkovProcess(mu={mu!r}, sigma={sigma!r}, mean={mean!r}, "
            f"limits=({lo!r}, {hi!r}), limiter={limiter!r}, method={method!r})"
        )


class CurrentRecord(NamedTuple):
    """A simulated current: times and components, each of shape ``(N,)``."""

    t: FloatArray
    """Times (s)."""
    speed: FloatArray
    """``V_c`` (m/s)."""
    direction: FloatArray
    """``beta_c`` (rad), the direction the current flows towards, from north."""
    vertical: FloatArray
    """``w_c`` (m/s, down)."""

    @property
    def velocity_ned(self) -> FloatArray:
        """``[V_c cos(beta_c), V_c sin(beta_c), w_c]`` (m/s), shape ``(N, 3)``."""
        return np.stack(
            [
                self.speed * np.cos(self.direction),
                self.speed * np.sin(self.direction),
                self.vertical,
            ],
            axis=1,
        )

    def series(self) -> CurrentSeries:
        """The record as a :class:`CurrentSeries` (linear between samples, with its rate)."""
        return CurrentSeries(self.t, self.speed, self.direction, self.vertical)


class GaussMarkovCurrent:
    """A current whose speed, direction and vertical component are Gauss-Markov processes
    (Fossen 2021, Sec. 10.3), driven by one seeded generator (three normals per step).

    Parameters
    ----------
    speed : GaussMarkovProcess
        ``V_c`` (m/s); its lower limit must be >= 0.
    direction : GaussMarkovProcess, optional
        ``beta_c`` (rad); default: constant 0 (north).
    vertical : GaussMarkovProcess, optional
        ``w_c`` (m/s, down); default: constant 0.
    initial : (float, float, float), optional
        ``[V_c, beta_c, w_c]`` at ``t[0]``; default: the three means.
    seed : int
        The generator's seed.
    """

    def __init__(
        self,
        speed: GaussMarkovProcess,
        direction: GaussMarkovProcess | None = None,
        vertical: GaussMarkovProcess | None = None,
        initial: ArrayLike | None = None,
        seed: int = 0,
    ) -> None:
        for name, p in (("speed", speed), ("direction", direction), ("vertical", vertical)):
            if p is not None and not isinstance(p, GaussMarkovProcess):
                raise TypeError(f"{name} must be a GaussMarkovProcess, got {type(p).__name__}")
        self.speed = speed
        self.direction = direction if direction is not None else GaussMarkovProcess(0.0, 0.0)
        self.vertical = vertical if vertical is not None else GaussMarkovProcess(0.0, 0.0)
        if initial is None:
            initial = (self.speed.mean, self.direction.mean, self.vertical.mean)
        self.initial = initial
        self.seed = seed
        self.simulate([0.0])  # validates the initial state and the speed's limits
        self.initial = np.array(initial, dtype=float)

    def simulate(self, t: ArrayLike) -> CurrentRecord:
        """One realisation at the times ``t`` (1-D, strictly increasing, s).

        Returns
        -------
        CurrentRecord
            ``t``, ``speed``, ``direction``, ``vertical`` (each ``(N,)``) and ``velocity_ned``
            ``(N, 3)``.
        """
        tt = _1d("t", t)
        out = _native.gauss_markov_current_simulate(
            self.speed._params,
            self.direction._params,
            self.vertical._params,
            self.initial,
            tt,
            self.seed,
        )
        return CurrentRecord(np.asarray(tt, dtype=float), out[:, 0], out[:, 1], out[:, 2])


class PowerLawProfile:
    """A surface current scaled with depth by ``((h - z)/h)^alpha`` (DNV-RP-C205 Sec. 4.1.4).

    ``alpha = 1/7`` with ``h`` the water depth is DNV's tidal current; ``alpha = 1`` with
    ``h = d0 = 50 m`` its wind-generated current (see :meth:`tidal`, :meth:`wind_generated`).
    The factor is 1 above the surface (``z < 0``) and 0 below ``h``; ``z`` is the depth (m,
    down). The whole velocity (the vertical part too) is scaled.

    Parameters
    ----------
    speed, direction, vertical : float
        The surface current ``V_c`` (m/s), ``beta_c`` (rad), ``w_c`` (m/s).
    depth : float
        ``h > 0`` (m).
    exponent : float
        ``alpha > 0``.
    """

    def __init__(
        self,
        speed: float,
        direction: float,
        depth: float,
        exponent: float = 1.0 / 7.0,
        vertical: float = 0.0,
    ) -> None:
        _unit_checks.check_direction("direction", direction)
        self._args = (speed, direction, vertical, depth, exponent)
        _native.depth_scaled_current(*self._args, np.zeros(0))  # validates

    @classmethod
    def tidal(cls, speed: float, direction: float, depth: float) -> PowerLawProfile:
        """DNV's tidal current: the 1/7 power law over the water depth ``depth`` (m)."""
        return cls(speed, direction, depth, 1.0 / 7.0)

    @classmethod
    def wind_generated(
        cls, speed: float, direction: float, reference_depth: float = 50.0
    ) -> PowerLawProfile:
        """DNV's wind-generated current: linear to zero at ``reference_depth`` (default 50 m)."""
        return cls(speed, direction, reference_depth, 1.0)

    def factor(self, z: ArrayLike) -> FloatArray:
        """``((h - z)/h)^alpha`` at the depths ``z`` (m), clamped to ``[0, h]``."""
        return _native.power_law_profile(self._args[3], self._args[4], _1d("z", z))[0]

    def slope(self, z: ArrayLike) -> FloatArray:
        """``d factor / dz`` (1/m) at the depths ``z`` (0 outside ``(0, h)``)."""
        return _native.power_law_profile(self._args[3], self._args[4], _1d("z", z))[1]

    def velocity(self, z: ArrayLike) -> FloatArray:
        """``v_c_ned`` (m/s) at the depths ``z``, shape ``(N, 3)``."""
        return _native.depth_scaled_current(*self._args, _1d("z", z))[0]

    def shear(self, z: ArrayLike) -> FloatArray:
        """``d v_c_ned / dz`` (1/s) at the depths ``z``, shape ``(N, 3)``."""
        return _native.depth_scaled_current(*self._args, _1d("z", z))[1]


class TabulatedProfile:
    """A measured current profile: rows ``(depth, speed, direction)`` interpolated linearly in
    depth (the direction along the shorter arc); the end rows hold above and below the table.

    Parameters
    ----------
    depth : array_like, shape (n,)
        Strictly increasing depths (m, down).
    speed : array_like, shape (n,)
        ``V_c >= 0`` (m/s).
    direction : array_like, shape (n,)
        ``beta_c`` (rad).
    """

    def __init__(self, depth: ArrayLike, speed: ArrayLike, direction: ArrayLike) -> None:
        _native.tabulated_profile(depth, speed, direction, np.zeros(0))  # validates
        self.depth = np.array(depth, dtype=float)
        self.speed = np.array(speed, dtype=float)
        self.direction = np.array(direction, dtype=float)

    def velocity(self, z: ArrayLike) -> FloatArray:
        """``v_c_ned`` (m/s) at the depths ``z``, shape ``(N, 3)``."""
        return _native.tabulated_profile(self.depth, self.speed, self.direction, _1d("z", z))[0]

    def shear(self, z: ArrayLike) -> FloatArray:
        """``d v_c_ned / dz`` (1/s) at the depths ``z``, shape ``(N, 3)``."""
        return _native.tabulated_profile(self.depth, self.speed, self.direction, _1d("z", z))[1]


class CurrentSeries:
    """A current given at sample times, ``(V_c, beta_c, w_c)`` linear between samples (the
    direction along the shorter arc), the first and last samples held outside.

    Its time derivative is that of the interpolant, the consistent choice for a sampled
    (Gauss-Markov) current: integrating it over a step gives back the change of the current.

    Parameters
    ----------
    time : array_like, shape (n,)
        Strictly increasing times (s).
    speed, direction, vertical : array_like, shape (n,)
        ``V_c >= 0`` (m/s), ``beta_c`` (rad), ``w_c`` (m/s, down; default zeros).
    """

    def __init__(
        self,
        time: ArrayLike,
        speed: ArrayLike,
        direction: ArrayLike,
        vertical: ArrayLike | None = None,
    ) -> None:
        if vertical is None:
            vertical = np.zeros(np.shape(time))
        _native.current_series(time, speed, direction, vertical, np.zeros(0))  # validates
        self.time = np.array(time, dtype=float)
        self.speed = np.array(speed, dtype=float)
        self.direction = np.array(direction, dtype=float)
        self.vertical = np.array(vertical, dtype=float)

    def _eval(self, t: ArrayLike) -> tuple[FloatArray, FloatArray]:
        return _native.current_series(self.time, self.speed, self.direction, self.vertical, t)

    def velocity(self, t: ArrayLike) -> FloatArray:
        """``v_c_ned`` (m/s) at the times ``t``, shape ``(N, 3)``."""
        return self._eval(_1d("t", t))[0]

    def rate(self, t: ArrayLike) -> FloatArray:
        """``d v_c_ned / dt`` (m/s^2) at the times ``t``, shape ``(N, 3)``."""
        return self._eval(_1d("t", t))[1]
