"""Fixed-step simulation of a :class:`~marine_dynamics.Craft` or a vehicle model, in Rust.

``Simulator(craft, dt, method, attitude)`` steps ``x_dot = f(t, x, u)`` with the inputs held
constant over each step (zero-order hold). States are ``x = [eta; nu]``: 12 numbers with Euler
angles (``attitude='euler'``) or 13 with a unit quaternion (``attitude='quaternion'``, kept
normalised). For a :class:`~marine_dynamics.Craft` the inputs are
``u = tau = [X, Y, Z, K, M, N]`` (N, N m); for a model of :mod:`marine_dynamics.models` they
are its actuator commands (``model.input_names``, e.g. ``[delta_r, delta_s, n]`` for
:func:`~marine_dynamics.models.remus100`).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._types import ArrayLike, FloatArray

__all__ = ["INPUT_NAMES", "STATE_NAMES", "Model", "Simulator", "Trajectory"]

STATE_NAMES = {
    "euler": ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"),
    "quaternion": ("x", "y", "z", "eta", "eps1", "eps2", "eps3", "u", "v", "w", "p", "q", "r"),
}
"""The state names of each attitude form (units: m, rad or -, m/s, rad/s)."""

INPUT_NAMES = ("X", "Y", "Z", "K", "M", "N")
"""The input names of a craft (N, N m); a model has its own (``model.input_names``)."""


_MAX_ELEMENTS = 1 << 28
"""The largest array any simulation returns (as ``marine_dynamics._native``'s limit)."""


def _real(v: object, name: str) -> float:
    """``v`` as a float if it is a real number (not bool, complex, string or long double)."""
    ok = isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(
        v, (bool, np.bool_)
    )
    if not ok or (isinstance(v, np.floating) and np.dtype(type(v)).itemsize > 8):
        raise TypeError(f"{name} must be a real number (int or float), got {type(v).__name__}")
    return float(v)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Trajectory:
    """A simulated run.

    Attributes
    ----------
    t : ndarray, shape (N + 1,)
        Times (s).
    x : ndarray, shape (N + 1, n_x)
        States, ``x[0]`` the initial state.
    u : ndarray, shape (N, n_u)
        The input held over each step.
    state_names, input_names : tuple of str
        Column labels.
    """

    t: FloatArray
    x: FloatArray
    u: FloatArray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]

    def to_pandas(self) -> Any:
        """The states and inputs as a ``pandas.DataFrame`` indexed by time.

        The input row of the last time is NaN (no step starts there). Needs pandas.
        """
        try:
            pd = importlib.import_module("pandas")
        except ImportError as e:  # pragma: no cover (depends on the environment)
            raise ImportError("Trajectory.to_pandas needs pandas: pip install pandas") from e
        u = np.vstack([self.u, np.full((1, self.u.shape[1]), np.nan)])
        data = np.hstack([self.x, u])
        return pd.DataFrame(
            data, index=pd.Index(self.t, name="t"), columns=self.state_names + self.input_names
        )


# Every model the Simulator accepts: the native base class of every model and of Craft.
Model = _native.Model
"""What a :class:`Simulator` can simulate: any :class:`marine_dynamics.Model` (a craft or a model
of :mod:`marine_dynamics.models`)."""


class Simulator:
    """Fixed-step simulator of a craft or a vehicle model.

    Parameters
    ----------
    craft : Craft or a model
        The craft, or any model from :mod:`marine_dynamics.models` (e.g.
        :func:`~marine_dynamics.models.remus100`).
    dt : float
        Step size (s), > 0.
    method : {'rk4', 'heun', 'euler', 'semi_implicit_euler'}
        The integrator (see :mod:`marine_dynamics.integrators`).
    attitude : {'euler', 'quaternion'}
        The state form: ``[eta; nu; actuator states]`` with Euler angles (12 + k states for a
        6-DOF model; 3-DOF ship models have ``[x, y, psi, u, v, r, ...]``) or with a unit
        quaternion at index 3 (13 + k), for the models that have that form.
    load : marine_dynamics.environmental.Load, optional
        An environmental load ``w(t, eta, nu)`` (N, N m in the body frame) added at every
        derivative, evaluated in Rust (see :mod:`marine_dynamics.environmental`); only for
        models with a 6-DOF state.
    """

    def __init__(
        self,
        craft: Model,
        dt: float,
        method: str = "rk4",
        attitude: str = "euler",
        load: _native.Load | None = None,
    ) -> None:
        self._sim = _native.Simulator(craft, dt, method, attitude, load)
        # Immutable: read once, so that simulate adds as little as possible to the native call.
        self._dt = self._sim.dt
        self._n_u = self._sim.n_u
        self._state_names = tuple(self._sim.state_names)
        self._input_names = tuple(self._sim.input_names)

    @property
    def craft(self) -> Model:
        """The simulated craft or model, as given."""
        return self._sim.craft

    @property
    def load(self) -> _native.Load | None:
        """The environmental load applied at every derivative, or ``None``."""
        return self._sim.load

    @property
    def dt(self) -> float:
        """The step size (s)."""
        return self._dt

    @property
    def method(self) -> str:
        """The integrator's name."""
        return self._sim.method

    @property
    def attitude(self) -> str:
        """``'euler'`` or ``'quaternion'``."""
        return self._sim.attitude

    @property
    def n_x(self) -> int:
        """The number of states (12 or 13 for a craft; see ``state_names``)."""
        return self._sim.n_x

    @property
    def n_u(self) -> int:
        """The number of inputs (6 for a craft; a model's ``input_names``)."""
        return self._n_u

    @property
    def state_names(self) -> tuple[str, ...]:
        """The state names."""
        return self._state_names

    @property
    def input_names(self) -> tuple[str, ...]:
        """The input names."""
        return self._input_names

    def step(self, x: ArrayLike, u: ArrayLike, t: float = 0.0) -> FloatArray:
        """One step of ``dt`` from ``x`` with ``u`` held (for closed-loop control from Python).

        Parameters
        ----------
        x : array_like, shape (n_x,)
        u : array_like, shape (n_u,)
        t : float
            Time at the start of the step (s).

        Returns
        -------
        ndarray, shape (n_x,)
        """
        # The native step checks the shaft commands (unit_checks) while it reads u.
        return self._sim.step(x, u, t)

    def rhs(self, t: float, x: ArrayLike, u: ArrayLike) -> FloatArray:
        """The right-hand side ``f(t, x, u)``, e.g. for ``scipy.integrate.solve_ivp``.

        Returns
        -------
        ndarray, shape (n_x,)
        """
        return self._sim.rhs(t, x, u)

    def simulate(self, x0: ArrayLike, inputs: ArrayLike, t0: float = 0.0) -> Trajectory:
        """Simulate ``N = len(inputs)`` steps from ``x0`` (in Rust, the GIL released).

        Parameters
        ----------
        x0 : array_like, shape (n_x,)
            Initial state.
        inputs : array_like, shape (N, n_u)
            Input held over each step.
        t0 : float
            Initial time (s).

        Returns
        -------
        Trajectory
            ``t`` (N + 1,), ``x`` (N + 1, n_x), ``u`` (N, n_u).

        Raises
        ------
        MarineError
            Wrong shapes, non-finite values, or a step that fails (named by its index).
        """
        # The native call checks the types (no complex, string or masked inputs), the shapes and
        # the shaft commands (unit_checks) in its one pass over the inputs.
        x = self._sim.simulate(x0, inputs, t0)
        u = inputs if type(inputs) is np.ndarray else np.asarray(inputs)
        if u.dtype != np.float64:
            u = u.astype(np.float64)
        t = float(t0) + self._dt * np.arange(x.shape[0], dtype=np.float64)
        return Trajectory(t, x, u, self._state_names, self._input_names)

    def simulate_closed_loop(
        self,
        x0: ArrayLike,
        controller: Callable[[float, FloatArray], ArrayLike],
        n_steps: int,
        t0: float = 0.0,
    ) -> Trajectory:
        """Simulate ``n_steps`` steps with the input from a Python feedback law.

        At each step ``k`` the controller is called as ``u_k = controller(t_k, x_k)`` and
        ``u_k`` is held over the step (zero-order hold), so the result is exactly what
        :meth:`simulate` gives for the recorded inputs. Each step costs one Python call; for
        open-loop inputs use :meth:`simulate`, which runs entirely in Rust.

        Parameters
        ----------
        x0 : array_like, shape (n_x,)
            Initial state.
        controller : callable
            ``controller(t, x) -> u`` with ``t`` (s) a float, ``x`` an ndarray of shape
            ``(n_x,)`` (a copy) and ``u`` array_like of shape ``(n_u,)``.
        n_steps : int
            Number of steps, >= 0.
        t0 : float
            Initial time (s).

        Returns
        -------
        Trajectory
            ``t`` (N + 1,), ``x`` (N + 1, n_x), ``u`` (N, n_u) with the inputs the controller
            returned.

        Raises
        ------
        MarineError
            A controller output of the wrong shape or non-finite, a bad ``x0`` or ``n_steps``,
            or a step that fails (named by its index). An exception raised by the controller
            propagates unchanged.
        """
        if isinstance(n_steps, bool) or not isinstance(n_steps, (int, np.integer)) or n_steps < 0:
            raise _native.MarineError(f"n_steps must be an integer >= 0, got {n_steps!r}")
        n = int(n_steps)
        if (n + 1) * (self.n_x + self.n_u) > _MAX_ELEMENTS:
            raise MemoryError(
                f"n_steps = {n} would record {(n + 1) * (self.n_x + self.n_u)} numbers, more "
                f"than the limit of {_MAX_ELEMENTS} (2^28)"
            )
        t0 = _real(t0, "t0")
        xs = np.empty((n + 1, self.n_x))
        us = np.empty((n, self.n_u))
        x_init = np.asarray(x0, dtype=np.float64)
        if x_init.shape != (self.n_x,):
            raise _native.MarineError(f"x0 must have shape ({self.n_x},), got {x_init.shape}")
        if not np.all(np.isfinite(x_init)):
            raise _native.MarineError(f"x0 must be finite, got {x_init}")
        xs[0] = x_init
        for k in range(n):
            t = t0 + k * self.dt
            u = np.asarray(controller(t, xs[k].copy()), dtype=np.float64)
            if u.shape != (self.n_u,):
                raise _native.MarineError(
                    f"controller output at step {k} (t = {t} s) must have shape "
                    f"({self.n_u},), got {u.shape}"
                )
            if not np.all(np.isfinite(u)):
                raise _native.MarineError(
                    f"controller output at step {k} (t = {t} s) must be finite, got {u}"
                )
            us[k] = u  # the native step checks the shaft commands (unit_checks)
            try:
                xs[k + 1] = self._sim.step(xs[k], u, t)
            except _native.MarineError as e:
                raise _native.MarineError(f"step {k} (t = {t} s) failed: {e}") from e
        t_grid = t0 + self.dt * np.arange(n + 1, dtype=np.float64)
        return Trajectory(t_grid, xs, us, self.state_names, self.input_names)

    def simulate_batch(self, x0: ArrayLike, inputs: ArrayLike, t0: float = 0.0) -> FloatArray:
        """Simulate a batch of runs in parallel over all cores (GIL released).

        Parameters
        ----------
        x0 : array_like, shape (B, n_x)
            Initial states.
        inputs : array_like, shape (B, N, n_u) or (N, n_u)
            Inputs per run, or one input sequence shared by all.
        t0 : float
            Initial time (s).

        Returns
        -------
        ndarray, shape (B, N + 1, n_x)
        """
        return self._sim.simulate_batch(x0, inputs, t0)

    def __repr__(self) -> str:
        return repr(self._sim)
